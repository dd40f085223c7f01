# stride_geometry: primitive shapes (sphere, capsule, box), their exact signed distances with witness points
# and normal, and their text form (Eigen only). Used by the collision plugins and by the simulation host's
# obstacles.
file(GLOB stride_geometry_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(stride_geometry SHARED ${stride_geometry_sources})
add_library(stride::geometry ALIAS stride_geometry)
target_include_directories(stride_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_geometry PUBLIC Eigen3::Eigen PRIVATE stride_compile_options)
install(TARGETS stride_geometry EXPORT strideTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/stride DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
