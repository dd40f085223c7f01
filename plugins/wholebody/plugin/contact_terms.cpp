// Terms on the contact wrenches: Newton–Euler (eq. 2), friction cone (eq. 5), torsion and CoP (eq. 6-7),
// contact maintenance (eq. 8), torque limits (eq. 1).
#include <algorithm>
#include <span>
#include <vector>
#include <stdexcept>

#include "contact_wrenches.hpp"
#include "stride/wholebody/contact_maintenance.hpp"
#include "stride/wholebody/newton_euler.hpp"
#include "stride/wholebody/torques.hpp"
#include "terms.hpp"

namespace stride::wholebody::plugin {
namespace {

/// The parameter every contact term declares: `contacts`, the contact_wrenches component (default "contacts").
ComponentKey<ContactWrenches> declareContacts(ParameterSchema& s) {
  return s.component<ContactWrenches>("contacts").value("contacts").doc(
      "the contact_wrenches component (supports and their wrench block)");
}

/// Parameters of the contact terms that have no other.
struct ContactsOnly {
  ComponentKey<ContactWrenches> contacts;
};

/// Hot start of terms with `block` rows per support: a surface that stays in support keeps its rows' statuses
/// (its rows move when another surface lifts off or lands); a new support starts inactive. scratch: max rows.
void shiftPerSupport(const ContactWrenches& contacts, int block, std::span<hqp::RowStatus> status, int previous_rows,
                     std::vector<hqp::RowStatus>& scratch) {
  const int M = contacts.supportCount();
  for (int k = 0; k < M; ++k) {
    const int p = contacts.previousSupport(k);
    for (int r = 0; r < block; ++r)
      scratch[static_cast<std::size_t>(block * k + r)] =
          p >= 0 && block * (p + 1) <= previous_rows ? status[static_cast<std::size_t>(block * p + r)]
                                                      : hqp::RowStatus::Inactive;
  }
  std::copy(scratch.begin(), scratch.begin() + block * M, status.begin());
}

/// Eq. 2: H₂ q̈ + h₂ = J_{c,2}ᵀ f, 6 equality rows on q̈ and the wrench block.
class NewtonEuler final : public core::Term {
 public:
  using Parameters = ContactsOnly;
  static Parameters declare(ParameterSchema& s) { return {.contacts = declareContacts(s)}; }
  NewtonEuler(SetupContext& ctx, const Parameters& p) : contacts_(ctx.get(p.contacts)) {
    ctx.declareRows(kNewtonEulerRows);
  }
  int rowCount(const CycleInput&) override { return kNewtonEulerRows; }
  void fillRows(const CycleInput&, core::Rows& rows) override {
    const auto& robot = contacts_.robot();
    auto A_qdd = rows.A(robot.qdd());
    auto A_w = rows.A(contacts_.wrench());
    auto b = rows.lb();
    newtonEulerRows(robot.model(), robot.data(), contacts_.supports(), A_qdd, A_w, b);
    rows.setEqual(b);
  }

 private:
  const ContactWrenches& contacts_;
};

/// Eq. 5: λ ≥ 0, 4 simple bounds per support on the cone coefficients.
class FrictionCone final : public core::Term {
 public:
  using Parameters = ContactsOnly;
  static Parameters declare(ParameterSchema& s) { return {.contacts = declareContacts(s)}; }
  FrictionCone(SetupContext& ctx, const Parameters& p) : contacts_(ctx.get(p.contacts)) {
    ctx.declareBounds(kConeEdges * contacts_.surfaceCount());
    scratch_.resize(static_cast<std::size_t>(kConeEdges * contacts_.surfaceCount()));
  }
  int rowCount(const CycleInput&) override { return kConeEdges * contacts_.supportCount(); }
  void shiftActiveSet(std::span<hqp::RowStatus> status, int previous_rows, int) override {
    shiftPerSupport(contacts_, kConeEdges, status, previous_rows, scratch_);
  }
  void fillBounds(const CycleInput&, core::Bounds& bounds) override {
    for (int k = 0; k < contacts_.supportCount(); ++k)
      for (int e = 0; e < kConeEdges; ++e)
        bounds.set(kConeEdges * k + e, contacts_.wrench(), kWrenchVariables * k + e, 0.0, kInfinity);
  }

