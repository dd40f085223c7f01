#include "stride/model/model.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace stride {
namespace {

// Levenshtein distance, case-insensitive; used only to suggest names in error messages.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

template <class Item>
int findByName(const std::vector<Item>& items, const std::string& name, const char* what, const Model& model) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  std::vector<std::pair<std::size_t, std::string>> close;
  const std::size_t budget = std::max<std::size_t>(2, name.size() / 3);
  for (const Item& it : items) {
    const std::size_t d = editDistance(name, it.name);
    if (d <= budget) close.emplace_back(d, it.name);
  }
  std::sort(close.begin(), close.end());
  std::ostringstream msg;
  msg << "model '" << model.name << "' has no " << what << " named '" << name << "'";
  if (!close.empty()) {
    msg << "; close matches:";
    for (std::size_t i = 0; i < close.size() && i < 5; ++i) msg << (i ? ", " : " ") << "'" << close[i].second << "'";
  } else {
    msg << " (it has " << items.size() << " " << what << "s)";
  }
  throw std::invalid_argument(msg.str());
}

}  // namespace

const char* toString(JointType type) {
  switch (type) {
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
  }
  return "unknown";
}

JointIndex Model::jointIndex(const std::string& n) const { return findByName(joints, n, "joint", *this); }
FrameIndex Model::frameId(const std::string& n) const { return findByName(frames, n, "frame", *this); }

bool Model::hasJoint(const std::string& n) const {
  return std::any_of(joints.begin(), joints.end(), [&](const Joint& j) { return j.name == n; });
}
bool Model::hasFrame(const std::string& n) const {
  return std::any_of(frames.begin(), frames.end(), [&](const Frame& f) { return f.name == n; });
}

double totalMass(const Model& model) {
  double m = 0.0;
  for (const Body& b : model.bodies) m += b.mass;
  return m;
}

}  // namespace stride
