// Plugin library "stride_sim_toys": two small terms that make the built-in robot stand, so that the
// simulation host can be exercised end to end without the walking plugins.
//   toy_fixed_feet: J_f q̈ = −J̇_f q̇ − kd J_f q̇ for each sole frame (6 rows per foot), and the output `tau`:
//                   inverse dynamics τ = [H q̈ + h]_joints − J_f,jointsᵀ w with the contact wrenches
//                   w = [f; n] per foot that balance the base rows, [H q̈ + h]_base = J_f,baseᵀ w, and
//                   minimise Σ ‖f‖² + ‖n‖²/ρ² (ρ = `moment_arm`: moments cost like forces at that arm, so
//                   the feet share the load by force differences, keeping each CoP near its sole centre).
//   toy_posture:    q̈_j = kp (q_ref,j − q_j) − kd q̇_j on every joint, [p̈; ω̇] = −kd_base v_base.
// They ignore friction cones and CoP limits: a test tool, not a controller.
#include <stride/core/plugin.hpp>
#include <stride/core/robot_term.hpp>

#include <Eigen/Cholesky>

#include <cmath>
#include <sstream>

namespace stride::sim::toys {

using namespace stride::core;

class FixedFeet final : public RobotTerm {
 public:
  struct Parameters {
    ComponentKey<RobotModel> robot;
    ParamKey<std::string> feet;
    ParamKey<double> kd, moment_arm;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.robot = declareRobot(s),
            .feet = s.string("feet").value("r_sole l_sole").doc("sole frames held still, separated by spaces"),
            .kd = s.real("kd").value(10.0).min(0.0).unit("1/s").doc("damping of a residual foot velocity"),
            .moment_arm = s.real("moment_arm").value(0.02).positive().unit("m")
                              .doc("ρ: weight of the foot moments in the wrench distribution")};
  }
  FixedFeet(SetupContext& ctx, const Parameters& p) : RobotTerm(ctx, p.robot), kd_(ctx.get(p.kd)) {
    std::istringstream in(*ctx.get(p.feet));
    for (std::string f; in >> f;) feet_.push_back(useFrame(f));
    if (feet_.empty()) ctx.fail(p.feet, "expected at least one sole frame");
    const double rho = *ctx.get(p.moment_arm);
    const int nv = model().nv, nj = model().nj, m = 6 * static_cast<int>(feet_.size());
    ctx.declareRows(m);
    tau_ = ctx.declareOutput("tau", nj, "N m");
    wrench_ = ctx.declareSignal("wrenches", m, "N, N m");
    Jb_.resize(6, m);
    weight_.resize(m);
    for (int i = 0; i < m; ++i) weight_[i] = (i % 6) < 3 ? 1.0 : rho * rho;
    gen_.resize(nv);
    w_.resize(m);
  }
  int rowCount(const CycleInput&) override { return 6 * static_cast<int>(feet_.size()); }
  void fillRows(const CycleInput&, Rows& rows) override {
    auto b = rows.lb();
    for (std::size_t i = 0; i < feet_.size(); ++i) {
      const int r = 6 * static_cast<int>(i);
      const FrameKinematics f = frame(feet_[i]);
      rows.A(qdd()).middleRows(r, 6) = f.jacobian;
      b.segment<6>(r) = -f.bias - *kd_ * (f.jacobian * state().v);
    }
    rows.ub() = b;
  }
  void afterSolve(const CycleInput&, const Solution& solution) override {
    const auto& d = data();
    const int nj = model().nj;
    gen_.noalias() = d.H * solution.value(qdd());
    gen_ += d.h;
    for (std::size_t i = 0; i < feet_.size(); ++i) Jb_.middleCols<6>(6 * static_cast<int>(i)) = d.frame_jacobian[feet_[i]].leftCols<6>().transpose();
    // Weighted least-norm w with Jb w = gen_base: w = W Jbᵀ (Jb W Jbᵀ)⁻¹ gen_base, W = diag(1, ρ²).
    const Eigen::Matrix<double, 6, 6> G = Jb_ * weight_.asDiagonal() * Jb_.transpose();
    const Eigen::Matrix<double, 6, 1> y = G.ldlt().solve(gen_.head<6>());
    w_.noalias() = weight_.asDiagonal() * (Jb_.transpose() * y);
    auto tau = tau_.value();
    tau = gen_.tail(nj);
    for (std::size_t i = 0; i < feet_.size(); ++i)
      tau.noalias() -= d.frame_jacobian[feet_[i]].rightCols(nj).transpose() * w_.segment<6>(6 * static_cast<int>(i));
    wrench_.value() = w_;
  }

