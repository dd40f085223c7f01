#pragma once
/// \file
/// NumPy arrays of Eigen data for the bindings of the `stride` Python package (framework/python,
/// sim/python): read-only views that share the C++ storage, and size checks of the arrays given to C++.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include <string>

namespace stride::python {

namespace py = pybind11;

/// A read-only NumPy view of `v` (no copy). `owner` (the Python object that keeps the storage alive) is
/// the array's base, so the storage outlives the array; the values are those of the storage when read.
inline py::array_t<double> readOnlyView(const Eigen::Ref<const Eigen::VectorXd>& v, py::handle owner) {
  py::array_t<double> a({static_cast<py::ssize_t>(v.size())}, {static_cast<py::ssize_t>(sizeof(double))}, v.data(),
                        owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// Throws ValueError unless `v` has `n` elements: "`what` has 3 elements; expected nq = 37".
inline void checkSize(const char* what, const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Index n,
                      const char* expected) {
  if (v.size() != n)
    throw py::value_error(std::string(what) + " has " + std::to_string(v.size()) + " elements; expected " + expected +
                          " = " + std::to_string(n));
}

}  // namespace stride::python
