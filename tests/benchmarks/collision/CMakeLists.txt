# stride-bench-collision: cost of the primitive distances and of the collision terms in the walking cycle.
if(NOT TARGET stride_geometry OR NOT TARGET stride_core)
  return()
endif()
add_executable(stride-bench-collision bench_collision.cpp)
target_link_libraries(stride-bench-collision PRIVATE stride_geometry stride_core benchmark::benchmark
  stride_compile_options)
target_compile_definitions(stride-bench-collision PRIVATE STRIDE_BENCH_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
foreach(lib stride_collision stride_walking stride_wholebody)
  if(TARGET ${lib})
    add_dependencies(stride-bench-collision ${lib})
  endif()
endforeach()
