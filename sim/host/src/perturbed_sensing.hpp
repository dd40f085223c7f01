#pragma once
// The sensing and timing perturbations of a run (Perturbation::q_noise, v_noise, latency; docs/sim.md,
// "Perturbations"): what the controller reads, and when its commands reach the engine.
#include <stride/sim/engine.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <deque>
#include <random>
#include <utility>

namespace stride::sim::detail {

/// What the controller reads: the simulated state with the perturbation's Gaussian noise (the base
/// orientation turned by a random small rotation of the same std).
class Sensing {
 public:
  explicit Sensing(const Perturbation& p) : p_(p), rng_(p.seed + 7919u) {}
  /// (q_read, v_read) = (q, v) + noise; `floating_base`: q starts with [p; quaternion x, y, z, w].
  void read(const Eigen::VectorXd& q, const Eigen::VectorXd& v, bool floating_base, Eigen::VectorXd& q_read,
            Eigen::VectorXd& v_read) {
    q_read = q;
    v_read = v;
    if (p_.q_noise > 0) {
      const int first_joint = floating_base ? 7 : 0;
      for (int i = 0; i < (floating_base ? 3 : 0); ++i) q_read[i] += p_.q_noise * gauss_(rng_);
      for (int i = first_joint; i < q.size(); ++i) q_read[i] += p_.q_noise * gauss_(rng_);
      if (floating_base) {
        const Eigen::Vector3d w(gauss_(rng_), gauss_(rng_), gauss_(rng_));
        Eigen::Quaterniond r(q[6], q[3], q[4], q[5]);
        const double angle = p_.q_noise * w.norm();
        if (angle > 0) r = r * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized()));
        q_read.segment<4>(3) << r.x(), r.y(), r.z(), r.w();
      }
    }
    if (p_.v_noise > 0)
      for (int i = 0; i < v.size(); ++i) v_read[i] += p_.v_noise * gauss_(rng_);
  }

 private:
  Perturbation p_;
  std::mt19937 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
};

/// Commands applied `latency` control periods after they were computed (before the first is due, the first).
class CommandDelay {
 public:
  explicit CommandDelay(int latency) : latency_(static_cast<std::size_t>(latency)) {}
  /// Queues this cycle's command and replaces it by the one to apply now.
  void apply(Eigen::VectorXd& qdd, Eigen::VectorXd& tau) {
    if (latency_ == 0) return;
    queue_.emplace_back(qdd, tau);
    qdd = queue_.front().first;
    tau = queue_.front().second;
    if (queue_.size() > latency_) queue_.pop_front();
  }

 private:
  std::size_t latency_;
  std::deque<std::pair<Eigen::VectorXd, Eigen::VectorXd>> queue_;
};

}  // namespace stride::sim::detail
