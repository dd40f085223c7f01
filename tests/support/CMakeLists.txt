# Test support (no tests of its own): stride_test_allocation_counter, a malloc-family interposer with a
# scoped counter. Linking it into a test program replaces that program's allocator entry points, so link it
# only into programs of their own that exist to count allocations.
add_library(stride_test_allocation_counter STATIC allocation_counter.cpp)
target_include_directories(stride_test_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stride_test_allocation_counter PRIVATE stride_compile_options)
