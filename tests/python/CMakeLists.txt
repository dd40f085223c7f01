# The `stride` Python package (label python; docs/python.md): pytest under Debian's /usr/bin/python3 on the
# package assembled in <build>/python — the controller, the model against framework/model's own results (the
# helper test_python_model_values), the simulation host, and the examples of docs/python.md.
if(TARGET stride_python_core)
  stride_python_lacks(python_missing ${STRIDE_PYTHON_EXECUTABLE} pytest numpy pandas)
endif()
if(NOT TARGET stride_python_core OR python_missing)
  message(STATUS "tests/python: needs the Python package (framework/python) and pytest, numpy and pandas for "
                 "${STRIDE_PYTHON_EXECUTABLE} (packages.debian); not registered")
  return()
endif()

add_executable(test_python_model_values model_values.cpp)
target_link_libraries(test_python_model_values PRIVATE stride_model stride_compile_options)

function(stride_python_test name file)
  add_test(NAME python_${name}
           COMMAND ${STRIDE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${STRIDE_PYTHON_PACKAGE_DIR};STRIDE_TEST_MODEL_VALUES=$<TARGET_FILE:test_python_model_values>;STRIDE_CHECK=$<TARGET_FILE:stride-check>;MPLBACKEND=Agg")
endfunction()

stride_python_test(model test_model.py)
stride_python_test(controller test_controller.py)
stride_python_test(kinematics test_kinematics.py)
if(TARGET stride_python_sim)
  stride_python_test(sim test_sim.py)
  stride_python_test(log test_log.py)
  set_property(TEST python_log APPEND PROPERTY ENVIRONMENT "STRIDE_SIM=$<TARGET_FILE:stride-sim>")
  stride_python_test(guide test_guide.py)
  stride_python_test(hand_accuracy test_hand_accuracy.py)
endif()
# The guide's example blocks are those files, verbatim (the same check as docs/authoring-plugins.md's).
add_test(NAME python_guide_code_is_the_examples
  COMMAND ${STRIDE_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/core/check_guide_code.py
          ${PROJECT_SOURCE_DIR}/docs/python.md ${CMAKE_CURRENT_SOURCE_DIR}/examples)
set_tests_properties(python_guide_code_is_the_examples PROPERTIES LABELS python)
