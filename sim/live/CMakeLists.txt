# sim/live: the live session (docs/viewer.md, "Live sessions"). No Stride library: the host (sim/host)
# drives it through stride::live::Channel.
#   stride_sim_live_channel  the commands, replies and state between the control thread and the server
#                            (standard library only; the host links it)
#   stride_sim_live          the server: Boost.Beast (WebSocket and HTTP on Boost.Asio, header-only) and
#                            nlohmann/json for the page's messages (stride-sim links it for --live)
find_package(Threads REQUIRED)
add_library(stride_sim_live_channel STATIC src/channel.cpp)
set_target_properties(stride_sim_live_channel PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(stride_sim_live_channel PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(stride_sim_live_channel PRIVATE stride_compile_options PUBLIC Threads::Threads)

find_package(Boost 1.74 QUIET)
find_package(nlohmann_json 3 QUIET CONFIG)
find_package(spdlog QUIET CONFIG)
if(NOT nlohmann_json_FOUND OR (NOT Boost_FOUND AND NOT STRIDE_FUZZ))
  message(STATUS "sim/live: needs Boost (libboost-dev: Beast, Asio) and nlohmann/json (nlohmann-json3-dev); stride-sim --live not built")
  return()
endif()
# The page's messages read into checked commands: a library of its own, which the fuzz target links
# (tests/fuzz, built without the server).
add_library(stride_sim_live_commands STATIC src/parse_command.cpp)
set_target_properties(stride_sim_live_commands PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(stride_sim_live_commands PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(stride_sim_live_commands PRIVATE stride_compile_options nlohmann_json::nlohmann_json)
if(STRIDE_FUZZ OR NOT Boost_FOUND)
  return()
endif()
add_library(stride_sim_live STATIC src/messages.cpp src/files.cpp src/server.cpp)
target_link_libraries(stride_sim_live
  PRIVATE stride_compile_options Boost::headers spdlog::spdlog
  PUBLIC stride_sim_live_commands stride_sim_live_channel)
