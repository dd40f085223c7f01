#include "stride/wholebody/contact_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stride::wholebody {

double soleCornerSpeed(const Vector6& twist, const Matrix3& rotation, const ContactParameters& rectangle) {
  const Vector3 v = twist.head<3>(), w = twist.tail<3>();
  double fastest = 0.0;
  for (const double x : {rectangle.x_min, rectangle.x_max})
    for (const double y : {rectangle.y_min, rectangle.y_max}) {
      const double speed = (v + w.cross(rotation * Vector3(x, y, 0.0))).norm();
      if (!std::isfinite(speed)) return speed;
      fastest = std::max(fastest, speed);
    }
  return fastest;
}

int movingSupportCycles(int previous, bool in_support, double corner_speed, const MissingContactParameters& parameters) {
  if (!in_support) return 0;
  const bool moving = !(corner_speed <= parameters.speed);  // NaN: moving
  if (!moving) return 0;
  return previous < std::numeric_limits<int>::max() ? previous + 1 : previous;
}

}  // namespace stride::wholebody
