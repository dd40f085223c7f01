#pragma once
// Private state of an OdeWorld: the ODE handles and the preallocated per-step buffers.

#include "robot_tree.hpp"

#include <stride/sim/ode_world.hpp>

#include <ode/ode.h>

#include <unordered_map>

namespace stride::sim {

static_assert(sizeof(dReal) == sizeof(double), "ODE must be built in double precision (dDOUBLE)");

namespace detail {

/// ODE's per-thread collision data, allocated once for each thread that builds or steps a world.
void prepareOdeThread();

/// A simulated rigid body. For a fixed-base robot the root has no ODE body (id == nullptr).
struct BodySlot {
  dBodyID id = nullptr;
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // centre of mass in the body's link frame
  int foot = -1;                                  // index into the foot reports, -1 if no contact points
};

struct GeomSlot {
  dGeomID id = nullptr;
  int body = 0;
  std::string link;
  bool contact = false;
  int max_contacts = 1;
  SimGeometry::Kind kind = SimGeometry::Kind::Sphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

struct PulseSlot {
  ForcePulse spec;
  int body = 0;
  Eigen::Vector3d point_in_body_link = Eigen::Vector3d::Zero();
  long first_step = 0;
  PulseReport report;
};

/// A hole of OdeWorld::addGroundHole: its body and its steps [first_step, end_step).
struct HoleSlot {
  int body = 0;
  long first_step = 0;
  long end_step = 0;  ///< LONG_MAX: to the end of the run
};

/// Where a URDF link lives: its body and its frame in the body's link frame.
struct LinkPlace {
  int body = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

}  // namespace detail

struct OdeWorld::Impl {
  detail::RobotTree tree;
  OdeSettings settings;
  dWorldID world = nullptr;
  /// The stepper's threading implementation of this world alone (ODE's default one is shared by every world
  /// and breaks when two worlds step on two threads at once).
  dThreadingImplementationID threading = nullptr;
  dJointGroupID contact_group = nullptr;
  dGeomID plane = nullptr;
  std::vector<detail::BodySlot> bodies;
  std::vector<detail::GeomSlot> geoms;
  std::vector<dJointID> joints;  // joint i attaches bodies[i + 1] (child) to its parent
  std::unordered_map<std::string, int> joint_index;
  std::unordered_map<std::string, detail::LinkPlace> links;
  Eigen::VectorXd tau;
  std::vector<detail::PulseSlot> pulses;
  std::vector<detail::HoleSlot> holes;
  long step_index = 0;

  // Per-step buffers, sized at construction.
  std::vector<dContact> contacts;
  std::vector<dJointFeedback> feedback;
  std::vector<int> contact_geom;  // geom slot of each contact
  std::vector<Eigen::Vector3d> body_position_before;
  std::vector<dJointFeedback> joint_feedback;       // one per joint, set once
  std::vector<Eigen::Vector3d> joint_anchor_before;  // hinge anchor (world) at the start of the step
  std::vector<Eigen::Vector3d> joint_axis_before;    // joint axis (world) at the start of the step
  std::vector<JointWrench> joint_wrench;
  std::vector<char> link_touching;  // per geom: its link has raised its Fall event already
  std::vector<FootContact> feet;
  std::vector<SimEvent> events;
  bool fallen = false;
  bool diverged = false;

  // Static obstacles: their ODE geometries and descriptions, and per robot geometry whether its link has
  // touched one already.
  std::vector<dGeomID> obstacle_geoms;
  std::vector<SimGeometry> obstacles;
  std::vector<char> link_touching_obstacle;

  // Forward-kinematics workspace: link frame pose, angular velocity and origin velocity of each body.
  std::vector<Eigen::Isometry3d> fk_pose;
  std::vector<Eigen::Vector3d> fk_omega;
  std::vector<Eigen::Vector3d> fk_velocity;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl();

  int nj() const { return static_cast<int>(tree.joint_names.size()); }
  bool floating() const { return !settings.fixed_base; }
  int jointOffsetQ() const { return floating() ? 7 : 0; }
  int jointOffsetV() const { return floating() ? 6 : 0; }

  void build();
  void forwardKinematics(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v);
  void step();
  /// Whether a hole of `holes` under body `body` is open at step `step`.
  bool groundOpen(int body, long step) const;
  /// Contacts of every robot geometry with every obstacle, from contacts[first]; returns how many.
  int obstacleContacts(int first, double t);
  /// Makes contact joints of contacts[first .. first + count) (filled by dCollide for geometry `geom`) between
  /// its body and the static world, with the soft contact law of the settings (ERP/CFM from kp, kd and h).
  void attachContacts(std::size_t geom, int first, int count);
  /// Throws std::runtime_error (and marks the world diverged) if a body moves absurdly fast or is not finite.
  void checkDivergence(double t);
};

}  // namespace stride::sim
