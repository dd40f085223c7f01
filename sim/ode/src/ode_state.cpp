// State conversion between the project's generalized coordinates and the ODE bodies (docs/sim.md).

#include "ode_convert.hpp"
#include "ode_world_impl.hpp"

#include <stdexcept>
#include <string>

namespace stride::sim {
namespace {

using detail::fromOde;

void checkSize(const char* what, Eigen::Index got, int expected) {
  if (got != expected)
    throw std::invalid_argument(std::string("OdeWorld: ") + what + " has size " + std::to_string(got) +
                                ", expected " + std::to_string(expected));
}

/// Rate of a slider: a · (v₁ − v₂ − ω₂ × (x₁ − x₂)), body 1 the child. dJointGetSliderPositionRate omits the
/// ω₂ × (x₁ − x₂) term, so it is wrong whenever the parent body rotates.
double sliderRate(dJointID joint) {
  dVector3 axis;
  dJointGetSliderAxis(joint, axis);
  const dBodyID child = dJointGetBody(joint, 0), parent = dJointGetBody(joint, 1);
  Eigen::Vector3d rel = fromOde(dBodyGetLinearVel(child));
  if (parent)
    rel -= fromOde(dBodyGetLinearVel(parent)) +
           fromOde(dBodyGetAngularVel(parent)).cross(fromOde(dBodyGetPosition(child)) - fromOde(dBodyGetPosition(parent)));
  return fromOde(axis).dot(rel);
}

}  // namespace

void OdeWorld::Impl::forwardKinematics(const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& v) {
  if (floating()) {
    const Eigen::Quaterniond orientation = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized();
    fk_pose[0].linear() = orientation.toRotationMatrix();
    fk_pose[0].translation() = q.head<3>();
    fk_velocity[0] = v.head<3>();
    fk_omega[0] = v.segment<3>(3);
  } else {
    fk_pose[0].setIdentity();
    fk_velocity[0].setZero();
    fk_omega[0].setZero();
  }
  const int oq = jointOffsetQ(), ov = jointOffsetV();
  for (std::size_t b = 1; b < tree.bodies.size(); ++b) {
    const detail::BodySpec& spec = tree.bodies[b];
    const auto p = static_cast<std::size_t>(spec.parent);
    const int j = static_cast<int>(b) - 1;
    const Eigen::Isometry3d joint_frame = fk_pose[p] * spec.joint_pose;
    const Eigen::Vector3d axis = joint_frame.linear() * spec.axis;
    if (spec.joint == detail::JointKind::Revolute) {
      fk_pose[b] = joint_frame * Eigen::AngleAxisd(q[oq + j], spec.axis);
      fk_omega[b] = fk_omega[p] + axis * v[ov + j];
      fk_velocity[b] = fk_velocity[p] + fk_omega[p].cross(fk_pose[b].translation() - fk_pose[p].translation());
    } else {
      fk_pose[b] = joint_frame * Eigen::Translation3d(spec.axis * q[oq + j]);
      fk_omega[b] = fk_omega[p];
      fk_velocity[b] = fk_velocity[p] + fk_omega[p].cross(fk_pose[b].translation() - fk_pose[p].translation()) +
                       axis * v[ov + j];
    }
  }
}

int OdeWorld::nq() const { return impl_->jointOffsetQ() + impl_->nj(); }
int OdeWorld::nv() const { return impl_->jointOffsetV() + impl_->nj(); }
int OdeWorld::nj() const { return impl_->nj(); }
bool OdeWorld::hasFloatingBase() const { return impl_->floating(); }
const std::vector<std::string>& OdeWorld::jointNames() const { return impl_->tree.joint_names; }
const std::string& OdeWorld::rootLink() const { return impl_->tree.root; }
const OdeSettings& OdeWorld::settings() const { return impl_->settings; }

int OdeWorld::jointIndex(const std::string& name) const {
  const auto it = impl_->joint_index.find(name);
  if (it == impl_->joint_index.end())
    throw std::out_of_range(impl_->tree.source + ": no joint named '" + name + "'");
  return it->second;
}

void OdeWorld::setState(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v) {
  checkSize("q", q.size(), nq());
  checkSize("v", v.size(), nv());
  if (!q.allFinite() || !v.allFinite()) throw std::invalid_argument("OdeWorld::setState: q or v is not finite");
  if (impl_->floating() && !(q.segment<4>(3).norm() > 1e-9))
    throw std::invalid_argument("OdeWorld::setState: the root quaternion q[3..6] is zero");
  Impl& w = *impl_;
  w.diverged = false;
  w.forwardKinematics(q, v);
  for (std::size_t b = 0; b < w.bodies.size(); ++b) {
    const detail::BodySlot& slot = w.bodies[b];
    if (!slot.id) continue;
    const Eigen::Vector3d lever = w.fk_pose[b].linear() * slot.com;
    const Eigen::Vector3d x = w.fk_pose[b].translation() + lever;
    const Eigen::Vector3d vc = w.fk_velocity[b] + w.fk_omega[b].cross(lever);
    dBodySetPosition(slot.id, x.x(), x.y(), x.z());
    // The root keeps the caller's quaternion (and its sign), so that getState returns it unchanged.
    const Eigen::Quaterniond orientation = (b == 0 && w.floating())
                                               ? Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized()
                                               : Eigen::Quaterniond(w.fk_pose[b].linear());
    dQuaternion quat;
    detail::quaternionToOde(orientation, quat);
    dBodySetQuaternion(slot.id, quat);
    dBodySetLinearVel(slot.id, vc.x(), vc.y(), vc.z());
    dBodySetAngularVel(slot.id, w.fk_omega[b].x(), w.fk_omega[b].y(), w.fk_omega[b].z());
  }
  for (auto& foot : w.feet) {
    const std::string link = foot.link;
    foot = FootContact{};
    foot.link = link;
  }
}

void OdeWorld::getState(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) const {
  checkSize("q", q.size(), nq());
  checkSize("v", v.size(), nv());
  const Impl& w = *impl_;
  if (w.floating()) {
    const detail::BodySlot& root = w.bodies[0];
    const Eigen::Matrix3d r = detail::rotationFromOde(dBodyGetRotation(root.id));
    const Eigen::Quaterniond orientation = detail::quaternionFromOde(dBodyGetQuaternion(root.id));
    const Eigen::Vector3d lever = r * root.com;
    const Eigen::Vector3d omega = fromOde(dBodyGetAngularVel(root.id));
    q.head<3>() = fromOde(dBodyGetPosition(root.id)) - lever;
    q.segment<4>(3) = orientation.coeffs();  // (x, y, z, w)
    v.head<3>() = fromOde(dBodyGetLinearVel(root.id)) - omega.cross(lever);
    v.segment<3>(3) = omega;
  }
  const int oq = w.jointOffsetQ(), ov = w.jointOffsetV();
  for (int j = 0; j < w.nj(); ++j) {
    const dJointID joint = w.joints[static_cast<std::size_t>(j)];
    if (dJointGetType(joint) == dJointTypeHinge) {
      q[oq + j] = dJointGetHingeAngle(joint);
      v[ov + j] = dJointGetHingeAngleRate(joint);
    } else {
      q[oq + j] = dJointGetSliderPosition(joint);
      v[ov + j] = sliderRate(joint);
    }
  }
}

double OdeWorld::totalMass() const {
  double m = 0.0;
  for (const auto& b : impl_->bodies) m += b.mass;
  return m;
}

Eigen::Vector3d OdeWorld::centerOfMass() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double m = 0.0;
  for (const auto& b : impl_->bodies) {
    if (!b.id) continue;
    sum += b.mass * fromOde(dBodyGetPosition(b.id));
    m += b.mass;
  }
  return sum / m;
}

Eigen::Vector3d OdeWorld::linearMomentum() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& b : impl_->bodies)
    if (b.id) sum += b.mass * fromOde(dBodyGetLinearVel(b.id));
  return sum;
}

Eigen::Isometry3d OdeWorld::linkPose(const std::string& link) const {
  const auto it = impl_->links.find(link);
  if (it == impl_->links.end()) throw std::out_of_range(impl_->tree.source + ": no link named '" + link + "'");
  const detail::BodySlot& slot = impl_->bodies[static_cast<std::size_t>(it->second.body)];
  Eigen::Isometry3d body_link = Eigen::Isometry3d::Identity();
  if (slot.id) {
    body_link.linear() = detail::rotationFromOde(dBodyGetRotation(slot.id));
    body_link.translation() = fromOde(dBodyGetPosition(slot.id)) - body_link.linear() * slot.com;
  }
  return body_link * it->second.pose;
}

}  // namespace stride::sim
