# An out-of-tree Stride plugin: the example of docs/authoring-plugins.md.
cmake_minimum_required(VERSION 3.25)
project(stride_posture_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(stride 0.2 REQUIRED)   # stride::framework, stride_add_plugin(), STRIDE_ROBOTS_DIR

# libstride_posture.so in ${CMAKE_BINARY_DIR}/plugins
stride_add_plugin(stride_posture SOURCES posture.cpp)

# The hierarchy file, pointing at that directory and at the installed robot.
set(EXAMPLE_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
configure_file(posture.xml.in ${CMAKE_BINARY_DIR}/posture.xml @ONLY)

# A host that loads the hierarchy and checks the command.
add_executable(check_posture check_posture.cpp)
target_link_libraries(check_posture PRIVATE stride::framework)

# Its allocation test: a program of its own, since stride::testing interposes malloc.
add_executable(check_allocations check_allocations.cpp)
target_link_libraries(check_allocations PRIVATE stride::framework stride::testing)
