#pragma once
// What a live run adds to the host loop: at each cycle boundary the page's commands (applied, answered and
// recorded), pause and step, the wall-clock pacing; after each row, the state for the page.
#include "live_pacer.hpp"
#include "live_record.hpp"

#include <stride/core/controller.hpp>
#include <stride/core/log_columns.hpp>
#include <stride/live/channel.hpp>
#include <stride/sim/engine.hpp>
#include <stride/sim/host.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <vector>

namespace stride::sim::detail {

class LiveControl {
 public:
  /// Opens the record in `out`; the channel's shape is the registry's (its header must be fixed).
  LiveControl(const LiveOptions& options, const core::ColumnRegistry& columns, const std::filesystem::path& out);

  /// A reload request of the page (the file as given, "" for the running hierarchy): answered by the caller.
  using ReloadRequest = std::function<void(const live::Command&)>;
  void onReload(ReloadRequest request) { reload_ = std::move(request); }
  /// Called while the run is paused, every few milliseconds (a reload loaded meanwhile is then taken).
  using Idle = std::function<void(core::Controller& controller, long k, double t)>;
  void onIdle(Idle idle) { idle_ = std::move(idle); }
  /// Told the object of every parameter set from the page (the host's hand tracker follows its target).
  void onSet(std::function<void(const std::string& object)> changed) { changed_ = std::move(changed); }

  /// Before cycle k at time t (after the scenario's timeline): applies the queued commands; while paused
  /// keeps taking them until a step or a resume (or `cancel`); then waits for the cycle's wall-clock time.
  void boundary(core::Controller& controller, Engine& engine, const Model& model, long k, double t,
                const std::atomic<bool>* cancel);
  /// After cycle k's row: the row for the page (the channel keeps the latest; the server sends it at its
  /// stream's rate). No allocation.
  void publish(long k, double t, bool last);
  /// Answers a command (ok or with why not) and records it.
  void answer(const live::Command& c, long k, double t, bool ok, const std::string& message);
  /// An event for every page (a reload taken or refused, with its torque steps).
  void event(live::CommandKind kind, long k, double t, bool ok, const std::string& message, double torque_step = 0,
             double torque_jump = 0);

  LiveRecord& record() { return record_; }
  const LiveOptions& options() const { return options_; }
  bool paused() const { return pacer_.paused(); }

 private:
  void take(core::Controller& controller, Engine& engine, const Model& model, long k, double t);
  /// The registry's last row (cycle k at t) to the channel.
  void send(long k, double t, bool last);

  LiveOptions options_;
  live::Channel& channel_;
  const core::ColumnRegistry& columns_;
  std::vector<std::size_t> text_quantities_;
  std::vector<const char*> texts_;
  LiveRecord record_;
  Pacer pacer_;
  ReloadRequest reload_;
  Idle idle_;
  std::function<void(const std::string&)> changed_;
  long last_k_ = -1;
  double last_t_ = 0;
};

}  // namespace stride::sim::detail