 private:
  Param<double> kd_;
  std::vector<stride::FrameIndex> feet_;
  SignalHandle tau_, wrench_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jb_;
  Eigen::VectorXd gen_, w_, weight_;
};

class Posture final : public RobotTerm {
 public:
  struct Parameters {
    ComponentKey<RobotModel> robot;
    ParamKey<double> kp, kd, kd_base;
    ParamKey<bool> base;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.robot = declareRobot(s),
            .kp = s.real("kp").value(25.0).min(0.0).unit("1/s^2").live().doc("joint stiffness"),
            .kd = s.real("kd").value(10.0).min(0.0).unit("1/s").live().doc("joint damping"),
            .kd_base = s.real("kd_base").value(2.0).min(0.0).unit("1/s").live().doc("damping of the base motion"),
            .base = s.boolean("base").value(true).doc("add the 6 base rows (false: joints only; the feet then set the base)")};
  }
  Posture(SetupContext& ctx, const Parameters& p)
      : RobotTerm(ctx, p.robot), kp_(ctx.get(p.kp)), kd_(ctx.get(p.kd)), kd_base_(ctx.get(p.kd_base)),
        base_(*ctx.get(p.base)) {
    q_ref_ = robot().initialState().q.tail(model().nj);
    ctx.declareRows(model().nv);
  }
  int rowCount(const CycleInput&) override { return base_ ? model().nv : model().nj; }
  void fillRows(const CycleInput&, Rows& rows) override {
    const RobotState& s = state();
    const int nj = model().nj, first = base_ ? 6 : 0;
    rows.A(qdd()).rightCols(nj).bottomRows(nj).setIdentity();
    auto b = rows.lb();
    if (base_) {
      rows.A(qdd()).topLeftCorner<6, 6>().setIdentity();
      b.head<6>() = -*kd_base_ * s.v.head<6>();
    }
    b.segment(first, nj) = *kp_ * (q_ref_ - s.q.tail(nj)) - *kd_ * s.v.tail(nj);
    rows.ub() = b;
  }

 private:
  Param<double> kp_, kd_, kd_base_;
  bool base_;
  Eigen::VectorXd q_ref_;
};

class FramePosition final : public RobotTerm {
 public:
  struct Parameters {
    ComponentKey<RobotModel> robot;
    ParamKey<std::string> frame;
    ParamKey<Eigen::Vector3d> target;
    ParamKey<double> kp, kd;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.robot = declareRobot(s),
            .frame = s.frame("frame").doc("frame whose origin is driven to the target"),
            .target = s.vec3("target").unit("m").live().doc("target position, world frame"),
            .kp = s.real("kp").value(10.0).min(0.0).unit("1/s^2").live().doc("stiffness"),
            .kd = s.real("kd").value(2.0 * std::sqrt(10.0)).min(0.0).unit("1/s").live().doc("damping")};
  }
  FramePosition(SetupContext& ctx, const Parameters& p)
      : RobotTerm(ctx, p.robot), target_(ctx.get(p.target)), kp_(ctx.get(p.kp)), kd_(ctx.get(p.kd)),
        frame_(useFrame(ctx, p.frame)) {
    ctx.declareRows(3);
  }
  int rowCount(const CycleInput&) override { return 3; }
  void fillRows(const CycleInput&, Rows& rows) override {
    const FrameKinematics f = frame(frame_);
    const auto J = f.jacobian.topRows<3>();
    rows.A(qdd()) = J;
    rows.setEqual(*kp_ * (*target_ - f.position) - *kd_ * (J * state().v) - f.bias.head<3>());
  }

 private:
  Param<Eigen::Vector3d> target_;
  Param<double> kp_, kd_;
  stride::FrameIndex frame_;
};

}  // namespace stride::sim::toys

STRIDE_PLUGIN(registry) {
  registry.addTerm<stride::sim::toys::FixedFeet>(
      "toy_fixed_feet", "sole frames held still (6 rows each); output tau: least-norm-wrench inverse dynamics");
  registry.addTerm<stride::sim::toys::FramePosition>("toy_frame_position", "PD of a frame origin toward a target (3 rows)");
  registry.addTerm<stride::sim::toys::Posture>("toy_posture", "PD on every joint toward the initial posture, damping on the base");
}
