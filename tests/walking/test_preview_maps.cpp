// Preview maps: world CoP ↔ foot frames, CoM states and capturability against an exact simulation,
// CoP velocity and centering rows, simple bounds (eq. 11, 12).
#include "stride/walking/point_mass.hpp"
#include "stride/walking/preview.hpp"
#include "stride/walking/step_schedule.hpp"

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <random>

namespace sw = stride::walking;

namespace {

Eigen::Matrix2d rot(double yaw) {
  return Eigen::Rotation2Dd(yaw).toRotationMatrix();
}

Eigen::Matrix4d augmentedExp(double h, double omega) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M(0, 1) = 1.0;
  M(1, 2) = 1.0;
  M(2, 1) = omega * omega;
  M(2, 3) = -omega * omega;
  return (M * h).exp();
}

struct Fixture {
  sw::StepSchedule schedule;
  sw::PreviewHorizon horizon;
  sw::PointMassPreview preview{16};
  sw::PreviewInput input;
  Eigen::VectorXd v;

  Fixture(double t, sw::SamplingPolicy policy, std::mt19937& rng, bool random_yaw)
      : schedule(sw::StepTiming{}, sw::PreviewSampling{16, 0.1, policy}) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    schedule.reserve(horizon);
    schedule.horizon(t, horizon);
    input.com_position = Eigen::Vector2d(0.3 * u(rng), 0.1 * u(rng));
    input.com_velocity = Eigen::Vector2d(0.3 * u(rng), 0.3 * u(rng));
    input.com_height = 0.81;
    input.support_position = Eigen::Vector2d(u(rng), u(rng));
    input.support_yaw = random_yaw ? u(rng) : 0.0;
    if (random_yaw) {
      input.step_yaw.resize(horizon.steps);
      for (int j = 0; j < horizon.steps; ++j) input.step_yaw(j) = u(rng);
    }
    preview.update(horizon, input);
    v.resize(preview.variables());
    for (int i = 0; i < v.size(); ++i) v(i) = 0.1 * u(rng);
  }

  // Footstep j world pose by the chain p_j = p_{j-1} + R_{j-1} Δp̂_j, written out independently.
  Eigen::Vector2d footstep(int j) const {
    Eigen::Vector2d p = input.support_position;
    for (int i = 1; i <= j; ++i) {
      const double yaw = i - 1 == 0 ? input.support_yaw
                                    : (input.step_yaw.size() ? input.step_yaw(i - 2) : input.support_yaw);
      p += rot(yaw) * v.segment<2>(preview.stepColumn(i));
    }
    return p;
  }
  double yawOf(int j) const {
    return j == 0 ? input.support_yaw : (input.step_yaw.size() ? input.step_yaw(j - 1) : input.support_yaw);
  }
  Eigen::Vector2d copWorld(int k) const {
    const auto& s = horizon.samples[k - 1];
    const int j = s.step_var + 1;
    Eigen::Vector2d frame = footstep(j);
    if (s.blend > 1e-9) frame += s.blend * (footstep(j + 1) - footstep(j));  // sliding transition frame
    return frame + rot(yawOf(j)) * v.segment<2>(sw::PointMassPreview::copColumn(k));
  }
};

}  // namespace

TEST(PreviewMaps, WorldCopFromFootFramesAndBack) {
  std::mt19937 rng(3);
  for (double t : {0.05, 0.45, 0.93, 1.37, 2.0}) {
    Fixture f(t, sw::SamplingPolicy::ShiftWholeHorizon, rng, true);
    const Eigen::VectorXd z = f.preview.copWorld().evaluate(f.v);
    for (int k = 1; k <= 16; ++k) {
      EXPECT_LT((z.segment<2>(2 * (k - 1)) - f.copWorld(k)).norm(), 1e-14) << "t " << t << " k " << k;
      // Back to the support frame: ẑ = Rᵀ (z − p).
      const auto& smp = f.horizon.samples[k - 1];
      const int j = smp.step_var + 1;
      Eigen::Vector2d frame = f.footstep(j);
      if (smp.blend > 1e-9) frame += smp.blend * (f.footstep(j + 1) - f.footstep(j));
      const Eigen::Vector2d zhat = rot(f.yawOf(j)).transpose() * (z.segment<2>(2 * (k - 1)) - frame);
      EXPECT_LT((zhat - f.v.segment<2>(sw::PointMassPreview::copColumn(k))).norm(), 1e-14);
    }
    for (int j = 0; j <= f.preview.steps(); ++j)
      EXPECT_LT((f.preview.footstepWorld(j).evaluate(f.v) - f.footstep(j)).norm(), 1e-14);
  }
}

