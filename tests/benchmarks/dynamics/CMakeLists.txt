add_executable(stride-bench-dynamics bench_dynamics.cpp)
target_link_libraries(stride-bench-dynamics PRIVATE stride_model benchmark::benchmark stride_compile_options)
target_compile_definitions(stride-bench-dynamics PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
