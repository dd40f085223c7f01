# Tests of the plugin framework (label plugins): parameters, loader and broken plugins, XML validation,
# Controller against the solver called directly, allocation-free cycles, stride-check, SDK round trip.
set(fixture_dir ${CMAKE_CURRENT_BINARY_DIR}/plugins)
stride_add_plugin(stride_toy SOURCES plugins/toy.cpp OUTPUT_DIRECTORY ${fixture_dir} NO_INSTALL)
foreach(broken throws no_entry abi abi1 unresolved segfault)
  stride_add_plugin(stride_broken_${broken} SOURCES plugins/broken_${broken}.cpp
    OUTPUT_DIRECTORY ${fixture_dir} NO_INSTALL)
endforeach()
if(STRIDE_SANITIZE)
  # The fixture's null store must crash, not stop at UndefinedBehaviorSanitizer's report.
  target_compile_options(stride_broken_segfault PRIVATE -fno-sanitize=undefined)
endif()
# The fault terms (docs/reliability.md, "Faults injected at run time"): in the framework's plugin directory,
# so that the hierarchies the simulation host runs find them as well as the core tests.
stride_add_plugin(stride_faults SOURCES plugins/faults.cpp NO_INSTALL)
set(fixtures stride_toy stride_faults stride_broken_throws stride_broken_no_entry stride_broken_abi stride_broken_abi1 stride_broken_unresolved
  stride_broken_segfault)

function(stride_core_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE stride_core stride_test_scratch GTest::gtest GTest::gtest_main stride_compile_options)
  target_compile_definitions(${name} PRIVATE
    STRIDE_TEST_PLUGIN_DIR="${fixture_dir}"
    STRIDE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    STRIDE_TEST_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
    STRIDE_TEST_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs"
    STRIDE_CHECK_EXE="$<TARGET_FILE:stride-check>")
  add_dependencies(${name} ${fixtures} stride-check)
  set(env "")
  if(STRIDE_SANITIZE)
    # stride-check reports a plugin that crashes from its own signal handler: AddressSanitizer's must not
    # take the signal first.
    set(env ENVIRONMENT "ASAN_OPTIONS=handle_segv=0:detect_leaks=1:strict_string_checks=1")
  endif()
  set(prefix "")
  if(name STREQUAL "test_core_faults")
    set(prefix TEST_PREFIX "core_fault.")  # `ctest -R fault` selects every fault test
  endif()
  gtest_discover_tests(${name} ${prefix} PROPERTIES LABELS plugins ${env} DISCOVERY_TIMEOUT 60)
endfunction()

stride_core_test(test_core_parameters test_parameters.cpp)
stride_core_test(test_core_loader test_loader.cpp)
stride_core_test(test_core_config test_config.cpp)
stride_core_test(test_core_controller test_controller.cpp)
stride_core_test(test_core_allocation test_allocation.cpp)
target_link_libraries(test_core_allocation PRIVATE stride_testing)
stride_core_test(test_core_faults test_faults.cpp)
target_link_libraries(test_core_faults PRIVATE stride_testing)
stride_core_test(test_core_log_columns test_log_columns.cpp)
target_link_libraries(test_core_log_columns PRIVATE stride_testing)
stride_core_test(test_core_check test_check.cpp)
stride_core_test(test_core_number_text test_number_text.cpp)
stride_core_test(test_core_suggest test_suggest.cpp)
if(TARGET stride_model AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_robot.cpp)
  stride_core_test(test_core_robot test_robot.cpp)
  stride_core_test(test_core_frame_rows test_frame_rows.cpp)
  target_link_libraries(test_core_frame_rows PRIVATE stride_testing)
endif()

# SDK: install this build to a temporary prefix, build an example plugin out of tree against it, load it.
add_test(NAME core_sdk_out_of_tree
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/sdk
    -DEXAMPLE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/sdk_example
    -DGENERATOR=${CMAKE_GENERATOR}
    -DSANITIZE=${STRIDE_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk_test.cmake)
set_tests_properties(core_sdk_out_of_tree PROPERTIES LABELS plugins TIMEOUT 600)
# The guide's code blocks are those example files, verbatim: the SDK test above builds what the guide shows.
add_test(NAME core_guide_code_is_the_example
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_guide_code.py
    ${PROJECT_SOURCE_DIR}/docs/authoring-plugins.md ${CMAKE_CURRENT_SOURCE_DIR}/sdk_example)
set_tests_properties(core_guide_code_is_the_example PROPERTIES LABELS plugins)

# stride-check --schema: the shipped hierarchies validate with xmllint, broken ones do not.
find_program(STRIDE_XMLLINT xmllint)
add_test(NAME core_check_schema_xmllint
  COMMAND ${CMAKE_COMMAND}
    -DCHECK=$<TARGET_FILE:stride-check>
    -DXMLLINT=${STRIDE_XMLLINT}
    -DCONFIGS_DIR=${PROJECT_SOURCE_DIR}/configs
    -DDATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/schema
    -P ${CMAKE_CURRENT_SOURCE_DIR}/schema_test.cmake)
set_tests_properties(core_check_schema_xmllint PROPERTIES LABELS plugins TIMEOUT 300)
