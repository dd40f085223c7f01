# Oracle tests of the HQP solver (label hqp):
#   test_hqp_lexls_io   LexLS file format (round trip, 1-based indices, malformed files) and the
#                              stride-hqp command line (exit codes, JSON)            [GoogleTest]
#   hqp_oracle_cascade_check   the cascade oracle itself on closed-form hierarchies  [Python]
#   hqp_oracle_<family>        random hierarchies: stride-hqp vs the cascade of QPs  [Python + cvxopt]
#   hqp_oracle_lexls_snapshot  test_01.dat: stride-hqp cold/warm and the cascade reach #Solution's norms
#   hqp_oracle_detects_errors  the driver catches a solver whose x is off by 1e-4
#   hqp_oracle_regressions     hierarchies (regressions/) on which stride-hqp once disagreed
# The Python tests need an interpreter that imports cvxopt and numpy (Debian's python3-cvxopt belongs to
# /usr/bin/python3). Without one they are registered to fail with a message saying so.

add_executable(stride-hqp-gen random_hierarchy.cpp)
target_link_libraries(stride-hqp-gen PRIVATE stride_hqp stride_compile_options)

set(STRIDE_LEXLS_DEFAULT ${PROJECT_SOURCE_DIR}/../shared/data/lexls/test_01.dat)

add_executable(test_hqp_lexls_io test_lexls_io.cpp test_cli.cpp)
target_link_libraries(test_hqp_lexls_io PRIVATE stride_hqp GTest::gtest_main stride_compile_options)
target_compile_definitions(test_hqp_lexls_io PRIVATE
  STRIDE_HQP_TOOL="$<TARGET_FILE:stride-hqp>"
  STRIDE_LEXLS_DEFAULT="${STRIDE_LEXLS_DEFAULT}"
  STRIDE_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(test_hqp_lexls_io stride-hqp)
gtest_discover_tests(test_hqp_lexls_io PROPERTIES LABELS hqp)

# --- Python with cvxopt + numpy ---
if(NOT STRIDE_ORACLE_PYTHON)
  find_program(_stride_path_python3 NAMES python3)
  foreach(candidate /usr/bin/python3 ${_stride_path_python3})
    if(EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import cvxopt, numpy" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(STRIDE_ORACLE_PYTHON ${candidate} CACHE FILEPATH "Python interpreter with cvxopt and numpy (HQP oracle)")
        break()
      endif()
    endif()
  endforeach()
endif()

set(oracle_families equality inequality conflict degenerate bounds unique sparse vertex)
set(oracle_count_equality 200)
set(oracle_count_inequality 220)
set(oracle_count_conflict 220)
set(oracle_count_degenerate 220)
set(oracle_count_bounds 200)
set(oracle_count_sparse 200)
set(oracle_count_vertex 200)
set(oracle_count_unique 220)

if(NOT STRIDE_ORACLE_PYTHON)
  set(_msg "no Python interpreter that imports cvxopt and numpy was found (tried /usr/bin/python3 and python3 on PATH); install python3-cvxopt python3-numpy or set -DSTRIDE_ORACLE_PYTHON=<interpreter>")
  message(WARNING "HQP oracle tests: ${_msg}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/missing_python.cmake "message(FATAL_ERROR \"${_msg}\")\n")
  foreach(name cascade_check lexls_snapshot detects_errors regressions ${oracle_families})
    add_test(NAME hqp_oracle_${name} COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_BINARY_DIR}/missing_python.cmake)
    set_tests_properties(hqp_oracle_${name} PROPERTIES LABELS hqp)
  endforeach()
  return()
endif()

set(_py ${STRIDE_ORACLE_PYTHON} -B)  # -B: no __pycache__ in the source tree
add_test(NAME hqp_oracle_cascade_check COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/check_cascade.py)
set_tests_properties(hqp_oracle_cascade_check PROPERTIES LABELS hqp TIMEOUT 60)

add_test(NAME hqp_oracle_lexls_snapshot
  COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/check_lexls_snapshot.py
          --tool $<TARGET_FILE:stride-hqp> --default ${STRIDE_LEXLS_DEFAULT})
set_tests_properties(hqp_oracle_lexls_snapshot PROPERTIES LABELS hqp TIMEOUT 120 SKIP_RETURN_CODE 77)

# the driver must catch a slightly wrong solver (x moved by 1e-4): guards against a vacuous oracle
add_test(NAME hqp_oracle_detects_errors
  COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/check_oracle_detects.py --python ${STRIDE_ORACLE_PYTHON}
          --tool $<TARGET_FILE:stride-hqp> --generator $<TARGET_FILE:stride-hqp-gen>
          --workdir ${CMAKE_CURRENT_BINARY_DIR}/detects_errors)
set_tests_properties(hqp_oracle_detects_errors PROPERTIES LABELS hqp TIMEOUT 120)

# hierarchies on which stride-hqp once disagreed with the cascade (regressions/README.md says where from),
# with the iteration cap of the walking hierarchies (hrp2_walking_3level.xml: 1000; from the perturbed
# cascade solution its cycles take up to 207 changes)
add_test(NAME hqp_oracle_regressions
  COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/run_oracle.py --tool "$<TARGET_FILE:stride-hqp> --max-iterations 1000"
          --input-dir ${CMAKE_CURRENT_SOURCE_DIR}/regressions --family regressions --perturbed-every 1
          --workdir ${CMAKE_CURRENT_BINARY_DIR}/regressions)
set_tests_properties(hqp_oracle_regressions PROPERTIES LABELS hqp TIMEOUT 120)

set(_seed 1000)
foreach(family IN LISTS oracle_families)
  math(EXPR _seed "${_seed} + 1")
  add_test(NAME hqp_oracle_${family}
    COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/run_oracle.py
            --tool $<TARGET_FILE:stride-hqp> --generator $<TARGET_FILE:stride-hqp-gen>
            --family ${family} --count ${oracle_count_${family}} --seed ${_seed}
            --workdir ${CMAKE_CURRENT_BINARY_DIR}/${family})
  set_tests_properties(hqp_oracle_${family} PROPERTIES LABELS hqp TIMEOUT 300)
endforeach()
