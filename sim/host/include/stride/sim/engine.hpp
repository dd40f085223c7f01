#pragma once
/// \file
/// The engines of the simulation host behind one interface: `ode` (OdeWorld driven by the controller's τ)
/// and `ideal` (the controller's q̈ integrated on stride::Model, contacts enforced kinematically).

#include <stride/sim/scenario.hpp>

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace stride {
class Model;
}

namespace stride::sim {

/// What a push really delivered.
struct PushReport {
  Push push;
  Eigen::Vector3d delivered = Eigen::Vector3d::Zero();  ///< impulse applied to the body [N·s], world frame
  bool done = false;                                     ///< the whole push has been applied
};

/// A contact the controller expects but the engine does not have (stride-sim --fault no_ground; docs/sim.md,
/// "Faults"): from T s for DURATION s the ground makes no contact with the body of frame `frame`'s link
/// (a hole under that foot). Only the ode engine can simulate it.
struct GroundFault {
  double time = 0;                                              ///< start [s]
  double duration = std::numeric_limits<double>::infinity();    ///< [s]; ∞: to the end of the run
  std::string frame;                                            ///< a frame of the robot, e.g. r_sole
  bool on(double t) const { return t >= time - 1e-9 && t < time + duration - 1e-9; }
};
/// The --fault kind of a GroundFault: "no_ground".
inline constexpr const char* kNoGroundFault = "no_ground";

/// A simulated robot stepped by a host at the control period (zero-order hold on the command).
class Engine {
 public:
  virtual ~Engine() = default;
  virtual EngineKind kind() const = 0;
  /// Places the robot at (q, v) (nq, nv) and the clock at 0.
  virtual void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& v) = 0;
  /// Registers a push (before the run, or at any time before it starts).
  virtual void addPush(const Push& push) = 0;
  /// Advances by `duration` (a whole number of simulation steps) holding the command: joint torques τ (nj)
  /// for `ode`, accelerations q̈ (nv) for `ideal`.
  virtual void advance(const Eigen::VectorXd& qdd, const Eigen::VectorXd& tau, double duration) = 0;
  /// Current state (perfect estimation), q: nq, v: nv.
  virtual void state(Eigen::VectorXd& q, Eigen::VectorXd& v) const = 0;
  virtual double time() const = 0;
  /// Per foot (in the order given at construction): in contact with the ground during the last step.
  virtual const std::vector<bool>& feetInContact() const = 0;
  /// Measured centre of pressure of the ground reaction on z = 0 (x, y): the CoP of the mean ground wrench
  /// over the last advance() (ode: Σ forces and moments of its steps / steps); false when not measured
  /// (ideal engine) or without a vertical force.
  virtual bool measuredCop(Eigen::Vector2d& cop) const = 0;
  /// Measured ground reaction of foot i during the last step: force (world) and its centre of pressure on
  /// z = 0 (x, y); false when not measured (ideal engine) or the foot carries no load.
  virtual bool measuredFootWrench(std::size_t /*i*/, Eigen::Vector3d& /*force*/, Eigen::Vector2d& /*cop*/) const {
    return false;
  }
  /// true once a body other than a foot has touched the ground (ode) — the ideal engine has no ground
  /// geometry and reports false.
  virtual bool nonFootContact() const = 0;
  /// The first body other than a foot that touched the ground ("" while none has): a URDF link name.
  virtual std::string nonFootContactLink() const = 0;
  virtual std::vector<PushReport> pushReports() const = 0;
  /// Adds a static obstacle before the run: `ode` creates it in the world (the robot collides with it);
  /// `ideal` has no collisions and only measures it.
  virtual void addObstacle(const SimGeometry& obstacle) = 0;
  /// The robot's collision geometries (the URDF's) at the current state, world frame. `ode`: the ODE
  /// geometries as simulated; `ideal`: the same geometries placed at the integrated state. Only
  /// available once an obstacle was added (it is what they are measured against); otherwise empty.
  virtual void robotGeometry(std::vector<SimGeometry>& out) const = 0;
  /// Links that touched an obstacle so far (ode; always empty for ideal).
  virtual std::vector<std::string> obstacleContacts() const = 0;
  /// Registers a hole in the ground under `fault.frame`'s body before the run (ode). Throws
  /// std::invalid_argument naming the option when the frame is unknown, and on an engine that cannot
  /// remove the ground (ideal: it holds a stance foot from the commanded q̈, ground or not).
  virtual void addGroundFault(const GroundFault& fault) = 0;
};

