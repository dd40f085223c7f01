#pragma once
// Fall detection: the CoM low, the torso tilted, a body other than a foot on the ground, or a diverged
// simulation.
#include <string>

namespace stride::sim::detail {

/// What a cycle's state says about a fall.
struct FallInputs {
  bool diverged = false;          ///< the engine could not advance
  double com_height = 0;          ///< CoM z [m]
  double torso_tilt = 0;          ///< torso tilt from the vertical [rad]
  bool non_foot_contact = false;  ///< a body other than a foot touches the ground
};

/// The reason of a fall ("diverged", "com_low", "torso_tilt", "non_foot_contact", in that priority), or
/// nullptr when the robot stands.
const char* fallReason(const FallInputs& in);

class FallDetector {
 public:
  static constexpr double kComHeight = 0.5;             ///< a CoM below this has fallen [m]
  static constexpr double kTilt = 30.0 * 3.14159265358979323846 / 180;  ///< a torso tilted beyond this has fallen [rad]
  /// The definition written to summary.json.
  static constexpr const char* kDefinition =
      "CoM below 0.5 m, torso tilt above 30 deg, a non-foot body touching the ground, or a diverged simulation";

  /// Checks the cycle at t [s]; on a fall records it (and the link, read through `link` only then) and
  /// returns true.
  template <class Link>
  bool check(double t, const FallInputs& in, Link&& link) {
    const char* reason = fallReason(in);
    if (!reason) return false;
    record(t, reason, std::string(reason) == "non_foot_contact" ? link() : std::string());
    return true;
  }

  bool fell() const { return fell_; }
  const std::string& reason() const { return reason_; }
  const std::string& link() const { return link_; }  ///< non_foot_contact: the link that touched the ground
  double time() const { return time_; }               ///< [s], −1 without a fall

 private:
  void record(double t, const char* reason, std::string link);
  bool fell_ = false;
  std::string reason_, link_;
  double time_ = -1;
};

}  // namespace stride::sim::detail
