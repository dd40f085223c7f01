/// \file
/// Interface between plugin families: which contact surfaces carry the robot this cycle.
///
/// Implemented by the component that owns the support sequence (the walking family's step schedule) and read
/// by the whole-body family (contact wrenches, Newton–Euler rows, contact maintenance) and by hosts (logs).
/// Plugins find it through a typed component key: `.schedule = s.component<stride::plugins::SupportState>("schedule")`
/// in declare(), then `ctx.get(p.schedule)`.
/// Header-only on purpose: both sides include it, neither links the other.
#pragma once

#include <string>

namespace stride::plugins {

/// A flat rectangular contact surface of the robot (a sole), described in its own frame: z is the surface
/// normal, the rectangle is [x_min, x_max] × [y_min, y_max] around the frame origin (m).
struct ContactSurface {
  std::string name;   ///< e.g. "left_sole"
  std::string frame;  ///< robot frame at the surface (e.g. "l_sole")
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
};

/// Support state of a legged robot at the current cycle.
class __attribute__((visibility("default"))) SupportState {
 public:
  virtual ~SupportState() = default;
  /// Number of contact surfaces the robot has (2 for a biped); constant after construction.
  virtual int surfaceCount() const = 0;
  /// Surface i, 0 ≤ i < surfaceCount().
  virtual const ContactSurface& surface(int i) const = 0;
  /// Whether surface i carries load this cycle (is a support).
  virtual bool inSupport(int i) const = 0;
  /// Surface that is swinging this cycle, −1 when every surface is in support (double support, standing).
  virtual int swingSurface() const = 0;
  /// Time left until the swinging surface touches down (s); 0 when none swings.
  virtual double swingTimeLeft() const = 0;
};

}  // namespace stride::plugins
