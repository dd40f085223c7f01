add_executable(stride-model-info model_info.cpp)
target_link_libraries(stride-model-info PRIVATE stride_model stride_compile_options)
install(TARGETS stride-model-info)
