// Terms on the swinging sole (single support only): translation coupling with the preview (eq. 16),
// jerk of the swing cubic (eq. 20), orientation held level (eq. 18).
#include "preview_component.hpp"
#include "terms.hpp"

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

/// eq. 16: J_s q̈ + J̇_s q̇ = s̈₀(Δp̂), 3 rows on qdd and the preview (s̈₀ is affine in Δp̂₁ through the
/// cubic to the next footstep; near touchdown the frozen cubic is played feed-forward).
class SwingFootCoupling final : public Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("preview").value("preview").doc("the point_mass_preview component");
  }
  explicit SwingFootCoupling(SetupContext& ctx) : p_(ctx.component<PreviewComponent>("preview")) {
    ctx.declareRows(3);
    error_ = ctx.declareSignal("target_error", 2, "m");
  }
  int rowCount(const CycleInput&) override { return p_.swing().active ? 3 : 0; }
  void fillRows(const CycleInput&, Rows& rows) override {
    if (rows.size() == 0) return;  // called with 0 rows outside single support
    const int f = swingFrame(p_);
    const stride::Data& d = p_.robot().data();
    rows.A(p_.robot().qdd()) = d.frame_jacobian[static_cast<std::size_t>(f)].topRows<3>();
    const AffineRows& acc = p_.swing().acceleration;
    writePreviewRows(p_, acc, 0, 3, rows, 0, -1.0);
    rows.lb() = acc.b.head<3>() - d.frame_bias[static_cast<std::size_t>(f)].head<3>();
    rows.ub() = rows.lb();
  }
  void afterSolve(const CycleInput&, const Solution& sol) override {
    const int f = swingFrame(p_);
    if (f < 0 || p_.preview().steps() < 1) {
      error_.value().setZero();
      return;
    }
    const int N = p_.preview().samples();
    Eigen::Vector2d target = p_.preview().footstepOffset(1);
    target.noalias() += p_.preview().footstepMatrix(1).middleCols(2 + 2 * N, 2 * p_.preview().steps()) *
                        sol.value(p_.footsteps());
    error_.value() = target - p_.robot().data().frame_translation[static_cast<std::size_t>(f)].head<2>();
  }

 private:
  const PreviewComponent& p_;
  SignalHandle error_;
};

/// eq. 20: the (constant) jerk of the swing cubic, 2 rows (x, y), minimised; 0 rows once frozen.
class SwingFootJerk final : public Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("preview").value("preview").doc("the point_mass_preview component");
  }
  explicit SwingFootJerk(SetupContext& ctx) : p_(ctx.component<PreviewComponent>("preview")) { ctx.declareRows(2); }
  int rowCount(const CycleInput&) override { return p_.swing().active && !p_.swing().frozen ? 2 : 0; }
  void fillRows(const CycleInput&, Rows& rows) override {
    if (rows.size() == 0) return;
    const AffineRows& j = p_.swing().jerk;
    writePreviewRows(p_, j, 0, 2, rows);
    rows.lb() = -j.b.head<2>();
    rows.ub() = rows.lb();
  }

 private:
  const PreviewComponent& p_;
};

/// eq. 18 for the swinging sole: ω̇ = k_p log(R_ref Rᵀ) − k_d ω, R_ref = level with the landing footstep's yaw
/// (the support foot's, the paper's fixed orientation, unless predetermined headings turn it),
/// J_ω q̈ + J̇_ω q̇ = ω̇ (3 rows in single support).
class SwingFootOrientation final : public Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("preview").value("preview").doc("the point_mass_preview component");
    s.real("kp").value(100.0).unit("1/s^2").doc("orientation stiffness");
    s.real("kd").value(20.0).unit("1/s").doc("angular velocity damping (critical for kp = 100)");
  }
  explicit SwingFootOrientation(SetupContext& ctx)
      : p_(ctx.component<PreviewComponent>("preview")), kp_(ctx.param<double>("kp")), kd_(ctx.param<double>("kd")) {
    if (*kp_ < 0.0 || *kd_ < 0.0) ctx.fail("kp and kd must be >= 0");
    ctx.declareRows(3);
    error_ = ctx.declareSignal("orientation_error", 3, "rad");
  }
  void onParameterChanged(std::string_view) override {
    if (*kp_ < 0.0 || *kd_ < 0.0) throw std::invalid_argument("kp and kd must be >= 0");
  }
  int rowCount(const CycleInput&) override { return swingFrame(p_) >= 0 ? 3 : 0; }
  void fillRows(const CycleInput&, Rows& rows) override {
    if (rows.size() == 0) {
      error_.value().setZero();
      return;
    }
    const auto f = static_cast<std::size_t>(swingFrame(p_));
    const stride::Data& d = p_.robot().data();
    const auto Jw = d.frame_jacobian[f].bottomRows<3>();
    // The landing footstep's heading: the support's yaw unless predetermined headings turn it (step_heading.hpp).
    const double yaw = p_.preview().steps() >= 1 ? p_.preview().stepYaw(1) : p_.supportYaw();
    const Eigen::Matrix3d R_ref = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::AngleAxisd e(R_ref * d.frame_rotation[f].transpose());
    const Eigen::Vector3d err = e.angle() * e.axis();
    Eigen::Vector3d w;
    w.noalias() = Jw * p_.robot().state().v;
    rows.A(p_.robot().qdd()) = Jw;
    rows.lb() = *kp_ * err - *kd_ * w - d.frame_bias[f].tail<3>();
    rows.ub() = rows.lb();
    error_.value() = err;
  }

 private:
  const PreviewComponent& p_;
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
