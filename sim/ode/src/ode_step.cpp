// One simulation step: torques, force pulses, ground contacts, dWorldStep, contact feedback.

#include "ode_convert.hpp"
#include "ode_world_impl.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace stride::sim {

using detail::fromOde;

namespace {

/// Speeds beyond which a body is taken as diverged [m/s, rad/s]: far past any robot, well before ODE
/// meets an overflow (which it answers by stopping the process).
constexpr double kDivergedSpeed = 1e4;

}  // namespace

void OdeWorld::Impl::checkDivergence(double t) {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (!bodies[b].id) continue;
    const Eigen::Vector3d v = fromOde(dBodyGetLinearVel(bodies[b].id)), w = fromOde(dBodyGetAngularVel(bodies[b].id));
    const Eigen::Vector3d x = fromOde(dBodyGetPosition(bodies[b].id));
    if (!(v.norm() < kDivergedSpeed) || !(w.norm() < kDivergedSpeed) || !x.allFinite()) {
      diverged = true;
      throw std::runtime_error(tree.source + ": the simulation diverged at t = " + std::to_string(t) + " s: body '" +
                               tree.bodies[b].link + "' moves at " + std::to_string(v.norm()) + " m/s, " +
                               std::to_string(w.norm()) +
                               " rad/s (check the controller's gains against the step size; setState resets)");
    }
  }
}