 private:
  const ContactWrenches& contacts_;
  std::vector<hqp::RowStatus> scratch_;
};

/// Eq. 6-7: |μ_z| ≤ γ f_z and the CoP in the sole rectangle shrunk by `cop_margin`, 6 inequality rows
/// 0 ≤ A w per support.
class ContactWrenchLimits final : public core::Term {
 public:
  struct Parameters {
    ComponentKey<ContactWrenches> contacts;
    ParamKey<double> cop_margin;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.contacts = declareContacts(s),
            .cop_margin = s.real("cop_margin").value(0.0).min(0.0).unit("m").live().doc(
                "the CoP stays at least this far inside every edge of the sole rectangle, below half of its smaller "
                "side (0 = eq. 7 as published)")};
  }
  ContactWrenchLimits(SetupContext& ctx, const Parameters& p)
      : contacts_(ctx.get(p.contacts)), margin_(ctx.get(p.cop_margin)) {
    ctx.locatedAt(p.cop_margin, [&] { checkMargin(); });
    ctx.declareRows(kContactWrenchRows * contacts_.surfaceCount());
    scratch_.resize(static_cast<std::size_t>(kContactWrenchRows * contacts_.surfaceCount()));
  }
  void onParameterChanged(std::string_view) override { checkMargin(); }
  int rowCount(const CycleInput&) override { return kContactWrenchRows * contacts_.supportCount(); }
  void shiftActiveSet(std::span<hqp::RowStatus> status, int previous_rows, int) override {
    shiftPerSupport(contacts_, kContactWrenchRows, status, previous_rows, scratch_);
  }
  void fillRows(const CycleInput&, core::Rows& rows) override {
    auto lb = rows.lb();
    auto ub = rows.ub();
    for (int k = 0; k < contacts_.supportCount(); ++k) {
      auto columns = rows.A(contacts_.wrench(), kWrenchVariables * k, kWrenchVariables);
      auto A = columns.middleRows(kContactWrenchRows * k, kContactWrenchRows);
      auto lb_k = lb.segment(kContactWrenchRows * k, kContactWrenchRows);
      auto ub_k = ub.segment(kContactWrenchRows * k, kContactWrenchRows);
      contactWrenchRows(withCopMargin(contacts_.supports()[static_cast<std::size_t>(k)].parameters, *margin_), A,
                        lb_k, ub_k);
    }
  }

 private:
  /// The margin must leave a non-empty rectangle on every surface the supports can use.
  void checkMargin() const {
    for (int i = 0; i < contacts_.surfaceCount(); ++i) {
      const auto& surface = contacts_.surface(i);
      const double half_side = 0.5 * std::min(surface.x_max - surface.x_min, surface.y_max - surface.y_min);
      if (!(*margin_ < half_side))
        throw std::invalid_argument("cop_margin must be below half of the smaller side of surface '" +
                                    surface.name + "' (" + std::to_string(half_side) + " m), got " +
                                    std::to_string(*margin_));
    }
  }

  const ContactWrenches& contacts_;
  core::Param<double> margin_;
  std::vector<hqp::RowStatus> scratch_;
};

/// Eq. 8: J_c q̈ + J̇_c q̇ = a_c, 6 equality rows per support; a_c = 0 (eq. 8 as published) or −k_d v_c.
class ContactMaintenance final : public core::Term {
 public:
  struct Parameters {
    ComponentKey<ContactWrenches> contacts;
    ParamKey<double> kd;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.contacts = declareContacts(s),
            .kd = s.real("kd").value(0.0).min(0.0).unit("1/s").live().doc(
                "drift damping: a_c = -kd * (sole velocity); 0 = eq. 8 as published")};
  }
  ContactMaintenance(SetupContext& ctx, const Parameters& p) : contacts_(ctx.get(p.contacts)), kd_(ctx.get(p.kd)) {
    ctx.declareRows(kContactMaintenanceRows * contacts_.surfaceCount());
  }
  int rowCount(const CycleInput&) override { return kContactMaintenanceRows * contacts_.supportCount(); }
  void fillRows(const CycleInput& in, core::Rows& rows) override {
    const auto& robot = contacts_.robot();
    auto A_qdd = rows.A(robot.qdd());
    auto b = rows.lb();
    for (int k = 0; k < contacts_.supportCount(); ++k) {
      const FrameIndex f = contacts_.supports()[static_cast<std::size_t>(k)].frame;
      Vector6 a_c = Vector6::Zero();
      if (*kd_ > 0.0) a_c.noalias() = -*kd_ * (robot.data().frame_jacobian[static_cast<std::size_t>(f)] * in.state->v);
      auto A_k = A_qdd.middleRows(kContactMaintenanceRows * k, kContactMaintenanceRows);
      auto b_k = b.segment(kContactMaintenanceRows * k, kContactMaintenanceRows);
      contactMaintenanceRows(robot.model(), robot.data(), f, A_k, b_k, a_c);
    }
    rows.setEqual(b);
  }

