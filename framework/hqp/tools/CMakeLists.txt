# stride-hqp: solve a hierarchy stored in a LexLS text file (build/bin/stride-hqp).
add_executable(stride-hqp stride_hqp.cpp)
target_link_libraries(stride-hqp PRIVATE stride_hqp stride_compile_options)
install(TARGETS stride-hqp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
