# Test support (no tests of its own but the sanitizer canaries). The allocation counter is the SDK's
# (framework/testing, stride::testing).

# stride_test_scratch: the scratch files of a test process (stride/testing/scratch_file.hpp), one directory
# per process so that tests run side by side never share a path.
add_library(stride_test_scratch INTERFACE)
target_include_directories(stride_test_scratch INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# stride_test_hrp2: the HRP-2 model loaded once by the test and uniform random vectors, for the term tests.
add_library(stride_test_hrp2 STATIC hrp2.cpp)
target_include_directories(stride_test_hrp2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stride_test_hrp2 PUBLIC stride_model PRIVATE stride_compile_options)
target_compile_definitions(stride_test_hrp2 PRIVATE STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")

# The sanitizer build proves its checks fire: known-bad code, each report expected in the output.
if(STRIDE_SANITIZE)
  add_executable(stride_sanitizer_canary sanitizer_canary.cpp)
  # UBSan's object-size check would catch the heap read first; the canary is for AddressSanitizer's report.
  target_compile_options(stride_sanitizer_canary PRIVATE -fno-sanitize=object-size)
  add_test(NAME sanitizer_catches_heap_overflow COMMAND stride_sanitizer_canary heap)
  set_tests_properties(sanitizer_catches_heap_overflow PROPERTIES LABELS sanitize
    PASS_REGULAR_EXPRESSION "AddressSanitizer: heap-buffer-overflow")
  add_test(NAME sanitizer_catches_signed_overflow COMMAND stride_sanitizer_canary overflow)
  set_tests_properties(sanitizer_catches_signed_overflow PROPERTIES LABELS sanitize
    PASS_REGULAR_EXPRESSION "runtime error: signed integer overflow")
endif()
