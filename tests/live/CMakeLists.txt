# sim/live: the page's messages read into checked commands (every refusal names the message, the field and
# what was expected), and the channel between the control thread and the server (no allocation on the
# control thread's side, nothing lost or reordered between two threads).
if(NOT TARGET stride_sim_live)
  return()
endif()
add_executable(test_live test_parse_command.cpp test_channel.cpp)
target_link_libraries(test_live PRIVATE stride_sim_live stride_testing GTest::gtest_main stride_compile_options)
gtest_discover_tests(test_live PROPERTIES LABELS "live" DISCOVERY_TIMEOUT 60)
