# stride_add_plugin(<name> SOURCES <files...> [LINK <targets...>] [OUTPUT_DIRECTORY <dir>] [NO_INSTALL])
#
# Builds a Stride plugin: a shared library (MODULE) lib<name>.so linked against stride::framework,
# with hidden symbols except the entry points that STRIDE_PLUGIN(...) exports.
#  - In the build tree it is written to OUTPUT_DIRECTORY (default ${CMAKE_BINARY_DIR}/plugins, the
#    directory the loader searches last when the framework runs from its own build tree).
#  - `cmake --install` puts it in ${CMAKE_INSTALL_LIBDIR}/stride/plugins (the directory the loader searches
#    last when the framework runs from an install prefix), unless NO_INSTALL (test fixtures).
# A plugin built out of tree (find_package(stride)) is found through <plugins path="..."> in the XML or
# STRIDE_PLUGIN_PATH; see docs/authoring-plugins.md.
include_guard(GLOBAL)
include(GNUInstallDirs)

function(stride_add_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LINK" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "stride_add_plugin(${name}): SOURCES is required")
  endif()
  if(NOT ARG_OUTPUT_DIRECTORY)
    set(ARG_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  if(TARGET stride::framework)
    target_link_libraries(${name} PRIVATE stride::framework ${ARG_LINK})
  else()
    target_link_libraries(${name} PRIVATE stride_framework ${ARG_LINK})
  endif()
  if(TARGET stride_compile_options)
    target_link_libraries(${name} PRIVATE stride_compile_options)
  elseif(TARGET stride::stride_compile_options)
    target_link_libraries(${name} PRIVATE stride::stride_compile_options)
  endif()
  set_target_properties(${name} PROPERTIES PREFIX "lib" SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  if(NOT ARG_NO_INSTALL)
    # Installed in <libdir>/stride/plugins: the framework libraries it needs are two folders up.
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/stride/plugins)
  endif()
endfunction()