TEST(PreviewMaps, ComStatesMatchSimulationOfWorldCop) {
  std::mt19937 rng(11);
  for (auto policy : {sw::SamplingPolicy::ShiftWholeHorizon, sw::SamplingPolicy::ShrinkFirstInterval}) {
    for (double t : {0.0, 0.123, 0.87, 1.5}) {
      Fixture f(t, policy, rng, true);
      const double w = f.preview.omega();
      const Eigen::VectorXd X = f.preview.comStates().evaluate(f.v);
      const Eigen::VectorXd Z = f.preview.copWorld().evaluate(f.v);
      for (int a = 0; a < 2; ++a) {
        Eigen::Vector3d x(f.input.com_position(a), f.input.com_velocity(a), f.v(a));
        double z = x(0) - x(2) / (w * w);
        for (int k = 1; k <= 16; ++k) {
          const double h = f.horizon.samples[k - 1].interval;
          Eigen::Vector4d xa;
          xa << x, (Z(2 * (k - 1) + a) - z) / h;
          x = (augmentedExp(h, w) * xa).head<3>();
          z = Z(2 * (k - 1) + a);
          const double scale = std::max(1.0, x.cwiseAbs().maxCoeff());
          EXPECT_LT((X.segment<3>(6 * (k - 1) + 3 * a) - x).cwiseAbs().maxCoeff(), 1e-12 * scale)
              << "t " << t << " axis " << a << " k " << k;
        }
      }
    }
  }
}

TEST(PreviewMaps, CapturabilityZeroIffPointMassStaysBounded) {
  std::mt19937 rng(5);
  Fixture f(0.6, sw::SamplingPolicy::ShiftWholeHorizon, rng, false);
  const double w = f.preview.omega();
  const auto& cap = f.preview.capturability();
  // Project v onto {cap(v) = 0} (least-norm correction).
  const Eigen::MatrixXd A = cap.matrix();
  Eigen::VectorXd v = f.v;
  for (int pass = 0; pass < 3; ++pass)  // refined: a residual δ of eq. 14 grows like e^{ωt} below
    v -= A.transpose() * (A * A.transpose()).ldlt().solve(cap.evaluate(v));
  ASSERT_LT(cap.evaluate(v).norm(), 1e-13);
  const Eigen::VectorXd X = f.preview.comStates().evaluate(v);
  const Eigen::VectorXd Z = f.preview.copWorld().evaluate(v);
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector3d xN = X.segment<3>(6 * 15 + 3 * a);
    const double zN = Z(2 * 15 + a);
    EXPECT_NEAR(xN(0) + xN(1) / w, zN, 1e-10) << "capture point = z_N, axis " << a;
    // Continue with ż = 0 for 2 s. Capturable: c − z_N = (c_N − z_N) e^{−ωt} exactly (no unstable mode);
    // perturbed by 1 cm/s the unstable mode e^{ωt} takes over.
    for (double dv : {0.0, 0.01}) {
      Eigen::Vector4d xa;
      xa << xN(0), xN(1) + dv, xN(2), 0.0;
      double worst = 0.0;
      for (int i = 0; i < 40; ++i) {
        xa = augmentedExp(0.05, w) * xa;
        worst = std::max(worst, std::abs(xa(0) - zN));
      }
      if (dv == 0.0) {
        EXPECT_LT(worst, std::abs(xN(0) - zN) + 1e-9) << "bounded, axis " << a;
        const double decay = std::exp(-2.0 * w);
        EXPECT_NEAR(xa(0) - zN, (xN(0) - zN) * decay, 1e-9) << "axis " << a;
        EXPECT_NEAR(xa(1), -w * (xN(0) - zN) * decay, 1e-9) << "comes to rest, axis " << a;
      } else {
        EXPECT_GT(worst, 1.0) << "diverges when eq. 14 is violated, axis " << a;
      }
    }
  }
}

TEST(PreviewMaps, CopVelocityAndCenteringRows) {
  std::mt19937 rng(9);
  sw::PreviewParameters par;
  par.sole_center = Eigen::Vector2d(0.01, 0.005);
  for (double t : {0.1, 0.95, 1.3}) {
    Fixture f(t, sw::SamplingPolicy::ShrinkFirstInterval, rng, true);
    sw::PointMassPreview p(16, par);
    p.update(f.horizon, f.input);
    const double w = p.omega();
    const Eigen::VectorXd vel = p.copVelocity().evaluate(f.v);
    const Eigen::VectorXd Z = p.copWorld().evaluate(f.v);
    Eigen::Vector2d prev = f.input.com_position - f.v.head<2>() / (w * w);
    for (int k = 1; k <= 16; ++k) {
      const Eigen::Vector2d zk = Z.segment<2>(2 * (k - 1));
      const Eigen::Vector2d expect = (zk - prev) / f.horizon.samples[k - 1].interval;
      EXPECT_LT((vel.segment<2>(2 * (k - 1)) - expect).norm(), 1e-11 * std::max(1.0, expect.norm()));
      prev = zk;
    }
    const Eigen::VectorXd cen = p.copCentering().evaluate(f.v);
    for (int k = 1; k <= 16; ++k) {
      const auto& s = f.horizon.samples[k - 1];
      const sw::Foot foot = s.step_var < 0 ? f.horizon.now.support_foot : f.horizon.step_foot[s.step_var];
      Eigen::Vector2d centre = par.sole_center;
      if (s.phase == sw::Phase::InitialDouble) centre.setZero();
      else if (foot == sw::Foot::Right) centre.y() = -centre.y();
      EXPECT_LT((cen.segment<2>(2 * (k - 1)) - (f.v.segment<2>(sw::PointMassPreview::copColumn(k)) - centre)).norm(), 1e-15);
    }
  }
}

