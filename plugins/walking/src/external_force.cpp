#include "stride/walking/external_force.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::walking {

ExternalForceObserver::ExternalForceObserver(ExternalForceObserverParameters parameters) {
  setParameters(parameters);
}

void ExternalForceObserver::setParameters(ExternalForceObserverParameters parameters) {
  if (!(parameters.filter > 0.0))
    throw std::invalid_argument("ExternalForceObserver: 'filter' must be > 0 s, got " +
                                std::to_string(parameters.filter));
  if (!(parameters.threshold >= 0.0))
    throw std::invalid_argument("ExternalForceObserver: 'threshold' must be >= 0 m/s^2, got " +
                                std::to_string(parameters.threshold));
  p_ = parameters;
}

void ExternalForceObserver::reset() {
  previous_raw_.setZero();
  filtered_.setZero();
  estimate_.setZero();
}

void ExternalForceObserver::update(double dt, const Eigen::Vector2d& raw) {
  if (!raw.allFinite() || !std::isfinite(dt) || !(dt > 0.0)) {
    reset();
    return;
  }
  Eigen::Vector2d persistent;
  for (int a = 0; a < 2; ++a)
    persistent(a) = raw(a) * previous_raw_(a) <= 0.0 ? 0.0
                    : (std::abs(raw(a)) < std::abs(previous_raw_(a)) ? raw(a) : previous_raw_(a));
  previous_raw_ = raw;
  filtered_ += dt / (p_.filter + dt) * (persistent - filtered_);
  const double norm = filtered_.norm();
  estimate_ = norm > p_.threshold ? Eigen::Vector2d((1.0 - p_.threshold / norm) * filtered_) : Eigen::Vector2d::Zero();
}

}  // namespace stride::walking
