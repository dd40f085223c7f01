# stride-jstar: the recoverable impulse J* of a hierarchy's walking preview (build/bin/stride-jstar).
find_package(spdlog REQUIRED CONFIG)
add_executable(stride-jstar stride_jstar.cpp walking_model_loader.cpp cells.cpp)
target_link_libraries(stride-jstar PRIVATE stride_core stride_walking_balance spdlog::spdlog stride_compile_options)
install(TARGETS stride-jstar RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