TEST(PreviewMaps, BoundsPerPhaseAndMirroredFootsteps) {
  std::mt19937 rng(1);
  // During the initial double support (t = 0.05, anchored grid): DS box on the samples of the standing
  // start, footstep 1 fixed.
  {
    Fixture f(0.05, sw::SamplingPolicy::ShrinkFirstInterval, rng, false);
    const auto lb = f.preview.lowerBounds();
    const auto ub = f.preview.upperBounds();
    EXPECT_TRUE(std::isinf(lb(0)) && std::isinf(ub(1)));
    int ds = 0;
    for (int k = 1; k <= 16; ++k) {
      const int c = sw::PointMassPreview::copColumn(k);
      if (f.horizon.samples[k - 1].phase == sw::Phase::InitialDouble) {
        ++ds;
        EXPECT_DOUBLE_EQ(ub(c), 0.0686);
        EXPECT_DOUBLE_EQ(ub(c + 1), 0.124);
        EXPECT_DOUBLE_EQ(lb(c + 1), -0.124);
      } else {
        EXPECT_DOUBLE_EQ(ub(c), 0.0686);
        EXPECT_DOUBLE_EQ(lb(c), -0.0686);
        EXPECT_DOUBLE_EQ(ub(c + 1), 0.029);
        EXPECT_DOUBLE_EQ(lb(c + 1), -0.029);
      }
    }
    EXPECT_EQ(ds, 2);  // intervals (0.05, 0.1] and (0.1, 0.2] lie in the standing start [0, D₀ = 0.2)
    const int c1 = f.preview.stepColumn(1);
    EXPECT_DOUBLE_EQ(lb(c1), 0.0);
    EXPECT_DOUBLE_EQ(ub(c1), 0.0);
    EXPECT_DOUBLE_EQ(lb(c1 + 1), -0.095);  // first support = right foot (first swing = left)
    EXPECT_DOUBLE_EQ(ub(c1 + 1), -0.095);
    const int c2 = f.preview.stepColumn(2);  // footstep 2 = left foot, from the right one
    EXPECT_DOUBLE_EQ(lb(c2), -0.2);
    EXPECT_DOUBLE_EQ(ub(c2), 0.2);
    EXPECT_DOUBLE_EQ(lb(c2 + 1), 0.19);
    EXPECT_DOUBLE_EQ(ub(c2 + 1), 0.30);
  }
  // In walking: footsteps alternate; left → y ∈ [0.19, 0.30], right → [−0.30, −0.19].
  for (double t : {0.5, 1.0, 1.4, 2.2}) {
    Fixture f(t, sw::SamplingPolicy::ShiftWholeHorizon, rng, false);
    ASSERT_GE(f.preview.steps(), 1);
    for (int j = 1; j <= f.preview.steps(); ++j) {
      const int c = f.preview.stepColumn(j);
      const bool left = f.horizon.step_foot[j - 1] == sw::Foot::Left;
      EXPECT_DOUBLE_EQ(f.preview.lowerBounds()(c + 1), left ? 0.19 : -0.30) << "t " << t << " j " << j;
      EXPECT_DOUBLE_EQ(f.preview.upperBounds()(c + 1), left ? 0.30 : -0.19) << "t " << t << " j " << j;
      if (j > 1) {
        EXPECT_NE(f.horizon.step_foot[j - 1], f.horizon.step_foot[j - 2]);
      }
    }
    const sw::Foot prev_foot = f.horizon.now.support_foot;
    EXPECT_NE(f.horizon.step_foot[0], prev_foot);
  }
  // Touchdown freeze fixes Δp̂₁.
  {
    Fixture f(0.88, sw::SamplingPolicy::ShiftWholeHorizon, rng, false);
    f.input.freeze_next_step = true;
    f.input.frozen_next_step = Eigen::Vector2d(0.13, 0.21);
    f.preview.update(f.horizon, f.input);
    const int c1 = f.preview.stepColumn(1);
    EXPECT_DOUBLE_EQ(f.preview.lowerBounds()(c1), 0.13);
    EXPECT_DOUBLE_EQ(f.preview.upperBounds()(c1), 0.13);
    EXPECT_DOUBLE_EQ(f.preview.lowerBounds()(c1 + 1), 0.21);
    EXPECT_DOUBLE_EQ(f.preview.upperBounds()(c1 + 1), 0.21);
  }
}

