/// \file
/// `stride-check --time`: cycles on the initial state, and the table of their times.
#include "cycle_times.hpp"

#include <algorithm>
#include <iomanip>
#include <map>
#include <ostream>

namespace stride::core {
namespace {

/// One series per level and one per term, in the order of levels().
std::vector<TimeSeries> levelSeries(const std::vector<LevelSummary>& levels) {
  std::vector<TimeSeries> out;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    out.push_back({std::to_string(i) + " " + levels[i].name, 0, {}});
    for (const auto& t : levels[i].terms) out.push_back({t.name + " (" + t.type + ")", 1, {}});
  }
  return out;
}

void recordLevels(const std::vector<LevelSummary>& levels, std::vector<TimeSeries>& series) {
  std::size_t k = 0;
  for (const auto& l : levels) {
    TimeSeries& level = series[k++];
    double sum = 0.0;
    for (const auto& t : l.terms) {
      series[k++].seconds.push_back(t.assembly_time);
      sum += t.assembly_time;
    }
    level.seconds.push_back(sum);
  }
}

void printRow(std::ostream& out, const TimeSeries& s) {
  const double us = 1e6;
  const std::string label = std::string(2 + 4 * static_cast<std::size_t>(s.depth), ' ') + s.label;
  const double max = s.seconds.empty() ? 0.0 : *std::max_element(s.seconds.begin(), s.seconds.end());
  out << std::left << std::setw(56) << label << std::right << std::fixed << std::setprecision(1) << std::setw(12)
      << median(s.seconds) * us << std::setw(12) << max * us << "\n";
}

}  // namespace

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

CycleTimes runCycles(Controller& c, int cycles, double period) {
  CycleTimes times;
  for (const char* part : {"cycle (total)", "model (component updates)", "assembly (terms' rows)", "solve (HQP, all levels)",
                           "post (policy, afterSolve, signals)"})
    times.parts.push_back({part, 0, {}});
  times.levels = levelSeries(c.levels());
  const RobotState state = c.initialState();
  std::map<std::string, int> statuses;
  c.measureTermTimes(true);
  for (int i = 0; i < cycles; ++i) {
    const CycleResult& r = c.update(state, i * period);
    const CycleTiming& t = r.timing;
    const double parts[] = {t.total, t.model, t.assembly, t.solve, t.post};
    for (std::size_t k = 0; k < times.parts.size(); ++k) times.parts[k].seconds.push_back(parts[k]);
    recordLevels(c.levels(), times.levels);
    std::string status = toString(r.status);
    if (r.status != CycleStatus::Solved && *r.message) status += std::string(" (") + r.message + ")";
    ++statuses[status];
  }
  c.measureTermTimes(false);
  for (const auto& [status, count] : statuses) times.statuses.push_back(std::to_string(count) + " " + status);
  return times;
}

void printCycleTimes(std::ostream& out, const CycleTimes& times) {
  out << std::left << std::setw(56) << "" << std::right << std::setw(12) << "median us" << std::setw(12) << "max us" << "\n";
  for (const auto& s : times.parts) printRow(out, s);
  out << "assembly per level (the sum of its terms) and per term:\n";
  for (const auto& s : times.levels) printRow(out, s);
  out << "status:";
  for (const auto& s : times.statuses) out << " " << s << ";";
  out << "\n";
}

}  // namespace stride::core
