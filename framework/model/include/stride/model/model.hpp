#pragma once
/// \file
/// Kinematic tree of a floating-base robot with 1-DoF joints.
///
/// ## Configuration and velocity convention (shared by every part of Stride)
/// - q ∈ R^{nq}, nq = 7 + nj: q = [p (3): world position of the root link frame origin;
///   quaternion (x, y, z, w) of the root orientation R (Eigen's coeffs() order); joint positions in model order].
/// - v ∈ R^{nv}, nv = 6 + nj: v = [ṗ (3): world-frame velocity of the root origin; ω (3): angular velocity of the
///   root, world frame; q̇: joint velocities in model order].
/// - Accelerations likewise: [p̈; ω̇; q̈] (classical, world-aligned).
/// - Rows 0..5 of the equations of motion are the unactuated ones (H₂, h₂), rows 6..nv−1 the actuated ones
///   (H₁, h₁).
/// - Joint order: depth first from the root; the children of a link are visited in the order urdfdom lists them
///   (sorted by joint name). Address joints by name (jointIndex), never by a hard-coded index.
/// - Frame Jacobians are 6×nv, rows [linear; angular], world-aligned at the frame origin; a_frame = J q̈ + J̇q̇
///   with classical (not spatial) accelerations.
/// - Gravity g = (0, 0, −9.81) m/s², SI units.
///
/// ## Tree
/// Body 0 is the root link (the free flyer). Body b ≥ 1 is moved by joint j = b − 1, whose velocity is
/// v[6 + j] and position q[7 + j]. parent(b) < b. Links attached by fixed joints are merged into the moving body
/// they hang from (mass and inertia combined) and stay available as frames.

#include <limits>
#include <string>
#include <vector>

#include "stride/model/spatial.hpp"

namespace stride {

using BodyIndex = int;   ///< index of a moving body, 0 = root
using JointIndex = int;  ///< index of an actuated joint, 0..nj−1 (velocity index 6 + j)
using FrameIndex = int;  ///< index of a named frame

/// 1-DoF joint kinds. Continuous is a revolute joint without position limits.
enum class JointType { Revolute, Continuous, Prismatic };

/// Name of a joint type as in URDF ("revolute", "continuous", "prismatic").
const char* toString(JointType type);

/// An actuated 1-DoF joint; joint j moves body j + 1.
struct Joint {
  std::string name;                             ///< URDF joint name
  JointType type = JointType::Revolute;         ///< kind of motion
  BodyIndex parent = 0;                         ///< moving body the joint is mounted on
  BodyIndex child = 1;                          ///< moving body it moves (= index + 1)
  Matrix3 origin_rotation = Matrix3::Identity();  ///< rotation of the joint frame in the parent body frame at q=0
  Vector3 origin_translation = Vector3::Zero();   ///< joint frame origin in the parent body frame
  bool origin_rotation_is_identity = true;      ///< lets the kinematics skip a 3×3 product
  Vector3 axis = Vector3::UnitZ();              ///< unit axis in the joint (= child body) frame
  int axis_index = -1;                          ///< k when axis = ±e_k, else −1 (general axis)
  double lower = -std::numeric_limits<double>::infinity();  ///< position lower limit (rad or m)
  double upper = std::numeric_limits<double>::infinity();   ///< position upper limit (rad or m)
  double velocity_limit = std::numeric_limits<double>::infinity();  ///< |q̇| bound (rad/s or m/s)
  double effort_limit = std::numeric_limits<double>::infinity();    ///< |τ| bound (N·m or N)
};

/// A moving rigid body (a link plus every link welded to it by fixed joints).
struct Body {
  std::string name;                       ///< name of the URDF link that carries the body frame
  BodyIndex parent = -1;                  ///< parent body, −1 for the root
  double mass = 0.0;                      ///< m (kg), fixed children included
  Vector3 com = Vector3::Zero();          ///< centre of mass in the body frame (m)
  Matrix3 inertia = Matrix3::Zero();      ///< rotational inertia about the centre of mass, body axes (kg·m²)
};

/// A named frame rigidly attached to a body: every URDF link is one.
struct Frame {
  std::string name;                        ///< URDF link name
  BodyIndex body = 0;                      ///< body the frame is attached to
  Matrix3 rotation = Matrix3::Identity();  ///< orientation in the body frame
  Vector3 translation = Vector3::Zero();   ///< origin in the body frame (m)
  bool is_body = true;                     ///< true when this is the body's own frame (identity placement)
};

/// Kinematic and inertial description of a floating-base tree; immutable after loading.
class Model {
 public:
  std::string name;              ///< robot name (URDF <robot name>)
  std::string source;            ///< file the model was loaded from (for messages)
  int nj = 0;                    ///< number of actuated 1-DoF joints
  int nq = 7;                    ///< configuration size, 7 + nj
  int nv = 6;                    ///< velocity size, 6 + nj
  std::vector<Body> bodies;      ///< nj + 1 moving bodies, parents first
  std::vector<Joint> joints;     ///< nj joints, joint j moves body j + 1
  std::vector<Frame> frames;     ///< every link of the URDF, in tree order
  Vector3 gravity{0.0, 0.0, -9.81};  ///< g (m/s²), world frame

  /// Index of the joint called `name`. Throws std::invalid_argument naming it and listing close matches.
  JointIndex jointIndex(const std::string& name) const;
  /// Index of the frame (link) called `name`. Throws std::invalid_argument naming it and listing close matches.
  FrameIndex frameId(const std::string& name) const;
  /// True if a joint called `name` exists.
  bool hasJoint(const std::string& name) const;
  /// True if a frame called `name` exists.
  bool hasFrame(const std::string& name) const;
  /// Index of the joint in q (7 + j).
  static int idxQ(JointIndex j) { return 7 + j; }
  /// Index of the joint in v (6 + j).
  static int idxV(JointIndex j) { return 6 + j; }
  /// Number of moving bodies (nj + 1).
  int bodyCount() const { return static_cast<int>(bodies.size()); }
  /// Number of frames.
  int frameCount() const { return static_cast<int>(frames.size()); }
};

/// Total mass Σ m_b (kg).
double totalMass(const Model& model);

}  // namespace stride