void OdeWorld::Impl::step() {
  const double h = settings.time_step;
  const double t = static_cast<double>(step_index) * h;
  detail::prepareOdeThread();
  if (diverged) throw std::runtime_error(tree.source + ": the simulation has diverged; call setState first");
  checkDivergence(t);

  // ODE clears the force accumulators after every step: the torques are applied anew each time.
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const double tj = tau[static_cast<Eigen::Index>(j)];
    if (dJointGetType(joints[j]) == dJointTypeHinge)
      dJointAddHingeTorque(joints[j], tj);
    else
      dJointAddSliderForce(joints[j], tj);
  }

  for (auto& p : pulses) {
    if (step_index < p.first_step || p.report.steps_applied >= p.report.steps_total) continue;
    const dBodyID body = bodies[static_cast<std::size_t>(p.body)].id;
    const Eigen::Vector3d& f = p.spec.force;
    if (p.spec.point) {
      dVector3 at;
      const Eigen::Vector3d rel = p.point_in_body_link - bodies[static_cast<std::size_t>(p.body)].com;
      dBodyGetRelPointPos(body, rel.x(), rel.y(), rel.z(), at);
      dBodyAddForceAtPos(body, f.x(), f.y(), f.z(), at[0], at[1], at[2]);
    } else {
      dBodyAddForce(body, f.x(), f.y(), f.z());
    }
    p.report.impulse += f * h;
    ++p.report.steps_applied;
  }

  // Ground contacts: every dynamic geometry against the plane.
  int n = 0;
  if (plane) {
    for (std::size_t gi = 0; gi < geoms.size(); ++gi) {
      detail::GeomSlot& g = geoms[gi];
      const dBodyID body = bodies[static_cast<std::size_t>(g.body)].id;
      if (!body || groundOpen(g.body, step_index)) continue;  // a hole under this body: no ground contact
      const int k = dCollide(g.id, plane, g.max_contacts, &contacts[static_cast<std::size_t>(n)].geom, sizeof(dContact));
      if (k > 0 && !g.contact && !link_touching[gi]) {
        // One event per link: the first time one of its geometries touches the ground.
        for (std::size_t o = 0; o < geoms.size(); ++o)
          if (geoms[o].link == g.link) link_touching[o] = 1;
        fallen = true;
        events.push_back({SimEvent::Kind::Fall, t, g.link});
        spdlog::warn("t = {:.3f} s: link '{}' touches the ground (fall)", t, g.link);
      }
      attachContacts(gi, n, k);
      n += k;
    }
  }
  const int ground_contacts = n;
  n += obstacleContacts(n, t);
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (bodies[b].id) body_position_before[b] = fromOde(dBodyGetPosition(bodies[b].id));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    dVector3 a;
    if (dJointGetType(joints[j]) == dJointTypeHinge) {
      dJointGetHingeAnchor(joints[j], a);
      joint_anchor_before[j] = fromOde(a);
      dJointGetHingeAxis(joints[j], a);
    } else {
      joint_anchor_before[j] = body_position_before[j + 1];
      dJointGetSliderAxis(joints[j], a);
    }
    joint_axis_before[j] = fromOde(a);
  }

  if (!dWorldStep(world, h)) spdlog::error("t = {:.3f} s: dWorldStep ran out of memory; the step was skipped", t);

  // Foot wrenches from the contact joints' feedback: force on body 1 (the foot) and its moment about the
  // foot's centre of mass before the step, moved to the world origin.
  for (auto& foot : feet) {
    foot.force.setZero();
    foot.moment.setZero();
    foot.cop.setZero();
    foot.points = 0;
    foot.in_contact = false;
  }
  for (int i = 0; i < ground_contacts; ++i) {
    const detail::GeomSlot& g = geoms[static_cast<std::size_t>(contact_geom[static_cast<std::size_t>(i)])];
    if (!g.contact) continue;
    const int fi = bodies[static_cast<std::size_t>(g.body)].foot;
    FootContact& foot = feet[static_cast<std::size_t>(fi)];
    const dJointFeedback& fb = feedback[static_cast<std::size_t>(i)];
    const Eigen::Vector3d f = fromOde(fb.f1);
    foot.force += f;
    foot.moment += fromOde(fb.t1) + body_position_before[static_cast<std::size_t>(g.body)].cross(f);
    ++foot.points;
  }
  // Joint wrenches: the constraint part from the feedback (force on body 1 = the child, torque about its
  // CoM) plus the joint's own torque, moved to the anchor.
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const dJointFeedback& fb = joint_feedback[j];
    const double tj = tau[static_cast<Eigen::Index>(j)];
    const bool hinge = dJointGetType(joints[j]) == dJointTypeHinge;
    JointWrench& jw = joint_wrench[j];
    jw.point = joint_anchor_before[j];
    jw.force = fromOde(fb.f1) + (hinge ? Eigen::Vector3d::Zero() : Eigen::Vector3d(tj * joint_axis_before[j]));
    const Eigen::Vector3d moment_com = fromOde(fb.t1) + (hinge ? Eigen::Vector3d(tj * joint_axis_before[j]) : Eigen::Vector3d::Zero());
    jw.moment = moment_com + (body_position_before[j + 1] - jw.point).cross(jw.force);
  }
  for (auto& foot : feet) {
    foot.in_contact = foot.force.z() > 1e-6;
    if (foot.in_contact) foot.cop = Eigen::Vector3d(-foot.moment.y() / foot.force.z(), foot.moment.x() / foot.force.z(), 0.0);
  }
  dJointGroupEmpty(contact_group);
  ++step_index;
}

void OdeWorld::step() { impl_->step(); }

void OdeWorld::applyTorques(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  if (tau.size() != nj())
    throw std::invalid_argument("OdeWorld::applyTorques: tau has size " + std::to_string(tau.size()) +
                                ", expected nj = " + std::to_string(nj()));
  if (!tau.allFinite()) throw std::invalid_argument("OdeWorld::applyTorques: tau is not finite");
  impl_->tau = tau;
}

const Eigen::VectorXd& OdeWorld::torques() const { return impl_->tau; }

