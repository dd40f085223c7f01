#pragma once
/// \file
/// Components of the whole-body plugin library:
///  - `contact_wrenches`: the contact wrench variables of the surfaces in support this cycle and the joint torques
///    of the solution (paper eq. 1, 3-5);
///  - `fixed_support`: a support state that does not change (standing on both soles, or on a given set), for
///    hierarchies that run without a walking schedule.

#include <span>
#include <string>
#include <vector>

#include <stride/core/plugin.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/plugins/support_state.hpp>

#include "stride/wholebody/contact.hpp"
#include "stride/wholebody/torque_guard.hpp"

namespace stride::wholebody::plugin {

/// The contact surfaces of a robot description with a support set that changes only when `select` is called:
/// the support state of a robot standing without a walking schedule.
class FixedSupportSet : public stride::plugins::SupportState {
 public:
  /// Reads the surfaces of the robot's description (std::invalid_argument if it has none or a frame is missing).
  void load(const core::RobotModel& robot);
  /// Sets the supports: "both" (or "all": every surface) or surface names separated by spaces
  /// (std::invalid_argument naming the surfaces otherwise; the set is unchanged then).
  void select(const std::string& text);

  int surfaceCount() const override { return static_cast<int>(surfaces_.size()); }
  const stride::plugins::ContactSurface& surface(int i) const override {
    return surfaces_[static_cast<std::size_t>(i)];
  }
  bool inSupport(int i) const override { return support_[static_cast<std::size_t>(i)] != 0; }
  /// The first surface not in support (a lifted foot), −1 when all are.
  int swingSurface() const override;
  /// Always 0: nothing is scheduled to land.
  double swingTimeLeft() const override { return 0.0; }

 private:
  std::vector<stride::plugins::ContactSurface> surfaces_;
  std::vector<char> support_;
};

/// Component `fixed_support` (implements stride::plugins::SupportState): a FixedSupportSet whose support set is
/// the parameter `surfaces`, changeable by the host between cycles.
class FixedSupport final : public core::Component, public FixedSupportSet {
 public:
  struct Parameters {
    core::ComponentKey<core::RobotModel> robot;
    core::ParamKey<std::string> surfaces;
  };
  static Parameters declare(core::ParameterSchema& s);
  FixedSupport(core::SetupContext& ctx, const Parameters& p);
  void update(const core::CycleInput&) override {}
  void onParameterChanged(std::string_view name) override;

 private:
  core::Param<std::string> selection_;
};

/// Component `contact_wrenches`. The supports come from the component named by `schedule` (a SupportState, e.g.
/// the walking family's step schedule) or, when `schedule` names none and `surfaces` is given, from
/// a fixed set of the robot description's surfaces (`surfaces="both"`: standing). Declares the block `wrench` (7 variables per support, supports in surface order:
/// support k at columns 7k..7k+6 = [λ (4) cone-edge coefficients; μ (3) moment about the sole origin, sole axes]),
/// sized 7 M each cycle, M = number of surfaces the schedule says are in support (≤ surfaceCount()).
/// After the solve it publishes the output `tau` (nj, N·m): τ = H₁ q̈ + h₁ − J_{c,1}ᵀ f (eq. 1, first block),
/// and per surface the signals `<surface>_force` (3, N, world) and `<surface>_cop` (3, m, world; 0 when the
/// surface carries no load).
/// `tau` is guarded (stride/wholebody/torque_guard.hpp): with `effort_guard` every |τ_j| above the URDF's
/// effort is clamped to it, and with a finite `max_torque_rate` r every change above r Δt since the last cycle
/// is limited to it. The signals `tau_effort_clamped` and `tau_rate_limited` (1 each) count the joints the
/// guard changed this cycle (a host logs them; the guard itself writes no log line, which would allocate in
/// the cycle).
/// Each cycle, before the solve, every surface in support is checked against the measured state
/// (stride/wholebody/contact_check.hpp): the signal `<surface>_sole_speed` (m/s) is the largest speed of its
/// sole's corners (J_f q̇ through the model), and `<surface>_missing` is 1 once that speed has stayed above
/// `missing_contact_speed` for `missing_contact_cycles` consecutive cycles in support — the contact the
/// schedule assumes is not there (a hole, a slipping or tipping foot) — and 0 otherwise.
class ContactWrenches final : public core::Component {
 public:
  struct Parameters {
    core::ComponentKey<core::RobotModel> robot;
    core::OptionalComponentKey<stride::plugins::SupportState> schedule;
    core::ParamKey<std::string> surfaces;
    core::ParamKey<double> friction, torsional;
    core::ParamKey<bool> effort_guard;
    core::ParamKey<double> max_torque_rate;
    core::ParamKey<double> missing_contact_speed;
    core::ParamKey<int> missing_contact_cycles;
  };
  static Parameters declare(core::ParameterSchema& s);
  ContactWrenches(core::SetupContext& ctx, const Parameters& p);

