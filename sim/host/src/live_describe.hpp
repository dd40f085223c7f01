#pragma once
// The live page's description of the session (the hello message, docs/viewer.md "Live protocol"): the log's
// columns, the scenario, the soles and obstacles, the hierarchy's levels and terms, and every object's
// declared parameters with their current values.
#include "obstacle_tracker.hpp"
#include "support_tracker.hpp"

#include <stride/core/controller.hpp>
#include <stride/core/log_columns.hpp>
#include <stride/sim/host.hpp>

#include <string>

namespace stride::sim::detail {

struct SessionFacts {
  const Scenario& sc;
  EngineKind engine;
  double period;
  const LiveOptions& live;
  const core::ColumnRegistry& columns;
  const SupportTracker& support;
  const ObstacleTracker& obstacles;
};

/// The hello message's JSON for the controller running now.
std::string describeSession(const SessionFacts& facts, const core::Controller& controller);

/// The value of a parameter as JSON (numbers, booleans, texts, arrays of numbers).
std::string parameterJson(const core::ParamValue& value);

}  // namespace stride::sim::detail
