# The replay viewer in headless Chromium (label viewer; tests/viewer/test_replay.py): a short stride-sim run
# served by sim/viewer/serve.py, the robot's pixels, the joint angles at a scrubbed time, the plots' values
# and the collision pairs in danger against stride-log csv.
find_program(STRIDE_CHROMIUM chromium)
stride_python_lacks(viewer_python_lacks /usr/bin/python3 websocket)
if(NOT TARGET stride_viewer OR NOT TARGET stride-sim OR NOT STRIDE_CHROMIUM OR viewer_python_lacks)
  message(STATUS "Stride viewer tests: not registered (they need the viewer bundle (node, npm), chromium and "
                 "python3-websocket; ./stride build installs them)")
  return()
endif()
add_test(NAME viewer_replay
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_replay.py
    --sim $<TARGET_FILE:stride-sim> --log-tool $<TARGET_FILE:stride-log>
    --serve ${PROJECT_SOURCE_DIR}/sim/viewer/serve.py --bundle ${PROJECT_BINARY_DIR}/viewer
    --urdf ${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf
    --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/reach_around_obstacle.xml --chromium ${STRIDE_CHROMIUM})
set_tests_properties(viewer_replay PROPERTIES LABELS viewer TIMEOUT 120)
# The frame-rate probe (sim/viewer/frame_rate.py; tests/viewer/test_frame_rate.py): what it reports, and its
# refusals.
add_test(NAME viewer_frame_rate
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_frame_rate.py
    --sim $<TARGET_FILE:stride-sim> --probe ${PROJECT_SOURCE_DIR}/sim/viewer/frame_rate.py
    --bundle ${PROJECT_BINARY_DIR}/viewer --urdf ${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf
    --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/walk_in_place.xml --chromium ${STRIDE_CHROMIUM})
set_tests_properties(viewer_frame_rate PROPERTIES LABELS viewer TIMEOUT 120)

# Live sessions (stride-sim --live; tests/viewer/test_live.py, test_live_reload.py): the page driven with the
# mouse in headless Chromium, its commands in the run's log, bad messages, the token, the saved scenario's
# rerun; a broken and a valid hierarchy saved while the robot walks.
add_test(NAME viewer_live
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_live.py
    --sim $<TARGET_FILE:stride-sim> --log-tool $<TARGET_FILE:stride-log> --root ${PROJECT_SOURCE_DIR}
    --chromium ${STRIDE_CHROMIUM})
set_tests_properties(viewer_live PROPERTIES LABELS viewer TIMEOUT 180)
add_test(NAME viewer_live_reload
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_live_reload.py
    --sim $<TARGET_FILE:stride-sim> --root ${PROJECT_SOURCE_DIR} --chromium ${STRIDE_CHROMIUM})
set_tests_properties(viewer_live_reload PROPERTIES LABELS viewer TIMEOUT 180)

# The recorder (sim/viewer/record.py; tests/viewer/test_record.py): 1 s of a short run to an MP4 video,
# checked with ffprobe and ffmpeg; its refusals and a SIGTERM mid-recording.
find_program(STRIDE_FFMPEG ffmpeg)
find_program(STRIDE_FFPROBE ffprobe)
stride_python_lacks(record_python_lacks /usr/bin/python3 tqdm)
if(STRIDE_FFMPEG AND STRIDE_FFPROBE AND NOT record_python_lacks)
  add_test(NAME viewer_record
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_record.py
      --sim $<TARGET_FILE:stride-sim> --recorder ${PROJECT_SOURCE_DIR}/sim/viewer/record.py
      --bundle ${PROJECT_BINARY_DIR}/viewer --urdf ${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf
      --scenario ${PROJECT_SOURCE_DIR}/configs/scenarios/walk_in_place.xml --chromium ${STRIDE_CHROMIUM}
      --ffmpeg ${STRIDE_FFMPEG} --ffprobe ${STRIDE_FFPROBE})
  set_tests_properties(viewer_record PROPERTIES LABELS viewer TIMEOUT 120)
else()
  message(STATUS "Stride viewer recording test: not registered (it needs ffmpeg and python3-tqdm; ./stride build "
                 "installs them)")
endif()
