/// \file
/// An estimate of the horizontal external force on the CoM (a push that lasts), from the momentum the
/// controller commanded against the one measured.
///
/// The contacts give the CoM the acceleration c̈ᶜ the last cycle commanded (the preview's c̈₀, eq. 15);
/// whatever else changed the measured CoM velocity over the period Δt is an external force per unit mass:
///
///   a_raw,k = (ċ_k − ċ_{k−1}) / Δt − c̈ᶜ_{k−1}                                  [m/s²], world xy,
///   p_k = per axis the smaller in magnitude of a_raw,k and a_raw,k−1, 0 if their signs differ (persistence),
///   â_k = â_{k−1} + Δt / (τ_f + Δt) · (p_k − â_{k−1})                           (first-order filter),
///   a_k = â_k · max(0, 1 − a_min / |â_k|)                                       (soft threshold).
///
/// Only a force seen over two consecutive periods counts: an impulse (or a touchdown's impact) is a
/// velocity jump within one period, already in the measured state and over — read as a force, it would
/// make the preview expect it again. The filter smooths what remains; the threshold keeps the tracking
/// error of the whole body (c̈ is never exactly the commanded one on a stiff engine or a robot) from
/// reading as a force. The estimate lags a step of force by one period plus ≈ τ_f.
#pragma once

#include <Eigen/Core>

namespace stride::walking {

/// Settings of ExternalForceObserver.
struct ExternalForceObserverParameters {
  double filter = 0.01;    ///< τ_f [s], > 0
  double threshold = 0.5;  ///< a_min [m/s²], ≥ 0
};

/// One estimate per control cycle. No allocation.
class ExternalForceObserver {
 public:
  /// Throws std::invalid_argument unless filter > 0 and threshold ≥ 0.
  explicit ExternalForceObserver(ExternalForceObserverParameters parameters = {});

  /// Feeds this cycle's measured CoM velocity ċ_k (xy, world) [m/s], the time since the previous cycle
  /// Δt [s] and the acceleration the previous cycle commanded c̈ᶜ_{k−1} [m/s²]. The first call (or one
  /// with Δt ≤ 0, or after reset) only records ċ. Non-finite input resets the observer (estimate 0).
  void update(double dt, const Eigen::Vector2d& com_velocity, const Eigen::Vector2d& commanded_acceleration);
  /// a_k, the thresholded estimate [m/s²].
  const Eigen::Vector2d& estimate() const { return estimate_; }
  /// â_k, the filtered persistent acceleration before the threshold [m/s²].
  const Eigen::Vector2d& filtered() const { return filtered_; }
  void reset();

 private:
  ExternalForceObserverParameters p_;
  bool has_previous_ = false;
  Eigen::Vector2d previous_velocity_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d previous_raw_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d filtered_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d estimate_ = Eigen::Vector2d::Zero();
};

}  // namespace stride::walking
