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
#include <stride/core/robot_model.hpp>

#include <Eigen/Cholesky>

#include <cmath>
#include <sstream>

namespace stride::sim::toys {

using namespace stride::core;

class FixedFeet final : public Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot component");
    s.string("feet").value("r_sole l_sole").doc("sole frames held still, separated by spaces");
    s.real("kd").value(10.0).unit("1/s").doc("damping of a residual foot velocity");
    s.real("moment_arm").value(0.02).unit("m").doc("ρ: weight of the foot moments in the wrench distribution");
  }
  explicit FixedFeet(SetupContext& ctx) : robot_(ctx.component<RobotModel>("robot")), kd_(ctx.param<double>("kd")) {
    std::istringstream in(*ctx.param<std::string>("feet"));
    for (std::string f; in >> f;) feet_.push_back(robot_.useFrame(f));
    if (feet_.empty()) ctx.fail("feet: expected at least one sole frame");
    if (*kd_ < 0) ctx.fail("kd must be >= 0");
    const double rho = *ctx.param<double>("moment_arm");
    if (!(rho > 0)) ctx.fail("moment_arm must be > 0");
    const int nv = robot_.model().nv, nj = robot_.model().nj, m = 6 * static_cast<int>(feet_.size());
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
    const auto& d = robot_.data();
    const RobotState& s = robot_.state();
    auto b = rows.lb();
    for (std::size_t i = 0; i < feet_.size(); ++i) {
      const int r = 6 * static_cast<int>(i);
      rows.A(robot_.qdd()).middleRows(r, 6) = d.frame_jacobian[feet_[i]];
      b.segment<6>(r) = -d.frame_bias[feet_[i]] - *kd_ * (d.frame_jacobian[feet_[i]] * s.v);
    }
    rows.ub() = b;
  }
  void afterSolve(const CycleInput&, const Solution& solution) override {
    const auto& d = robot_.data();
    const int nj = robot_.model().nj;
    gen_.noalias() = d.H * solution.value(robot_.qdd());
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
  RobotModel& robot_;
  Param<double> kd_;
  std::vector<stride::FrameIndex> feet_;
  SignalHandle tau_, wrench_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jb_;
  Eigen::VectorXd gen_, w_, weight_;
};

class Posture final : public Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot component");
    s.real("kp").value(25.0).unit("1/s^2").doc("joint stiffness");
    s.real("kd").value(10.0).unit("1/s").doc("joint damping");
    s.real("kd_base").value(2.0).unit("1/s").doc("damping of the base motion");
    s.boolean("base").value(true).doc("add the 6 base rows (false: joints only; the feet then set the base)");
  }
  explicit Posture(SetupContext& ctx)
      : robot_(ctx.component<RobotModel>("robot")), kp_(ctx.param<double>("kp")), kd_(ctx.param<double>("kd")),
        kd_base_(ctx.param<double>("kd_base")), base_(*ctx.param<bool>("base")) {
    if (*kp_ < 0 || *kd_ < 0 || *kd_base_ < 0) ctx.fail("gains must be >= 0");
    q_ref_ = robot_.initialState().q.tail(robot_.model().nj);
    ctx.declareRows(robot_.model().nv);
  }
  int rowCount(const CycleInput&) override { return base_ ? robot_.model().nv : robot_.model().nj; }
  void fillRows(const CycleInput&, Rows& rows) override {
    const RobotState& s = robot_.state();
    const int nj = robot_.model().nj, first = base_ ? 6 : 0;
    rows.A(robot_.qdd()).rightCols(nj).bottomRows(nj).setIdentity();
    auto b = rows.lb();
    if (base_) {
      rows.A(robot_.qdd()).topLeftCorner<6, 6>().setIdentity();
      b.head<6>() = -*kd_base_ * s.v.head<6>();
    }
    b.segment(first, nj) = *kp_ * (q_ref_ - s.q.tail(nj)) - *kd_ * s.v.tail(nj);
    rows.ub() = b;
  }

 private:
  RobotModel& robot_;
  Param<double> kp_, kd_, kd_base_;
  bool base_;
  Eigen::VectorXd q_ref_;
};

class FramePosition final : public Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot component");
    s.frame("frame").doc("frame whose origin is driven to the target");
    s.vec3("target").doc("target position, world frame").unit("m");
    s.real("kp").value(10.0).unit("1/s^2").doc("stiffness");
    s.real("kd").value(2.0 * std::sqrt(10.0)).unit("1/s").doc("damping");
  }
  explicit FramePosition(SetupContext& ctx)
      : robot_(ctx.component<RobotModel>("robot")), target_(ctx.param<Eigen::Vector3d>("target")),
        kp_(ctx.param<double>("kp")), kd_(ctx.param<double>("kd")) {
    frame_ = robot_.useFrame(*ctx.param<std::string>("frame"));
    if (*kp_ < 0 || *kd_ < 0) ctx.fail("gains must be >= 0");
    ctx.declareRows(3);
  }
  int rowCount(const CycleInput&) override { return 3; }
  void fillRows(const CycleInput&, Rows& rows) override {
    const auto& d = robot_.data();
    const auto J = d.frame_jacobian[frame_].topRows<3>();
    rows.A(robot_.qdd()) = J;
    const Eigen::Vector3d x = d.frame_translation[frame_];
    rows.setEqual(*kp_ * (*target_ - x) - *kd_ * (J * robot_.state().v) - d.frame_bias[frame_].head<3>());
  }

 private:
  RobotModel& robot_;
  Param<Eigen::Vector3d> target_;
  Param<double> kp_, kd_;
  stride::FrameIndex frame_ = 0;
};

}  // namespace stride::sim::toys

STRIDE_PLUGIN(registry) {
  registry.addTerm<stride::sim::toys::FixedFeet>(
      "toy_fixed_feet", "sole frames held still (6 rows each); output tau: least-norm-wrench inverse dynamics");
  registry.addTerm<stride::sim::toys::FramePosition>("toy_frame_position", "PD of a frame origin toward a target (3 rows)");
  registry.addTerm<stride::sim::toys::Posture>("toy_posture", "PD on every joint toward the initial posture, damping on the base");
}
