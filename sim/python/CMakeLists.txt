# The `stride` Python package, simulation part: stride._sim (runScenario and the stepped Session of sim/host)
# and stride/sim.py, next to framework/python's stride._core in <build>/python/stride (docs/python.md).
if(NOT TARGET stride_python_core OR NOT TARGET stride_sim_host)
  message(STATUS "sim/python: needs the framework's Python module (framework/python) and sim/host; not built")
  return()
endif()
find_package(spdlog REQUIRED CONFIG)
# pybind11's targets are local to the folder that finds it: found again here for the same interpreter.
set(PYTHON_EXECUTABLE ${STRIDE_PYTHON_EXECUTABLE})
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(stride_python_sim MODULE NO_EXTRAS src/sim_module.cpp)
target_link_libraries(stride_python_sim PRIVATE stride_sim_host stride_python_arrays stride_compile_options spdlog::spdlog)
# stride._sim imports stride._core (the error classes): build them together.
add_dependencies(stride_python_sim stride_python_core)
set_target_properties(stride_python_sim PROPERTIES
  OUTPUT_NAME _sim
  LIBRARY_OUTPUT_DIRECTORY ${STRIDE_PYTHON_PACKAGE_DIR}/stride
  BUILD_RPATH ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
configure_file(stride/sim.py ${STRIDE_PYTHON_PACKAGE_DIR}/stride/sim.py COPYONLY)
