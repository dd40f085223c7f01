# Walking preview mathematics (Eigen only): step schedule, point-mass preview, swing foot.
# A static, position-independent library that the walking plugins link.
add_library(stride_walking_preview STATIC
  src/step_schedule.cpp
  src/point_mass.cpp
  src/preview.cpp
  src/swing_foot.cpp
  src/step_heading.cpp
  src/parameters.cpp
  src/external_force.cpp)
add_library(stride::walking_preview ALIAS stride_walking_preview)
set_target_properties(stride_walking_preview PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(stride_walking_preview PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_walking_preview PUBLIC Eigen3::Eigen PRIVATE stride_compile_options)
install(TARGETS stride_walking_preview EXPORT strideTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The preview solved alone with the HQP solver: its closed loop and J*, the recoverable impulse of the model.
add_library(stride_walking_balance STATIC src/recoverable_impulse.cpp)
add_library(stride::walking_balance ALIAS stride_walking_balance)
set_target_properties(stride_walking_balance PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(stride_walking_balance PUBLIC stride_walking_preview stride_hqp PRIVATE stride_compile_options)
install(TARGETS stride_walking_balance EXPORT strideTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# Plugin library stride_walking: components step_schedule, point_mass_preview and the walking terms.
stride_add_plugin(stride_walking
  SOURCES
    plugin/schedule_component.cpp
    plugin/preview_component.cpp
    plugin/preview_terms.cpp
    plugin/swing_terms.cpp
    plugin/anchor_term.cpp
    plugin/register.cpp
  LINK stride_walking_balance stride::plugin_interfaces)

# stride-jstar (build/bin): J* of a hierarchy's walking model, read through the core's Controller.
if(TARGET stride_core)
  add_subdirectory(tools)
endif()
