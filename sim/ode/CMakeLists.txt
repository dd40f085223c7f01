# stride_sim_ode: the ODE 0.16 world of the simulation host (double precision, dWorldStep, soft contacts).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
if(NOT ODE_precision STREQUAL "dDOUBLE")
  pkg_get_variable(ODE_precision ode precision)
endif()
if(NOT ODE_precision STREQUAL "dDOUBLE")
  message(FATAL_ERROR "sim/ode needs ODE built in double precision; pkg-config ode reports precision='${ODE_precision}'")
endif()
find_package(urdfdom REQUIRED)
find_package(spdlog REQUIRED)

add_library(stride_sim_ode SHARED
  src/robot_tree.cpp
  src/ode_build.cpp
  src/ode_state.cpp
  src/ode_step.cpp
  src/ode_obstacles.cpp)
add_library(stride::sim_ode ALIAS stride_sim_ode)
target_include_directories(stride_sim_ode PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_sim_ode
  PUBLIC Eigen3::Eigen
  PRIVATE stride_compile_options PkgConfig::ODE urdfdom::urdfdom_model spdlog::spdlog)

install(TARGETS stride_sim_ode EXPORT strideTargets)
install(DIRECTORY include/stride DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
