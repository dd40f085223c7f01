# stride-bench-cycle: a recorded run replayed through the whole controller, the cycle per phase
# (docs/performance.md, "The control cycle replayed"). The recording shipped with it: Test 2
# (configs/scenarios/reach_push.xml, ideal engine) up to 0.3 s after its first push, the log's time, q and v
# columns as stride-sim wrote them.
if(NOT TARGET stride_sim_host)
  return()
endif()
find_package(spdlog REQUIRED)
add_executable(stride-bench-cycle bench_cycle.cpp)
target_link_libraries(stride-bench-cycle PRIVATE stride_sim_host stride_core stride_compile_options spdlog::spdlog)
target_compile_definitions(stride-bench-cycle PRIVATE
  STRIDE_BENCH_CYCLE_SCENARIO="${PROJECT_SOURCE_DIR}/configs/scenarios/reach_push.xml"
  STRIDE_BENCH_CYCLE_RECORDING="${CMAKE_CURRENT_SOURCE_DIR}/reach_push_ideal_2.8s.csv")
# Not a timing test: the replays must agree with each other (the controller is deterministic) and the
# report must name its slowest cycles; a broken recording must be refused with its line.
add_test(NAME bench_cycle_replays_deterministically
         COMMAND stride-bench-cycle --repeat 2 --top 3)
set_tests_properties(bench_cycle_replays_deterministically PROPERTIES LABELS "bench;sim"
  PASS_REGULAR_EXPRESSION "slowest cycles:\n  cycle +[0-9]+  t = ")
add_test(NAME bench_cycle_refuses_a_log_without_the_robots_columns
         COMMAND stride-bench-cycle ${PROJECT_SOURCE_DIR}/configs/scenarios/reach_push.xml
                 ${CMAKE_CURRENT_SOURCE_DIR}/too_few_columns.csv)
set_tests_properties(bench_cycle_refuses_a_log_without_the_robots_columns PROPERTIES LABELS "bench;sim"
  PASS_REGULAR_EXPRESSION "too_few_columns.csv:1: expected a column 'time', 37 columns q_\\* and 36 columns v_\\*")
# A whole stride-sim log has text columns (the statuses) after the numbers: they are not read.
add_test(NAME bench_cycle_reads_a_whole_sim_log
         COMMAND stride-bench-cycle ${PROJECT_SOURCE_DIR}/configs/scenarios/reach_push.xml
                 ${CMAKE_CURRENT_SOURCE_DIR}/with_text_columns.csv --repeat 1)
set_tests_properties(bench_cycle_reads_a_whole_sim_log PROPERTIES LABELS "bench;sim"
  PASS_REGULAR_EXPRESSION "with_text_columns.csv: 3 cycles of ")
# The parametric warm start through the whole controller (docs/hqp-solver.md, "Parametric warm start"): the
# recording's push cycle takes 23 active-set changes on the path (at most 30 here), 127 with the plain start
# (at least 100), the same states replayed.
add_test(NAME bench_cycle_push_on_the_path COMMAND stride-bench-cycle --repeat 1 --top 1)
set_tests_properties(bench_cycle_push_on_the_path PROPERTIES LABELS "bench;sim"
  PASS_REGULAR_EXPRESSION "changes +[0-9.]+ +[0-9]+ +[0-9]+ +([0-9]|[12][0-9]|30) +\\[active-set changes\\]")
add_test(NAME bench_cycle_push_plain_start
         COMMAND stride-bench-cycle ${PROJECT_SOURCE_DIR}/configs/scenarios/reach_push.xml
                 ${CMAKE_CURRENT_SOURCE_DIR}/reach_push_ideal_2.8s.csv
                 --hierarchy ${CMAKE_CURRENT_SOURCE_DIR}/hrp2_walking_plain_start.xml --repeat 1 --top 1)
set_tests_properties(bench_cycle_push_plain_start PROPERTIES LABELS "bench;sim"
  PASS_REGULAR_EXPRESSION "changes +[0-9.]+ +[0-9]+ +[0-9]+ +[1-9][0-9][0-9] +\\[active-set changes\\]")
# The cost curves' script (docs/performance.md, "Cost curves") in its quick mode: two points per curve, one
# replay each. Not a timing test: every variant hierarchy must load (stride-check) and replay, and the script
# must write its CSVs and its figure.
if(EXISTS /usr/bin/python3)
  execute_process(COMMAND /usr/bin/python3 -c "import matplotlib, numpy" RESULT_VARIABLE cost_curves_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(cost_curves_missing)
    message(STATUS "tests/benchmarks/cycle: /usr/bin/python3 lacks matplotlib or numpy; cost_curves_quick not registered")
  else()
    set(cost_curves_out ${CMAKE_CURRENT_BINARY_DIR}/cost_curves_quick)
    add_test(NAME cost_curves_quick
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cost_curves.py --quick --repeat 1
                     --out ${cost_curves_out} --scratch ${cost_curves_out}/variants --bench $<TARGET_FILE:stride-bench-cycle>
                     --check $<TARGET_FILE:stride-check> --sim $<TARGET_FILE:stride-sim> --verify)
    set_tests_properties(cost_curves_quick PROPERTIES LABELS "bench;sim" TIMEOUT 120
      PASS_REGULAR_EXPRESSION "verified: [0-9]+ variants loaded and replayed, results.csv, fits.csv and cost_curves.png written")
  endif()
endif()
