// Copies of the controller's vectors at addresses of the host's.
#include "vector_mirrors.hpp"

#include <algorithm>
#include <limits>

namespace stride::sim::detail {
namespace {

const core::NamedVector* find(const core::Controller& c, const core::NamedVector& v) {
  try {
    return &c.namedVector(v.owner + "." + v.name, v.output);
  } catch (const std::exception&) {
    return nullptr;
  }
}

}  // namespace

const core::NamedVector* VectorMirrors::mirror(const core::NamedVector* source) {
  if (!source) return nullptr;
  for (const Entry& e : entries_)
    if (e.source == source) return &e.copy;
  entries_.push_back({source, *source});
  return &entries_.back().copy;
}

void VectorMirrors::refresh() {
  for (Entry& e : entries_) {
    const Eigen::Index n = std::min(e.source->data.size(), e.copy.data.size());
    e.copy.data.head(n) = e.source->data.head(n);
    e.copy.size = std::min(e.source->size, static_cast<int>(n));
  }
}

std::string VectorMirrors::missingIn(const core::Controller& c) const {
  for (const Entry& e : entries_)
    if (!find(c, e.copy))
      return std::string("it has no ") + (e.copy.output ? "output" : "signal") + " '" + e.copy.owner + "." + e.copy.name +
             "', which this run logs or reads";
  return {};
}

void VectorMirrors::rebind(const core::Controller& c) {
  for (Entry& e : entries_) {
    e.source = find(c, e.copy);
    if (e.source->data.size() > e.copy.data.size())
      e.copy.data.conservativeResize(e.source->data.size());
  }
}

}  // namespace stride::sim::detail
