// The ideal engine: the paper's own simulation. The controller's q̈ is integrated on the model; stance feet
// are kept still kinematically and pushes are velocity jumps (eq. 23-24), spread over the sub-steps of a pulse.
#include <stride/sim/engine.hpp>
#include <stride/sim/impact.hpp>
#include <stride/sim/ode_world.hpp>

#include <stride/model/configuration.hpp>
#include <stride/model/kinematics.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stride::sim {
namespace {

/// A foot is in stance when its sole is within this height of the ground [m] ...
constexpr double kStanceHeight = 1e-3;
/// ... and the command does not accelerate it upward faster than this [m/s²] (a lift-off). The lift-off is
/// judged once per control period, on the state the command was computed for: within the period the held
/// q̈ meets other velocities (after a push, J̇q̇ of a fast-turning chain is large) and would otherwise
/// "lift" a stance foot the controller holds on the ground (it did: the robot then floated after the
/// 15 N s push of reach_push.xml). Touch-downs are still detected at every sub-step.
constexpr double kLiftOffAcceleration = 0.05;
/// The ideal engine has no ground geometry: a body other than a foot whose frame origin (its joint) comes
/// this close to the ground counts as touching it [m] (a knee on the ground is a fall). HRP-2's lowest
/// joints above the soles, the ankles, stand 0.105 m high; its knees 0.3 m in half-sitting.
constexpr double kNonFootClearance = 0.03;

class IdealEngine final : public Engine {
 public:
  explicit IdealEngine(const EngineSetup& setup)
      : model_(*setup.model), data_(model_), step_(setup.step),
        impact_(model_, static_cast<int>(setup.feet.size())), in_contact_(setup.feet.size(), false),
        J_(6, model_.nv) {
    for (const auto& f : setup.feet) feet_.push_back(model_.frameId(f));
    foot_body_.assign(model_.bodies.size(), false);
    for (auto f : feet_) foot_body_[static_cast<std::size_t>(model_.frames[static_cast<std::size_t>(f)].body)] = true;
    stance_.reserve(feet_.size());
    urdf_ = setup.urdf;
  }

  EngineKind kind() const override { return EngineKind::Ideal; }

  // Obstacles are only measured: an OdeWorld of the same URDF (never stepped) places the URDF's collision
  // geometries at the integrated state.
  void addObstacle(const SimGeometry& obstacle) override {
    if (!geometry_) {
      OdeSettings settings;
      settings.time_step = step_;
      geometry_ = std::make_unique<OdeWorld>(OdeWorld::fromUrdfFile(urdf_, settings));
    }
    geometry_->addObstacle(obstacle);
  }
  void robotGeometry(std::vector<SimGeometry>& out) const override {
    if (!geometry_) {
      out.clear();
      return;
    }
    geometry_->setState(q_, v_);
    geometry_->robotGeometry(out);
  }
  std::vector<std::string> obstacleContacts() const override { return {}; }
  void addGroundFault(const GroundFault& fault) override {
    throw std::invalid_argument(std::string("--fault ") + kNoGroundFault + " under " + fault.frame +
                                ": the ideal engine cannot remove the ground: it integrates the controller's q̈, "
                                "which holds a stance foot still with or without ground; use the ode engine");
  }

  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& v) override {
    q_ = q;
    v_ = v;
    q_next_ = q;
    steps_ = 0;
    placed_at_q_ = false;
    non_foot_link_.clear();
  }

  void addPush(const Push& push) override {
    PushReport r;
    r.push = push;
    push_frames_.push_back(model_.frameId(push.body));  // throws naming the frame
    pushes_.push_back(r);
    delivered_parts_.push_back(0);
  }

  void advance(const Eigen::VectorXd& qdd, const Eigen::VectorXd& /*tau*/, double duration) override {
    const long n = std::lround(duration / step_);
    for (long s = 0; s < n; ++s) subStep(qdd, s == 0);
  }

  void state(Eigen::VectorXd& q, Eigen::VectorXd& v) const override {
    q = q_;
    v = v_;
  }
  double time() const override { return static_cast<double>(steps_) * step_; }
  const std::vector<bool>& feetInContact() const override { return in_contact_; }
  bool measuredCop(Eigen::Vector2d&) const override { return false; }
  bool nonFootContact() const override { return !non_foot_link_.empty(); }
  std::string nonFootContactLink() const override { return non_foot_link_; }
  std::vector<PushReport> pushReports() const override { return pushes_; }

