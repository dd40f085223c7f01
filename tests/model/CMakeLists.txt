# Model room tests (label dynamics): closed forms, MuJoCo 2.2.2 as an oracle, finite differences, allocation.
find_library(MUJOCO_LIBRARY mujoco)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)

set(model_test_defs
  STRIDE_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(test_model
  test_loading.cpp test_closed_form.cpp test_derivatives.cpp test_consistency.cpp)
target_link_libraries(test_model PRIVATE stride_model GTest::gtest_main stride_compile_options)
target_compile_definitions(test_model PRIVATE ${model_test_defs})
gtest_discover_tests(test_model PROPERTIES LABELS dynamics)

# Counts every malloc while the algorithms run: a program of its own because it replaces the allocator.
add_executable(test_model_allocation test_allocation.cpp)
target_link_libraries(test_model_allocation PRIVATE stride_model stride_testing GTest::gtest_main
                      stride_compile_options)
target_compile_definitions(test_model_allocation PRIVATE ${model_test_defs})
gtest_discover_tests(test_model_allocation PROPERTIES LABELS dynamics)

if(MUJOCO_LIBRARY AND MUJOCO_INCLUDE_DIR)
  add_executable(test_model_mujoco test_mujoco.cpp)
  target_include_directories(test_model_mujoco PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(test_model_mujoco PRIVATE stride_model ${MUJOCO_LIBRARY} GTest::gtest_main
                        stride_compile_options)
  target_compile_definitions(test_model_mujoco PRIVATE ${model_test_defs})
  gtest_discover_tests(test_model_mujoco PROPERTIES LABELS dynamics)
else()
  message(WARNING "MuJoCo (libmujoco-dev) not found: the MuJoCo oracle tests of the model are not built")
endif()

# The model-info tool on HRP-2 (mass and half-sitting CoM height of robots/hrp2) and on a missing file.
if(EXISTS ${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf)
  add_test(NAME model_info.hrp2 COMMAND stride-model-info ${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf)
  set_tests_properties(model_info.hrp2 PROPERTIES LABELS dynamics
    PASS_REGULAR_EXPRESSION "nq, nv +37, 36.*total mass +58\\.000 kg.*half_sitting.*height 0\\.81")
endif()
add_test(NAME model_info.missing_file COMMAND stride-model-info ${CMAKE_CURRENT_SOURCE_DIR}/data/none.urdf)
set_tests_properties(model_info.missing_file PROPERTIES LABELS dynamics
  PASS_REGULAR_EXPRESSION "error: URDF '.*none\\.urdf': cannot open the file")
