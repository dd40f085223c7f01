# Header-only interfaces shared between plugin families (no family links another).
add_library(stride_plugin_interfaces INTERFACE)
add_library(stride::plugin_interfaces ALIAS stride_plugin_interfaces)
target_include_directories(stride_plugin_interfaces INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS stride_plugin_interfaces EXPORT strideTargets)
