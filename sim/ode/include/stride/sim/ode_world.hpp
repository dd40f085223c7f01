#pragma once
/// \file
/// An ODE 0.16 (double precision) world built from a URDF, driven by joint torques, read and written in
/// the project's generalized coordinates.

#include <stride/sim/ode_geometry.hpp>
#include <stride/sim/ode_reports.hpp>
#include <stride/sim/ode_settings.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace stride::sim {

/// A torque-controlled articulated robot on a flat ground, simulated by ODE.
///
/// Construction (docs/sim.md): one ODE body per moving URDF link, placed at the link centre of mass with
/// the orientation of the link frame; links attached by fixed joints are merged into their parent's mass
/// and carry their geometries there; revolute/continuous joints become hinges and prismatic joints
/// sliders, created at the URDF zero pose with the child body first, so that ODE's angle, rate and torque
/// have the URDF sign.
///
/// Coordinates (floating base, nq = 7 + nj, nv = 6 + nj):
///   q = [p (root link origin, world); quaternion (x, y, z, w) of the root; joint positions],
///   v = [ṗ (world); ω (world); joint rates].
/// With OdeSettings::fixed_base, q and v are the joint positions and rates only (nq = nv = nj).
/// Joints are numbered in depth-first URDF tree order (the order of urdfdom's child joints); address them
/// by name with jointIndex().
///
/// Each step(): the stored joint torques and the active force pulses are applied (ODE clears its force
/// accumulators after every step), ground contacts are generated, dWorldStep advances by h, and the foot
/// wrenches are read from the contact joints' feedback.
class OdeWorld {
 public:
  /// Builds the world from a URDF file. Throws std::runtime_error naming the file, the element and what
  /// was expected when the URDF cannot be used, or when ODE is not built in double precision.
  static OdeWorld fromUrdfFile(const std::string& path, const OdeSettings& settings = {});
  /// Builds the world from URDF text; `source` names it in error messages.
  static OdeWorld fromUrdfString(const std::string& xml, const OdeSettings& settings = {},
                                 const std::string& source = "<urdf string>");

  OdeWorld(OdeWorld&&) noexcept;
  OdeWorld& operator=(OdeWorld&&) noexcept;
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;
  ~OdeWorld();

  /// Size of q: 7 + nj (floating base) or nj (fixed base).
  int nq() const;
  /// Size of v: 6 + nj (floating base) or nj (fixed base).
  int nv() const;
  /// Number of actuated joints nj (revolute, continuous, prismatic).
  int nj() const;
  /// true unless OdeSettings::fixed_base.
  bool hasFloatingBase() const;
  /// Joint names in model order (size nj).
  const std::vector<std::string>& jointNames() const;
  /// Index in [0, nj) of a joint; throws std::out_of_range naming the joint if it does not exist.
  int jointIndex(const std::string& name) const;
  /// Name of the URDF root link.
  const std::string& rootLink() const;
  /// The settings the world was built with.
  const OdeSettings& settings() const;

  /// Writes every body's pose and velocity from forward kinematics at (q, v) (q: nq, v: nv; the quaternion
  /// is normalised). No joint is driven: the whole configuration is placed at once. Clears contact reports.
  void setState(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v);
  /// Reads the state back: root origin p = x_c − R c, ṗ = v_c − ω × (R c) (x_c, v_c: the root body's centre
  /// of mass and its velocity, c: that centre in the root link frame), quaternion from dBodyGetQuaternion,
  /// joint positions and rates from the hinges/sliders (hinge angles are wrapped to (−π, π]).
  void getState(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) const;

  /// Stores the joint torques τ (size nj, model order) [N·m or N]; they are re-applied on every step until
  /// changed. Throws std::invalid_argument on a size mismatch.
  void applyTorques(const Eigen::Ref<const Eigen::VectorXd>& tau);
  /// The joint torques currently applied on every step (size nj).
  const Eigen::VectorXd& torques() const;

  /// Adds a force pulse; returns its id for pulseReport(). Throws std::invalid_argument when the link is
  /// unknown or the duration is shorter than one step.
  int addForcePulse(const ForcePulse& pulse);
  /// What pulse `id` has delivered so far (Σ F·h).
  const PulseReport& pulseReport(int id) const;

  /// Adds a hole in the ground under a link's body (GroundHole): on the steps it is open, the ground makes
  /// no contact with that body's geometries (a non-foot geometry of it touching the ground is then no fall
  /// either). Returns its index. Throws std::invalid_argument when the link is unknown, welded to the
  /// world or without collision geometry, or the start or duration is not > 0 (start ≥ 0).
  int addGroundHole(const GroundHole& hole);
  /// Whether the ground under `link`'s body is open at the current step (a hole of addGroundHole).
  /// Throws std::out_of_range for an unknown link.
  bool groundOpenUnder(const std::string& link) const;

  /// Advances the simulation by one step h. Throws std::runtime_error naming the body when the state has
  /// diverged (a body faster than 1e4 m/s or rad/s, or not finite), typically from unstable gains; the
  /// world then refuses to step until setState().
  void step();
  /// Simulated time [s] (number of steps × h, reset to 0 by setTime()).
  double time() const;
  /// Sets the simulated time (and the step counter used by force pulses) to t [s].
  void setTime(double t);

  /// Ground reaction of each foot during the last step (one entry per body that carries contact points,
  /// in body order; the entries persist, their values are refreshed by every step).
  const std::vector<FootContact>& footContacts() const;
  /// Wrench transmitted by joint j ∈ [0, nj) during the last step (zero before the first step).
  /// Throws std::out_of_range.
  const JointWrench& jointWrench(int j) const;
  /// Events since construction (in time order).
  const std::vector<SimEvent>& events() const;
  /// true once any geometry other than a foot contact point has touched the ground.
  bool fallen() const;

  /// Total mass of the simulated bodies [kg] (the fixed root of a fixed-base robot excluded).
  double totalMass() const;
  /// Centre of mass of the simulated bodies [m], world frame.
  Eigen::Vector3d centerOfMass() const;
  /// Linear momentum Σ m_i v_i of the simulated bodies [N·s], world frame.
  Eigen::Vector3d linearMomentum() const;
  /// World pose of a URDF link frame (also of links merged by fixed joints). Throws std::out_of_range.
  Eigen::Isometry3d linkPose(const std::string& link) const;

  /// Adds a static obstacle (kind Sphere, Box or Capsule; link ignored): a world-fixed ODE geometry that
  /// every robot geometry collides with from the next step on (soft contacts with the ground's settings;
  /// the first touch of each link raises an ObstacleContact event). Returns its index. Throws
  /// std::invalid_argument on a cylinder or a size ≤ 0.
  int addObstacle(const SimGeometry& obstacle);
  /// The obstacles added so far.
  const std::vector<SimGeometry>& obstacles() const;
  /// Every robot collision geometry at its current world pose, in construction order (`out` is resized
  /// to their number; no allocation when it already has that size).
  void robotGeometry(std::vector<SimGeometry>& out) const;

 private:
  struct Impl;
  explicit OdeWorld(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace stride::sim
