# Tests mirror the source folders. Each registers its ctest tests with a label:
#   dynamics (model), hqp (solver), geometry (shapes and distances), plugins (core and plugins), controller,
#   scenario (sim), architecture (the house rules on the include graph).
find_package(GTest REQUIRED)
include(GoogleTest)
# Test support libraries first: the rooms below link them.
add_subdirectory(support)
file(GLOB rooms LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(REMOVE_ITEM rooms support)
foreach(room IN LISTS rooms)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
