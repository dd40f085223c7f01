// Fuzz target: the C++ side of a sweep file. Sweep files themselves are read by the Python runner
// (sim/sweep/stride_sweep/spec.py, outside libFuzzer's reach); what it makes of a cell reaches stride-sim as
// the options --push, --set and --perturb (stride/sim/overrides.hpp), read here with --fault, the other
// option of a run. Each line of the input is given to all four readers. Contract: a value that passed the documented checks, or std::invalid_argument
// naming the option.
#include "fuzz_support.hpp"

#include <stride/sim/overrides.hpp>

#include <algorithm>
#include <cmath>
#include <variant>
#include <sstream>

namespace {

using stride::fuzz::require;

/// Runs `read`; an error must be std::invalid_argument whose message starts with `option`.
template <class Read>
bool accepted(const std::string& option, const std::string& text, Read&& read) {
  try {
    read();
    return true;
  } catch (const std::invalid_argument& e) {
    require(stride::fuzz::startsWith(e.what(), option + " " + text), "the error does not name the option", e.what());
  } catch (const std::exception& e) {
    require(false, "an exception that is not std::invalid_argument", e.what());
  }
  return false;
}

void readLine(const std::string& line, stride::sim::Scenario& scenario, stride::sim::Perturbation& perturbation) {
  stride::sim::Push push;
  if (accepted("--push", line, [&] { push = stride::sim::parsePushOption(line); })) {
    require(push.time >= 0 && push.duration > 0 && push.impulse.allFinite() && !push.body.empty(),
            "a push out of range was accepted", line);
    stride::sim::addPush(scenario, push);
  }
  stride::sim::TimelineEntry set;
  if (accepted("--set", line, [&] { set = stride::sim::parseSetOption(line); })) {
    require(!set.object.empty() && !set.parameter.empty(), "a --set without object or parameter", line);
    stride::sim::addOverride(scenario, set);
  }
  accepted("--perturb", line, [&] { stride::sim::parsePerturbOption(line, perturbation); });
  stride::sim::FaultOption fault;
  if (accepted("--fault", line, [&] { fault = stride::sim::parseFaultOption(line); })) {
    if (const auto* g = std::get_if<stride::sim::GroundFault>(&fault)) {
      require(g->time >= 0 && g->duration > 0 && !g->frame.empty(), "a ground fault out of range was accepted", line);
    } else {
      const auto& f = std::get<stride::sim::SensingFault>(fault);
      const bool needs_joint = f.kind == stride::sim::SensingFault::Kind::Stuck ||
                               f.kind == stride::sim::SensingFault::Kind::Noisy;
      require(f.time >= 0 && f.duration > 0 && f.q_std >= 0 && f.v_std >= 0 && std::isfinite(f.q_std) &&
                  std::isfinite(f.v_std) && (!needs_joint || !f.joint.empty()),
              "a sensing fault out of range was accepted", line);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(stride::fuzz::text(data, size));
  stride::sim::Scenario scenario;
  stride::sim::Perturbation perturbation;
  // A command-line argument holds no NUL byte (and an exception's message would end at it).
  for (std::string line; std::getline(in, line);)
    if (line.find('\0') == std::string::npos) readLine(line, scenario, perturbation);
  const auto byTime = [](const auto& a, const auto& b) { return a.time < b.time; };
  require(std::is_sorted(scenario.pushes.begin(), scenario.pushes.end(), byTime), "the pushes are not sorted", "");
  require(std::is_sorted(scenario.timeline.begin(), scenario.timeline.end(), byTime), "the timeline is not sorted", "");
  const auto& p = perturbation;
  require(p.mass >= 0 && p.mass < 1 && p.com >= 0 && p.q_noise >= 0 && p.v_noise >= 0 && p.latency >= 0 &&
              (!p.friction || *p.friction > 0),
          "a perturbation out of range was accepted", "");
  return 0;
}