int OdeWorld::addForcePulse(const ForcePulse& pulse) {
  Impl& w = *impl_;
  const auto it = w.links.find(pulse.link);
  if (it == w.links.end())
    throw std::invalid_argument(w.tree.source + ": force pulse on unknown link '" + pulse.link + "'");
  const int body = it->second.body;
  if (!w.bodies[static_cast<std::size_t>(body)].id)
    throw std::invalid_argument(w.tree.source + ": force pulse on link '" + pulse.link + "', which is welded to the world");
  const double h = w.settings.time_step;
  const long steps = std::lround(pulse.duration / h);
  if (steps < 1 || !pulse.force.allFinite() || !(pulse.start_time >= 0.0))
    throw std::invalid_argument(w.tree.source + ": force pulse on '" + pulse.link +
                                "': needs a finite force, start_time >= 0 and a duration of at least one step (" +
                                std::to_string(h) + " s)");
  detail::PulseSlot slot;
  slot.spec = pulse;
  slot.body = body;
  if (pulse.point) slot.point_in_body_link = it->second.pose * *pulse.point;
  slot.first_step = std::lround(pulse.start_time / h);
  slot.report.steps_total = static_cast<int>(steps);
  w.pulses.push_back(slot);
  return static_cast<int>(w.pulses.size()) - 1;
}

bool OdeWorld::Impl::groundOpen(int body, long step) const {
  for (const auto& h : holes)
    if (h.body == body && step >= h.first_step && step < h.end_step) return true;
  return false;
}

int OdeWorld::addGroundHole(const GroundHole& hole) {
  Impl& w = *impl_;
  const auto it = w.links.find(hole.link);
  if (it == w.links.end()) throw std::invalid_argument(w.tree.source + ": ground hole under unknown link '" + hole.link + "'");
  const int body = it->second.body;
  if (!w.bodies[static_cast<std::size_t>(body)].id)
    throw std::invalid_argument(w.tree.source + ": ground hole under link '" + hole.link + "', which is welded to the world");
  bool has_geometry = false;
  for (const auto& g : w.geoms) has_geometry = has_geometry || g.body == body;
  if (!has_geometry)
    throw std::invalid_argument(w.tree.source + ": ground hole under link '" + hole.link +
                                "', whose body has no collision geometry (nothing touches the ground)");
  if (!(hole.start_time >= 0.0) || !(hole.duration > 0.0))
    throw std::invalid_argument(w.tree.source + ": ground hole under '" + hole.link +
                                "': needs start_time >= 0 and a duration > 0 s");
  const double h = w.settings.time_step;
  detail::HoleSlot slot;
  slot.body = body;
  slot.first_step = std::lround(hole.start_time / h);
  slot.end_step = std::isinf(hole.duration) ? std::numeric_limits<long>::max()
                                            : slot.first_step + std::max(1L, std::lround(hole.duration / h));
  w.holes.push_back(slot);
  return static_cast<int>(w.holes.size()) - 1;
}

bool OdeWorld::groundOpenUnder(const std::string& link) const {
  const auto it = impl_->links.find(link);
  if (it == impl_->links.end()) throw std::out_of_range("OdeWorld::groundOpenUnder: unknown link '" + link + "'");
  return impl_->groundOpen(it->second.body, impl_->step_index);
}

const PulseReport& OdeWorld::pulseReport(int id) const {
  if (id < 0 || id >= static_cast<int>(impl_->pulses.size()))
    throw std::out_of_range("OdeWorld::pulseReport: no pulse with id " + std::to_string(id));
  return impl_->pulses[static_cast<std::size_t>(id)].report;
}

double OdeWorld::time() const { return static_cast<double>(impl_->step_index) * impl_->settings.time_step; }
void OdeWorld::setTime(double t) { impl_->step_index = std::lround(t / impl_->settings.time_step); }
const std::vector<FootContact>& OdeWorld::footContacts() const { return impl_->feet; }
const JointWrench& OdeWorld::jointWrench(int j) const {
  if (j < 0 || j >= nj()) throw std::out_of_range("OdeWorld::jointWrench: no joint " + std::to_string(j));
  return impl_->joint_wrench[static_cast<std::size_t>(j)];
}
const std::vector<SimEvent>& OdeWorld::events() const { return impl_->events; }
bool OdeWorld::fallen() const { return impl_->fallen; }

}  // namespace stride::sim
