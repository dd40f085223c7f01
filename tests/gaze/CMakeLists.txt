# Gaze family (label plugins): the gaze row against closed forms and central finite differences on the
# HRP-2 model, a closed loop of the PD through the row, and the term loaded through the Controller.
if(TARGET stride_gaze_rows)
  add_executable(test_gaze_row test_gaze_row.cpp)
  target_link_libraries(test_gaze_row PRIVATE stride_gaze_rows stride_test_hrp2 GTest::gtest_main
    stride_compile_options)
  gtest_discover_tests(test_gaze_row PROPERTIES LABELS plugins DISCOVERY_TIMEOUT 30)
endif()

if(TARGET stride_gaze AND TARGET stride_core)
  add_executable(test_gaze_plugin test_gaze_plugin.cpp)
  target_link_libraries(test_gaze_plugin PRIVATE stride_gaze_rows stride_core stride_test_scratch GTest::gtest_main stride_compile_options)
  target_compile_definitions(test_gaze_plugin PRIVATE
    STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf"
    STRIDE_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
    STRIDE_GAZE_PLUGIN_DIR="$<TARGET_FILE_DIR:stride_gaze>")
  add_dependencies(test_gaze_plugin stride_gaze)
  gtest_discover_tests(test_gaze_plugin PROPERTIES LABELS plugins DISCOVERY_TIMEOUT 30)
endif()

# No allocation in Controller::update with the gaze hierarchy (it loads the walking and whole-body plugins).
if(TARGET stride_gaze AND TARGET stride_walking AND TARGET stride_wholebody AND TARGET stride_testing)
  add_executable(test_gaze_allocation test_gaze_allocation.cpp)
  target_link_libraries(test_gaze_allocation PRIVATE stride_core stride_testing GTest::gtest_main
    stride_compile_options)
  target_compile_definitions(test_gaze_allocation PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_gaze_allocation stride_gaze stride_walking stride_wholebody)
  gtest_discover_tests(test_gaze_allocation PROPERTIES LABELS plugins DISCOVERY_TIMEOUT 30)
endif()

# The host's <outputs signals> on gaze_follow (label scenario).
if(TARGET stride_sim_host AND TARGET stride_gaze AND TARGET stride_walking AND TARGET stride_wholebody)
  add_executable(test_gaze_host test_gaze_host.cpp)
  target_link_libraries(test_gaze_host PRIVATE stride_sim_host stride_model stride_test_scratch GTest::gtest_main stride_compile_options)
  target_compile_definitions(test_gaze_host PRIVATE
    STRIDE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/configs/scenarios"
    STRIDE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs"
    STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
  add_dependencies(test_gaze_host stride_gaze stride_walking stride_wholebody)
  gtest_discover_tests(test_gaze_host PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 30)
endif()

# Scenario acceptance (label scenario): configs/scenarios/gaze_follow.xml through stride-sim on the ideal
# engine, checked by check_gaze_follow.py on log.csv (gaze error after each move, base yaw toward the targets
# behind). The short run (13 s, 2 s wall) covers three reachable moves and the first target behind the left
# shoulder; the full runs (label scenario_full, -DSTRIDE_SCENARIO_FULL=ON) the whole 25 s, also on ODE.
find_program(STRIDE_GAZE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(TARGET stride-sim AND STRIDE_GAZE_PYTHON)
  function(gaze_scenario_test name engine duration reachable behind label)
    add_test(NAME ${name}
      COMMAND ${CMAKE_COMMAND}
        -DSTRIDE_SIM=$<TARGET_FILE:stride-sim> -DPYTHON=${STRIDE_GAZE_PYTHON}
        -DSCENARIO=${PROJECT_SOURCE_DIR}/configs/scenarios/gaze_follow.xml
        -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_gaze_follow.py
        -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name} -DENGINE=${engine} -DDURATION=${duration}
        "-DREACHABLE=${reachable}" "-DBEHIND=${behind}"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_gaze_follow.cmake)
    set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT 3600)
  endfunction()
  gaze_scenario_test(scenario_gaze_follow_ideal_short ideal 13 "1;4;7" "10" scenario)
  if(STRIDE_SCENARIO_FULL)
    gaze_scenario_test(scenario_gaze_follow_ideal_full ideal 25 "1;4;7;16" "10;22" scenario_full)
    gaze_scenario_test(scenario_gaze_follow_ode_full ode 25 "1;4;7;16" "10;22" scenario_full)
  endif()
endif()
