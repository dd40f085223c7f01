// The estimated external force (external_force.hpp) against its closed forms, and the preview's CoM maps
// with an external acceleration against a numerical integration of c̈ = ω²(c − z) + a.
#include "stride/walking/external_force.hpp"
#include "stride/walking/preview.hpp"
#include "stride/walking/step_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace sw = stride::walking;

namespace {

constexpr double kDt = 0.005;

// Feeds the reading a_raw of each period.
struct Loop {
  sw::ExternalForceObserver observer;
  void step(const Eigen::Vector2d& external) { observer.update(kDt, external); }
};

}  // namespace

TEST(ExternalForceObserver, ConstantForceFollowsTheFilterClosedForm) {
  const sw::ExternalForceObserverParameters p{0.01, 0.5};
  Loop loop{sw::ExternalForceObserver(p)};
  const Eigen::Vector2d a(1.5, -2.0);
  const double beta = p.filter / (p.filter + kDt);
  for (int k = 1; k <= 40; ++k) {
    loop.step(a);
    // p_1 = 0 (no earlier reading), p_k = a from k = 2 on: â_k = a (1 − β^{k−1}).
    const Eigen::Vector2d expected = a * (1.0 - std::pow(beta, k - 1));
    EXPECT_LT((loop.observer.filtered() - expected).norm(), 1e-9) << "cycle " << k;
    const double n = expected.norm();
    const Eigen::Vector2d shrunk = n > p.threshold ? Eigen::Vector2d((1.0 - p.threshold / n) * expected)
                                                   : Eigen::Vector2d::Zero();
    EXPECT_LT((loop.observer.estimate() - shrunk).norm(), 1e-9) << "cycle " << k;
  }
  EXPECT_NEAR(loop.observer.estimate().norm(), a.norm() - p.threshold, 1e-3);
}

TEST(ExternalForceObserver, AnImpulseOrAnImpactIsNotAForce) {
  Loop loop;
  for (int k = 0; k < 10; ++k) loop.step(Eigen::Vector2d::Zero());
  loop.step(Eigen::Vector2d(60.0, 40.0));  // a velocity jump of (0.3, 0.2) m/s within one period
  for (int k = 0; k < 20; ++k) {
    EXPECT_EQ(loop.observer.filtered(), Eigen::Vector2d::Zero()) << "cycle " << k;
    loop.step(Eigen::Vector2d::Zero());
  }
  // A reading whose sign alternates (tracking chatter) is no force either.
  for (int k = 0; k < 20; ++k) {
    loop.step(Eigen::Vector2d(k % 2 ? 3.0 : -3.0, 0.0));
    EXPECT_EQ(loop.observer.estimate(), Eigen::Vector2d::Zero()) << "cycle " << k;
  }
}

TEST(ExternalForceObserver, BelowTheThresholdNothingAndTheEstimateEndsWithTheForce) {
  Loop small{sw::ExternalForceObserver({0.01, 0.5})};
  for (int k = 0; k < 100; ++k) small.step(Eigen::Vector2d(0.3, 0.3));  // |a| 0.42
  EXPECT_EQ(small.observer.estimate(), Eigen::Vector2d::Zero());
  EXPECT_NEAR(small.observer.filtered().norm(), std::sqrt(0.18), 1e-6);
  Loop loop{sw::ExternalForceObserver({0.01, 0.5})};
  for (int k = 0; k < 60; ++k) loop.step(Eigen::Vector2d(0.0, 4.0));
  ASSERT_GT(loop.observer.estimate().y(), 3.4);
  // The force stops: the persistent reading is 0 at once; â decays by β = 2/3 per cycle: 4 β⁵ > 0.5 > 4 β⁶.
  for (int k = 1; k <= 5; ++k) loop.step(Eigen::Vector2d::Zero());
  EXPECT_GT(loop.observer.estimate().y(), 0.0);
  loop.step(Eigen::Vector2d::Zero());
  EXPECT_NEAR(loop.observer.filtered().y(), 4.0 * std::pow(2.0 / 3.0, 6), 1e-3);
  EXPECT_EQ(loop.observer.estimate(), Eigen::Vector2d::Zero());
}

