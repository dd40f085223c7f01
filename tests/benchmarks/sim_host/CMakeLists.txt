# stride-bench-sim_host: one control period of the simulation host (controller cycle + engine advance) on
# the toy standing hierarchy, for both engines, and the ideal engine's impact solve.
if(NOT TARGET stride_sim_host)
  return()
endif()
add_executable(stride-bench-sim_host bench_sim_host.cpp)
find_package(spdlog REQUIRED)
target_link_libraries(stride-bench-sim_host PRIVATE stride_sim_host stride_model stride_compile_options benchmark::benchmark spdlog::spdlog)
target_compile_definitions(stride-bench-sim_host PRIVATE STRIDE_FIXTURE_DIR="${PROJECT_SOURCE_DIR}/tests/scenario/fixtures")
add_dependencies(stride-bench-sim_host stride_sim_toys)
