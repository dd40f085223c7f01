add_executable(stride-bench-wholebody bench_wholebody.cpp)
target_link_libraries(stride-bench-wholebody PRIVATE stride_wholebody_rows benchmark::benchmark stride_compile_options)
target_compile_definitions(stride-bench-wholebody PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
