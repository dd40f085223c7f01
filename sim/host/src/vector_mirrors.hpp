#pragma once
// Host-owned copies of the controller vectors the host reads every cycle (the <outputs> signals, the
// torque output), refreshed after every update. The log's columns and the trackers bind to the copies, so
// that a reloaded hierarchy (HierarchySwitch) only re-points their sources.
#include <stride/core/controller.hpp>

#include <deque>
#include <string>

namespace stride::sim::detail {

class VectorMirrors {
 public:
  /// The copy of `source` (nullptr for nullptr); the same copy for the same source.
  const core::NamedVector* mirror(const core::NamedVector* source);
  /// Copies every source into its copy (size and elements; no allocation).
  void refresh();
  /// What `c` lacks of the vectors mirrored: "" when it has every one, else a sentence naming the first
  /// missing one. Reads only names: safe from another thread while the control thread refreshes.
  std::string missingIn(const core::Controller& c) const;
  /// Takes the sources from `c` (which has them all: missingIn). A source larger than its copy grows it.
  void rebind(const core::Controller& c);

 private:
  struct Entry {
    const core::NamedVector* source;
    core::NamedVector copy;
  };
  std::deque<Entry> entries_;  // stable addresses
};

}  // namespace stride::sim::detail
