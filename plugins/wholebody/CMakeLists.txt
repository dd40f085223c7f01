# stride_wholebody_rows: the whole-body terms of the controller (paper eq. 2-9, 15-19) as free functions that
# write rows into caller-provided blocks. Static and position independent so that the whole-body plugins (shared
# objects) can embed it.
set(stride_wholebody_sources
  src/checks.cpp
  src/contact.cpp
  src/contact_check.cpp
  src/newton_euler.cpp
  src/torque_guard.cpp
  src/torques.cpp
  src/contact_maintenance.cpp
  src/joint_limits.cpp
  src/com_coupling.cpp
  src/frame_tasks.cpp
  src/joint_posture.cpp
  src/so3.cpp)
add_library(stride_wholebody_rows STATIC ${stride_wholebody_sources})
add_library(stride::wholebody_rows ALIAS stride_wholebody_rows)
set_target_properties(stride_wholebody_rows PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(stride_wholebody_rows PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_wholebody_rows PUBLIC stride_model Eigen3::Eigen PRIVATE stride_compile_options)
install(TARGETS stride_wholebody_rows EXPORT strideTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# stride_wholebody: the plugin library wrapping the row library (components contact_wrenches and fixed_support,
# every whole-body term type); see docs/wholebody-terms.md, section "Plugins".
stride_add_plugin(stride_wholebody
  SOURCES
    plugin/register.cpp
    plugin/contact_wrenches.cpp
    plugin/contact_terms.cpp
    plugin/joint_terms.cpp
    plugin/task_terms.cpp
  LINK stride_wholebody_rows stride::plugin_interfaces)
