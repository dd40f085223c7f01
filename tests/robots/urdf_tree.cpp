#include "urdf_tree.hpp"

#include <functional>
#include <stdexcept>

#include <urdf_parser/urdf_parser.h>

namespace stride::test {

urdf::ModelInterfaceSharedPtr loadUrdf(const std::string& path) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  if (!model) throw std::runtime_error(path + ": urdfdom could not parse this URDF file");
  return model;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
  pose.rotation.getQuaternion(x, y, z, w);
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

namespace {

Eigen::Isometry3d jointMotion(const urdf::Joint& joint, double q) {
  const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      m.linear() = Eigen::AngleAxisd(q, axis.normalized()).toRotationMatrix();
      break;
    case urdf::Joint::PRISMATIC:
      m.translation() = q * axis.normalized();
      break;
    default:
      break;
  }
  return m;
}

bool isMovable(const urdf::Joint& joint) {
  return joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS ||
         joint.type == urdf::Joint::PRISMATIC;
}

}  // namespace

LinkPoses linkPoses(const urdf::ModelInterface& model, const Eigen::Isometry3d& base, const JointPositions& q) {
  for (const auto& [name, value] : q) {
    (void)value;
    const auto joint = model.getJoint(name);
    if (!joint || !isMovable(*joint))
      throw std::invalid_argument("joint position given for '" + name + "', which is not a movable joint of " +
                                  model.getName());
  }
  LinkPoses poses;
  const std::function<void(const urdf::Link&, const Eigen::Isometry3d&)> visit =
      [&](const urdf::Link& link, const Eigen::Isometry3d& pose) {
        poses[link.name] = pose;
        for (const auto& joint : link.child_joints) {
          const auto it = q.find(joint->name);
          const double qj = it == q.end() ? 0.0 : it->second;
          const Eigen::Isometry3d child =
              pose * toIsometry(joint->parent_to_joint_origin_transform) * jointMotion(*joint, qj);
          visit(*model.getLink(joint->child_link_name), child);
        }
      };
  visit(*model.getRoot(), base);
  return poses;
}

MassProperties massProperties(const urdf::ModelInterface& model, const LinkPoses& poses) {
  MassProperties out;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& [name, link] : model.links_) {
    if (!link->inertial) continue;
    const Eigen::Isometry3d com_local = toIsometry(link->inertial->origin);
    moment += link->inertial->mass * (poses.at(name) * com_local.translation());
    out.mass += link->inertial->mass;
  }
  if (out.mass > 0.0) out.com = moment / out.mass;
  return out;
}

Eigen::Matrix3d inertiaInLinkAxes(const urdf::Inertial& in) {
  Eigen::Matrix3d i;
  i << in.ixx, in.ixy, in.ixz,  //
      in.ixy, in.iyy, in.iyz,   //
      in.ixz, in.iyz, in.izz;
  const Eigen::Matrix3d r = toIsometry(in.origin).linear();
  return r * i * r.transpose();
}

JointPositions publishedHalfSitting() {
  JointPositions q;
  const double leg[6] = {0.0, 0.0, -0.453786, 0.872665, -0.418879, 0.0};
  const double right_arm[7] = {0.261799, -0.17453, 0.0, -0.523599, 0.0, 0.0, 0.1};
  for (int i = 0; i < 6; ++i) {
    q["RLEG_JOINT" + std::to_string(i)] = leg[i];
    q["LLEG_JOINT" + std::to_string(i)] = leg[i];
  }
  for (int i = 0; i < 7; ++i) {
    q["RARM_JOINT" + std::to_string(i)] = right_arm[i];
    q["LARM_JOINT" + std::to_string(i)] = i == 1 ? -right_arm[i] : right_arm[i];
  }
  q["CHEST_JOINT0"] = q["CHEST_JOINT1"] = q["HEAD_JOINT0"] = q["HEAD_JOINT1"] = 0.0;
  return q;
}

}  // namespace stride::test
