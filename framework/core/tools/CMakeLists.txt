add_executable(stride-check stride_check.cpp cycle_times.cpp xml_schema.cpp xml_schematron.cpp)
target_link_libraries(stride-check PRIVATE stride_core stride_compile_options)
install(TARGETS stride-check RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# stride-model-info: size, mass, posture CoM and dynamics-update time of a robot (the description read by the core).
if(TARGET stride_model)
  add_executable(stride-model-info model_info.cpp)
  target_link_libraries(stride-model-info PRIVATE stride_core stride_model stride_compile_options)
  install(TARGETS stride-model-info RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