  /// The robot the wrenches act on.
  const core::RobotModel& robot() const { return robot_; }
  /// The wrench block (7 · supportCount()).
  const core::VariableRef& wrench() const { return wrench_; }
  /// Surfaces of the schedule (constant).
  int surfaceCount() const { return static_cast<int>(surfaces_.size()); }
  /// Surface i < surfaceCount() of the schedule (name, frame, rectangle).
  const stride::plugins::ContactSurface& surface(int i) const { return surfaces_[static_cast<std::size_t>(i)]; }
  /// Supports this cycle, in surface order.
  int supportCount() const { return count_; }
  /// Contact (sole frame and parameters) of support k < supportCount(), for the row library.
  std::span<const Contact> supports() const { return {contacts_.data(), static_cast<std::size_t>(count_)}; }
  /// Surface index of support k.
  int supportSurface(int k) const { return support_surface_[static_cast<std::size_t>(k)]; }
  /// Index support k had last cycle (the same surface), −1 when its surface was not in support.
  int previousSupport(int k) const { return previous_support_[static_cast<std::size_t>(supportSurface(k))]; }

  void update(const core::CycleInput& in) override;
  void onParameterChanged(std::string_view name) override;
  /// Keeps the wrench of every surface that was already in support; a new support starts at its static share.
  void shiftGuess(const core::VariableRef& block, const Eigen::Ref<const Eigen::VectorXd>& previous,
                  Eigen::Ref<Eigen::VectorXd> guess) const override;
  /// Static share of the weight: each support carries m g / M along its sole normal, CoP at the sole origin.
  void safeValue(const core::VariableRef& block, const core::CycleInput& in,
                 Eigen::Ref<Eigen::VectorXd> out) const override;
  void afterSolve(const core::CycleInput& in, const core::Solution& solution) override;

 private:
  void staticShare(int support, Eigen::Ref<Eigen::VectorXd> w) const;
  /// Guards tau_ against the effort and rate limits and publishes the counts.
  void guardTorqueOutput(const core::CycleInput& in);
  /// Checks every surface's assumed contact against the measured sole velocity; publishes the signals.
  void checkContacts();

  core::RobotModel& robot_;
  const stride::plugins::SupportState* schedule_ = nullptr;  // the schedule component, or &fixed_
  FixedSupportSet fixed_;                                     // used without a schedule (parameter surfaces)
  core::Param<double> friction_, torsional_;
  core::Param<bool> effort_guard_;
  core::Param<double> max_torque_rate_;
  core::Param<double> missing_contact_speed_;
  core::Param<int> missing_contact_cycles_;
  core::Param<std::string> surfaces_param_;
  std::vector<stride::plugins::ContactSurface> surfaces_;
  std::vector<FrameIndex> frames_;           // per surface
  std::vector<Contact> contacts_;            // per support this cycle (capacity: every surface)
  std::vector<int> support_surface_;         // per support: surface index
  std::vector<int> previous_support_;        // per surface: its support index last cycle, −1 if none
  std::vector<int> current_support_;         // per surface: its support index this cycle, −1 if none
  int count_ = 0;
  double weight_ = 0.0;                      // m g (N)
  core::VariableHandle wrench_;
  core::SignalHandle tau_;
  core::SignalHandle effort_clamped_, rate_limited_;  // joints changed by the guard this cycle
  Eigen::VectorXd previous_tau_;                     // the last guarded τ (nj)
  bool have_previous_tau_ = false;
  std::vector<core::SignalHandle> force_, cop_;
  std::vector<core::SignalHandle> sole_speed_, missing_;  // per surface
  std::vector<int> moving_cycles_;                         // per surface: consecutive cycles its sole moved in support
};

void registerComponents(core::PluginRegistry& registry);

}  // namespace stride::wholebody::plugin
