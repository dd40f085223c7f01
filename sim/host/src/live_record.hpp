#pragma once
// What happened in a live session: every command with its cycle and time (and whether it was taken) in
// <out>/live_commands.jsonl, and the scenario that reruns the session (stride-sim --save-scenario).
#include <stride/core/config.hpp>
#include <stride/live/command.hpp>
#include <stride/sim/host.hpp>
#include <stride/sim/scenario.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace stride::sim::detail {

/// Writes `text` to `path` (a copy the saved scenario reads). Throws std::runtime_error naming it when it cannot.
void writeCopy(const std::string& path, const std::string& text);

/// Writes each included file's text as read to `<out>/<stem>.include_<k>.xml` (k = 1, 2, …): what a saved
/// scenario reads instead of the files, whatever they hold by then. Throws std::runtime_error naming a copy
/// it cannot write.
std::vector<IncludeCopy> writeIncludeCopies(const std::filesystem::path& out, const std::string& stem,
                                            const std::vector<core::IncludedFile>& included);

class LiveRecord {
 public:
  /// Opens <out>/live_commands.jsonl (throws std::runtime_error naming it when it cannot).
  explicit LiveRecord(const std::filesystem::path& out);
  /// The hierarchy's text the run started from, for the file `as`: kept as <out>/hierarchy_0.xml, which the
  /// saved scenario's <controller> loads. Throws std::runtime_error naming the copy it cannot write.
  void setStart(const std::string& text, const std::string& as, const std::vector<core::IncludedFile>& included = {});
  /// One command applied (or refused, with why) before cycle `cycle` at time `t`; one line, flushed.
  void add(const live::Command& c, long cycle, double t, bool ok, const std::string& message);
  /// A hierarchy taken before cycle `cycle`: its file, a copy of its text as it was read (kept for the
  /// rerun: the file may change again), the copies of its includes as read, and its ramp [s].
  void addReload(long cycle, double t, const std::string& file, const std::string& copy,
                 const std::vector<IncludeCopy>& includes, double ramp);
  /// The parameter changes and term switches taken so far, as timeline entries (a reloaded hierarchy gets
  /// them again).
  std::vector<TimelineEntry> timeline() const;
  /// Writes the scenario that reruns the session: `sc`'s file with the run's duration, engine and control
  /// period, its hierarchy path made absolute, the command line's sets and pushes, and the taken commands as
  /// <set>, <push> and <reload> entries at their times. Throws ScenarioError or std::runtime_error naming
  /// the file.
  void saveScenario(const std::string& path, const Scenario& sc, double duration, EngineKind engine, double period,
                    const LiveOptions& options) const;

 private:
  struct Taken {
    live::Command command;
    double time;
    std::string reload_copy;  ///< a reload: the copy of the hierarchy taken
    double ramp = 0;          ///< a reload: its ramp [s]
    std::vector<IncludeCopy> includes;  ///< a reload: the copies of its includes
  };
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_{nullptr, &std::fclose};
  std::vector<Taken> taken_;
  std::filesystem::path out_;
  std::string start_copy_, start_as_;
  std::vector<IncludeCopy> start_includes_;
};

}  // namespace stride::sim::detail
