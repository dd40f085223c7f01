# stride-bench-core: cost of one Controller::update (model, assembly, solve) on toy hierarchies.
set(bench_plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/plugins)
stride_add_plugin(stride_bench_toy SOURCES ${PROJECT_SOURCE_DIR}/tests/core/plugins/toy.cpp
  OUTPUT_DIRECTORY ${bench_plugin_dir} NO_INSTALL)
# The toy library registers itself as stride_toy's types; the file name differs, which the loader allows.
add_executable(stride-bench-core bench_core.cpp)
target_link_libraries(stride-bench-core PRIVATE stride_core benchmark::benchmark stride_compile_options)
target_compile_definitions(stride-bench-core PRIVATE
  STRIDE_BENCH_PLUGIN="${bench_plugin_dir}/libstride_bench_toy.so"
  STRIDE_BENCH_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
add_dependencies(stride-bench-core stride_bench_toy)
