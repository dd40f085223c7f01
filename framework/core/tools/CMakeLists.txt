add_executable(stride-check stride_check.cpp cycle_times.cpp xml_schema.cpp xml_schematron.cpp)
target_link_libraries(stride-check PRIVATE stride_core stride_compile_options)
install(TARGETS stride-check RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
