# stride_add_plugin(<name> SOURCES <files...> [LINK <targets...>])
#
# Builds a Stride plugin: a shared library linked against stride::framework, named lib<name>.so and
# placed where the plugin loader looks for it (build/plugins in the build tree).
function(stride_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_library(${name} MODULE ${ARG_SOURCES})
  if(TARGET stride::framework)
    target_link_libraries(${name} PRIVATE stride::framework ${ARG_LINK})
  else()
    target_link_libraries(${name} PRIVATE stride_framework ${ARG_LINK})
  endif()
  set_target_properties(${name} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
endfunction()
