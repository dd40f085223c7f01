#include <stride/sim/overrides.hpp>

#include <stride/core/number_text.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace stride::sim {
namespace {

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!text.empty() && text.back() == sep) parts.emplace_back();
  return parts;
}

/// The whole of `text` as a finite number, or throws naming `what`.
double number(const std::string& text, const std::string& what) {
  const auto x = core::finiteNumber(text);
  if (!x) throw std::invalid_argument(what + ": '" + text + "' is not a number");
  return *x;
}

}  // namespace

Push parsePushOption(const std::string& text) {
  const auto f = split(text, ',');
  const std::string what = "--push " + text;
  if (f.size() != 6) throw std::invalid_argument(what + ": expected TIME,BODY,JX,JY,JZ,DURATION (6 fields, got " + std::to_string(f.size()) + ")");
  Push p;
  p.time = number(f[0], what + ": TIME");
  p.body = f[1];
  p.impulse = Eigen::Vector3d(number(f[2], what + ": JX"), number(f[3], what + ": JY"), number(f[4], what + ": JZ"));
  p.duration = number(f[5], what + ": DURATION");
  if (p.time < 0) throw std::invalid_argument(what + ": TIME must be ≥ 0 s");
  if (p.body.empty()) throw std::invalid_argument(what + ": BODY must name a frame of the robot");
  if (!(p.duration > 0)) throw std::invalid_argument(what + ": DURATION must be > 0 s");
  return p;
}

TimelineEntry parseSetOption(const std::string& text) {
  const std::string what = "--set " + text;
  const auto eq = text.find('=');
  const auto dot = text.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 >= eq)
    throw std::invalid_argument(what + ": expected OBJECT.PARAMETER=VALUE");
  TimelineEntry e;
  e.time = 0.0;
  e.object = text.substr(0, dot);
  e.parameter = text.substr(dot + 1, eq - dot - 1);
  e.value = text.substr(eq + 1);
  e.line = 0;  // from the command line, not from the file
  return e;
}

void parsePerturbOption(const std::string& text, Perturbation& p) {
  const std::string what = "--perturb " + text;
  const auto eq = text.find('=');
  if (eq == std::string::npos) throw std::invalid_argument(what + ": expected KEY=VALUE");
  const std::string key = text.substr(0, eq);
  const double x = number(text.substr(eq + 1), what);
  auto nonNegative = [&](double& field) {
    if (x < 0) throw std::invalid_argument(what + ": " + key + " must be ≥ 0");
    field = x;
  };
  if (key == "mass") {
    if (x < 0 || x >= 1) throw std::invalid_argument(what + ": mass is a fraction in [0, 1)");
    p.mass = x;
  } else if (key == "com") {
    nonNegative(p.com);
  } else if (key == "friction") {
    if (!(x > 0)) throw std::invalid_argument(what + ": friction must be > 0");
    p.friction = x;
  } else if (key == "q_noise") {
    nonNegative(p.q_noise);
  } else if (key == "v_noise") {
    nonNegative(p.v_noise);
  } else if (key == "latency" || key == "seed") {
    if (x < 0 || x != std::floor(x) || x > 1e9) throw std::invalid_argument(what + ": " + key + " is a whole number ≥ 0");
    if (key == "latency") p.latency = static_cast<int>(x);
    else p.seed = static_cast<unsigned>(x);
  } else {
    throw std::invalid_argument(what + ": unknown key '" + key + "'; expected one of mass, com, friction, q_noise, v_noise, latency, seed");
  }
}

const char* toString(SensingFault::Kind kind) {
  switch (kind) {
    case SensingFault::Kind::StateNan: return "state_nan";
    case SensingFault::Kind::StateInf: return "state_inf";
    case SensingFault::Kind::Stuck: return "stuck";
    case SensingFault::Kind::Noisy: return "noisy";
  }
  return "?";
}

