#pragma once
// The URDF reduced to what the ODE world needs: one entry per rigid body (a moving link plus the links
// welded to it by fixed joints), in depth-first order, each with its joint to the parent body.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace stride::sim::detail {

enum class JointKind { Root, Revolute, Prismatic };
enum class GeomKind { Sphere, Box, Cylinder };

/// One <inertial> of a link merged into a body: mass, pose of the inertial frame in the body's link
/// frame, inertia about the CoM in the inertial frame (URDF order ixx, iyy, izz, ixy, ixz, iyz).
struct LinkInertial {
  std::string link;
  double mass = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double ixx = 0, iyy = 0, izz = 0, ixy = 0, ixz = 0, iyz = 0;
};

/// One collision primitive, posed in the body's link frame.
struct GeomSpec {
  std::string link;
  std::string name;
  GeomKind kind = GeomKind::Sphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // sphere: (r,·,·); box: (x,y,z); cylinder: (r, length,·)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  bool contact = false;  // a foot contact point (tag matched)
};

/// A link welded to a body: its name and its frame in the body's link frame.
struct WeldedLink {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

struct BodySpec {
  std::string link;      // the moving link that names the body
  int parent = -1;       // parent body index, -1 for the root
  JointKind joint = JointKind::Root;
  std::string joint_name;
  Eigen::Isometry3d joint_pose = Eigen::Isometry3d::Identity();  // child link frame at q = 0, in parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                // unit, child link frame
  std::vector<LinkInertial> inertials;
  std::vector<GeomSpec> geoms;
  std::vector<WeldedLink> links;  // includes the body's own link with the identity pose
};

struct RobotTree {
  std::string source;
  std::string root;
  std::vector<BodySpec> bodies;         // bodies[0] is the root; bodies[i], i ≥ 1, has joint i − 1
  std::vector<std::string> joint_names;  // depth-first order
};

/// Parses URDF text into a RobotTree. Throws std::runtime_error "<source>: <element> '<name>': <problem>".
RobotTree buildRobotTree(const std::string& xml, const std::string& source, const std::string& contact_tag);

}  // namespace stride::sim::detail
