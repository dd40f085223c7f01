// Construction of the ODE world from the robot tree (docs/sim.md, "Building the world").

#include "ode_convert.hpp"
#include "ode_world_impl.hpp"

#include <spdlog/spdlog.h>

#include <Eigen/Eigenvalues>

#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace stride::sim {
namespace {

using detail::fromOde;
using detail::quaternionToOde;
using detail::rotationToOde;

/// ODE's messages (e.g. "LCP internal error" of an ill-conditioned step): the first 20, then every 1000th.
void logOdeMessage(int num, const char* msg, va_list ap) {
  static std::atomic<long> count{0};
  const long n = ++count;
  if (n > 20 && n % 1000 != 0) return;
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  spdlog::warn("ODE message {} (#{}): {}", num, n, text);
}

void logOdeError(int num, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg, ap);
  spdlog::critical("ODE error {} (ODE stops the process): {}", num, text);
}

/// dInitODE2 once per process, and the precision check on every world.
void initOde() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetMessageHandler(&logOdeMessage);
    dSetErrorHandler(&logOdeError);
    dSetDebugHandler(&logOdeError);
  });
  detail::prepareOdeThread();
  if (!dCheckConfiguration("ODE_double_precision"))
    throw std::runtime_error(
        "the ODE library in use is not built in double precision (dCheckConfiguration(\"ODE_double_precision\") "
        "is false); install a double-precision libode");
}

}  // namespace

namespace detail {

void prepareOdeThread() {
  thread_local bool prepared = false;
  if (prepared) return;
  if (!dAllocateODEDataForThread(dAllocateMaskAll))
    throw std::runtime_error("ODE could not allocate its per-thread data (dAllocateODEDataForThread)");
  prepared = true;
}

}  // namespace detail

namespace {

/// Contacts one geometry can produce against a plane (dCollide's N).
int maxContacts(detail::GeomKind kind) { return kind == detail::GeomKind::Sphere ? 1 : 8; }

}  // namespace

OdeWorld::Impl::~Impl() {
  for (auto& g : geoms)
    if (g.id) dGeomDestroy(g.id);
  for (dGeomID g : obstacle_geoms) dGeomDestroy(g);
  if (plane) dGeomDestroy(plane);
  if (contact_group) dJointGroupDestroy(contact_group);
  if (world) dWorldDestroy(world);  // also destroys the bodies and joints
  if (threading) dThreadingFreeImplementation(threading);
}

