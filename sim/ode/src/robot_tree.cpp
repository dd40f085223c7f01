#include "robot_tree.hpp"

#include <spdlog/spdlog.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <stdexcept>

namespace stride::sim::detail {
namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

[[noreturn]] void fail(const RobotTree& tree, const std::string& what) {
  throw std::runtime_error(tree.source + ": " + what);
}

class TreeBuilder {
 public:
  TreeBuilder(RobotTree& tree, std::string contact_tag) : tree_(tree), tag_(std::move(contact_tag)) {}

  void visit(const urdf::Link& link, int body, const Eigen::Isometry3d& pose_in_body) {
    BodySpec& b = tree_.bodies[static_cast<std::size_t>(body)];
    b.links.push_back({link.name, pose_in_body});
    addInertial(link, b, pose_in_body);
    addGeoms(link, b, pose_in_body);
    for (const auto& joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = model_->getLink(joint->child_link_name);
      if (!child) fail(tree_, "joint '" + joint->name + "': child link '" + joint->child_link_name + "' not found");
      const Eigen::Isometry3d origin = pose_in_body * toIsometry(joint->parent_to_joint_origin_transform);
      switch (joint->type) {
        case urdf::Joint::FIXED:
          visit(*child, body, origin);
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          BodySpec nb;
          nb.link = child->name;
          nb.parent = body;
          nb.joint = joint->type == urdf::Joint::PRISMATIC ? JointKind::Prismatic : JointKind::Revolute;
          nb.joint_name = joint->name;
          nb.joint_pose = origin;
          const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
          if (!(axis.norm() > 1e-9))
            fail(tree_, "joint '" + joint->name + "': <axis xyz> must be a non-zero vector");
          nb.axis = axis.normalized();
          tree_.joint_names.push_back(joint->name);
          tree_.bodies.push_back(std::move(nb));
          visit(*child, static_cast<int>(tree_.bodies.size()) - 1, Eigen::Isometry3d::Identity());
          break;
        }
        default:
          fail(tree_, "joint '" + joint->name +
                          "': type must be revolute, continuous, prismatic or fixed (only the root link floats)");
      }
    }
  }

  void setModel(const urdf::ModelInterface& model) { model_ = &model; }

 private:
  void addInertial(const urdf::Link& link, BodySpec& b, const Eigen::Isometry3d& pose_in_body) {
    if (!link.inertial) return;
    const urdf::Inertial& in = *link.inertial;
    if (!(in.mass > 0.0) || !std::isfinite(in.mass))
      fail(tree_, "link '" + link.name + "': <inertial><mass value> must be positive, got " + std::to_string(in.mass));
    LinkInertial li;
    li.link = link.name;
    li.mass = in.mass;
    li.pose = pose_in_body * toIsometry(in.origin);
    li.ixx = in.ixx; li.iyy = in.iyy; li.izz = in.izz;
    li.ixy = in.ixy; li.ixz = in.ixz; li.iyz = in.iyz;
    b.inertials.push_back(li);
  }

  void addGeoms(const urdf::Link& link, BodySpec& b, const Eigen::Isometry3d& pose_in_body) {
    for (const auto& col : link.collision_array) {
      if (!col || !col->geometry) continue;
      GeomSpec g;
      g.link = link.name;
      g.name = col->name;
      g.pose = pose_in_body * toIsometry(col->origin);
      g.contact = !tag_.empty() && (col->name.find(tag_) != std::string::npos ||
                                    link.name.find(tag_) != std::string::npos);
      switch (col->geometry->type) {
        case urdf::Geometry::SPHERE: {
          const auto& s = static_cast<const urdf::Sphere&>(*col->geometry);
          g.kind = GeomKind::Sphere;
          g.size = Eigen::Vector3d(s.radius, 0, 0);
          break;
        }
        case urdf::Geometry::BOX: {
          const auto& s = static_cast<const urdf::Box&>(*col->geometry);
          g.kind = GeomKind::Box;
          g.size = Eigen::Vector3d(s.dim.x, s.dim.y, s.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& s = static_cast<const urdf::Cylinder&>(*col->geometry);
          g.kind = GeomKind::Cylinder;
          g.size = Eigen::Vector3d(s.radius, s.length, 0);
          break;
        }
        default:
          spdlog::warn("{}: link '{}': collision '{}' is a mesh; only box, sphere and cylinder collide, ignored",
                       tree_.source, link.name, col->name);
          continue;
      }
      if (!(g.size.maxCoeff() > 0.0))
        fail(tree_, "link '" + link.name + "': collision '" + col->name + "' has a non-positive size");
      b.geoms.push_back(g);
    }
  }

  RobotTree& tree_;
  std::string tag_;
  const urdf::ModelInterface* model_ = nullptr;
};

}  // namespace

RobotTree buildRobotTree(const std::string& xml, const std::string& source, const std::string& contact_tag) {
  RobotTree tree;
  tree.source = source;
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) fail(tree, "not a valid URDF (urdfdom could not parse it; its message is above)");
  urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) fail(tree, "<robot> has no root link");
  // MuJoCo-style files put a massless <link name="world"/> and a floating joint above the real base.
  if (!root->inertial && root->collision_array.empty() && root->child_joints.size() == 1 &&
      root->child_joints.front()->type == urdf::Joint::FLOATING) {
    root = model->getLink(root->child_joints.front()->child_link_name);
    if (!root) fail(tree, "floating joint below the world link has no child link");
  }
  tree.root = root->name;
  BodySpec base;
  base.link = root->name;
  tree.bodies.push_back(std::move(base));
  TreeBuilder builder(tree, contact_tag);
  builder.setModel(*model);
  builder.visit(*root, 0, Eigen::Isometry3d::Identity());
  return tree;
}

}  // namespace stride::sim::detail
