/// \file
/// An estimate of the horizontal external force on the CoM (a push that lasts), from the motion the last
/// command did not produce.
///
/// The caller reads, each control period Δt, the acceleration per unit mass at the CoM that the command
/// does not explain — for a robot whose generalized velocity v should have changed by the commanded q̈:
///
///   a_raw,k = J_com^{xy}(q_k) ((v_k − v_{k−1}) / Δt − q̈_{k−1})                  [m/s²], world xy,
///
/// (zero on a perfect model without a push, whatever the motion) and the observer keeps what persists:
///
///   p_k = per axis the smaller in magnitude of a_raw,k and a_raw,k−1, 0 if their signs differ (persistence),
///   â_k = â_{k−1} + Δt / (τ_f + Δt) · (p_k − â_{k−1})                           (first-order filter),
///   a_k = â_k · max(0, 1 − a_min / |â_k|)                                       (soft threshold).
///
/// Only a force seen over two consecutive periods counts: an impulse (or a touchdown's impact) is a
/// velocity jump within one period, already in the measured state and over — read as a force, it would
/// make the preview expect it again. The filter smooths what remains; the threshold keeps the model's
/// error (on a stiff engine or a robot, q̈ is never exactly the commanded one) from reading as a force.
/// The estimate lags a step of force by one period plus ≈ τ_f.
#pragma once

#include <Eigen/Core>

namespace stride::walking {

/// Settings of ExternalForceObserver.
struct ExternalForceObserverParameters {
  double filter = 0.01;    ///< τ_f [s], > 0
  double threshold = 0.2;  ///< a_min [m/s²], ≥ 0
};

/// One estimate per control cycle. No allocation.
class ExternalForceObserver {
 public:
  /// Throws std::invalid_argument unless filter > 0 and threshold ≥ 0.
  explicit ExternalForceObserver(ExternalForceObserverParameters parameters = {});

  /// Feeds this period's reading a_raw,k (xy, world) [m/s²] and its length Δt [s] (> 0). Non-finite input
  /// (or Δt ≤ 0) resets the observer (estimate 0).
  void update(double dt, const Eigen::Vector2d& unexplained_acceleration);
  /// a_k, the thresholded estimate [m/s²].
  const Eigen::Vector2d& estimate() const { return estimate_; }
  /// â_k, the filtered persistent acceleration before the threshold [m/s²].
  const Eigen::Vector2d& filtered() const { return filtered_; }
  void reset();
  /// New settings from the next update on (the state is kept). Throws as the constructor.
  void setParameters(ExternalForceObserverParameters parameters);

 private:
  ExternalForceObserverParameters p_;
  Eigen::Vector2d previous_raw_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d filtered_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d estimate_ = Eigen::Vector2d::Zero();
};

}  // namespace stride::walking
