# Walking preview tests (label controller): condensing vs exact simulation, capturability, frames,
# bounds, step schedule, swing foot, LexLS snapshot structure, closed-loop preview.
add_executable(stride_walking_tests
  test_point_mass.cpp
  test_preview_maps.cpp
  test_step_schedule.cpp
  test_swing_foot.cpp
  test_lexls_structure.cpp
  test_closed_loop.cpp)
target_link_libraries(stride_walking_tests PRIVATE stride_walking_preview stride_hqp GTest::gtest_main stride_compile_options)
target_compile_definitions(stride_walking_tests PRIVATE
  STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(stride_walking_tests PROPERTIES LABELS controller)

# Separate program: it interposes malloc to count allocations.
add_executable(stride_walking_alloc_tests test_no_allocation.cpp)
target_link_libraries(stride_walking_alloc_tests PRIVATE stride_walking_preview GTest::gtest_main stride_compile_options)
gtest_discover_tests(stride_walking_alloc_tests PROPERTIES LABELS controller)
