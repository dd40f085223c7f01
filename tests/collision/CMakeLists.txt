# Collision avoidance (plugins/collision): distances against brute-force sampling, the damper in closed form,
# rows against finite differences on the HRP-2 model (label controller); the plugin through the Controller,
# its error messages and an out-of-tree build of the family loaded by the already-built stride-sim (label
# plugins).
if(NOT TARGET stride_collision_geometry)
  return()
endif()
add_executable(test_collision_geometry test_distance.cpp test_damper.cpp test_rows.cpp)
target_link_libraries(test_collision_geometry PRIVATE stride_collision_geometry stride_model GTest::gtest_main
  stride_compile_options)
target_compile_definitions(test_collision_geometry PRIVATE STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
gtest_discover_tests(test_collision_geometry PROPERTIES LABELS controller DISCOVERY_TIMEOUT 30)

if(TARGET stride_collision AND TARGET stride_core)
  add_executable(test_collision_plugin test_plugin.cpp)
  target_link_libraries(test_collision_plugin PRIVATE stride_core stride_model stride_collision_geometry
    GTest::gtest_main stride_compile_options)
  target_compile_definitions(test_collision_plugin PRIVATE
    STRIDE_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
    STRIDE_COLLISION_PLUGIN_DIR="$<TARGET_FILE_DIR:stride_collision>")
  add_dependencies(test_collision_plugin stride_collision)
  gtest_discover_tests(test_collision_plugin PROPERTIES LABELS plugins DISCOVERY_TIMEOUT 30)
endif()
