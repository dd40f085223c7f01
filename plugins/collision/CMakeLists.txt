# The collision-avoidance family: the velocity damper at the acceleration level, the rows of a distance
# between two bodies, and the plugin libstride_collision (component collision_model, term
# collision_avoidance); see docs/collision.md. It is built exactly as a plugin outside the Stride tree:
# against stride::framework only, with stride_add_plugin(). In the Stride build the framework targets exist
# already; on its own (cmake -S plugins/collision -DCMAKE_PREFIX_PATH=<stride prefix>) find_package finds
# the installed framework. The shapes and their distances are the framework's (stride/geometry).
cmake_minimum_required(VERSION 3.25)
project(stride_collision LANGUAGES CXX)
if(NOT TARGET stride::framework)
  find_package(stride REQUIRED)   # out of tree: the installed framework (gives stride_add_plugin too)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
endif()

# The damper and the distance rows as a static position-independent library, embedded in the plugin (and
# linked by its tests). Depends on Eigen only.
add_library(stride_collision_rows STATIC
  src/damper.cpp
  src/distance_rows.cpp)
set_target_properties(stride_collision_rows PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(stride_collision_rows PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
target_link_libraries(stride_collision_rows PUBLIC Eigen3::Eigen)
if(TARGET stride_compile_options)
  target_link_libraries(stride_collision_rows PRIVATE stride_compile_options)
elseif(TARGET stride::stride_compile_options)
  target_link_libraries(stride_collision_rows PRIVATE stride::stride_compile_options)
endif()

stride_add_plugin(stride_collision
  SOURCES
    plugin/register.cpp
    plugin/collision_model.cpp
    plugin/collision_avoidance.cpp
  LINK stride_collision_rows)
