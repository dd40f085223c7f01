# Tests mirror the source folders. Each registers its ctest tests with a label:
#   dynamics (model), hqp (solver), geometry (shapes and distances), plugins (core and plugins), controller,
#   scenario (sim), architecture (the house rules on the include graph).
find_package(GTest REQUIRED)
include(GoogleTest)
# stride_python_lacks(<var> <interpreter> <module>...): <var> is true when <interpreter> cannot import every
# <module> (the Python tests register only with what they need).
function(stride_python_lacks var python)
  list(JOIN ARGN ", " modules)
  execute_process(COMMAND ${python} -c "import ${modules}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc)
    set(${var} TRUE PARENT_SCOPE)
  else()
    set(${var} FALSE PARENT_SCOPE)
  endif()
endfunction()
# Test support libraries first: the rooms below link them.
add_subdirectory(support)
file(GLOB rooms LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(REMOVE_ITEM rooms support)
foreach(room IN LISTS rooms)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
