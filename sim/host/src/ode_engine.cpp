// The ODE engine: OdeWorld stepped at h with the controller's τ held over the control period.
#include <stride/sim/engine.hpp>
#include <stride/sim/ode_world.hpp>

#include <stride/model/model.hpp>

#include <cmath>
#include <stdexcept>

namespace stride::sim {
namespace {

class OdeEngine final : public Engine {
 public:
  explicit OdeEngine(const EngineSetup& setup)
      : world_(setup.perturbation.changesRobot()
                   ? OdeWorld::fromUrdfString(perturbedUrdf(setup.urdf, setup.perturbation), settings(setup), setup.urdf)
                   : OdeWorld::fromUrdfFile(setup.urdf, settings(setup))),
        model_(*setup.model), feet_(setup.feet), in_contact_(setup.feet.size(), false) {
    // A sole frame belongs to the body of its moving link: that body's name is OdeWorld's foot link.
    for (const auto& f : setup.feet) {
      const auto& frame = setup.model->frames[static_cast<std::size_t>(setup.model->frameId(f))];
      foot_links_.push_back(setup.model->bodies[static_cast<std::size_t>(frame.body)].name);
    }
  }

  EngineKind kind() const override { return EngineKind::Ode; }

  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& v) override {
    world_.setState(q, v);
    world_.setTime(0.0);
  }

  void addPush(const Push& push) override {
    ForcePulse pulse;
    pulse.link = push.body;
    pulse.force = push.impulse / push.duration;
    pulse.start_time = push.time;
    pulse.duration = push.duration;
    pulse.point = Eigen::Vector3d::Zero();  // at the frame origin, as the ideal engine's J_d
    ids_.push_back(world_.addForcePulse(pulse));
    pushes_.push_back(push);
  }

  void advance(const Eigen::VectorXd& /*qdd*/, const Eigen::VectorXd& tau, double duration) override {
    world_.applyTorques(tau);
    const long n = std::lround(duration / world_.settings().time_step);
    // The measured CoP is that of the mean ground wrench over the period (Σ f, Σ n of every step), so a
    // controller running at T > h is judged on what its held τ did over the whole period.
    force_sum_.setZero();
    moment_sum_.setZero();
    for (long s = 0; s < n; ++s) {
      world_.step();
      for (const auto& c : world_.footContacts()) {
        force_sum_ += c.force;
        moment_sum_ += c.moment;
      }
    }
    steps_in_sum_ = n;
    const auto& feet = world_.footContacts();
    for (std::size_t i = 0; i < foot_links_.size(); ++i) {
      in_contact_[i] = false;
      for (const auto& c : feet)
        if (c.link == foot_links_[i]) in_contact_[i] = c.in_contact;
    }
  }

  void state(Eigen::VectorXd& q, Eigen::VectorXd& v) const override { world_.getState(q, v); }
  double time() const override { return world_.time(); }
  const std::vector<bool>& feetInContact() const override { return in_contact_; }

  bool measuredCop(Eigen::Vector2d& cop) const override {
    if (steps_in_sum_ == 0) return false;
    const Eigen::Vector3d f = force_sum_ / static_cast<double>(steps_in_sum_);
    const Eigen::Vector3d n = moment_sum_ / static_cast<double>(steps_in_sum_);
    if (f.z() < 1e-6) return false;
    cop = Eigen::Vector2d(-n.y() / f.z(), n.x() / f.z());
    return true;
  }

  bool measuredFootWrench(std::size_t i, Eigen::Vector3d& force, Eigen::Vector2d& cop) const override {
    if (i >= foot_links_.size()) return false;
    for (const auto& c : world_.footContacts())
      if (c.link == foot_links_[i] && c.in_contact) {
        force = c.force;
        cop = c.cop.head<2>();
        return true;
      }
    return false;
  }

  bool nonFootContact() const override { return world_.fallen(); }
  std::string nonFootContactLink() const override {
    for (const auto& e : world_.events())
      if (e.kind == SimEvent::Kind::Fall) return e.link;
    return "";
  }

  std::vector<PushReport> pushReports() const override {
    std::vector<PushReport> out;
    for (std::size_t i = 0; i < ids_.size(); ++i) {
      const PulseReport& r = world_.pulseReport(ids_[i]);
      PushReport p;
      p.push = pushes_[i];
      p.delivered = r.impulse;
      p.done = r.steps_applied == r.steps_total;
      out.push_back(p);
    }
    return out;
  }

 private:
  void addObstacle(const SimGeometry& obstacle) override { world_.addObstacle(obstacle); }
  void robotGeometry(std::vector<SimGeometry>& out) const override {
    if (world_.obstacles().empty()) out.clear();
    else world_.robotGeometry(out);
  }
  std::vector<std::string> obstacleContacts() const override {
    std::vector<std::string> links;
    for (const auto& e : world_.events())
      if (e.kind == SimEvent::Kind::ObstacleContact) links.push_back(e.link);
    return links;
  }

  void addGroundFault(const GroundFault& fault) override {
    const std::string what = std::string("--fault ") + kNoGroundFault + " under " + fault.frame;
    if (!model_.hasFrame(fault.frame)) {
      std::string feet;
      for (const auto& f : feet_) feet += " " + f;
      throw std::invalid_argument(what + ": '" + fault.frame + "' is not a frame of " + model_.name +
                                  " (its feet:" + feet + ")");
    }
    // The frame's moving body is what the ODE world simulates (a sole frame is welded to its ankle link).
    const auto& frame = model_.frames[static_cast<std::size_t>(model_.frameId(fault.frame))];
    GroundHole hole;
    hole.link = model_.bodies[static_cast<std::size_t>(frame.body)].name;
    hole.start_time = fault.time;
    hole.duration = fault.duration;
    try {
      world_.addGroundHole(hole);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(what + ": " + e.what());
    }
  }

  static OdeSettings settings(const EngineSetup& setup) {
    OdeSettings s;
    s.time_step = setup.step;
    if (setup.perturbation.friction) s.friction = *setup.perturbation.friction;
    return s;
  }

  OdeWorld world_;
  const stride::Model& model_;
  std::vector<std::string> feet_;
  std::vector<std::string> foot_links_;
  std::vector<bool> in_contact_;
  std::vector<int> ids_;
  std::vector<Push> pushes_;
  Eigen::Vector3d force_sum_ = Eigen::Vector3d::Zero(), moment_sum_ = Eigen::Vector3d::Zero();  // over the last period
  long steps_in_sum_ = 0;
};

}  // namespace

std::unique_ptr<Engine> makeOdeEngine(const EngineSetup& setup) {
  if (!setup.model) throw std::invalid_argument("ode engine: no model");
  return std::make_unique<OdeEngine>(setup);
}

}  // namespace stride::sim
