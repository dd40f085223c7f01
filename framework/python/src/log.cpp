// stride._core.read_log: a Stride log (framework/log) as NumPy columns for stride.log (stride/log.py), which
// makes the DataFrame.
#include "bindings.hpp"

#include <stride/log/reader.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

namespace stride::python {

namespace {

/// Every complete chunk of the file: a dict with `metadata` (list of (key, value)), `columns` (list of
/// (name, quantity, unit, format, wall_clock, labels)), `values` (rows × columns, float64, column-major:
/// each column contiguous, no copy of the reader's table), `chunks` and `trailing_bytes`.
py::dict readLog(const std::string& path) {
  auto file = std::make_unique<log::LogFile>();
  {
    py::gil_scoped_release release;
    *file = log::readLog(path);
  }
  py::list columns;
  for (const auto& c : file->schema.columns)
    columns.append(py::make_tuple(c.name, c.quantity, c.unit, core::toString(c.format), c.wall_clock, c.labels));
  py::dict out;
  out["metadata"] = file->schema.metadata;
  out["columns"] = columns;
  out["chunks"] = file->chunks;
  out["trailing_bytes"] = file->trailing_bytes;
  const auto rows = static_cast<py::ssize_t>(file->rows.rows), width = static_cast<py::ssize_t>(file->schema.columns.size());
  const double* data = file->rows.values.data();
  py::capsule owner(file.release(), [](void* p) { delete static_cast<log::LogFile*>(p); });
  out["values"] = py::array_t<double>({rows, width}, {static_cast<py::ssize_t>(sizeof(double)), rows * static_cast<py::ssize_t>(sizeof(double))},
                                      data, owner);
  return out;
}

}  // namespace

void bindLog(py::module_& m) {
  auto& error = py::register_exception<log::LogError>(m, "LogError", PyExc_RuntimeError);
  error.attr("__module__") = "stride.log";
  error.doc() = "A file that is not a Stride log, or a damaged record of one (the message names the file and the byte).";
  m.def("read_log", &readLog, py::arg("path"),
        "Every complete chunk of a Stride log (GIL released while reading); stride.log.load makes the DataFrame.");
}

}  // namespace stride::python