void OdeWorld::Impl::build() {
  const std::string& src = tree.source;
  const OdeSettings& s = settings;
  if (!(s.time_step > 0.0)) throw std::invalid_argument(src + ": OdeSettings.time_step must be positive");
  if (!(s.contact_stiffness > 0.0) || !(s.contact_damping >= 0.0))
    throw std::invalid_argument(src + ": OdeSettings.contact_stiffness must be > 0 and contact_damping >= 0");
  if (!(s.friction >= 0.0)) throw std::invalid_argument(src + ": OdeSettings.friction must be >= 0");

  world = dWorldCreate();
  // Its own threading implementation: ODE's default is one object for every world, and two worlds stepped on
  // two threads at once corrupt it (ODE aborts inside dWorldStep).
  threading = dThreadingAllocateSelfThreadedImplementation();
  if (!threading) throw std::runtime_error(src + ": ODE could not allocate a threading implementation");
  dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading), threading);
  dWorldSetGravity(world, s.gravity.x(), s.gravity.y(), s.gravity.z());
  dWorldSetERP(world, s.erp);
  dWorldSetCFM(world, s.cfm);
  dWorldSetAutoDisableFlag(world, 0);
  dWorldSetDamping(world, 0.0, 0.0);
  dWorldSetContactSurfaceLayer(world, s.contact_surface_layer);
  dWorldSetContactMaxCorrectingVel(world, s.max_correcting_velocity);
  contact_group = dJointGroupCreate(0);
  if (s.ground) plane = dCreatePlane(nullptr, 0.0, 0.0, 1.0, 0.0);

  const std::size_t nb = tree.bodies.size();
  bodies.assign(nb, {});
  fk_pose.assign(nb, Eigen::Isometry3d::Identity());
  fk_omega.assign(nb, Eigen::Vector3d::Zero());
  fk_velocity.assign(nb, Eigen::Vector3d::Zero());
  tau = Eigen::VectorXd::Zero(nj());

  // Zero pose: the root at the origin, every joint at 0.
  {
    const int nq = jointOffsetQ() + nj(), nv = jointOffsetV() + nj();
    Eigen::VectorXd q = Eigen::VectorXd::Zero(nq), v = Eigen::VectorXd::Zero(nv);
    if (floating()) q[6] = 1.0;
    forwardKinematics(q, v);
  }

  for (std::size_t b = 0; b < nb; ++b) {
    const detail::BodySpec& spec = tree.bodies[b];
    for (const auto& l : spec.links) links[l.name] = {static_cast<int>(b), l.pose};
    if (b == 0 && s.fixed_base) continue;  // welded to the world: no ODE body
    dMass total;
    dMassSetZero(&total);
    for (const auto& in : spec.inertials) {
      dMass m;
      dMassSetParameters(&m, in.mass, 0, 0, 0, in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz);
      dMatrix3 r;
      rotationToOde(in.pose.linear(), r);
      dMassRotate(&m, r);
      dMassTranslate(&m, in.pose.translation().x(), in.pose.translation().y(), in.pose.translation().z());
      dMassAdd(&total, &m);
    }
    const std::string what = "link '" + spec.link + "'" + (spec.joint_name.empty() ? "" : " (joint '" + spec.joint_name + "')");
    if (!(total.mass > 0.0))
      throw std::runtime_error(src + ": " + what +
                               " moves, but neither it nor a link welded to it has an <inertial> with a mass");
    const Eigen::Vector3d c = fromOde(total.c);
    dMassTranslate(&total, -c.x(), -c.y(), -c.z());
    if (!dMassCheck(&total))
      throw std::runtime_error(src + ": " + what +
                               ": the inertia about the centre of mass is not positive definite or breaks the "
                               "triangle inequality (check <inertia> of it and of the links welded to it)");
    Eigen::Matrix3d inertia;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) inertia(i, j) = total.I[4 * i + j];
    const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues().minCoeff();
    if (smallest < 1e-5)
      spdlog::warn("{}: {}: smallest principal inertia {:.3g} kg·m² < 1e-5 (poorly conditioned contact LCP)", src,
                   what, smallest);

    detail::BodySlot& slot = bodies[b];
    slot.mass = total.mass;
    slot.com = c;
    slot.id = dBodyCreate(world);
    dBodySetMass(slot.id, &total);
    dBodySetGyroscopicMode(slot.id, s.gyroscopic_mode ? 1 : 0);
    const Eigen::Vector3d x = fk_pose[b] * c;
    dBodySetPosition(slot.id, x.x(), x.y(), x.z());
    dQuaternion quat;
    quaternionToOde(Eigen::Quaterniond(fk_pose[b].linear()), quat);
    dBodySetQuaternion(slot.id, quat);
  }

  // Geometries: attached to their body with the offset from its centre of mass; those of a welded root are
  // static and never tested against the ground.
  std::size_t capacity = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    for (const auto& g : tree.bodies[b].geoms) {
      detail::GeomSlot slot;
      slot.body = static_cast<int>(b);
      slot.link = g.link;
      slot.contact = g.contact;
      slot.max_contacts = maxContacts(g.kind);
      slot.size = g.size;
      slot.kind = g.kind == detail::GeomKind::Sphere ? SimGeometry::Kind::Sphere
                  : g.kind == detail::GeomKind::Box  ? SimGeometry::Kind::Box
                                                     : SimGeometry::Kind::Cylinder;
      switch (g.kind) {
        case detail::GeomKind::Sphere: slot.id = dCreateSphere(nullptr, g.size.x()); break;
        case detail::GeomKind::Box: slot.id = dCreateBox(nullptr, g.size.x(), g.size.y(), g.size.z()); break;
        case detail::GeomKind::Cylinder: slot.id = dCreateCylinder(nullptr, g.size.x(), g.size.y()); break;
      }
      dQuaternion quat;
      if (bodies[b].id) {
        dGeomSetBody(slot.id, bodies[b].id);
        const Eigen::Vector3d offset = g.pose.translation() - bodies[b].com;
        dGeomSetOffsetPosition(slot.id, offset.x(), offset.y(), offset.z());
        quaternionToOde(Eigen::Quaterniond(g.pose.linear()), quat);
        dGeomSetOffsetQuaternion(slot.id, quat);
        capacity += static_cast<std::size_t>(slot.max_contacts);
      } else {
        const Eigen::Isometry3d world_pose = fk_pose[b] * g.pose;
        dGeomSetPosition(slot.id, world_pose.translation().x(), world_pose.translation().y(),
                         world_pose.translation().z());
        quaternionToOde(Eigen::Quaterniond(world_pose.linear()), quat);
        dGeomSetQuaternion(slot.id, quat);
      }
      if (g.contact && bodies[b].id && bodies[b].foot < 0) {
        bodies[b].foot = static_cast<int>(feet.size());
        FootContact fc;
        fc.link = tree.bodies[b].link;
        feet.push_back(fc);
      }
      geoms.push_back(slot);
    }
  }

  // Joints at the zero pose, child body first so that angle, rate and torque have the URDF sign.
  joints.reserve(static_cast<std::size_t>(nj()));
  for (std::size_t b = 1; b < nb; ++b) {
    const detail::BodySpec& spec = tree.bodies[b];
    const dBodyID child = bodies[b].id;
    const dBodyID parent = bodies[static_cast<std::size_t>(spec.parent)].id;  // nullptr = the world
    const Eigen::Vector3d anchor = fk_pose[b].translation();
    const Eigen::Vector3d axis = fk_pose[b].linear() * spec.axis;
    dJointID j = nullptr;
    if (spec.joint == detail::JointKind::Revolute) {
      j = dJointCreateHinge(world, nullptr);
      dJointAttach(j, child, parent);
      dJointSetHingeAnchor(j, anchor.x(), anchor.y(), anchor.z());
      dJointSetHingeAxis(j, axis.x(), axis.y(), axis.z());
    } else {
      j = dJointCreateSlider(world, nullptr);
      dJointAttach(j, child, parent);
      dJointSetSliderAxis(j, axis.x(), axis.y(), axis.z());
    }
    joint_index[spec.joint_name] = static_cast<int>(joints.size());
    joints.push_back(j);
  }

  contacts.resize(capacity);
  feedback.resize(capacity);
  contact_geom.resize(capacity);
  body_position_before.assign(nb, Eigen::Vector3d::Zero());
  joint_feedback.assign(joints.size(), dJointFeedback{});
  for (std::size_t j = 0; j < joints.size(); ++j) dJointSetFeedback(joints[j], &joint_feedback[j]);
  joint_anchor_before.assign(joints.size(), Eigen::Vector3d::Zero());
  joint_axis_before.assign(joints.size(), Eigen::Vector3d::Zero());
  joint_wrench.assign(joints.size(), JointWrench{});
  link_touching.assign(geoms.size(), 0);
  link_touching_obstacle.assign(geoms.size(), 0);
  events.reserve(64);

  double mass = 0.0;
  for (const auto& b : bodies) mass += b.mass;
  spdlog::info("{}: ODE world with {} bodies, {} joints, {} geometries ({} foot bodies), mass {:.3f} kg, h = {} s",
               src, s.fixed_base ? nb - 1 : nb, joints.size(), geoms.size(), feet.size(), mass, s.time_step);
}

OdeWorld::OdeWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OdeWorld::OdeWorld(OdeWorld&&) noexcept = default;
OdeWorld& OdeWorld::operator=(OdeWorld&&) noexcept = default;
OdeWorld::~OdeWorld() = default;

OdeWorld OdeWorld::fromUrdfString(const std::string& xml, const OdeSettings& settings, const std::string& source) {
  initOde();
  auto impl = std::make_unique<Impl>();
  impl->tree = detail::buildRobotTree(xml, source, settings.contact_geometry_tag);
  impl->settings = settings;
  impl->build();
  return OdeWorld(std::move(impl));
}

OdeWorld OdeWorld::fromUrdfFile(const std::string& path, const OdeSettings& settings) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the URDF file");
  std::stringstream text;
  text << in.rdbuf();
  return fromUrdfString(text.str(), settings, path);
}

}  // namespace stride::sim
