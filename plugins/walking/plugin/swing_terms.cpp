// Terms on the swinging sole (single support only): translation coupling with the preview (eq. 16),
// jerk of the swing cubic (eq. 20), orientation held level (eq. 18).
#include "preview_component.hpp"
#include "terms.hpp"

#include <stride/core/robot_term.hpp>

#include <Eigen/Geometry>

#include <cmath>

namespace stride::walking::plugin {

using namespace stride::core;

namespace {

/// The swinging sole frame this cycle, −1 outside single support.
int swingFrame(const PreviewComponent& p) {
  const GaitState& g = p.gait();
  if (g.phase != Phase::Single) return -1;
  return static_cast<int>(p.soleFrame(surfaceOf(g.swing_foot)));
}

/// Parameters of a term on the swinging sole: the robot and the preview (whose robot it must be).
struct SwingParameters {
  ComponentKey<RobotModel> robot;
  ComponentKey<PreviewComponent> preview;
};
SwingParameters declareSwing(ParameterSchema& s) {
  return {.robot = RobotTerm::declareRobot(s), .preview = declarePreview(s)};
}

/// Base of the terms on the swinging sole: the robot's kinematics and the preview.
class SwingTerm : public RobotTerm {
 protected:
  SwingTerm(SetupContext& ctx, const SwingParameters& p) : RobotTerm(ctx, p.robot), p_(ctx.get(p.preview)) {
    if (&robot() != &p_.robot()) ctx.fail(p.robot, "must be the robot of the preview");
  }
  /// The swinging sole's kinematics this cycle (single support only).
  FrameKinematics swingSole() const { return frame(static_cast<FrameIndex>(swingFrame(p_))); }

  const PreviewComponent& p_;
};

/// eq. 16: J_s q̈ + J̇_s q̇ = s̈₀(Δp̂), 3 rows on qdd and the preview (s̈₀ is affine in Δp̂₁ through the
/// cubic to the next footstep; near touchdown the frozen cubic is played feed-forward).
class SwingFootCoupling final : public SwingTerm {
 public:
  static SwingParameters declare(ParameterSchema& s) { return declareSwing(s); }
  SwingFootCoupling(SetupContext& ctx, const SwingParameters& p) : SwingTerm(ctx, p) {
    ctx.declareRows(3);
    error_ = ctx.declareSignal("target_error", 2, "m");
  }
  int rowCount(const CycleInput&) override { return p_.swing().active ? 3 : 0; }
  void fillRows(const CycleInput&, Rows& rows) override {
    if (rows.size() == 0) return;  // called with 0 rows outside single support
    const FrameKinematics f = swingSole();
    rows.A(qdd()) = f.jacobian.topRows<3>();
    const AffineRows& acc = p_.swing().acceleration;
    writePreviewRows(p_, acc, 0, 3, rows, 0, -1.0);
    rows.setEqual(acc.b.head<3>() - f.bias.head<3>());
  }
  void afterSolve(const CycleInput&, const Solution& sol) override {
    if (swingFrame(p_) < 0 || p_.preview().steps() < 1) {
      error_.value().setZero();
      return;
    }
    const int N = p_.preview().samples();
    Eigen::Vector2d target = p_.preview().footstepOffset(1);
    target.noalias() += p_.preview().footstepMatrix(1).middleCols(2 + 2 * N, 2 * p_.preview().steps()) *
                        sol.value(p_.footsteps());
    error_.value() = target - swingSole().position.head<2>();
  }

 private:
  SignalHandle error_;
};

/// eq. 20: the (constant) jerk of the swing cubic, 2 rows (x, y), minimised; 0 rows once frozen.
class SwingFootJerk final : public Term {
 public:
  struct Parameters {
    ComponentKey<PreviewComponent> preview;
  };
  static Parameters declare(ParameterSchema& s) { return {.preview = declarePreview(s)}; }
  SwingFootJerk(SetupContext& ctx, const Parameters& p) : p_(ctx.get(p.preview)) { ctx.declareRows(2); }
  int rowCount(const CycleInput&) override { return p_.swing().active && !p_.swing().frozen ? 2 : 0; }
  void fillRows(const CycleInput&, Rows& rows) override {
    if (rows.size() == 0) return;
    const AffineRows& j = p_.swing().jerk;
    writePreviewRows(p_, j, 0, 2, rows);
    rows.setEqual(-j.b.head<2>());
  }

 private:
  const PreviewComponent& p_;
};

/// eq. 18 for the swinging sole: ω̇ = k_p log(R_ref Rᵀ) − k_d ω, R_ref = level with the landing footstep's yaw
/// (the support foot's, the paper's fixed orientation, unless predetermined headings turn it),
/// J_ω q̈ + J̇_ω q̇ = ω̇ (3 rows in single support).
class SwingFootOrientation final : public SwingTerm {
 public:
  struct Parameters {
    SwingParameters swing;
    ParamKey<double> kp, kd;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.swing = declareSwing(s),
            .kp = s.real("kp").value(100.0).min(0.0).unit("1/s^2").live().doc("orientation stiffness"),
            .kd = s.real("kd").value(20.0).min(0.0).unit("1/s").live()
                      .doc("angular velocity damping (critical for kp = 100)")};
  }
  SwingFootOrientation(SetupContext& ctx, const Parameters& p)
      : SwingTerm(ctx, p.swing), kp_(ctx.get(p.kp)), kd_(ctx.get(p.kd)) {
    ctx.declareRows(3);
    error_ = ctx.declareSignal("orientation_error", 3, "rad");
  }
  int rowCount(const CycleInput&) override { return swingFrame(p_) >= 0 ? 3 : 0; }
  void fillRows(const CycleInput&, Rows& rows) override {
    if (rows.size() == 0) {
      error_.value().setZero();
      return;
    }
    const FrameKinematics f = swingSole();
    const auto Jw = f.jacobian.bottomRows<3>();
    // The landing footstep's heading: the support's yaw unless predetermined headings turn it (step_heading.hpp).
    const double yaw = p_.preview().steps() >= 1 ? p_.preview().stepYaw(1) : p_.supportYaw();
    const Eigen::Matrix3d R_ref = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::AngleAxisd e(R_ref * f.rotation.transpose());
    const Eigen::Vector3d err = e.angle() * e.axis();
    Eigen::Vector3d w;
    w.noalias() = Jw * state().v;
    rows.A(qdd()) = Jw;
    rows.setEqual(*kp_ * err - *kd_ * w - f.bias.tail<3>());
    error_.value() = err;
  }

 private:
  Param<double> kp_, kd_;
  SignalHandle error_;
};

}  // namespace

void registerSwingTerms(PluginRegistry& r) {
  r.addTerm<SwingFootCoupling>("swing_foot_coupling",
                               "eq. 16: swinging sole acceleration = the preview's cubic to the next footstep (3 rows, single support)");
  r.addTerm<SwingFootJerk>("swing_foot_jerk", "eq. 20: jerk of the swing-foot cubic, minimised (2 rows, single support)");
  r.addTerm<SwingFootOrientation>("swing_foot_orientation",
                                  "eq. 18: swinging sole kept level at the support foot's yaw, PD (3 rows, single support)");
}

}  // namespace stride::walking::plugin