TEST(ExternalForceObserver, NonFiniteInputResetsAndBadParametersThrow) {
  Loop loop;
  for (int k = 0; k < 30; ++k) loop.step(Eigen::Vector2d(5.0, 0.0));
  ASSERT_GT(loop.observer.estimate().x(), 4.0);
  loop.observer.update(kDt, Eigen::Vector2d(std::nan(""), 0.0));
  EXPECT_EQ(loop.observer.estimate(), Eigen::Vector2d::Zero());
  EXPECT_EQ(loop.observer.filtered(), Eigen::Vector2d::Zero());
  loop.step(Eigen::Vector2d(5.0, 0.0));  // starts again: one reading is not yet a persistent one
  EXPECT_EQ(loop.observer.filtered(), Eigen::Vector2d::Zero());
  loop.step(Eigen::Vector2d(5.0, 0.0));
  EXPECT_GT(loop.observer.filtered().x(), 1.0);
  loop.observer.update(0.0, Eigen::Vector2d(5.0, 0.0));  // no period: reset
  EXPECT_EQ(loop.observer.filtered(), Eigen::Vector2d::Zero());
  EXPECT_THROW(sw::ExternalForceObserver({0.0, 0.5}), std::invalid_argument);
  EXPECT_THROW(sw::ExternalForceObserver({0.01, -1.0}), std::invalid_argument);
  EXPECT_THROW(sw::ExternalForceObserver({std::nan(""), 0.5}), std::invalid_argument);
}

namespace {

// c̈ = ω²(c − z(t)) + a(t) by RK4 in steps of h/200, z and a linear between the preview's instants
// (z₀ = c₀ − c̈ᶜ₀/ω² the CoP the contacts give now, a₀ the external acceleration now).
Eigen::Vector2d integrate(double c, double cd, double w, double h, double z0, double z1, double a0, double a1) {
  const int n = 200;
  const double dt = h / n;
  auto f = [&](double t, double x, double xd) {
    const double s = t / h;
    return Eigen::Vector2d(xd, w * w * (x - ((1 - s) * z0 + s * z1)) + (1 - s) * a0 + s * a1);
  };
  double t = 0.0;
  for (int i = 0; i < n; ++i, t += dt) {
    const Eigen::Vector2d k1 = f(t, c, cd);
    const Eigen::Vector2d k2 = f(t + dt / 2, c + dt / 2 * k1(0), cd + dt / 2 * k1(1));
    const Eigen::Vector2d k3 = f(t + dt / 2, c + dt / 2 * k2(0), cd + dt / 2 * k2(1));
    const Eigen::Vector2d k4 = f(t + dt, c + dt * k3(0), cd + dt * k3(1));
    c += dt / 6 * (k1(0) + 2 * k2(0) + 2 * k3(0) + k4(0));
    cd += dt / 6 * (k1(1) + 2 * k2(1) + 2 * k3(1) + k4(1));
  }
  return {c, cd};
}

}  // namespace

