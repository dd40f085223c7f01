# Gaze plugin family: the terms `gaze` (camera optical axis toward a 3-D point) and `axis_direction`. Built exactly as an
# out-of-tree plugin: against stride::framework only (the installed one when configured on its own).
cmake_minimum_required(VERSION 3.25)
project(stride_gaze LANGUAGES CXX)
if(NOT TARGET stride::framework)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(stride REQUIRED)   # out of tree: the installed framework (gives stride_add_plugin too)
endif()

# The row mathematics (free functions, gaze_row.hpp), also linked by the family's tests.
add_library(stride_gaze_rows STATIC src/gaze_row.cpp)
set_target_properties(stride_gaze_rows PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(stride_gaze_rows PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stride_gaze_rows PUBLIC stride::framework)
if(TARGET stride_compile_options)
  target_link_libraries(stride_gaze_rows PRIVATE stride_compile_options)
elseif(TARGET stride::stride_compile_options)
  target_link_libraries(stride_gaze_rows PRIVATE stride::stride_compile_options)
endif()

stride_add_plugin(stride_gaze SOURCES plugin/terms.cpp plugin/register.cpp LINK stride_gaze_rows)
