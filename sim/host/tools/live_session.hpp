#pragma once
// stride-sim's live session (--live): its options, and the run with the page's server beside it.
#include <stride/sim/host.hpp>

#include <string>

namespace stride::sim::tool {

/// The command line of a live session (stride-sim --live …).
struct LiveCommandLine {
  bool on = false;
  bool any_option = false;  ///< an option of a live session was given (it needs --live)
  std::string bind = "127.0.0.1", token, viewer;
  int port = 0;
  LiveOptions options;
};

/// Takes argv[i] (and its value) when it is a live option: returns 1 when taken, 0 when not one, −1 (with
/// `error` set) for a missing or bad value.
int parseLiveOption(int argc, char** argv, int& i, LiveCommandLine& live, std::string& error);

/// Checks the combination (--bind off this machine needs --token; the live options need --live).
std::string checkLiveOptions(const LiveCommandLine& live);

/// Runs the scenario with the server: prints the page's address once the hierarchy is loaded, stops the
/// server after the run. Throws what runScenario throws, and std::runtime_error when the server cannot listen.
RunSummary runLive(const Scenario& scenario, RunOptions options, LiveCommandLine& live);

/// The usage lines of the live options.
const char* liveUsage();

}  // namespace stride::sim::tool
