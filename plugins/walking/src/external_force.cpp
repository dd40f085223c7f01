#include "stride/walking/external_force.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::walking {

ExternalForceObserver::ExternalForceObserver(ExternalForceObserverParameters parameters) : p_(parameters) {
  if (!(p_.filter > 0.0))
    throw std::invalid_argument("ExternalForceObserver: 'filter' must be > 0 s, got " + std::to_string(p_.filter));
  if (!(p_.threshold >= 0.0))
    throw std::invalid_argument("ExternalForceObserver: 'threshold' must be >= 0 m/s^2, got " +
                                std::to_string(p_.threshold));
}

void ExternalForceObserver::reset() {
  has_previous_ = false;
  previous_raw_.setZero();
  filtered_.setZero();
  estimate_.setZero();
}

void ExternalForceObserver::update(double dt, const Eigen::Vector2d& com_velocity,
                                   const Eigen::Vector2d& commanded_acceleration) {
  if (!com_velocity.allFinite() || !commanded_acceleration.allFinite() || !std::isfinite(dt)) {
    reset();
    return;
  }
  if (has_previous_ && dt > 0.0) {
    const Eigen::Vector2d raw = (com_velocity - previous_velocity_) / dt - commanded_acceleration;
    Eigen::Vector2d persistent;
    for (int a = 0; a < 2; ++a)
      persistent(a) = raw(a) * previous_raw_(a) <= 0.0 ? 0.0
                      : (std::abs(raw(a)) < std::abs(previous_raw_(a)) ? raw(a) : previous_raw_(a));
    previous_raw_ = raw;
    filtered_ += dt / (p_.filter + dt) * (persistent - filtered_);
    const double norm = filtered_.norm();
    estimate_ = norm > p_.threshold ? Eigen::Vector2d((1.0 - p_.threshold / norm) * filtered_)
                                    : Eigen::Vector2d::Zero();
  }
  previous_velocity_ = com_velocity;
  has_previous_ = true;
}

}  // namespace stride::walking
