# HQP solver tests (label hqp): solver/ — closed forms, KKT, hot start, allocation; oracle/ — QP cascade,
# LexLS snapshot, file format, command-line tool.
foreach(part solver oracle)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
