# Tests of the simulation host's ODE engine (label scenario).
if(NOT TARGET stride_sim_ode)
  return()
endif()

add_executable(test_sim_ode
  test_ode_sign.cpp
  test_ode_pendulum.cpp
  test_ode_state.cpp
  test_ode_free_fall.cpp
  test_ode_pulse.cpp
  test_ode_contacts.cpp
  test_ode_obstacles.cpp)
target_link_libraries(test_sim_ode PRIVATE stride_sim_ode stride_compile_options GTest::gtest_main)
target_compile_definitions(test_sim_ode PRIVATE
  STRIDE_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
gtest_discover_tests(test_sim_ode PROPERTIES LABELS scenario)

# ODE against our own rigid-body dynamics (needs the model room).
if(TARGET stride_model)
  add_executable(test_sim_ode_vs_model test_ode_vs_model.cpp test_ode_standing.cpp)
  target_link_libraries(test_sim_ode_vs_model PRIVATE stride_sim_ode stride_model stride_compile_options
                        GTest::gtest_main)
  target_compile_definitions(test_sim_ode_vs_model PRIVATE
    STRIDE_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
  gtest_discover_tests(test_sim_ode_vs_model PROPERTIES LABELS scenario)
endif()

# No heap allocation while stepping (interposes malloc, hence its own executable).
add_executable(test_sim_ode_allocation test_ode_allocation.cpp)
target_link_libraries(test_sim_ode_allocation PRIVATE stride_sim_ode stride_testing
                      stride_compile_options GTest::gtest_main)
target_compile_definitions(test_sim_ode_allocation PRIVATE
  STRIDE_SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
gtest_discover_tests(test_sim_ode_allocation PROPERTIES LABELS scenario)

# The host's per-foot log columns on ODE (needs the host and the whole-body plugins of configs/hrp2_stand.xml).
if(TARGET stride_sim_host AND TARGET stride_wholebody)
  add_executable(test_sim_host_foot_wrench test_host_foot_wrench.cpp)
  target_link_libraries(test_sim_host_foot_wrench PRIVATE stride_sim_host stride_test_scratch stride_compile_options GTest::gtest_main)
  target_compile_definitions(test_sim_host_foot_wrench PRIVATE
    STRIDE_SIM_SCENARIOS="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
  add_dependencies(test_sim_host_foot_wrench stride_wholebody)
  gtest_discover_tests(test_sim_host_foot_wrench PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 60)
endif()

# The walking controller on ODE, torque-controlled, through stride_scenario_test (tests/scenario: stride-sim
# with checks on summary.json). walk_in_place, 3 s with the paper's 5 ms zero-order hold: no fall, at least
# 2 steps, the measured CoP in the support. reach, 4 s: past the 1.64 s where it used to fall (the soft
# corner contacts capped at 300 N, then the CoP on the sole's edge; docs/sim.md "ODE results"), every cycle
# solved. Full runs (label scenario_full): reach over its 15 s at both control periods with the paper's
# Test 1 checks, and walk_in_place at 1 ms with its drift bound.
if(TARGET stride-sim AND COMMAND stride_scenario_test)
  stride_scenario_test(NAME sim_ode_walk_in_place_5ms SCENARIO walk_in_place.xml ENGINE ode DURATION 3 PERIOD 0.005
    CHECKS "fell=false;steps_taken>=2;status.solved==600;cop_inside_support_ratio>=0.99")
  stride_scenario_test(NAME sim_ode_reach_5ms SCENARIO reach.xml ENGINE ode DURATION 4 PERIOD 0.005
    CHECKS "fell=false;steps_taken>=4;status.solved==800;cop_inside_support_ratio>=0.99")
  foreach(period 0.005 0.001)
    string(REPLACE "0.00" "" ms ${period})
    stride_scenario_test(NAME sim_ode_reach_${ms}ms_full SCENARIO reach.xml ENGINE ode PERIOD ${period} FULL
      CHECKS "fell=false;steps_taken>4;final_hand_error_m<0.03;cop_inside_support_ratio>=0.99")
  endforeach()
  stride_scenario_test(NAME sim_ode_walk_in_place_1ms_full SCENARIO walk_in_place.xml ENGINE ode PERIOD 0.001 FULL
    CHECKS "fell=false;steps_taken>4;cop_inside_support_ratio>=0.99;feet_drift_m<0.05;base_drift_m<0.05")
endif()
