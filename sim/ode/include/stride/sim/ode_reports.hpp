#pragma once
/// \file
/// What an OdeWorld reports after each step: foot contact wrenches, events, force pulses.

#include <Eigen/Core>

#include <optional>
#include <string>

namespace stride::sim {

/// Ground reaction on one foot (one ODE body that carries contact spheres), measured by the joint
/// feedback of its contact joints during the last step. All vectors in the world frame.
struct FootContact {
  /// Name of the URDF link whose body carries the contact points (the foot link).
  std::string link;
  /// Σ f_i [N]: total force the ground applies to the foot.
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  /// Σ p_i × f_i [N·m]: moment of that force about the world origin.
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  /// Centre of pressure on the ground plane z = 0 [m]: (−n_y/f_z, n_x/f_z, 0); zero when not in contact.
  Eigen::Vector3d cop = Eigen::Vector3d::Zero();
  /// Number of contact points active during the last step.
  int points = 0;
  /// true when f_z > 1e-6 N.
  bool in_contact = false;
};

/// What one joint transmitted during the last step: the wrench the parent side applies to the child side
/// (constraint force from the joint feedback plus the joint's own torque or force). World frame.
/// At an ankle this is what a force/torque sensor between shank and foot measures (before its offset).
struct JointWrench {
  /// Force on the child body [N].
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  /// Moment on the child body about the joint anchor (hinge) or the child's CoM (slider) [N·m], positions
  /// taken at the start of the step.
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  /// The point the moment is taken about [m], world frame, at the start of the step.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// Something noteworthy that happened during a step.
struct SimEvent {
  enum class Kind {
    /// A geometry that is not a foot contact point touched the ground (it is still simulated as contact).
    /// Raised once per link, the first time.
    Fall,
    /// A robot geometry touched a static obstacle (OdeWorld::addObstacle). Raised once per link.
    ObstacleContact,
  };
  Kind kind = Kind::Fall;
  /// Simulated time [s] at the start of the step in which it happened.
  double time = 0.0;
  /// The URDF link whose geometry touched the ground (or the obstacle).
  std::string link;
};

/// A push: a constant force on one link for a given time, re-applied on every step.
struct ForcePulse {
  /// URDF link to push (a link merged by a fixed joint is pushed through its parent body).
  std::string link;
  /// Force F [N], world frame.
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  /// Start time t₀ [s]; the pulse acts on the steps k with t₀ ≤ k·h < t₀ + T (rounded to whole steps).
  double start_time = 0.0;
  /// Duration T [s]; the delivered impulse is F·h·round(T/h).
  double duration = 0.0;
  /// Application point in the link frame [m]; none = at the centre of mass of the body (no moment).
  std::optional<Eigen::Vector3d> point;
};

/// A hole in the ground under one link: for a while, no contact is made between the geometries of that
/// link's body and the ground (obstacles still touch them).
struct GroundHole {
  /// URDF link (a link merged by a fixed joint, e.g. a sole frame, names its parent body).
  std::string link;
  /// Start time t₀ [s]; the hole is open on the steps k with t₀ ≤ k·h < t₀ + T (rounded to whole steps).
  double start_time = 0.0;
  /// Duration T [s]; +∞: to the end of the run.
  double duration = 0.0;
};

/// Bookkeeping of one force pulse: what has really been applied so far.
struct PulseReport {
  /// Σ F·h over the steps applied so far [N·s], world frame.
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
  /// Number of steps on which the force has been applied.
  int steps_applied = 0;
  /// Number of steps the pulse lasts in total, round(T/h).
  int steps_total = 0;
};

}  // namespace stride::sim
