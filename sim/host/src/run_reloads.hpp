#pragma once
// The hierarchy reloads of a run, each taken through a HierarchySwitch at a cycle boundary: the scenario's
// <reload> entries (what a saved live session reruns) and, in a live run, the loads of the LiveReloader
// (the page's reload, a save of the file), whose verdicts go to every page and to the session's record.
#include "hierarchy_switch.hpp"
#include "live_control.hpp"
#include "live_reloader.hpp"

#include <stride/sim/host.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

namespace stride::sim::detail {

class RunReloads {
 public:
  /// `live` (may be null) gets the page's reload requests and the verdicts; `described` is called after a
  /// switch (the live page's description is then rewritten).
  RunReloads(const Scenario& sc, const Model& model, EngineKind engine, double period, VectorMirrors& mirrors,
             LiveControl* live, const std::filesystem::path& out, std::function<void()> described);

  /// Before cycle k at time t, after its timeline and commands: takes the reload due, if any.
  void boundary(core::Controller& controller, long k, double t);
  /// After the update at t: blends the old hierarchy's command in while ramping; reports a finished ramp.
  void afterUpdate(const core::RobotState& state, double t, Eigen::VectorXd& qdd, Eigen::VectorXd& tau);

 private:
  void take(core::Controller& controller, std::unique_ptr<core::Controller> fresh, double ramp, long k, double t,
            const std::string& file, const std::string& copy, const std::vector<IncludeCopy>& includes);

  const Scenario& sc_;
  const Model& model_;
  EngineKind engine_;
  VectorMirrors& mirrors_;
  LiveControl* live_;
  std::function<void()> described_;
  HierarchySwitch switch_;
  std::size_t next_ = 0;  // the scenario's next <reload>
  std::unique_ptr<LiveReloader> loader_;
  long cycle_ = 0;
  double time_ = 0;
};

}  // namespace stride::sim::detail
