// Fuzz target: the scenario file reader (stride::sim::loadScenario). Contract (docs/sim.md, "Scenario
// files"): a scenario whose values passed their checks, or a ScenarioError reading
// `file:line: <element>: what was expected`.
#include "fuzz_support.hpp"

#include <stride/sim/scenario.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace {

using stride::fuzz::require;

void checkScenario(const stride::sim::Scenario& s) {
  require(s.duration > 0 && s.control_period > 0 && s.sim_step > 0, "a non-positive time was accepted", s.file);
  require(!s.hierarchy.empty(), "a scenario without hierarchy was accepted", s.file);
  const auto byTime = [](const auto& a, const auto& b) { return a.time < b.time; };
  require(std::is_sorted(s.timeline.begin(), s.timeline.end(), byTime), "the timeline is not sorted", s.file);
  require(std::is_sorted(s.pushes.begin(), s.pushes.end(), byTime), "the pushes are not sorted", s.file);
  for (const auto& p : s.pushes)
    require(p.time >= 0 && p.duration > 0 && p.impulse.allFinite(), "a push out of range was accepted", p.body);
  for (const auto& g : s.obstacles)
    require(g.size.allFinite() && g.pose.matrix().allFinite(), "an obstacle with a non-finite size or pose", s.file);
}

/// `file:N: ...` with N a line number.
void checkError(const std::string& message, const std::string& file) {
  require(stride::fuzz::startsWith(message, file + ":"), "the error does not start with the file", message);
  std::size_t i = file.size() + 1;
  std::size_t digits = 0;
  while (i + digits < message.size() && std::isdigit(static_cast<unsigned char>(message[i + digits]))) ++digits;
  require(digits > 0 && message.compare(i + digits, 2, ": ") == 0, "the error names no line", message);
  const bool line_zero = message.compare(i, digits, "0") == 0;
  // Line 0: a document that is empty (tinyxml2 has no line for it) or has no root element.
  const bool whole_file = message.find("root element") != std::string::npos ||
                          message.find("XML_ERROR_EMPTY_DOCUMENT") != std::string::npos;
  require(!line_zero || whole_file, "the error is at line 0", message);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = stride::fuzz::writeScratch("scenario.xml", stride::fuzz::text(data, size));
  try {
    checkScenario(stride::sim::loadScenario(path));
  } catch (const stride::sim::ScenarioError& e) {
    checkError(e.what(), path);
  } catch (const std::exception& e) {
    require(false, "an exception that is not a ScenarioError", e.what());
  }
  return 0;
}
