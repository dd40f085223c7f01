// Example Stride plugin: a posture task on the whole q̈ block of the built-in robot component.
//   base rows (6):   [p̈; ω̇] = −kd_base · v_base
//   joint rows (nj): q̈_j    = kp (q_ref,j − q_j) − kd q̇_j
// q_ref is the robot's initial posture unless `reference` is given (one value per joint).
#include <stride/core/plugin.hpp>
#include <stride/core/robot_model.hpp>

#include <cmath>

namespace example {

using namespace stride::core;

class Posture final : public Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot component");
    s.real("kp").value(10.0).unit("1/s^2").doc("joint stiffness");
    s.real("kd").value(2.0 * std::sqrt(10.0)).unit("1/s").doc("joint damping (critical for kp = 10)");
    s.real("kd_base").value(1.0).unit("1/s").doc("damping of the base motion");
    s.vector("reference").value(Eigen::VectorXd()).unit("rad").doc("joint reference (empty: initial posture)");
  }

  explicit Posture(SetupContext& ctx)
      : robot_(ctx.component<RobotModel>("robot")),
        kp_(ctx.param<double>("kp")),
        kd_(ctx.param<double>("kd")),
        kd_base_(ctx.param<double>("kd_base")),
        reference_(ctx.param<Eigen::VectorXd>("reference")) {
    const int nj = robot_.model().nj;
    if (*kp_ < 0 || *kd_ < 0 || *kd_base_ < 0) ctx.fail("gains must be >= 0");
    if (reference_->size() != 0 && reference_->size() != nj)
      ctx.fail("reference needs " + std::to_string(nj) + " values (one per joint), got " +
               std::to_string(reference_->size()));
    q_ref_ = reference_->size() == nj ? *reference_ : robot_.initialState().q.tail(nj);
    ctx.declareRows(robot_.model().nv);
  }

  void onParameterChanged(std::string_view name) override {
    const int nj = robot_.model().nj;
    if (name == "reference") {
      if (reference_->size() != nj) throw std::invalid_argument("reference needs one value per joint");
      q_ref_ = *reference_;
    }
  }

  int rowCount(const CycleInput&) override { return robot_.model().nv; }

  void fillRows(const CycleInput&, Rows& rows) override {
    const RobotState& s = robot_.state();
    const int nj = robot_.model().nj;
    rows.A(robot_.qdd()).setIdentity();
    auto b = rows.lb();
    b.head<6>() = -*kd_base_ * s.v.head<6>();
    b.tail(nj) = *kp_ * (q_ref_ - s.q.tail(nj)) - *kd_ * s.v.tail(nj);
    rows.ub() = b;
  }

 private:
  const RobotModel& robot_;
  Param<double> kp_, kd_, kd_base_;
  Param<Eigen::VectorXd> reference_;
  Eigen::VectorXd q_ref_;
};

}  // namespace example

STRIDE_PLUGIN(registry) {
  registry.addTerm<example::Posture>("posture", "PD on every joint toward a reference posture, damping on the base");
}
