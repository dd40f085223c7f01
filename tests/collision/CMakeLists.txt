# Collision avoidance (plugins/collision): the damper in closed form, rows against finite differences on the
# HRP-2 model (label controller); the plugin through the Controller,
# its error messages and an out-of-tree build of the family loaded by the already-built stride-sim (label
# plugins).
if(NOT TARGET stride_collision_rows OR NOT TARGET stride_geometry)
  return()
endif()
add_executable(test_collision_rows test_damper.cpp test_rows.cpp)
target_link_libraries(test_collision_rows PRIVATE stride_collision_rows stride_geometry stride_model GTest::gtest_main
  stride_compile_options)
target_compile_definitions(test_collision_rows PRIVATE STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
gtest_discover_tests(test_collision_rows PROPERTIES LABELS controller DISCOVERY_TIMEOUT 30)

if(TARGET stride_collision AND TARGET stride_core)
  add_executable(test_collision_plugin test_plugin.cpp)
  target_link_libraries(test_collision_plugin PRIVATE stride_test_scratch stride_core stride_model stride_geometry stride_collision_rows
    stride_testing GTest::gtest_main stride_compile_options)
  target_compile_definitions(test_collision_plugin PRIVATE
    STRIDE_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
    STRIDE_COLLISION_PLUGIN_DIR="$<TARGET_FILE_DIR:stride_collision>")
  add_dependencies(test_collision_plugin stride_collision)
  gtest_discover_tests(test_collision_plugin PROPERTIES LABELS plugins DISCOVERY_TIMEOUT 30)
endif()

# plugins/collision built out of tree against an install of this build and loaded by the already-built
# stride-sim / stride-check (cmake --install needs the whole build: ./stride build).
if(TARGET stride-sim AND TARGET stride-check)
  add_test(NAME collision_plugin_out_of_tree
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/oot
      -DGENERATOR=${CMAKE_GENERATOR}
      -DSTRIDE_SIM=$<TARGET_FILE:stride-sim>
      -DSTRIDE_CHECK=$<TARGET_FILE:stride-check>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/oot_test.cmake)
  set_tests_properties(collision_plugin_out_of_tree PROPERTIES LABELS plugins TIMEOUT 600)
endif()
