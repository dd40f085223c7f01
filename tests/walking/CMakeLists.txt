# Walking preview tests (label controller): condensing vs exact simulation, capturability, frames,
# bounds, step schedule, swing foot, LexLS snapshot structure, closed-loop preview.
add_executable(test_walking
  test_point_mass.cpp
  test_preview_maps.cpp
  test_step_schedule.cpp
  test_swing_foot.cpp
  test_lexls_structure.cpp
  test_closed_loop.cpp
  test_step_heading.cpp
  test_external_force.cpp)
target_link_libraries(test_walking PRIVATE stride_walking_balance stride_hqp GTest::gtest_main stride_compile_options)
target_compile_definitions(test_walking PRIVATE
  STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_walking PROPERTIES LABELS controller)

# J*, the recoverable impulse of the walking model: closed forms and properties (library only).
add_executable(test_walking_jstar test_jstar.cpp)
target_link_libraries(test_walking_jstar PRIVATE stride_walking_balance GTest::gtest_main stride_compile_options)
gtest_discover_tests(test_walking_jstar TEST_PREFIX jstar. PROPERTIES LABELS controller)

# Separate program: it links the malloc interposer to count allocations.
add_executable(test_walking_allocation test_no_allocation.cpp)
target_link_libraries(test_walking_allocation PRIVATE stride_walking_preview stride_testing
  GTest::gtest_main stride_compile_options)
gtest_discover_tests(test_walking_allocation PROPERTIES LABELS controller)

# The walking plugin (stride_walking) through the Controller: terms vs the library maps, components.
if(TARGET stride_walking AND TARGET stride_core)
  add_executable(test_walking_plugin test_plugin_terms.cpp test_planned_footsteps.cpp test_anchor_term.cpp)
  target_link_libraries(test_walking_plugin PRIVATE stride_core stride_walking_preview stride_test_scratch
    stride::plugin_interfaces GTest::gtest_main stride_compile_options)
  target_compile_definitions(test_walking_plugin PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_walking_plugin stride_walking)
  gtest_discover_tests(test_walking_plugin PROPERTIES LABELS controller)
endif()

# Programs that load the HRP-2 walking hierarchy files with the whole-body plugins (label controller).
if(TARGET stride_walking AND TARGET stride_wholebody AND TARGET stride_core)
  function(stride_walking_hierarchy_test name source)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE stride_core ${ARGN} GTest::gtest_main stride_compile_options)
    target_compile_definitions(${name} PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(${name} stride_walking stride_wholebody)
    gtest_discover_tests(${name} PROPERTIES LABELS controller)
  endfunction()
  # Sizes, physics of the solution.
  stride_walking_hierarchy_test(test_walking_hierarchy test_walking_hierarchy.cpp stride::plugin_interfaces)
  # Closed loop on an ideal integrator (a few seconds of simulated time).
  stride_walking_hierarchy_test(test_walking_closed_loop test_walking_closed_loop.cpp stride::plugin_interfaces)
  # No heap allocation in Controller::update while walking (separate program: it interposes malloc).
  stride_walking_hierarchy_test(test_walking_plugin_allocation test_plugin_allocation.cpp stride_testing
    stride::plugin_interfaces)
  # stride-jstar's command line on configs/hrp2_walking.xml (it loads the collision plugin too).
  if(TARGET stride-jstar AND TARGET stride_collision)
    add_executable(test_walking_jstar_tool test_jstar_tool.cpp)
    target_link_libraries(test_walking_jstar_tool PRIVATE GTest::gtest_main stride_compile_options)
    target_compile_definitions(test_walking_jstar_tool PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      STRIDE_JSTAR="$<TARGET_FILE:stride-jstar>")
    add_dependencies(test_walking_jstar_tool stride-jstar stride_walking stride_wholebody stride_collision)
    gtest_discover_tests(test_walking_jstar_tool TEST_PREFIX jstar. PROPERTIES LABELS controller)
  endif()
endif()
