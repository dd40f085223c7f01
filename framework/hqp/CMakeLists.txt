# stride_hqp: hierarchy data type, active-set HQP solver, LexLS text I/O (Eigen only).
file(GLOB stride_hqp_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(stride_hqp SHARED ${stride_hqp_sources})
add_library(stride::hqp ALIAS stride_hqp)
target_include_directories(stride_hqp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_hqp PUBLIC Eigen3::Eigen PRIVATE stride_compile_options)
install(TARGETS stride_hqp EXPORT strideTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/stride DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
