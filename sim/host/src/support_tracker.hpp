#pragma once
// The feet on the ground each cycle: steps (touch-downs after a flight), the support polygon and its centre,
// whether the CoP stays inside it, and where each foot last stood (drift, recovery).
#include "support.hpp"

#include <stride/model/data.hpp>

#include <Eigen/Core>

#include <array>
#include <vector>

namespace stride::sim::detail {

/// A foot that touched down in this cycle.
struct Touchdown {
  std::size_t foot = 0;                          ///< index into the scenario's feet
  Eigen::Vector2d at = Eigen::Vector2d::Zero();  ///< sole frame origin [m, world]
};

class SupportTracker {
 public:
  /// A touch-down after at least this long in the air is a step [s].
  static constexpr double kStepMinAirTime = 0.05;
  /// A CoP on the support boundary within this distance counts as inside [m].
  static constexpr double kCopMargin = 1e-3;

  /// `soles` in the order of `feet`; `period` the control period [s].
  SupportTracker(std::vector<SoleRectangle> soles, std::vector<FrameIndex> feet, double period);

  /// Cycle `k`: the feet's placements in `data`, their contact flags, the CoP to check (NaN: none). At
  /// k = 0 every foot counts as standing.
  void cycle(long k, const Data& data, const std::vector<bool>& contact, const Eigen::Vector2d& cop);

  const std::vector<Touchdown>& touchdowns() const { return touchdowns_; }  ///< this cycle's
  /// Mean of the origins of the feet in contact [m] (NaN: none in contact).
  const Eigen::Vector2d& center() const { return center_; }
  /// Convex hull of both soles, each where it last stood (counter-clockwise; `hull` overwritten).
  void stoodHull(std::vector<Eigen::Vector2d>& hull);

  int steps() const { return static_cast<int>(footsteps_.size()); }
  /// Every step: x, y [m], yaw [rad], foot index.
  const std::vector<std::array<double, 4>>& footsteps() const { return footsteps_; }
  /// Share of the cycles (after the first, with a CoP and known soles) with the CoP inside the support; −1: none.
  double copInsideRatio() const;
  /// Distance between the mid-points of the feet where each last stood, at the start and now [m].
  double feetDrift() const;
  const std::vector<SoleRectangle>& soles() const { return soles_; }

 private:
  std::vector<SoleRectangle> soles_;
  std::vector<FrameIndex> feet_;
  double period_;
  std::vector<double> air_time_;
  std::vector<bool> was_in_contact_;
  std::vector<Eigen::Vector2d> last_contact_;
  std::vector<std::vector<Eigen::Vector2d>> stood_;  // per foot: sole corners where it last stood
  std::vector<Eigen::Vector2d> corners_, hull_, stood_corners_;
  std::vector<Touchdown> touchdowns_;
  std::vector<std::array<double, 4>> footsteps_;
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero(), feet_start_ = Eigen::Vector2d::Zero();
  long cop_cycles_ = 0, cop_inside_ = 0;
};

}  // namespace stride::sim::detail
