# stride_log: the per-cycle log file (format.hpp) — its writer, fed by a core::ColumnRegistry, the
# Controller's Logger that writes it (SignalLogger), and its reader; the tool stride-log (docs/logs.md).
find_package(zstd REQUIRED CONFIG)  # Debian libzstd-dev
find_package(spdlog REQUIRED CONFIG)

add_library(stride_log SHARED src/writer.cpp src/reader.cpp src/codec.cpp src/signal_logger.cpp src/replay.cpp)
add_library(stride::log ALIAS stride_log)
target_include_directories(stride_log PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_log PUBLIC stride_core PRIVATE zstd::libzstd_shared spdlog::spdlog stride_compile_options)
find_package(Threads REQUIRED)
target_link_libraries(stride_log PRIVATE Threads::Threads)
set_target_properties(stride_log PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS stride_log EXPORT strideTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/stride DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_executable(stride-log tools/stride_log.cpp)
target_link_libraries(stride-log PRIVATE stride_log stride_compile_options)
install(TARGETS stride-log RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
