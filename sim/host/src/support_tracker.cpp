#include "support_tracker.hpp"

#include <cmath>
#include <limits>

namespace stride::sim::detail {

SupportTracker::SupportTracker(std::vector<SoleRectangle> soles, std::vector<FrameIndex> feet, double period)
    : soles_(std::move(soles)), feet_(std::move(feet)), period_(period), air_time_(feet_.size(), 0.0),
      was_in_contact_(feet_.size(), true), last_contact_(feet_.size(), Eigen::Vector2d::Zero()), stood_(feet_.size()) {
  touchdowns_.reserve(feet_.size());
}

void SupportTracker::cycle(long k, const Data& data, const std::vector<bool>& contact, const Eigen::Vector2d& cop) {
  corners_.clear();
  touchdowns_.clear();
  center_.setZero();
  int in_contact = 0;
  for (std::size_t i = 0; i < feet_.size(); ++i) {
    const Eigen::Matrix3d& R = data.frame_rotation[feet_[i]];
    const Eigen::Vector3d& p = data.frame_translation[feet_[i]];
    if (k > 0 && contact[i]) {
      if (!was_in_contact_[i] && air_time_[i] >= kStepMinAirTime) {
        touchdowns_.push_back({i, p.head<2>()});
        footsteps_.push_back({p.x(), p.y(), std::atan2(R(1, 0), R(0, 0)), static_cast<double>(i)});
      }
      air_time_[i] = 0;
    } else if (k > 0) {
      air_time_[i] += period_;
    }
    if (k > 0) was_in_contact_[i] = contact[i];
    if (k > 0 && !contact[i]) continue;
    last_contact_[i] = p.head<2>();
    center_ += p.head<2>();
    ++in_contact;
    stood_[i].clear();
    if (!soles_[i].known) continue;
    for (double x : {soles_[i].x_min, soles_[i].x_max})
      for (double y : {soles_[i].y_min, soles_[i].y_max}) {
        corners_.push_back((p + R * Eigen::Vector3d(x, y, 0)).head<2>());
        stood_[i].push_back(corners_.back());
      }
  }
  if (k == 0) {
    for (const auto& c : last_contact_) feet_start_ += c;
    feet_start_ /= static_cast<double>(feet_.size());
  }
  if (in_contact) center_ /= in_contact;
  else center_.setConstant(std::numeric_limits<double>::quiet_NaN());
  if (k > 0 && cop.allFinite() && !corners_.empty()) {
    convexHull(corners_, hull_);
    ++cop_cycles_;
    if (insideConvex(hull_, cop, kCopMargin)) ++cop_inside_;
  }
}

void SupportTracker::stoodHull(std::vector<Eigen::Vector2d>& hull) {
  stood_corners_.clear();
  for (const auto& c : stood_) stood_corners_.insert(stood_corners_.end(), c.begin(), c.end());
  hull.clear();
  if (!stood_corners_.empty()) convexHull(stood_corners_, hull);
}

double SupportTracker::copInsideRatio() const {
  return cop_cycles_ > 0 ? static_cast<double>(cop_inside_) / static_cast<double>(cop_cycles_) : -1.0;
}

double SupportTracker::feetDrift() const {
  // Where each foot last stood (a foot in the air counts where it took off): independent of the phase the
  // run ends in.
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  for (const auto& c : last_contact_) end += c;
  end /= static_cast<double>(std::max<std::size_t>(feet_.size(), 1));
  return (end - feet_start_).norm();
}

}  // namespace stride::sim::detail
