// The host's sensing and timing perturbations (sim/host/src/perturbed_sensing.hpp): a command applied
// `latency` periods late, and noise of the requested spread on what the controller reads.
#include "perturbed_sensing.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using stride::sim::Perturbation;
using stride::sim::detail::CommandDelay;
using stride::sim::detail::Sensing;

TEST(PerturbedSensing, ACommandIsAppliedLatencyPeriodsAfterItWasComputed) {
  for (int latency : {0, 1, 2}) {
    CommandDelay delay(latency);
    for (int k = 0; k < 8; ++k) {
      Eigen::VectorXd qdd = Eigen::VectorXd::Constant(3, k), tau = Eigen::VectorXd::Constant(2, 10 + k);
      delay.apply(qdd, tau);
      const int applied = std::max(0, k - latency);  // before the first is due: the first
      EXPECT_EQ(qdd, Eigen::VectorXd::Constant(3, applied)) << "latency " << latency << " cycle " << k;
      EXPECT_EQ(tau, Eigen::VectorXd::Constant(2, 10 + applied));
    }
  }
}

TEST(PerturbedSensing, NoiseHasTheRequestedSpreadAndKeepsTheBaseQuaternionUnit) {
  Perturbation p;
  p.q_noise = 0.01;
  p.v_noise = 0.1;
  Sensing sensing(p);
  const int nq = 7 + 30, nv = 6 + 30;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq), v = Eigen::VectorXd::Zero(nv), qr, vr;
  q[6] = 1.0;  // identity orientation (x, y, z, w)
  double sq = 0, sv = 0, mean_q = 0;
  long nq_samples = 0, nv_samples = 0;
  for (int k = 0; k < 2000; ++k) {
    sensing.read(q, v, true, qr, vr);
    EXPECT_NEAR(qr.segment<4>(3).norm(), 1.0, 1e-12);
    for (int i = 7; i < nq; ++i, ++nq_samples) {
      sq += qr[i] * qr[i];
      mean_q += qr[i];
    }
    for (int i = 0; i < nv; ++i, ++nv_samples) sv += vr[i] * vr[i];
  }
  // 60 000 and 72 000 draws: the sample std within 2 % of the requested one, the mean within 4 std errors.
  EXPECT_NEAR(std::sqrt(sq / nq_samples), p.q_noise, 0.02 * p.q_noise);
  EXPECT_NEAR(std::sqrt(sv / nv_samples), p.v_noise, 0.02 * p.v_noise);
  EXPECT_NEAR(mean_q / nq_samples, 0.0, 4 * p.q_noise / std::sqrt(static_cast<double>(nq_samples)));
}

TEST(PerturbedSensing, WithoutNoiseTheControllerReadsTheStateAsItIs) {
  Sensing sensing(Perturbation{});
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(9, 0.1, 0.9), v = Eigen::VectorXd::LinSpaced(8, -1, 1);
  Eigen::VectorXd qr, vr;
  sensing.read(q, v, true, qr, vr);
  EXPECT_EQ(qr, q);
  EXPECT_EQ(vr, v);
}

}  // namespace
