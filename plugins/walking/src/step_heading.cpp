#include "stride/walking/step_heading.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::walking {

double wrapAngle(double x) {
  x = std::remainder(x, 2.0 * M_PI);  // [−π, π]
  return x <= -M_PI ? x + 2.0 * M_PI : x;
}

void stepHeadings(const PreviewHorizon& h, double support_yaw, double reference_yaw, double max_turn,
                  bool first_frozen, double frozen_yaw, StepYaws& yaws) {
  if (!(max_turn >= 0.0))
    throw std::invalid_argument("stepHeadings: max_turn must be >= 0, got " + std::to_string(max_turn));
  if (h.steps > yaws.MaxRowsAtCompileTime)
    throw std::invalid_argument("stepHeadings: K = " + std::to_string(h.steps) + " footsteps, at most 8");
  yaws.resize(h.steps);
  double previous = support_yaw;
  for (int j = 1; j <= h.steps; ++j) {
    double yaw;
    if (h.step_on_ground[static_cast<std::size_t>(j - 1)]) yaw = support_yaw;
    else if (j == 1 && first_frozen) yaw = frozen_yaw;
    else yaw = previous + std::clamp(wrapAngle(reference_yaw - previous), -max_turn, max_turn);
    yaws(j - 1) = yaw;
    previous = yaw;
  }
}

}  // namespace stride::walking
