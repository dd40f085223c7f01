find_package(tinyxml2 REQUIRED)
add_executable(stride-model-info model_info.cpp)
target_link_libraries(stride-model-info PRIVATE stride_model tinyxml2::tinyxml2 stride_compile_options)
install(TARGETS stride-model-info)
