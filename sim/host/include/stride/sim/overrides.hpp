#pragma once
/// \file
/// Changes of a scenario given on the command line (stride-sim --push, --set, --perturb; docs/sim.md,
/// "Command line"): the sweeps run one base scenario with many of them.

#include <stride/sim/engine.hpp>
#include <stride/sim/scenario.hpp>

#include <string>
#include <variant>

namespace stride::sim {

/// "TIME,BODY,JX,JY,JZ,DURATION": impulse (JX, JY, JZ) N·s, world frame, on frame BODY from TIME s over
/// DURATION s. Throws std::invalid_argument saying what was expected.
Push parsePushOption(const std::string& text);

/// "OBJECT.PARAMETER=VALUE": a parameter change at t = 0 (VALUE in the parameter's text form). Throws
/// std::invalid_argument saying what was expected.
TimelineEntry parseSetOption(const std::string& text);

/// "KEY=VALUE" with KEY one of mass, com, friction, q_noise, v_noise, latency, seed (Perturbation);
/// sets that field of `p`. Throws std::invalid_argument naming the key and the values it takes.
void parsePerturbOption(const std::string& text, Perturbation& p);

/// A fault of the --fault option: of the state the controller reads, or of the ground under a foot.
using FaultOption = std::variant<SensingFault, GroundFault>;

/// "KIND@T[+DURATION][,JOINT[,Q_STD[,V_STD]]]": a fault of the state the controller reads (SensingFault),
/// KIND one of state_nan, state_inf (JOINT optional), stuck (JOINT), noisy (JOINT, Q_STD [rad], V_STD
/// [rad/s], default 0); or "no_ground@T[+DURATION],FRAME": no ground under FRAME's link (GroundFault).
/// Throws std::invalid_argument saying what was expected.
FaultOption parseFaultOption(const std::string& text);

/// Adds a push, keeping the pushes in time order.
void addPush(Scenario& scenario, const Push& push);

/// Adds a t = 0 parameter change after the scenario's own t = 0 entries, so that it overrides them.
void addOverride(Scenario& scenario, const TimelineEntry& entry);

}  // namespace stride::sim
