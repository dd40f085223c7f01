# Fuzz targets, one per input a user or a file hands Stride (docs/reliability.md, "Fuzzing"). Each
# fuzz_<input>.cpp defines LLVMFuzzerTestOneInput and is built two ways:
#   every build:       fuzz_<input>_replay, the target with replay_main.cpp; test fuzz_replay_<input> (label
#                      fuzz_replay) runs it on corpus/<input> and regressions/<input>, so every input that
#                      once crashed stays a test of the default suite (and of the sanitizer build);
#   STRIDE_FUZZ=ON:    fuzz_<input>, linked with libFuzzer; test fuzz_<input> (label fuzz, ./stride fuzz)
#                      fuzzes it for STRIDE_FUZZ_SECONDS (default 30) s from the corpus and the regressions.
find_package(tinyxml2 REQUIRED CONFIG)

set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
add_library(stride_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(stride_fuzz_support PRIVATE stride_compile_options)

# Adds the target of `input`: its source, and what it links (LINK) and compiles in beside it (SOURCES).
function(stride_fuzz_target input)
  cmake_parse_arguments(arg "" "" "LINK;SOURCES" ${ARGN})
  set(sources fuzz_${input}.cpp ${arg_SOURCES})
  if(STRIDE_FUZZ)
    set(exe fuzz_${input})
    add_executable(${exe} ${sources})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz_${input} COMMAND ${CMAKE_COMMAND}
      -DFUZZER=$<TARGET_FILE:${exe}> -DINPUT=${input} -DSOURCE_DIR=${fuzz_dir}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work/${input} -P ${fuzz_dir}/run_fuzz.cmake)
    # The run itself is bounded by -max_total_time; this is the backstop for a fuzzer that does not stop.
    set_tests_properties(fuzz_${input} PROPERTIES LABELS fuzz TIMEOUT 1800)
  else()
    set(exe fuzz_${input}_replay)
    add_executable(${exe} ${sources} replay_main.cpp)
    add_test(NAME fuzz_replay_${input}
      COMMAND ${exe} ${fuzz_dir}/corpus/${input} ${fuzz_dir}/regressions/${input})
    set_tests_properties(fuzz_replay_${input} PROPERTIES LABELS fuzz_replay)
  endif()
  target_link_libraries(${exe} PRIVATE stride_fuzz_support stride_compile_options ${arg_LINK})
endfunction()

stride_fuzz_target(hierarchy LINK stride_core)
stride_fuzz_target(scenario LINK stride_sim_scenario)
stride_fuzz_target(sweep_options LINK stride_sim_scenario)
stride_fuzz_target(urdf LINK stride_model)
stride_fuzz_target(lexls LINK stride_hqp)
stride_fuzz_target(log LINK stride_log)
stride_fuzz_target(robot_description LINK stride_core stride_model)
if(TARGET stride_sim_live_commands)
  stride_fuzz_target(live_command LINK stride_sim_live_commands)
endif()
foreach(t fuzz_robot_description fuzz_robot_description_replay)
  if(TARGET ${t})
    target_compile_definitions(${t} PRIVATE STRIDE_FUZZ_HRP2_URDF="${PROJECT_SOURCE_DIR}/robots/hrp2/hrp2.urdf")
  endif()
endforeach()
