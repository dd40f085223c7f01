#include "support.hpp"

#include <algorithm>
#include <limits>

namespace stride::sim::detail {

std::vector<SoleRectangle> soleRectangles(const core::RobotDescription& description, const std::vector<std::string>& frames) {
  std::vector<SoleRectangle> soles(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    soles[i].frame = frames[i];
    if (const core::DescriptionSurface* s = description.surfaceOnFrame(frames[i]))
      soles[i] = {frames[i], s->x_min, s->x_max, s->y_min, s->y_max, true};
  }
  return soles;
}

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

void convexHull(std::vector<Eigen::Vector2d>& p, std::vector<Eigen::Vector2d>& hull) {
  // Andrew's monotone chain.
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  hull.assign(2 * p.size(), Eigen::Vector2d::Zero());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
}

bool insideConvex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p, double margin) {
  if (hull.size() < 3) return false;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    const Eigen::Vector2d e = b - a;
    // Signed distance of p to the edge line, positive inside (left of a counter-clockwise edge).
    const double d = (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x())) / e.norm();
    if (d < -margin) return false;
  }
  return true;
}

double distanceOutsideConvex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p) {
  if (hull.empty()) return std::numeric_limits<double>::infinity();
  if (hull.size() >= 3 && insideConvex(hull, p, 0.0)) return 0.0;
  // Outside (or a degenerate polygon): the nearest point lies on an edge.
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d e = hull[(i + 1) % hull.size()] - a;
    const double n2 = e.squaredNorm();
    const double s = n2 > 0 ? std::clamp((p - a).dot(e) / n2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + s * e - p).norm());
  }
  return best;
}

}  // namespace stride::sim::detail
