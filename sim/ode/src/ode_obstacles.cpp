// Static obstacles of an OdeWorld: creation, contacts with the robot, and the robot's geometry as values.
#include "ode_convert.hpp"
#include "ode_world_impl.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

namespace stride::sim {

using detail::fromOde;

int OdeWorld::addObstacle(const SimGeometry& o) {
  Impl& w = *impl_;
  detail::prepareOdeThread();
  const Eigen::Vector3d& s = o.size;
  dGeomID id = nullptr;
  switch (o.kind) {
    case SimGeometry::Kind::Sphere:
      if (!(s.x() > 0)) throw std::invalid_argument("OdeWorld::addObstacle: sphere radius must be > 0");
      id = dCreateSphere(nullptr, s.x());
      break;
    case SimGeometry::Kind::Box:
      if (!(s.x() > 0 && s.y() > 0 && s.z() > 0)) throw std::invalid_argument("OdeWorld::addObstacle: box sizes must be > 0");
      id = dCreateBox(nullptr, s.x(), s.y(), s.z());
      break;
    case SimGeometry::Kind::Capsule:
      if (!(s.x() > 0 && s.y() >= 0)) throw std::invalid_argument("OdeWorld::addObstacle: capsule needs radius > 0, length >= 0");
      id = dCreateCapsule(nullptr, s.x(), s.y());
      break;
    case SimGeometry::Kind::Cylinder:
      throw std::invalid_argument("OdeWorld::addObstacle: cylinders are not supported as obstacles (use a capsule or a box)");
  }
  const Eigen::Vector3d& x = o.pose.translation();
  dGeomSetPosition(id, x.x(), x.y(), x.z());
  dQuaternion quat;
  detail::quaternionToOde(Eigen::Quaterniond(o.pose.linear()), quat);
  dGeomSetQuaternion(id, quat);
  w.obstacle_geoms.push_back(id);
  w.obstacles.push_back(o);
  w.obstacles.back().link.clear();
  // Room for the contacts with every dynamic robot geometry, sized now (never during a step).
  std::size_t extra = 0;
  for (const auto& g : w.geoms)
    if (w.bodies[static_cast<std::size_t>(g.body)].id) extra += static_cast<std::size_t>(g.max_contacts);
  const std::size_t capacity = w.contacts.size() + extra;
  w.contacts.resize(capacity);
  w.feedback.resize(capacity);
  w.contact_geom.resize(capacity);
  return static_cast<int>(w.obstacles.size()) - 1;
}

const std::vector<SimGeometry>& OdeWorld::obstacles() const { return impl_->obstacles; }

int OdeWorld::Impl::obstacleContacts(int first, double t) {
  if (obstacle_geoms.empty()) return 0;
  int n = first;
  for (dGeomID obstacle : obstacle_geoms) {
    for (std::size_t gi = 0; gi < geoms.size(); ++gi) {
      detail::GeomSlot& g = geoms[gi];
      const dBodyID body = bodies[static_cast<std::size_t>(g.body)].id;
      if (!body) continue;
      const int k = dCollide(g.id, obstacle, g.max_contacts, &contacts[static_cast<std::size_t>(n)].geom, sizeof(dContact));
      if (k > 0 && !link_touching_obstacle[gi]) {
        for (std::size_t o = 0; o < geoms.size(); ++o)
          if (geoms[o].link == g.link) link_touching_obstacle[o] = 1;
        events.push_back({SimEvent::Kind::ObstacleContact, t, g.link});
        spdlog::warn("t = {:.3f} s: link '{}' touches an obstacle", t, g.link);
      }
      attachContacts(gi, n, k);
      n += k;
    }
  }
  return n - first;
}

void OdeWorld::Impl::attachContacts(std::size_t geom, int first, int count) {
  const double h = settings.time_step, kp = settings.contact_stiffness, kd = settings.contact_damping;
  const dBodyID body = bodies[static_cast<std::size_t>(geoms[geom].body)].id;
  for (int i = first; i < first + count; ++i) {
    dContact& c = contacts[static_cast<std::size_t>(i)];
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = settings.friction;
    c.surface.soft_erp = h * kp / (h * kp + kd);
    c.surface.soft_cfm = 1.0 / (h * kp + kd);
    contact_geom[static_cast<std::size_t>(i)] = static_cast<int>(geom);
    dJointID joint = dJointCreateContact(world, contact_group, &c);
    dJointAttach(joint, body, nullptr);
    dJointSetFeedback(joint, &feedback[static_cast<std::size_t>(i)]);
  }
}

void OdeWorld::robotGeometry(std::vector<SimGeometry>& out) const {
  const Impl& w = *impl_;
  out.resize(w.geoms.size());
  for (std::size_t i = 0; i < w.geoms.size(); ++i) {
    const detail::GeomSlot& g = w.geoms[i];
    SimGeometry& o = out[i];
    o.kind = g.kind;
    o.size = g.size;
    if (o.link != g.link) o.link = g.link;
    o.contact_point = g.contact;
    const dReal* p = dGeomGetPosition(g.id);
    o.pose.translation() = fromOde(p);
    o.pose.linear() = detail::rotationFromOde(dGeomGetRotation(g.id));
  }
}

}  // namespace stride::sim
