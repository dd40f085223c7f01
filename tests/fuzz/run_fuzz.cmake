# Fuzzes one target for a bounded time (test fuzz_<input>, label fuzz; ./stride fuzz):
#   -DFUZZER=<exe> -DINPUT=<input> -DSOURCE_DIR=<tests/fuzz> -DWORK_DIR=<scratch folder>
# Environment: STRIDE_FUZZ_SECONDS (default 30) of fuzzing, STRIDE_FUZZ_TIMEOUT (default 10) seconds after
# which one input counts as a hang.
# New inputs go to WORK_DIR/corpus, never into the repository: the shipped corpus and the regressions are
# read-only seeds. A crash, hang, leak or broken check fails the test and prints the reproducer's path.
set(seconds 30)
if(DEFINED ENV{STRIDE_FUZZ_SECONDS})
  set(seconds $ENV{STRIDE_FUZZ_SECONDS})
endif()
set(timeout 10)
if(DEFINED ENV{STRIDE_FUZZ_TIMEOUT})
  set(timeout $ENV{STRIDE_FUZZ_TIMEOUT})
endif()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/corpus ${WORK_DIR}/artifacts)
set(seeds ${SOURCE_DIR}/corpus/${INPUT})
if(EXISTS ${SOURCE_DIR}/regressions/${INPUT})
  list(APPEND seeds ${SOURCE_DIR}/regressions/${INPUT})
endif()
execute_process(
  COMMAND ${FUZZER} -max_total_time=${seconds} -timeout=${timeout} -rss_limit_mb=2048
    -dict=${SOURCE_DIR}/dict/${INPUT}.dict -artifact_prefix=${WORK_DIR}/artifacts/ -print_final_stats=1
    ${WORK_DIR}/corpus ${seeds}
  RESULT_VARIABLE rc
  OUTPUT_FILE ${WORK_DIR}/fuzz.log ERROR_FILE ${WORK_DIR}/fuzz.log)
if(NOT rc EQUAL 0)
  file(READ ${WORK_DIR}/fuzz.log log)
  file(GLOB found ${WORK_DIR}/artifacts/*)
  message(FATAL_ERROR "${log}\nfuzz_${INPUT} failed (exit ${rc}); reproducer: ${found}\n"
    "replay it with: ${FUZZER} ${found}")
endif()
# The run's numbers (ctest -V shows them; docs/reliability.md quotes them).
file(STRINGS ${WORK_DIR}/fuzz.log stats REGEX "DONE|stat::(number_of_executed_units|average_exec_per_sec)")
string(REPLACE ";" "\n" stats "${stats}")
message(STATUS "fuzz_${INPUT}, ${seconds} s:\n${stats}")
