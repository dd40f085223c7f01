// Example Stride plugin: a posture task on the whole q̈ block of the built-in robot component.
//   base rows (6):   [p̈; ω̇] = −kd_base · v_base
//   joint rows (nj): q̈_j    = kp (q_ref,j − q_j) − kd q̇_j
// q_ref is the robot's initial posture unless `reference` is given (one value per joint).
#include <stride/core/plugin.hpp>
#include <stride/core/robot_term.hpp>

#include <cmath>

namespace example {

using namespace stride::core;

class Posture final : public RobotTerm {
 public:
  // (a) The parameters: one typed key each — name, type, default (none = required), range, unit, whether
  //     the host may change it between cycles (live), a one-line doc. The core checks every value.
  struct Parameters {
    ComponentKey<RobotModel> robot;
    ParamKey<double> kp, kd, kd_base;
    ParamKey<Eigen::VectorXd> reference;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.robot = declareRobot(s),
            .kp = s.real("kp").value(10.0).min(0.0).unit("1/s^2").live().doc("joint stiffness"),
            .kd = s.real("kd").value(2.0 * std::sqrt(10.0)).min(0.0).unit("1/s").live()
                      .doc("joint damping (critical for kp = 10)"),
            .kd_base = s.real("kd_base").value(1.0).min(0.0).unit("1/s").live().doc("damping of the base motion"),
            .reference = s.vector("reference").value(Eigen::VectorXd()).unit("rad").live()
                             .doc("joint reference (empty: initial posture)")};
  }

  // (b) Load time: read parameters through their keys, declare the maximum number of rows.
  Posture(SetupContext& ctx, const Parameters& p)
      : RobotTerm(ctx, p.robot), kp_(ctx.get(p.kp)), kd_(ctx.get(p.kd)), kd_base_(ctx.get(p.kd_base)),
        reference_(ctx.get(p.reference)) {
    if (reference_->size() != 0 && reference_->size() != model().nj)
      ctx.fail(p.reference, "needs " + std::to_string(model().nj) + " values (one per joint), got " +
                                std::to_string(reference_->size()));
    q_ref_ = reference_->size() == model().nj ? *reference_ : robot().initialState().q.tail(model().nj);
    ctx.declareRows(model().nv);
  }

  // (c) The host changed a live parameter between cycles (the Param handles already see the new value).
  void onParameterChanged(std::string_view name) override {
    if (name != "reference") return;
    if (reference_->size() != model().nj) throw std::invalid_argument("reference needs one value per joint");
    q_ref_ = *reference_;
  }

  // (d) Every cycle: how many rows now (<= the declared maximum), then fill them.
  int rowCount(const CycleInput&) override { return model().nv; }

  void fillRows(const CycleInput&, Rows& rows) override {
    const RobotState& s = state();
    const int nj = model().nj;
    rows.A(qdd()).setIdentity();
    auto b = rows.lb();
    b.head<6>() = -*kd_base_ * s.v.head<6>();
    b.tail(nj) = *kp_ * (q_ref_ - s.q.tail(nj)) - *kd_ * s.v.tail(nj);
    rows.ub() = b;
  }

 private:
  Param<double> kp_, kd_, kd_base_;
  Param<Eigen::VectorXd> reference_;
  Eigen::VectorXd q_ref_;
};

}  // namespace example

STRIDE_PLUGIN(registry) {
  registry.addTerm<example::Posture>("posture", "PD on every joint toward a reference posture, damping on the base");
}
