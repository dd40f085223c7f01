#pragma once
// The sensing and timing perturbations of a run (Perturbation::q_noise, v_noise, latency; docs/sim.md,
// "Perturbations"): what the controller reads, and when its commands reach the engine.
#include <stride/model/model.hpp>
#include <stride/sim/engine.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <deque>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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

/// The faults of the state the controller reads (RunOptions::faults), applied after the noise. Each fault's
/// start and end are reported once to the caller's `report(fault, joint name, starts)`.
class SensingFaults {
 public:
  /// Resolves each fault's joint; throws std::invalid_argument naming an unknown joint and the option.
  SensingFaults(std::vector<SensingFault> faults, const stride::Model& model, unsigned seed)
      : faults_(std::move(faults)), rng_(seed + 104729u) {
    for (const auto& f : faults_) {
      int j = f.joint.empty() ? 0 : -1;
      for (int i = 0; i < static_cast<int>(model.joints.size()) && j < 0; ++i)
        if (model.joints[static_cast<std::size_t>(i)].name == f.joint) j = i;
      if (j < 0 || model.nj == 0)
        throw std::invalid_argument("--fault " + std::string(toString(f.kind)) + ": the robot has no joint '" + f.joint + "'");
      qi_.push_back(model.nq - model.nj + j);
      vi_.push_back(model.nv - model.nj + j);
      names_.push_back(model.joints[static_cast<std::size_t>(j)].name);
    }
    held_.assign(faults_.size(), {0.0, 0.0});
    was_on_.assign(faults_.size(), false);
  }
  bool any() const { return !faults_.empty(); }
  /// (q, v) as read at t with every fault that is on.
  template <class Report>
  void apply(double t, Eigen::VectorXd& q, Eigen::VectorXd& v, Report&& report) {
    for (std::size_t i = 0; i < faults_.size(); ++i) {
      const SensingFault& f = faults_[i];
      const bool on = f.on(t);
      if (on != was_on_[i]) report(f, names_[i], on);
      if (on && !was_on_[i]) held_[i] = {q[qi_[i]], v[vi_[i]]};
      was_on_[i] = on;
      if (!on) continue;
      switch (f.kind) {
        case SensingFault::Kind::StateNan: q[qi_[i]] = std::numeric_limits<double>::quiet_NaN(); break;
        case SensingFault::Kind::StateInf: q[qi_[i]] = std::numeric_limits<double>::infinity(); break;
        case SensingFault::Kind::Stuck:
          q[qi_[i]] = held_[i].first;
          v[vi_[i]] = held_[i].second;
          break;
        case SensingFault::Kind::Noisy:
          q[qi_[i]] += f.q_std * gauss_(rng_);
          v[vi_[i]] += f.v_std * gauss_(rng_);
          break;
      }
    }
  }

 private:
  std::vector<SensingFault> faults_;
  std::vector<int> qi_, vi_;
  std::vector<std::string> names_;
  std::vector<std::pair<double, double>> held_;  // (q, v) when a stuck fault started
  std::vector<bool> was_on_;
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
