# Tests of the simulation host's ODE engine (label scenario).
if(NOT TARGET stride_sim_ode)
  return()
endif()

add_executable(stride_test_sim_ode
  test_ode_sign.cpp
  test_ode_pendulum.cpp
  test_ode_state.cpp
  test_ode_free_fall.cpp
  test_ode_pulse.cpp
  test_ode_contacts.cpp)
target_link_libraries(stride_test_sim_ode PRIVATE stride_sim_ode stride_compile_options GTest::gtest_main)
target_compile_definitions(stride_test_sim_ode PRIVATE
  STRIDE_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
gtest_discover_tests(stride_test_sim_ode PROPERTIES LABELS scenario)

# ODE against our own rigid-body dynamics (needs the model room).
if(TARGET stride_model)
  add_executable(stride_test_sim_ode_vs_model test_ode_vs_model.cpp test_ode_standing.cpp)
  target_link_libraries(stride_test_sim_ode_vs_model PRIVATE stride_sim_ode stride_model stride_compile_options
                        GTest::gtest_main)
  target_compile_definitions(stride_test_sim_ode_vs_model PRIVATE
    STRIDE_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
  gtest_discover_tests(stride_test_sim_ode_vs_model PROPERTIES LABELS scenario)
endif()

# No heap allocation while stepping (interposes malloc, hence its own executable).
add_executable(stride_test_sim_ode_allocation test_ode_allocation.cpp)
target_link_libraries(stride_test_sim_ode_allocation PRIVATE stride_sim_ode stride_compile_options GTest::gtest_main)
target_compile_definitions(stride_test_sim_ode_allocation PRIVATE
  STRIDE_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
gtest_discover_tests(stride_test_sim_ode_allocation PROPERTIES LABELS scenario)