TEST(PreviewExternalForce, ComStatesMatchIntegrationWithTheForce) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  sw::StepSchedule schedule(sw::StepTiming{}, sw::PreviewSampling{16, 0.1, sw::SamplingPolicy::ShrinkFirstInterval});
  sw::PreviewHorizon horizon;
  schedule.reserve(horizon);
  for (double decay : {0.05, 0.3, std::numeric_limits<double>::infinity()}) {
    for (double t : {0.0, 0.37, 1.13}) {
      schedule.horizon(t, horizon);
      sw::PointMassPreview preview(16);
      sw::PreviewInput in;
      in.com_position = Eigen::Vector2d(0.1 * u(rng), 0.05 * u(rng));
      in.com_velocity = Eigen::Vector2d(0.3 * u(rng), 0.3 * u(rng));
      in.com_height = 0.81;
      in.support_yaw = 0.3 * u(rng);
      in.external_acceleration = Eigen::Vector2d(3.0 * u(rng), 3.0 * u(rng));
      in.external_decay = decay;
      preview.update(horizon, in);
      Eigen::VectorXd v(preview.variables());
      for (int i = 0; i < v.size(); ++i) v(i) = 0.1 * u(rng);
      const double w = preview.omega();
      const Eigen::VectorXd X = preview.comStates().evaluate(v), Z = preview.copWorld().evaluate(v);
      for (int a = 0; a < 2; ++a) {
        double c = in.com_position(a), cd = in.com_velocity(a), z = c - v(a) / (w * w), ext = in.external_acceleration(a);
        double time = 0.0;
        for (int k = 1; k <= 16; ++k) {
          const double h = horizon.samples[k - 1].interval;
          time += h;
          const double ext1 = std::isinf(decay) ? ext : in.external_acceleration(a) * std::exp(-time / decay);
          const double z1 = Z(2 * (k - 1) + a);
          const Eigen::Vector2d x = integrate(c, cd, w, h, z, z1, ext, ext1);
          c = x(0);
          cd = x(1);
          z = z1;
          ext = ext1;
          const Eigen::Vector3d model = X.segment<3>(6 * (k - 1) + 3 * a);
          const double scale = std::max(1.0, std::abs(c));
          EXPECT_LT(std::abs(model(0) - c), 1e-9 * scale) << "decay " << decay << " t " << t << " k " << k;
          EXPECT_LT(std::abs(model(1) - cd), 1e-9 * scale) << "decay " << decay << " t " << t << " k " << k;
          // The model's c̈ is the real one: the contacts' ω²(c − z) and the external force.
          EXPECT_LT(std::abs(model(2) - (w * w * (c - z1) + ext1)), 1e-8 * scale) << "k " << k;
        }
      }
    }
  }
}

TEST(PreviewExternalForce, WithoutAForceTheMapsAreThePapersAndBadInputThrows) {
  sw::StepSchedule schedule(sw::StepTiming{}, sw::PreviewSampling{16, 0.1, sw::SamplingPolicy::ShrinkFirstInterval});
  sw::PreviewHorizon horizon;
  schedule.reserve(horizon);
  schedule.horizon(0.6, horizon);
  sw::PointMassPreview plain(16), zero(16);
  sw::PreviewInput in;
  in.com_velocity = Eigen::Vector2d(0.1, 0.2);
  plain.update(horizon, in);
  in.external_decay = 0.1;  // a decay with no force changes nothing
  zero.update(horizon, in);
  EXPECT_EQ(plain.comStates().offset(), zero.comStates().offset());
  EXPECT_EQ(plain.capturability().offset(), zero.capturability().offset());
  // The CoP rows keep the real CoP: the force moves only the CoM maps.
  sw::PointMassPreview pushed(16);
  in.external_acceleration = Eigen::Vector2d(0.0, 2.0);
  pushed.update(horizon, in);
  EXPECT_EQ(plain.copWorld().offset(), pushed.copWorld().offset());
  EXPECT_EQ(plain.copVelocity().offset(), pushed.copVelocity().offset());
  EXPECT_EQ(plain.currentCop().offset(), pushed.currentCop().offset());
  EXPECT_GT((plain.capturability().offset() - pushed.capturability().offset()).norm(), 0.1);
  sw::PointMassPreview p(16);
  in.external_acceleration = Eigen::Vector2d(std::nan(""), 0.0);
  EXPECT_THROW(p.update(horizon, in), std::invalid_argument);
  in.external_acceleration = Eigen::Vector2d::Zero();
  in.external_decay = 0.0;
  EXPECT_THROW(p.update(horizon, in), std::invalid_argument);
}
