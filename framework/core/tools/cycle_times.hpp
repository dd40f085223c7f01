/// \file
/// `stride-check --time`: the first cycles of a hierarchy on the robot's initial state, timed per part of
/// the cycle, per level and per term.
#pragma once

#include <stride/core/controller.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace stride::core {

/// The times of one row of the table over the cycles, in seconds.
struct TimeSeries {
  std::string label;
  int depth = 0;  ///< 0 a part of the cycle or a level, 1 a term
  std::vector<double> seconds;
};

/// What runCycles measured.
struct CycleTimes {
  std::vector<TimeSeries> parts;   ///< total, model, assembly, solve, post (CycleTiming)
  std::vector<TimeSeries> levels;  ///< each level's assembly followed by its terms'
  std::vector<std::string> statuses;  ///< "20 Solved", "1 Fallback (reason)"...
};

/// Runs `cycles` cycles of `c` at t = 0, period, 2·period... on its robot's initial state (standing
/// still: the same state every cycle) with the terms' times measured.
CycleTimes runCycles(Controller& c, int cycles, double period);

/// The median of `values` (the mean of the two middle values for an even count; 0 for none).
double median(std::vector<double> values);

/// The table: one row per series with its median and maximum, in microseconds.
void printCycleTimes(std::ostream& out, const CycleTimes& times);

}  // namespace stride::core
