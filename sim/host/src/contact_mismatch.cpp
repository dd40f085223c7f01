#include "contact_mismatch.hpp"

#include <spdlog/spdlog.h>

namespace stride::sim::detail {

ContactMismatchTracker::ContactMismatchTracker(const Scenario& sc, const core::Controller& c, VectorMirrors& mirrors) {
  for (const auto& name : sc.outputs.missing_contacts) {
    try {
      signals_.push_back(mirrors.mirror(&c.namedVector(name)));
      names_.push_back(name);
    } catch (const std::exception& e) {
      spdlog::warn("{}: <outputs missing_contacts>: '{}' is not a signal of the controller ({}); not checked", sc.file,
                   name, e.what());
    }
  }
  missing_.assign(names_.size(), 0);
  ever_.assign(names_.size(), 0);
}

void ContactMismatchTracker::cycle(double t) {
  bool any = false;
  for (std::size_t i = 0; i < signals_.size(); ++i) {
    const core::NamedVector& s = *signals_[i];
    const bool missing = s.size > 0 && s.data[0] > 0.5;
    any = any || missing;
    if (missing && !missing_[i]) {
      ++episodes_;
      if (first_time_ < 0) {
        first_time_ = t;
        first_contact_ = names_[i];
      }
      spdlog::warn("t = {:.3f} s: the controller finds a contact it assumes missing ({}; episode {} of the run)", t,
                   names_[i], episodes_);
    }
    missing_[i] = missing;
    ever_[i] = ever_[i] || missing;
  }
  if (any) ++cycles_;
}

}  // namespace stride::sim::detail