namespace {

/// "no_ground@T[+DURATION],FRAME" (the text after '@' in `rest`).
GroundFault parseGroundFault(const std::string& what, const std::string& rest) {
  const auto fields = split(rest, ',');
  const std::string& when = fields.empty() ? std::string() : fields[0];
  const auto plus = when.find('+');
  GroundFault f;
  f.time = number(when.substr(0, plus), what + ": T");
  if (plus != std::string::npos) f.duration = number(when.substr(plus + 1), what + ": DURATION");
  if (f.time < 0 || !(f.duration > 0)) throw std::invalid_argument(what + ": T must be >= 0 s and DURATION > 0 s");
  if (fields.size() < 2 || fields[1].empty())
    throw std::invalid_argument(what + ": no_ground needs a FRAME (the foot whose ground is removed, e.g. r_sole)");
  if (fields.size() > 2) throw std::invalid_argument(what + ": too many fields for no_ground (T[+DURATION],FRAME)");
  f.frame = fields[1];
  return f;
}

}  // namespace

FaultOption parseFaultOption(const std::string& text) {
  const std::string what = "--fault " + text;
  const auto at = text.find('@');
  if (at == std::string::npos) throw std::invalid_argument(what + ": expected KIND@T[+DURATION][,JOINT[,Q_STD[,V_STD]]] or no_ground@T[+DURATION],FRAME");
  const std::string kind = text.substr(0, at);
  if (kind == kNoGroundFault) return parseGroundFault(what, text.substr(at + 1));
  SensingFault f;
  bool found = false;
  for (auto k : {SensingFault::Kind::StateNan, SensingFault::Kind::StateInf, SensingFault::Kind::Stuck,
                 SensingFault::Kind::Noisy})
    if (kind == toString(k)) {
      f.kind = k;
      found = true;
    }
  if (!found)
    throw std::invalid_argument(what + ": unknown fault '" + kind + "'; expected one of state_nan, state_inf, stuck, noisy, no_ground");
  const auto fields = split(text.substr(at + 1), ',');
  const std::string& when = fields.empty() ? std::string() : fields[0];
  const auto plus = when.find('+');
  f.time = number(when.substr(0, plus), what + ": T");
  if (plus != std::string::npos) f.duration = number(when.substr(plus + 1), what + ": DURATION");
  if (f.time < 0 || !(f.duration > 0)) throw std::invalid_argument(what + ": T must be >= 0 s and DURATION > 0 s");
  if (fields.size() > 1) f.joint = fields[1];
  const bool needs_joint = f.kind == SensingFault::Kind::Stuck || f.kind == SensingFault::Kind::Noisy;
  if (needs_joint && f.joint.empty()) throw std::invalid_argument(what + ": " + kind + " needs a JOINT");
  const std::size_t max_fields = f.kind == SensingFault::Kind::Noisy ? 4 : 2;
  if (fields.size() > max_fields) throw std::invalid_argument(what + ": too many fields for " + kind);
  if (f.kind == SensingFault::Kind::Noisy) {
    if (fields.size() < 3) throw std::invalid_argument(what + ": noisy needs Q_STD (rad)");
    f.q_std = number(fields[2], what + ": Q_STD");
    if (fields.size() > 3) f.v_std = number(fields[3], what + ": V_STD");
    if (f.q_std < 0 || f.v_std < 0) throw std::invalid_argument(what + ": Q_STD and V_STD must be >= 0");
  }
  return f;
}

void addPush(Scenario& scenario, const Push& push) {
  const auto at = std::upper_bound(scenario.pushes.begin(), scenario.pushes.end(), push.time,
                                   [](double t, const Push& p) { return t < p.time; });
  scenario.pushes.insert(at, push);
}

void addOverride(Scenario& scenario, const TimelineEntry& entry) {
  const auto at = std::upper_bound(scenario.timeline.begin(), scenario.timeline.end(), entry.time,
                                   [](double t, const TimelineEntry& e) { return t < e.time; });
  scenario.timeline.insert(at, entry);
}

}  // namespace stride::sim
