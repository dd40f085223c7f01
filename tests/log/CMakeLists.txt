# The per-cycle log file (framework/log): round trips bit for bit, killed and growing files, damaged files,
# the allocation-free row; stride-log against the CSV writer (label log).
if(NOT TARGET stride_log)
  return()
endif()
add_executable(test_log test_log_file.cpp test_log_errors.cpp test_signal_logger.cpp)
find_package(zstd REQUIRED CONFIG)  # the damaged-file tests make zstd frames of their own
target_link_libraries(test_log PRIVATE stride_log stride_testing stride_test_scratch zstd::libzstd_shared stride_compile_options GTest::gtest_main)
gtest_discover_tests(test_log TEST_PREFIX "log." PROPERTIES LABELS log)

# stride-log on a stride-sim run: its CSV equals the run's own --log-csv byte for byte; columns, info, slice.
if(TARGET stride-sim)
  add_test(NAME log_stride_log_tool
    COMMAND ${CMAKE_COMMAND}
      -DSTRIDE_SIM=$<TARGET_FILE:stride-sim> -DSTRIDE_LOG=$<TARGET_FILE:stride-log>
      -DSCENARIO=${PROJECT_SOURCE_DIR}/configs/scenarios/walk_in_place.xml
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/stride_log_tool
      -P ${CMAKE_CURRENT_SOURCE_DIR}/check_stride_log.cmake)
  set_tests_properties(log_stride_log_tool PROPERTIES LABELS log TIMEOUT 300)
endif()
