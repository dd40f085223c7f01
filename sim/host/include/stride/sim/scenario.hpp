#pragma once
/// \file
/// A simulation scenario (configs/scenarios/*.xml): which hierarchy drives the robot, which engine
/// simulates it, for how long, what changes on the way (parameter timeline, pushes) and what is measured.
/// The format is documented in docs/sim.md, section "Scenario files".

#include <stride/sim/ode_geometry.hpp>

#include <Eigen/Core>

#include <stdexcept>
#include <string>
#include <vector>

namespace stride::sim {

/// A scenario file that cannot be used: the message starts with `file:line: element: ` and says what was
/// expected.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The engine that integrates the robot (docs/sim.md).
enum class EngineKind {
  Ode,    ///< ODE world driven by the controller's joint torques τ
  Ideal,  ///< the controller's q̈ integrated on stride::Model, contacts enforced kinematically
};
const char* toString(EngineKind kind);
/// "ode" or "ideal"; throws std::invalid_argument otherwise.
EngineKind engineKindFromString(const std::string& text);

/// A parameter change at a given time: `Controller::setParameterText(object, parameter, value)`;
/// parameter `active` calls `setActive`, parameter `weight` calls `setWeight`.
struct TimelineEntry {
  double time = 0.0;  ///< s, applied before the first cycle whose time is ≥ time
  std::string object, parameter, value;
  int line = 0;  ///< line in the scenario file (for run-time error messages)
};

/// A hierarchy taken over at a given time (`<reload>` of the timeline; what a live session's reload leaves
/// in its saved scenario): the file's text is loaded as if it were `as` (its includes and relative paths
/// resolve from there), checked to fit the run, and blended in over `ramp` seconds (docs/viewer.md).
/// `<include file="…" copy="…"/>` in `<controller>` or `<reload>`: the include `file` of the hierarchy is read
/// from `copy` (a saved live session's copy of it as the session read it). Both absolute.
struct IncludeCopy {
  std::string file;
  std::string copy;
};

struct ReloadEntry {
  double time = 0.0;      ///< s, before the first cycle whose time is ≥ time (after that cycle's <set>s)
  std::string hierarchy;  ///< the hierarchy file to load (absolute)
  std::string as;         ///< the file it stands for (absolute; default: hierarchy)
  std::vector<IncludeCopy> includes;  ///< its includes read from copies
  double ramp = 0.2;      ///< s
  int line = 0;
};

/// A push on a body frame, parallel to anything: an impulse r_d [N·s] (world frame) delivered at `time`.
/// ODE: a force pulse r_d / duration at the frame origin for `duration`; ideal: a velocity jump (eq. 23-24).
struct Push {
  double time = 0.0;                                   ///< s
  std::string body;                                    ///< a frame of the robot (e.g. torso)
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();   ///< N·s, world frame
  double duration = 0.1;                               ///< s (ODE pulse length)
};

/// What the host measures, and which controller signals it logs when they exist.
struct ScenarioOutputs {
  std::string hand_frame = "r_hand";              ///< hand whose error to the target is reported
  std::string target;                             ///< "object.parameter" (vec3) of the hand target; "" = none
  std::vector<std::string> feet{"r_sole", "l_sole"};  ///< sole frames of the description's contact surfaces
  std::string torso_frame = "torso";              ///< frame whose tilt defines a fall
  double settle_time = 2.0;                       ///< s after a target change before the hand error counts
  /// s: base_drift_m compares the base's start with its mean over the last drift_window of the run (one
  /// gait cycle, two 0.8 s steps, so that the sway over the feet averages out)
  double drift_window = 1.6;
  /// Recovery after the last push (summary "recovery", "survived"): settled once, for a whole
  /// recovery_window (one gait cycle) after the pulse, the capture point stays within
  /// recovery_capture_margin of the hull of both soles (each where it last stood) and the horizontal CoM
  /// speed below its largest value over the recovery_window before the push + recovery_speed_margin.
  double recovery_window = 1.6;          ///< s
  double recovery_speed_margin = 0.05;   ///< m/s
  double recovery_capture_margin = 0.01; ///< m
  std::string planned_cop;                        ///< signal "object.name" (≥ 2: x, y) or ""
  std::string footsteps;                          ///< signal "object.name" (x, y pairs) or ""
  /// Signal "object.name" of the whole footstep plan in landing order, (x, y, foot) triples with foot an
  /// index into plan_feet; "" = none. Used, when given, to tell which planned step a landing is.
  std::string footstep_plan;
  std::vector<std::string> plan_feet{"l_sole", "r_sole"};  ///< frames of the plan's foot indices 0, 1, ...
  bool plots = true;                              ///< run the plot script at the end
  std::vector<std::string> signals;               ///< controller signals "object.name" logged as columns name_i
  /// Controller signals "object.name", one per contact the controller assumes, each 1 while it finds that
  /// contact missing (e.g. contacts.right_sole_missing of contact_wrenches); logged as columns and counted
  /// in summary "contact_mismatch". Empty: not checked.
  std::vector<std::string> missing_contacts;
};

/// A parsed scenario file. Paths are absolute (resolved relative to the scenario file).
struct Scenario {
  std::string file;          ///< the scenario file
  std::string name;          ///< scenario name (default: the file's stem)
  std::string hierarchy;     ///< the hierarchy XML (stride::core::Controller)
  /// "" or the file the hierarchy's text stands for (`<controller as>`): its includes and relative paths
  /// resolve from there. A saved live session's controller is a copy of the file as the session started.
  std::string hierarchy_as;
  std::vector<IncludeCopy> hierarchy_includes;  ///< its includes read from copies (`<controller><include>`)
  std::string robot = "robot";           ///< the robot component's name in the hierarchy
  std::string acceleration = "qdd";      ///< variable block holding q̈ (ideal engine)
  std::string torque_output = "dynamics.tau";  ///< output holding τ (nj, ODE engine)
  EngineKind engine = EngineKind::Ode;
  double duration = 1.0;          ///< s
  double control_period = 0.005;  ///< s (controller period; the command is held in between)
  double sim_step = 0.001;        ///< s (ODE step, ideal sub-step)
  std::string posture;            ///< initial posture name of the robot description ("" = its default)
  std::vector<TimelineEntry> timeline;  ///< sorted by time (stable)
  std::vector<ReloadEntry> reloads;     ///< sorted by time (stable)
  std::vector<Push> pushes;             ///< sorted by time (stable)
  /// Static obstacles (<obstacles>): world-fixed spheres, capsules and boxes, created in the engine's world
  /// (ODE: static geometries the robot collides with) and measured against the robot every cycle. Their
  /// text form (stride/geometry/shape_text.hpp) is given to the controller at t = 0 through a timeline
  /// entry on `obstacles_target` ("object.parameter"; empty: not given).
  std::vector<SimGeometry> obstacles;
  std::string obstacles_target = "collision.obstacles";
  ScenarioOutputs outputs;
};

/// Reads and checks a scenario file. Throws ScenarioError (`file:line: element: what was expected`).
Scenario loadScenario(const std::string& path);

}  // namespace stride::sim
