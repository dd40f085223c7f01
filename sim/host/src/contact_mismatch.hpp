#pragma once
// The controller's own report of a contact it assumes but does not find: the signals <outputs
// missing_contacts> names, each 1 while its contact is missing. Read generically (the host knows no plugin):
// cycles flagged, episodes (a flag going from 0 to 1), the first one, with one warning per episode.
#include <stride/core/controller.hpp>

#include "vector_mirrors.hpp"
#include <stride/sim/scenario.hpp>

#include <string>
#include <vector>

namespace stride::sim::detail {

class ContactMismatchTracker {
 public:
  /// Resolves the signals of sc.outputs.missing_contacts; one the controller does not publish (another
  /// hierarchy, e.g. --hierarchy) is not checked, with a warning.
  ContactMismatchTracker(const Scenario& sc, const core::Controller& c, VectorMirrors& mirrors);
  /// Whether any signal is checked (else summary "contact_mismatch" is null).
  bool checked() const { return !signals_.empty(); }
  /// After the controller's update at t [s]: reads the flags; warns once when a contact's episode starts.
  void cycle(double t);
  long cycles() const { return cycles_; }      ///< cycles with at least one contact missing
  long episodes() const { return episodes_; }  ///< times a contact's flag went from 0 to 1
  double firstTime() const { return first_time_; }  ///< s; −1 before the first
  const std::string& firstContact() const { return first_contact_; }  ///< signal name; "" before the first
  /// The signals named, and per signal whether it was ever set.
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<char>& everMissing() const { return ever_; }

 private:
  std::vector<std::string> names_;
  std::vector<const core::NamedVector*> signals_;
  std::vector<char> missing_, ever_;
  long cycles_ = 0, episodes_ = 0;
  double first_time_ = -1;
  std::string first_contact_;
};

}  // namespace stride::sim::detail
