# Geometry (framework/geometry): exact primitive distances against brute-force sampling and closed forms, the
# text form of shapes (label geometry).
if(NOT TARGET stride_geometry)
  return()
endif()
add_executable(test_geometry test_distance.cpp)
target_link_libraries(test_geometry PRIVATE stride_geometry GTest::gtest_main stride_compile_options)
gtest_discover_tests(test_geometry PROPERTIES LABELS geometry DISCOVERY_TIMEOUT 30)
