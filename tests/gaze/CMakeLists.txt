# Gaze family (label plugins): the gaze row against closed forms and central finite differences on the
# HRP-2 model, a closed loop of the PD through the row, and the term loaded through the Controller.
if(TARGET stride_gaze_rows)
  add_executable(test_gaze_row test_gaze_row.cpp)
  target_link_libraries(test_gaze_row PRIVATE stride_gaze_rows GTest::gtest_main stride_compile_options)
  target_compile_definitions(test_gaze_row PRIVATE STRIDE_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
  gtest_discover_tests(test_gaze_row PROPERTIES LABELS plugins DISCOVERY_TIMEOUT 30)
endif()
