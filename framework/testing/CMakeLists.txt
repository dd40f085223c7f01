# stride_testing (stride::testing, installed with the SDK): what a plugin author's own tests need.
#   AllocationCounter          counts the heap allocations of the program while it is alive (an interposer of
#                              the malloc family: link it only into a test program of its own)
#   countUpdateAllocations()   a closed-loop host that counts the allocations of every Controller::update
add_library(stride_testing STATIC src/allocation_counter.cpp)
add_library(stride::testing ALIAS stride_testing)
target_include_directories(stride_testing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(stride_testing PRIVATE stride_compile_options)
if(TARGET stride_core AND TARGET stride_model)
  target_link_libraries(stride_testing INTERFACE stride_core stride_model)
endif()
set_target_properties(stride_testing PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS stride_testing EXPORT strideTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/stride DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
