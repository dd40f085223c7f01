#pragma once
// Shared helpers of the model tests.

#include <filesystem>
#include <random>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "stride/model/all.hpp"

namespace stride::test {

inline std::string dataFile(const std::string& name) { return std::string(STRIDE_MODEL_TEST_DATA) + "/" + name; }

/// robots/hrp2/hrp2.urdf of the source tree, or "" when it is not there (yet).
inline std::string hrp2Urdf() {
  const std::string path = std::string(STRIDE_SOURCE_DIR) + "/robots/hrp2/hrp2.urdf";
  return std::filesystem::exists(path) ? path : std::string();
}

/// Max-norm distance relative to the reference's max-norm (at least 1).
inline double relativeError(const Eigen::MatrixXd& value, const Eigen::MatrixXd& reference) {
  const double scale = std::max(1.0, reference.cwiseAbs().maxCoeff());
  return (value - reference).cwiseAbs().maxCoeff() / scale;
}

inline Eigen::VectorXd randomVector(int n, std::mt19937& rng, double amplitude = 1.0) {
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

}  // namespace stride::test
