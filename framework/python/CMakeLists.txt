# The `stride` Python package, framework part: stride._core (Controller, Model, errors) built with pybind11 for
# Debian's /usr/bin/python3, and the package's __init__.py, assembled in <build>/python/stride (docs/python.md).
# sim/python adds stride._sim and stride/sim.py to the same folder.
set(STRIDE_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter the Python package is built for")
if(NOT EXISTS ${STRIDE_PYTHON_EXECUTABLE})
  message(STATUS "framework/python: no ${STRIDE_PYTHON_EXECUTABLE}; the Python package is not built")
  return()
endif()
# A sanitized or fuzzing build would give the interpreter a module it cannot load (the sanitizer's runtime must
# be the first library of the process): the Python package belongs to the normal build.
if(STRIDE_SANITIZE OR STRIDE_FUZZ)
  message(STATUS "framework/python: not built in a sanitizer or fuzzing build (./stride build builds it)")
  return()
endif()
set(PYTHON_EXECUTABLE ${STRIDE_PYTHON_EXECUTABLE})
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT TARGET stride_core OR NOT TARGET stride_model OR NOT TARGET stride_log)
  message(STATUS "framework/python: needs pybind11 (Debian pybind11-dev), framework/core and framework/model; "
                 "the Python package is not built")
  return()
endif()

# Where the package is assembled; sim/python and tests/python use it.
set(STRIDE_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "Folder holding the built `stride` package")

# Header-only helpers of the bindings (NumPy views of Eigen data), shared with sim/python.
add_library(stride_python_arrays INTERFACE)
target_include_directories(stride_python_arrays INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stride_python_arrays INTERFACE pybind11::headers Eigen3::Eigen)

pybind11_add_module(stride_python_core MODULE NO_EXTRAS src/module.cpp src/errors.cpp src/controller.cpp src/model.cpp src/log.cpp)
target_link_libraries(stride_python_core PRIVATE stride_core stride_model stride_log stride_python_arrays stride_compile_options)
set_target_properties(stride_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${STRIDE_PYTHON_PACKAGE_DIR}/stride
  # the framework libraries in <build>/lib
  BUILD_RPATH ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
configure_file(stride/__init__.py ${STRIDE_PYTHON_PACKAGE_DIR}/stride/__init__.py COPYONLY)
configure_file(stride/log.py ${STRIDE_PYTHON_PACKAGE_DIR}/stride/log.py COPYONLY)
configure_file(stride/kinematics.py ${STRIDE_PYTHON_PACKAGE_DIR}/stride/kinematics.py COPYONLY)
