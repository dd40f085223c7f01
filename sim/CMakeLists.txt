# The simulation host: sub-folders build the ODE world, the ideal engine, scenarios and stride-sim.
# The engines (ode) and the live server come first: the host links them.
file(GLOB families LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(REMOVE_ITEM families ode live)
list(PREPEND families ode live)
foreach(family IN LISTS families)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${family}/CMakeLists.txt)
    add_subdirectory(${family})
  endif()
endforeach()
