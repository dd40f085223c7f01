# The house rules of docs/architecture.md on the include graph and the CMake link graph of framework/, plugins/
# and sim/ (label architecture): each forbidden use is reported as file:line with the include or target.
# architecture_checker_self_test runs the checker on a small tree that breaks each kind of rule once.
find_program(STRIDE_ARCHITECTURE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT STRIDE_ARCHITECTURE_PYTHON)
  message(STATUS "tests/architecture: no /usr/bin/python3; the include-graph test is not registered")
  return()
endif()
add_test(NAME architecture_include_graph
  COMMAND ${STRIDE_ARCHITECTURE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME architecture_checker_self_test
  COMMAND ${STRIDE_ARCHITECTURE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py --self-test)
# The naming rules (docs/architecture.md, Names): test files and programs, public headers, Doxygen commands.
add_test(NAME architecture_names
  COMMAND ${STRIDE_ARCHITECTURE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_names.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME architecture_names_self_test
  COMMAND ${STRIDE_ARCHITECTURE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_names.py --self-test)
set_tests_properties(architecture_include_graph architecture_checker_self_test architecture_names
  architecture_names_self_test PROPERTIES LABELS architecture TIMEOUT 60)
