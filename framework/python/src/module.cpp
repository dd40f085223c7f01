// stride._core: the framework's controller, rigid-body model and log reader for Python (docs/python.md). The package
// `stride` (framework/python/stride/__init__.py) re-exports what is public.
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "Stride's whole-body controller and rigid-body model (C++ bindings; use the package `stride`).";
  stride::python::bindErrors(m);
  stride::python::bindController(m);
  stride::python::bindModel(m);
  stride::python::bindLog(m);
}
