#pragma once
/// \file
/// Test-only kinematics over a urdfdom tree: link poses and mass properties, written independently of
/// framework/model so that the robot files can be checked against it.

#include <map>
#include <string>

#include <Eigen/Geometry>
#include <urdf_model/model.h>
#include <urdf_world/types.h>

namespace stride::test {

/// Joint positions by joint name [rad or m]; joints not named are at 0.
using JointPositions = std::map<std::string, double>;
/// World pose of every link frame, by link name.
using LinkPoses = std::map<std::string, Eigen::Isometry3d>;

/// Parses a URDF file with urdfdom. Throws std::runtime_error naming the file when it cannot be parsed.
urdf::ModelInterfaceSharedPtr loadUrdf(const std::string& path);

/// A urdfdom pose (translation, quaternion) as a rigid transform.
Eigen::Isometry3d toIsometry(const urdf::Pose& pose);

/// World poses of all links for root pose `base` and joint positions `q`:
/// T_child = T_parent · T_origin(joint) · M(q), with M(q) a rotation by q about the joint axis (revolute,
/// continuous), a translation by q·axis (prismatic) or the identity (fixed).
/// Throws std::invalid_argument if `q` names a joint that is not a movable joint of `model`.
LinkPoses linkPoses(const urdf::ModelInterface& model, const Eigen::Isometry3d& base, const JointPositions& q);

/// Total mass [kg] and world centre of mass [m] of a posed model: c = Σ mᵢ (Tᵢ cᵢ) / Σ mᵢ.
struct MassProperties {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
};
MassProperties massProperties(const urdf::ModelInterface& model, const LinkPoses& poses);

/// Inertia tensor (3×3, kg·m²) of a link about its CoM, expressed in the link axes: R I Rᵀ with R the
/// rotation of the <inertial><origin>.
Eigen::Matrix3d inertiaInLinkAxes(const urdf::Inertial& inertial);

/// Half-sitting posture of HRP-2 as published (sot-hrp2 hrp2_14/robot.py.in): legs (0, 0, −26°, 50°, −24°, 0),
/// right arm (15°, −10°, 0, −30°, 0, 0, 0.1 rad), left arm mirrored, chest and head 0.
JointPositions publishedHalfSitting();

/// Height [m] of the root link origin in the published half-sitting posture.
inline constexpr double kPublishedHalfSittingBaseZ = 0.648702;

}  // namespace stride::test
