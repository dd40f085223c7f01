# stride-bench-log LOG.stlog: the cost of writing a recorded run's rows as the log and as CSV (docs/logs.md).
add_executable(stride-bench-log bench_log.cpp)
target_link_libraries(stride-bench-log PRIVATE stride_log benchmark::benchmark stride_compile_options)
