# stride_model: URDF loading, kinematic tree and rigid-body algorithms (Eigen, urdfdom).
find_package(urdfdom REQUIRED)

add_library(stride_model SHARED
  src/model.cpp
  src/urdf.cpp
  src/data.cpp
  src/kinematics.cpp
  src/center_of_mass.cpp
  src/dynamics.cpp
  src/cycle_terms.cpp
  src/configuration.cpp)
add_library(stride::model ALIAS stride_model)
target_include_directories(stride_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_model PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model stride_compile_options)
install(TARGETS stride_model EXPORT strideTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