 private:
  /// period_start: judge every foot (height and commanded lift-off); otherwise a foot in stance stays in
  /// stance until the next period and only feet in the air are checked (touch-down).
  void findStance(const Eigen::VectorXd& qdd, bool period_start) {
    // The last projection left data_ at q_ (positions only); the velocities are computed only when a sole
    // near the ground needs the acceleration bias of the lift-off test.
    if (!placed_at_q_) forwardKinematics(model_, data_, q_);
    bool with_velocity = false;
    for (std::size_t b = 0; b < foot_body_.size() && non_foot_link_.empty(); ++b)
      if (!foot_body_[b] && data_.body_translation[b].z() < kNonFootClearance) non_foot_link_ = model_.bodies[b].name;
    stance_.clear();
    for (std::size_t i = 0; i < feet_.size(); ++i) {
      const FrameIndex f = feet_[i];
      if (period_start || !in_contact_[i]) {
        updateFramePlacement(model_, data_, f);
        in_contact_[i] = data_.frame_translation[f].z() < kStanceHeight;
        if (in_contact_[i]) {
          if (!with_velocity) {
            forwardKinematics(model_, data_, q_, v_);
            with_velocity = true;
          }
          frameJacobian(model_, data_, f, J_);
          const double a_z = J_.row(2).dot(qdd) + frameAccelerationBias(model_, data_, f)[2];
          in_contact_[i] = a_z < kLiftOffAcceleration;
        }
      }
      if (in_contact_[i]) stance_.push_back(f);
    }
  }

  void subStep(const Eigen::VectorXd& qdd, bool period_start) {
    const double t = static_cast<double>(steps_) * step_;
    findStance(qdd, period_start);
    for (std::size_t p = 0; p < pushes_.size(); ++p) {
      PushReport& r = pushes_[p];
      if (r.done || t + 0.5 * step_ < r.push.time) continue;
      // A push no longer than a step is one impact (eq. 23-24); a longer pulse is its impulse spread over
      // the sub-steps it spans, one small impact each, so the controller meets it while it still acts.
      const long parts = std::max(1L, std::lround(r.push.duration / step_));
      const Eigen::Vector3d part = r.push.impulse / static_cast<double>(parts);
      impact_.solve(model_, data_, q_, v_, stance_, push_frames_[p], part);
      v_ = impact_.velocity();
      r.delivered += part;
      if (++delivered_parts_[p] >= parts) r.done = true;
    }
    v_.noalias() += step_ * qdd;
    integrate(model_, q_, v_, step_, q_next_);
    q_.swap(q_next_);
    // Re-project at the new configuration, so the state handed out has J_c(q) q̇ = 0 for the stance feet.
    placed_at_q_ = !stance_.empty();  // the projection's crba places the bodies at the new q_
    if (!stance_.empty()) {
      impact_.solve(model_, data_, q_, v_, stance_, -1, Eigen::Vector3d::Zero());
      v_ = impact_.velocity();
    }
    ++steps_;
  }

  const Model& model_;
  Data data_;
  double step_;
  ImpactSolver impact_;
  std::vector<FrameIndex> feet_, stance_, push_frames_;
  std::vector<bool> in_contact_;
  std::vector<bool> foot_body_;      // per body: carries a sole frame
  std::string non_foot_link_;        // the first non-foot body that reached the ground (latched)
  std::vector<PushReport> pushes_;
  std::vector<long> delivered_parts_;  // per push: sub-steps of its pulse applied so far
  Matrix6X J_;
  Eigen::VectorXd q_, v_, q_next_;
  long steps_ = 0;
  bool placed_at_q_ = false;  // data_ holds the body placements at q_ (from the last projection)
  std::string urdf_;
  std::unique_ptr<OdeWorld> geometry_;  // placement of the collision geometries (obstacles only)
};

}  // namespace

std::unique_ptr<Engine> makeIdealEngine(const EngineSetup& setup) {
  if (!setup.model) throw std::invalid_argument("ideal engine: no model");
  if (setup.perturbation.changesRobot())
    throw std::invalid_argument("the ideal engine integrates the controller's own model: mass, com and friction "
                                "perturbations need the ode engine");
  return std::make_unique<IdealEngine>(setup);
}

}  // namespace stride::sim
