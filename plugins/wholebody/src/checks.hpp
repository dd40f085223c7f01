#pragma once
// Argument checks shared by the terms: a wrong size or parameter is a programming error of the caller and gets an
// exception that names the function, the argument and what was expected.

#include <Eigen/Core>

namespace stride::wholebody::detail {

/// Throws std::invalid_argument "<function>: <argument> is r×c, expected rows×cols" unless the sizes match.
void requireSize(const char* function, const char* argument, Eigen::Index r, Eigen::Index c, Eigen::Index rows,
                 Eigen::Index cols);

template <typename M>
void requireMatrix(const char* function, const char* argument, const M& m, Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() != rows || m.cols() != cols) requireSize(function, argument, m.rows(), m.cols(), rows, cols);
}

template <typename V>
void requireVector(const char* function, const char* argument, const V& v, Eigen::Index size) {
  if (v.size() != size) requireSize(function, argument, v.size(), 1, size, 1);
}

/// Throws std::invalid_argument "<function>: <parameter> = value, expected <expectation>" when !ok.
void requireParameter(bool ok, const char* function, const char* parameter, double value, const char* expectation);

}  // namespace stride::wholebody::detail
