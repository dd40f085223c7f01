// The reloads of a run: the scenario's, and a live session's.
#include "run_reloads.hpp"

#include "host_setup.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stride::sim::detail {
namespace {

std::string number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", x);
  return b;
}

/// The scenario's <reload>: the copy's text loaded as the file it stands for. Throws ScenarioError.
std::unique_ptr<core::Controller> loadEntry(const Scenario& sc, const ReloadEntry& e) {
  try {
    return std::make_unique<core::Controller>(hierarchyDocument(readHierarchyText(e.hierarchy), e.as, e.includes));
  } catch (const std::exception& ex) {
    throw ScenarioError(sc.file + ":" + std::to_string(e.line) + ": <reload hierarchy=\"" + e.hierarchy + "\">: " + ex.what());
  }
}

}  // namespace

RunReloads::RunReloads(const Scenario& sc, const Model& model, EngineKind engine, double period, VectorMirrors& mirrors,
                       LiveControl* live, const std::filesystem::path& out, std::function<void()> described)
    : sc_(sc), model_(model), engine_(engine), mirrors_(mirrors), live_(live), described_(std::move(described)),
      switch_(sc, period, model.nj) {
  if (!live_) return;
  loader_ = std::make_unique<LiveReloader>(hierarchyFile(sc), out, [this](const core::Controller& c) {
    return reloadMismatch(c, sc_, model_, engine_, mirrors_);
  });
  live_->onIdle([this](core::Controller& controller, long k, double t) { boundary(controller, k, t); });
  live_->onReload([this](const live::Command& c) {
    const std::string why = loader_->request(c.text.data(), c.client, c.id);
    live_->answer(c, cycle_, time_, why.empty(), why.empty() ? "loading " + (c.text[0] ? std::string(c.text.data()) : sc_.hierarchy) : why);
  });
}

void RunReloads::take(core::Controller& controller, std::unique_ptr<core::Controller> fresh, double ramp, long k, double t,
                      const std::string& file, const std::string& copy, const std::vector<IncludeCopy>& includes) {
  std::vector<TimelineEntry> timeline = sc_.timeline;
  if (live_) {
    const auto taken = live_->record().timeline();
    timeline.insert(timeline.end(), taken.begin(), taken.end());
    std::stable_sort(timeline.begin(), timeline.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  }
  const std::string note = switch_.begin(controller, std::move(fresh), ramp, timeline, mirrors_, t);
  spdlog::info("t = {:.3f} s: hierarchy {} taken (ramp {} s){}{}", t, file, ramp, note.empty() ? "" : "; ", note);
  if (!live_) return;
  live_->record().addReload(k, t, file, copy, includes, ramp);
  if (loader_) loader_->running(file);
  if (described_) described_();
  live_->event(live::CommandKind::Reload, k, t, true,
               file + " taken; ramp " + number(ramp) + " s" + (note.empty() ? "" : "; " + note), NAN, NAN);
}

void RunReloads::boundary(core::Controller& controller, long k, double t) {
  cycle_ = k;
  time_ = t;
  for (; next_ < sc_.reloads.size() && sc_.reloads[next_].time <= t + 1e-9; ++next_) {
    const ReloadEntry& e = sc_.reloads[next_];
    auto fresh = loadEntry(sc_, e);
    if (const std::string why = reloadMismatch(*fresh, sc_, model_, engine_, mirrors_); !why.empty())
      throw ScenarioError(sc_.file + ":" + std::to_string(e.line) + ": <reload>: " + e.hierarchy + " does not fit the run: " + why);
    take(controller, std::move(fresh), e.ramp, k, t, e.as, e.hierarchy, e.includes);
  }
  LiveReloader::Outcome o;
  if (!loader_ || !loader_->take(o)) return;
  if (o.controller) {
    take(controller, std::move(o.controller), live_->options().ramp, k, t, o.file, o.copy, o.includes);
    return;
  }
  spdlog::warn("t = {:.3f} s: reload refused, the running hierarchy stays: {}", t, o.message);
  live::Command c;
  c.kind = live::CommandKind::Reload;
  c.client = o.client;
  c.id = o.id;
  live::copyText(c.text, o.file.data(), o.file.size());
  live_->record().add(c, k, t, false, o.message);
  live_->event(live::CommandKind::Reload, k, t, false, o.message, NAN, NAN);
}

void RunReloads::afterUpdate(const core::RobotState& state, double t, Eigen::VectorXd& qdd, Eigen::VectorXd& tau) {
  switch_.blend(state, t, qdd, tau);
  SwitchReport r;
  if (!switch_.finished(r)) return;
  const std::string text = "the reload at " + number(r.time) + " s, ramped over " + std::to_string(r.ramp_cycles) +
                           " cycle(s), added a torque step of at most " + number(r.step) + " N·m (the ramp's bound " +
                           number(r.bound) + ", its first cycle " + number(r.first) + " N·m); switched at once: " +
                           number(r.at_once) + " N·m over the same cycles, " + number(r.jump) +
                           " N·m at the first; the run's own steps: " + number(r.run_step) + " N·m during the ramp, " +
                           number(r.before) + " N·m before";
  spdlog::info("t = {:.3f} s: {}", t, text);
  if (live_) live_->event(live::CommandKind::Reload, cycle_, t, true, text, r.step, r.at_once);
}

}  // namespace stride::sim::detail
