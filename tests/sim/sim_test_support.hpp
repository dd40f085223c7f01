#pragma once
// Helpers shared by the ODE engine tests: data paths, test URDFs, random states.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <filesystem>
#include <map>
#include <vector>
#include <random>
#include <string>

namespace stride::sim::test {

/// tests/sim/data/<name>.
inline std::string dataFile(const std::string& name) { return std::string(STRIDE_SIM_TEST_DATA) + "/" + name; }

/// robots/hrp2/hrp2.urdf of the source tree (may be absent while the model is being written).
inline std::string hrp2Urdf() { return STRIDE_HRP2_URDF; }
inline bool hrp2Available() { return std::filesystem::exists(hrp2Urdf()); }

/// A one-joint robot on a fixed support: joint `type` ("revolute" or "prismatic") about/along `axis`,
/// a 2 kg link with its CoM at (0.1, 0.05, −0.5) in the link frame and inertia diag(0.02, 0.03, 0.01).
inline std::string singleJointUrdf(const std::string& type, const Eigen::Vector3d& axis) {
  const std::string a = std::to_string(axis.x()) + " " + std::to_string(axis.y()) + " " + std::to_string(axis.z());
  return R"(<?xml version="1.0"?>
<robot name="single_joint">
  <link name="support"/>
  <joint name="j" type=")" + type + R"(">
    <parent link="support"/><child link="link"/>
    <origin xyz="0 0 2" rpy="0 0 0"/>
    <axis xyz=")" + a + R"("/>
    <limit lower="-3" upper="3" effort="10" velocity="10"/>
  </joint>
  <link name="link">
    <inertial>
      <origin xyz="0.1 0.05 -0.5" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" iyy="0.03" izz="0.01" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
</robot>)";
}

/// Half-sitting of the HRP-2-like model (robots/hrp2/hrp2.robot.xml, posture "half_sitting"), in the joint
/// order of `names`: base at (0, 0, 0.648702), identity orientation, both soles flat on z = 0.
inline Eigen::VectorXd hrp2HalfSitting(const std::vector<std::string>& names) {
  const std::map<std::string, double> joints = {
      {"RLEG_JOINT2", -0.453786}, {"RLEG_JOINT3", 0.872665}, {"RLEG_JOINT4", -0.418879},
      {"LLEG_JOINT2", -0.453786}, {"LLEG_JOINT3", 0.872665}, {"LLEG_JOINT4", -0.418879},
      {"RARM_JOINT0", 0.261799},  {"RARM_JOINT1", -0.17453}, {"RARM_JOINT3", -0.523599},
      {"RARM_JOINT6", 0.1},       {"LARM_JOINT0", 0.261799}, {"LARM_JOINT1", 0.17453},
      {"LARM_JOINT3", -0.523599}, {"LARM_JOINT6", 0.1}};
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7 + static_cast<Eigen::Index>(names.size()));
  q[2] = 0.648702;
  q[6] = 1.0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto it = joints.find(names[i]);
    if (it != joints.end()) q[7 + static_cast<Eigen::Index>(i)] = it->second;
  }
  return q;
}

/// A random floating-base state: p in [−1, 1]³ + (0, 0, 1), a uniformly random unit quaternion (x,y,z,w),
/// joint positions in [−joint_range, joint_range]; v entries in [−1, 1].
inline void randomState(std::mt19937& rng, int nj, Eigen::VectorXd& q, Eigen::VectorXd& v, double joint_range = 2.5) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q.resize(7 + nj);
  v.resize(6 + nj);
  for (int i = 0; i < 3; ++i) q[i] = u(rng);
  q[2] += 1.0;
  Eigen::Quaterniond quat;
  do {
    quat = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng));
  } while (quat.norm() < 0.1 || quat.norm() > 1.0);
  quat.normalize();
  q.segment<4>(3) = quat.coeffs();
  for (int i = 0; i < nj; ++i) q[7 + i] = joint_range * u(rng);
  for (int i = 0; i < 6 + nj; ++i) v[i] = u(rng);
}

}  // namespace stride::sim::test