TEST(PreviewMaps, RejectsBadInput) {
  sw::StepSchedule s;
  sw::PreviewHorizon h;
  s.reserve(h);
  s.horizon(0.5, h);
  sw::PointMassPreview p8(8);
  EXPECT_THROW(p8.update(h, sw::PreviewInput{}), std::invalid_argument);
  sw::PointMassPreview p(16);
  sw::PreviewInput in;
  in.com_height = -1.0;
  EXPECT_THROW(p.update(h, in), std::invalid_argument);
  EXPECT_THROW(sw::PointMassPreview(0), std::invalid_argument);
}

TEST(PreviewMaps, HotStartGuessKeepsTheWorldGeometry) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  sw::StepSchedule schedule;
  sw::PreviewHorizon ha, hb;
  schedule.reserve(ha);
  schedule.reserve(hb);
  sw::PointMassPreview pa(16), pb(16);
  sw::PreviewInput in;
  in.com_position = Eigen::Vector2d(0.05, 0.02);
  in.com_velocity = Eigen::Vector2d(0.1, -0.1);
  in.support_position = Eigen::Vector2d(0.4, 0.095);
  for (double t : {0.47, 0.895, 0.995}) {  // inside a step, across a touchdown, across a grid point
    schedule.horizon(t, ha);
    in.support_position = Eigen::Vector2d(0.4, 0.095);
    pa.update(ha, in);
    // A solution inside the bounds.
    Eigen::VectorXd x(pa.variables());
    for (int i = 0; i < x.size(); ++i) {
      const double lo = std::isinf(pa.lowerBounds()(i)) ? -1.0 : pa.lowerBounds()(i);
      const double hi = std::isinf(pa.upperBounds()(i)) ? 1.0 : pa.upperBounds()(i);
      x(i) = lo + 0.5 * (u(rng) + 1.0) * (hi - lo);
    }
    // Same cycle: the guess is the solution itself.
    Eigen::VectorXd g(pa.variables());
    sw::previewGuess(pa, ha, x, t, pa, ha, g);
    EXPECT_LT((g - x).cwiseAbs().maxCoeff(), 1e-12) << t;
    // Next cycle (5 ms later): footsteps keep their world positions, CoP samples follow the old path.
    schedule.horizon(t + 0.005, hb);
    const int dropped = hb.now.support_step - ha.now.support_step;
    sw::PreviewInput inb = in;
    if (dropped == 1) inb.support_position = pa.footstepWorld(1).evaluate(x);
    pb.update(hb, inb);
    Eigen::VectorXd gb(pb.variables());
    sw::previewGuess(pa, ha, x, t, pb, hb, gb);
    for (int j = 1; j <= pb.steps(); ++j) {
      const int jp = j + dropped;
      if (jp > pa.steps()) continue;
      const Eigen::Vector2d before = pa.footstepWorld(jp).evaluate(x), after = pb.footstepWorld(j).evaluate(gb);
      EXPECT_LT((before - after).norm(), 1e-12) << "t " << t << " footstep " << j;
    }
    const Eigen::VectorXd Za = pa.copWorld().evaluate(x), Zb = pb.copWorld().evaluate(gb);
    for (int k = 1; k < 16; ++k) {
      // New sample k lies 5 ms after old sample k: on the old segment towards sample k+1, unless clipped.
      const double s = (hb.samples[k - 1].time - ha.samples[k - 1].time) / ha.samples[k].interval;
      const Eigen::Vector2d expect = Za.segment<2>(2 * (k - 1)) + s * (Za.segment<2>(2 * k) - Za.segment<2>(2 * (k - 1)));
      const int c = sw::PointMassPreview::copColumn(k);
      const bool clipped = (gb.segment<2>(c) - pb.lowerBounds().segment<2>(c)).cwiseAbs().minCoeff() < 1e-15 ||
                           (gb.segment<2>(c) - pb.upperBounds().segment<2>(c)).cwiseAbs().minCoeff() < 1e-15;
      if (!clipped) {
        EXPECT_LT((Zb.segment<2>(2 * (k - 1)) - expect).norm(), 1e-12) << "t " << t << " k " << k;
      }
    }
  }
}
