#include "stride/testing/hrp2.hpp"

#include "stride/model/urdf.hpp"

namespace stride::testing {

const Model& hrp2() {
  static const Model model = loadUrdf(STRIDE_HRP2_URDF);
  return model;
}

Eigen::VectorXd uniform(std::mt19937& rng, Eigen::Index n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

}  // namespace stride::testing
