# stride-bench-log [LOG.stlog]: the cost of writing a recorded run's rows as the log and as CSV (docs/logs.md).
add_executable(stride-bench-log bench_log.cpp)
target_link_libraries(stride-bench-log PRIVATE stride_log benchmark::benchmark stride_compile_options)
target_compile_definitions(stride-bench-log PRIVATE
  STRIDE_BENCH_LOG_RECORDING="${CMAKE_CURRENT_SOURCE_DIR}/reach_push_ode_2.0-3.5s.stlog")
