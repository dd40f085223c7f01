#pragma once
// The hierarchy loads of a live run, on a thread of their own (a load takes far longer than a cycle): the
// page's reload requests and the saves of the running hierarchy file (its modification time, looked at four
// times a second). Only files under the config directory (the folder of the scenario's hierarchy) are read.
// Each load is checked as the controller checks a file (file:line messages) and then by `check` (that it fits
// the run); a taken one's text is kept as <out>/reload_<n>.xml for the rerun.
#include <stride/core/controller.hpp>
#include <stride/sim/scenario.hpp>

#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace stride::sim::detail {

class LiveReloader {
 public:
  /// A finished load.
  struct Outcome {
    std::unique_ptr<core::Controller> controller;  ///< null: refused
    std::string file;     ///< the file loaded (absolute)
    std::string message;  ///< why it was refused (the controller's file:line message, or the check's)
    std::string copy;     ///< a taken one: the copy of its text
    std::vector<IncludeCopy> includes;  ///< a taken one: the copies of the files it included
    std::uint64_t client = 0;  ///< the page that asked (0: a save of the file)
    std::int64_t id = -1;
  };
  /// "" when the controller fits the run, else why not.
  using Check = std::function<std::string(const core::Controller&)>;

  /// Watches `hierarchy` (the running file) and reads under its folder; copies go to `out`.
  LiveReloader(const std::string& hierarchy, std::filesystem::path out, Check check);
  ~LiveReloader();  ///< stops the thread (a load under way ends first)
  LiveReloader(const LiveReloader&) = delete;
  LiveReloader& operator=(const LiveReloader&) = delete;

  /// A page's reload of `file` (relative to the config directory, or absolute; "" = the running file):
  /// "" when it is on its way, else why not (outside the config directory, not a file, a load under way).
  std::string request(const std::string& file, std::uint64_t client, std::int64_t id);
  /// A finished load, if any (the control thread; never waits for the loader).
  bool take(Outcome& out);
  /// The running file is now `file` (a taken load): its saves are watched.
  void running(const std::string& file);
  const std::filesystem::path& configDir() const { return config_dir_; }

 private:
  void loop();
  Outcome load(const std::filesystem::path& file, std::uint64_t client, std::int64_t id);

  std::filesystem::path config_dir_, out_;
  Check check_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool pending_ = false;  // a page's request waits
  std::filesystem::path request_file_, watched_;
  std::uint64_t request_client_ = 0;
  std::int64_t request_id_ = -1;
  std::filesystem::file_time_type watched_time_{};
  std::unique_ptr<Outcome> done_;
  int copies_ = 0;
  std::thread thread_;
};

/// `file` (relative to `dir`, or absolute) resolved, when it lies under `dir`; empty otherwise.
std::filesystem::path underDirectory(const std::filesystem::path& dir, const std::string& file);

}  // namespace stride::sim::detail