 private:
  const ContactWrenches& contacts_;
  core::Param<double> kd_;
};

/// Eq. 1: −scale·τ_max ≤ H₁ q̈ + h₁ − J_{c,1}ᵀ f ≤ scale·τ_max, nj inequality rows.
class JointTorqueLimits final : public core::Term {
 public:
  struct Parameters {
    ComponentKey<ContactWrenches> contacts;
    ParamKey<double> scale;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.contacts = declareContacts(s),
            .scale = s.real("scale").value(1.0).range(core::kSmallestPositive, 1.0).live().doc(
                "fraction of the URDF effort limit allowed, in (0, 1]")};
  }
  JointTorqueLimits(SetupContext& ctx, const Parameters& p) : contacts_(ctx.get(p.contacts)), scale_(ctx.get(p.scale)) {
    ctx.declareRows(contacts_.robot().model().nj);
  }
  int rowCount(const CycleInput&) override { return contacts_.robot().model().nj; }
  void fillRows(const CycleInput&, core::Rows& rows) override {
    const auto& robot = contacts_.robot();
    auto A_qdd = rows.A(robot.qdd());
    auto A_w = rows.A(contacts_.wrench());
    auto lb = rows.lb();
    auto ub = rows.ub();
    torqueLimitRows(robot.model(), robot.data(), contacts_.supports(), A_qdd, A_w, lb, ub, *scale_);
  }

 private:
  const ContactWrenches& contacts_;
  core::Param<double> scale_;
};

/// Regularisation of the contact wrenches: λ = 0 and k μ = 0 (7 rows per support) in the least-squares sense.
/// On a low-priority level it picks, among the wrenches that realise the motion, the one that spreads each
/// sole's load evenly over its cone edges (no internal tangential forces) and centres the CoPs.
class WrenchRegularization final : public core::Term {
 public:
  struct Parameters {
    ComponentKey<ContactWrenches> contacts;
    ParamKey<double> moment_weight;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.contacts = declareContacts(s),
            .moment_weight = s.real("moment_weight").value(10.0).positive().unit("1/m").live().doc(
                "weight of the moment rows relative to the force rows (1/lever arm), > 0")};
  }
  WrenchRegularization(SetupContext& ctx, const Parameters& p)
      : contacts_(ctx.get(p.contacts)), moment_weight_(ctx.get(p.moment_weight)) {
    ctx.declareRows(kWrenchVariables * contacts_.surfaceCount());
  }
  int rowCount(const CycleInput&) override { return kWrenchVariables * contacts_.supportCount(); }
  void fillRows(const CycleInput&, core::Rows& rows) override {
    rows.A(contacts_.wrench()).setIdentity();
    rows.setEqual(Eigen::VectorXd::Zero(rows.size()));
    auto w = rows.weight();
    for (int k = 0; k < contacts_.supportCount(); ++k)
      w.segment<3>(kWrenchVariables * k + kConeEdges).setConstant(*moment_weight_);
  }

 private:
  const ContactWrenches& contacts_;
  core::Param<double> moment_weight_;
};

}  // namespace

void registerContactTerms(core::PluginRegistry& registry) {
  registry.addTerm<NewtonEuler>("newton_euler", "Newton-Euler equations of the floating base, H2 qdd + h2 = J_c2^T f (eq. 2, 6 rows)");
  registry.addTerm<FrictionCone>("friction_cone", "cone-edge coefficients lambda >= 0 of every support (eq. 5, simple bounds)");
  registry.addTerm<ContactWrenchLimits>("contact_wrench_limits", "torsional friction and CoP inside the sole rectangle (eq. 6-7, 6 rows per support)");
  registry.addTerm<ContactMaintenance>("contact_maintenance", "support soles do not accelerate, J_c qdd + dJ_c v = 0 (eq. 8, 6 rows per support)");
  registry.addTerm<WrenchRegularization>("wrench_regularization", "least contact wrench variables: load spread over the cone edges, CoPs centred (7 rows per support)");
  registry.addTerm<JointTorqueLimits>("joint_torque_limits", "joint torques within +-scale * URDF effort (eq. 1, nj rows)");
}

}  // namespace stride::wholebody::plugin