/// Perturbations of the simulated robot against the controller's model, for robustness maps (docs/sim.md,
/// "Perturbations"). The engine applies the robot's (ODE only); the host applies the sensing and the delay.
struct Perturbation {
  double mass = 0;                  ///< each link's mass and inertia × (1 + u), u uniform in [−mass, mass]
  double com = 0;                   ///< each link's centre of mass moved by a uniform vector in [−com, com]³ [m]
  std::optional<double> friction;   ///< ground friction coefficient μ (none: the engine's own)
  double q_noise = 0;               ///< std of Gaussian noise on the q the controller reads [rad; m for the base]
  double v_noise = 0;               ///< std of Gaussian noise on the v the controller reads [rad/s; m/s for the base]
  int latency = 0;                  ///< control periods between a command's computation and its application
  unsigned seed = 1;                ///< of every random draw above
  /// Any perturbation of the simulated robot itself (not of its sensing or timing).
  bool changesRobot() const { return mass != 0 || com != 0 || friction.has_value(); }
  bool any() const { return changesRobot() || q_noise != 0 || v_noise != 0 || latency != 0; }
};

/// A fault of the state the controller reads, injected by the host (stride-sim --fault; docs/sim.md,
/// "Faults"): the engine's state is untouched, only the reading handed to Controller::update changes.
struct SensingFault {
  enum class Kind {
    StateNan,  ///< the joint's q reads NaN
    StateInf,  ///< the joint's q reads +∞
    Stuck,     ///< the joint's q and v read the values they had when the fault started
    Noisy,     ///< Gaussian noise of std q_std on the joint's q and v_std on its v (seeded by Perturbation::seed)
  };
  Kind kind = Kind::StateNan;
  double time = 0;                                              ///< start [s]
  double duration = std::numeric_limits<double>::infinity();    ///< [s]; ∞: to the end of the run
  std::string joint;                                            ///< URDF joint name ("" = the first joint)
  double q_std = 0, v_std = 0;                                  ///< Noisy [rad, rad/s]
  bool on(double t) const { return t >= time - 1e-9 && t < time + duration - 1e-9; }
};
/// "state_nan", "state_inf", "stuck", "noisy".
const char* toString(SensingFault::Kind kind);


/// The URDF text of `urdf_file` with every <inertial> perturbed as `p` says (mass, inertia, CoM; seeded).
/// Throws std::runtime_error naming the file when it cannot be read or parsed.
std::string perturbedUrdf(const std::string& urdf_file, const Perturbation& p);

/// Construction data common to both engines.
struct EngineSetup {
  std::string urdf;                 ///< URDF of the robot (the one the controller's model was loaded from)
  const stride::Model* model = nullptr;  ///< the controller's model (ideal engine; frames of the feet)
  std::vector<std::string> feet;    ///< sole frames
  double step = 1e-3;               ///< simulation step h [s]
  Perturbation perturbation;        ///< of the simulated robot (ODE); the ideal engine rejects changesRobot()
};

/// ODE engine (sim/ode's OdeWorld, dWorldStep at `step`). Throws std::runtime_error on a bad URDF.
std::unique_ptr<Engine> makeOdeEngine(const EngineSetup& setup);
/// Ideal engine on a copy of the model. Throws std::invalid_argument when the setup perturbs the robot (the
/// ideal engine integrates the controller's own model).
std::unique_ptr<Engine> makeIdealEngine(const EngineSetup& setup);

}  // namespace stride::sim
