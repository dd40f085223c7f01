// Lower bound of the walking parameters that must be positive (durations, sizes, gravity).
#pragma once

namespace stride::walking::plugin {

/// A declared range is closed: "> 0" is written `.min(kPositive)`, the least value the family accepts.
inline constexpr double kPositive = 1e-9;

}  // namespace stride::walking::plugin
