// Text form of shapes (see shape_text.hpp).
#include <stride/geometry/shape_text.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace stride::geometry {

std::vector<std::string> splitList(std::string_view text, std::string_view separators) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (separators.find(c) != std::string_view::npos) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

namespace {

std::vector<std::string> splitEntries(std::string_view text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == ';' || c == '\n') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::vector<std::string> splitWords(const std::string& entry) { return splitList(entry, " \t,\r"); }

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

std::vector<NamedShape> parseShapes(std::string_view text, bool with_link) {
  std::vector<NamedShape> shapes;
  int index = 0;
  for (const std::string& raw : splitEntries(text)) {
    std::vector<std::string> words = splitWords(raw);
    if (words.empty()) continue;
    ++index;
    const std::string entry = trimmed(raw);
    auto fail = [&](const std::string& what) -> std::invalid_argument {
      return std::invalid_argument("entry " + std::to_string(index) + " ('" + entry + "'): " + what);
    };
    NamedShape out;
    out.text = entry;
    std::size_t w = 0;
    if (with_link) {
      out.link = words[w++];
      if (w >= words.size()) throw fail("expected '<link> sphere|capsule|box <numbers>'");
    }
    const std::string kind = words[w++];
    std::vector<double> x;
    for (; w < words.size(); ++w) {
      double v = 0.0;
      const std::string& s = words[w];
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v))
        throw fail("'" + s + "' is not a finite number");
      x.push_back(v);
    }
    auto need = [&](std::size_t n, const char* form) {
      if (x.size() != n)
        throw fail(kind + " needs " + std::to_string(n) + " numbers (" + form + "), got " + std::to_string(x.size()));
    };
    if (kind == "sphere") {
      need(4, "cx cy cz r");
      if (!(x[3] > 0.0)) throw fail("sphere radius must be > 0");
      out.shape.kind = ShapeKind::Sphere;
      out.shape.sphere = {Eigen::Vector3d(x[0], x[1], x[2]), x[3]};
    } else if (kind == "capsule") {
      need(7, "ax ay az bx by bz r");
      if (!(x[6] >= 0.0)) throw fail("capsule radius must be >= 0");
      out.shape.kind = ShapeKind::Capsule;
      out.shape.capsule = {Eigen::Vector3d(x[0], x[1], x[2]), Eigen::Vector3d(x[3], x[4], x[5]), x[6]};
    } else if (kind == "box") {
      need(9, "cx cy cz roll pitch yaw sx sy sz");
      if (!(x[6] > 0.0 && x[7] > 0.0 && x[8] > 0.0)) throw fail("box sizes must be > 0");
      out.shape.kind = ShapeKind::Box;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
      pose.linear() = (Eigen::AngleAxisd(x[5], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(x[4], Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(x[3], Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
      out.shape.box = {pose, 0.5 * Eigen::Vector3d(x[6], x[7], x[8])};
    } else {
      throw fail("unknown shape kind '" + kind + "'; expected sphere, capsule or box");
    }
    shapes.push_back(std::move(out));
  }
  return shapes;
}

std::string formatShape(const Shape& s) {
  std::ostringstream o;
  o.precision(17);
  switch (s.kind) {
    case ShapeKind::Sphere: {
      const auto& c = s.sphere.center;
      o << "sphere " << c.x() << ' ' << c.y() << ' ' << c.z() << ' ' << s.sphere.radius;
      break;
    }
    case ShapeKind::Capsule: {
      const auto& a = s.capsule.a;
      const auto& b = s.capsule.b;
      o << "capsule " << a.x() << ' ' << a.y() << ' ' << a.z() << ' ' << b.x() << ' ' << b.y() << ' ' << b.z() << ' '
        << s.capsule.radius;
      break;
    }
    case ShapeKind::Box: {
      const auto& c = s.box.pose.translation();
      // R = Rz(y) Ry(p) Rx(r): yaw-pitch-roll angles of the rotation.
      const Eigen::Matrix3d R = s.box.pose.linear();
      const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
      const double roll = std::atan2(R(2, 1), R(2, 2));
      const double yaw = std::atan2(R(1, 0), R(0, 0));
      o << "box " << c.x() << ' ' << c.y() << ' ' << c.z() << ' ' << roll << ' ' << pitch << ' ' << yaw << ' '
        << 2 * s.box.half.x() << ' ' << 2 * s.box.half.y() << ' ' << 2 * s.box.half.z();
      break;
    }
  }
  return o.str();
}

}  // namespace stride::geometry
