# stride_core: plugin API, dlopen loader and ABI check, XML hierarchy, Controller.
find_package(tinyxml2 REQUIRED CONFIG)
find_package(spdlog REQUIRED CONFIG)

file(GLOB stride_core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT TARGET stride_model)
  # The built-in robot component and the robot description need framework/model.
  list(REMOVE_ITEM stride_core_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/robot_model.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/robot_description.cpp)
endif()
add_library(stride_core SHARED ${stride_core_sources})
add_library(stride::core ALIAS stride_core)
target_include_directories(stride_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_core
  PUBLIC stride_hqp Eigen3::Eigen
  PRIVATE tinyxml2::tinyxml2 spdlog::spdlog ${CMAKE_DL_LIBS} stride_compile_options)
if(TARGET stride_model)
  target_link_libraries(stride_core PUBLIC stride_model)
  target_compile_definitions(stride_core PRIVATE STRIDE_CORE_HAVE_MODEL=1)
endif()
# The loader's last search directory: build/plugins when running from the build tree, else
# <prefix>/lib/stride/plugins next to the installed library (see loader.hpp).
target_compile_definitions(stride_core PRIVATE
  STRIDE_BUILD_LIBRARY_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
  STRIDE_BUILD_PLUGIN_DIR="${PROJECT_BINARY_DIR}/plugins")
set_target_properties(stride_core PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

install(TARGETS stride_core EXPORT strideTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/stride DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY DESTINATION ${CMAKE_INSTALL_LIBDIR}/stride/plugins)

add_subdirectory(tools)
