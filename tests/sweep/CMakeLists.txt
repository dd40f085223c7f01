# The sweep runner (sim/sweep, docs/sweeps.md), label `sweep`: the sweep file, the bisection and the outputs
# with closed-form stand-ins for stride-sim and stride-jstar; then the tiny sweeps through the real stride-sim
# (ideal engine), resumed after SIGKILL and SIGINT, and on a real Dask cluster on 127.0.0.1.
set(sweep_python /usr/bin/python3)
if(NOT EXISTS ${sweep_python})
  message(STATUS "tests/sweep: no /usr/bin/python3; the sweep tests are not registered")
  return()
endif()
stride_python_lacks(sweep_python_missing ${sweep_python} tqdm matplotlib)
if(sweep_python_missing)
  message(STATUS "tests/sweep: /usr/bin/python3 lacks tqdm or matplotlib (packages.debian); not registered")
  return()
endif()
stride_python_lacks(sweep_no_dask ${sweep_python} distributed)

set(sweep_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${sweep_work})

function(stride_sweep_test name script)
  add_test(NAME ${name} COMMAND ${sweep_python} -W ignore::DeprecationWarning -W ignore::ResourceWarning
           ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS sweep TIMEOUT 300
    ENVIRONMENT "STRIDE_SIM=$<TARGET_FILE:stride-sim>;STRIDE_LOG=$<TARGET_FILE:stride-log>;SWEEP_TEST_WORK=${sweep_work}")
endfunction()

stride_sweep_test(sweep_file test_sweep_file.py)
stride_sweep_test(sweep_bisection test_bisection.py)
stride_sweep_test(sweep_outputs test_outputs.py)
stride_sweep_test(sweep_tiny_sim test_tiny_sim.py)
stride_sweep_test(sweep_resume_sigkill test_resume.py KILL)
stride_sweep_test(sweep_resume_sigint test_resume.py INT)
if(sweep_no_dask)
  message(STATUS "tests/sweep: no Dask distributed for /usr/bin/python3 (python3-distributed); Dask tests skipped")
else()
  stride_sweep_test(sweep_dask_vs_local test_dask.py local)
  stride_sweep_test(sweep_dask_worker_death test_dask.py death)
endif()

# The full maps of docs/balance.md (label sweep_full; tens of minutes on 2 cores), registered only with
#   cmake -B build -DSTRIDE_SWEEP_FULL=ON && ctest --test-dir build -L sweep_full
# Each checks that every cell is decided and has its J*, and that no all-phase limit is below the floor
# (the smallest all-phase limit measured on that map, rounded down).
option(STRIDE_SWEEP_FULL "Register the full push-recovery maps (label sweep_full)" OFF)
function(stride_sweep_full_map file engine floor)
  add_test(NAME sweep_full_${file}_${engine}
           COMMAND ${sweep_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_full_map.py
                   ${PROJECT_SOURCE_DIR}/configs/sweeps/${file}.xml ${engine} ${sweep_work}/full_${file}_${engine} ${floor})
  set_tests_properties(sweep_full_${file}_${engine} PROPERTIES LABELS sweep_full TIMEOUT 7200
    ENVIRONMENT "STRIDE_SIM=$<TARGET_FILE:stride-sim>;STRIDE_JSTAR=$<TARGET_FILE:stride-jstar>")
endfunction()
if(STRIDE_SWEEP_FULL AND TARGET stride-jstar)
  stride_sweep_full_map(push_map ideal 9)
  stride_sweep_full_map(push_map_coarse ode 8)
endif()
