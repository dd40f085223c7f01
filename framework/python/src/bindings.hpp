#pragma once
// The parts of the stride._core extension module, each registered by its own function (module.cpp).
#include <pybind11/pybind11.h>

namespace stride::python {

namespace py = pybind11;

/// stride.Error and its subclasses, and the translation of the C++ errors into them (errors.cpp).
void bindErrors(py::module_& m);
/// stride.Controller, its cycle result and the parameter schema (controller.cpp).
void bindController(py::module_& m);
/// stride.Model: kinematics and dynamics of a robot (model.cpp).
void bindModel(py::module_& m);
/// read_log and LogError: the per-cycle log file for stride.log (log.cpp).
void bindLog(py::module_& m);

}  // namespace stride::python
