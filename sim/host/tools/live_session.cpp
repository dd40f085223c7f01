// stride-sim --live: the options and the server of a live session (sim/live).
#include "live_session.hpp"

#include <spdlog/spdlog.h>

#ifdef STRIDE_SIM_LIVE
#include <stride/live/channel.hpp>
#include <stride/live/server.hpp>
#endif

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace stride::sim::tool {
namespace {

bool positive(const char* text, double& x) {
  char* end = nullptr;
  x = std::strtod(text, &end);
  return end != text && *end == '\0' && x > 0;
}

}  // namespace

const char* liveUsage() {
  return "Live session (docs/viewer.md): --live serves a page that shows the run as it goes and drives it; paced\n"
         "to the wall clock at --speed X (default 1); --port N (default: a free one) on --bind ADDRESS (default\n"
         "127.0.0.1; another address needs --token TOKEN, which the page presents); --stream-hz N states a second\n"
         "to the page (default 30); --ramp S the blend of a reloaded hierarchy (default 0.2 s, 0: none);\n"
         "--paused waits for the page before the first cycle; --save-scenario FILE writes the scenario that\n"
         "reruns the session; --viewer DIR the page's files (default: this build's viewer).\n";
}

int parseLiveOption(int argc, char** argv, int& i, LiveCommandLine& live, std::string& error) {
  const std::string a = argv[i];
  const bool takes_value = a == "--speed" || a == "--port" || a == "--bind" || a == "--token" || a == "--stream-hz" ||
                           a == "--ramp" || a == "--save-scenario" || a == "--viewer";
  if (a == "--live") return live.on = true, 1;
  if (a != "--paused" && !takes_value) return 0;
  live.any_option = true;
  if (a == "--paused") return live.options.start_paused = true, 1;
  if (i + 1 >= argc) return error = a + " needs a value", -1;
  const char* v = argv[++i];
  double x = 0;
  if (a == "--speed" || a == "--stream-hz") {
    if (!positive(v, x)) return error = a + " needs a positive number", -1;
    (a == "--speed" ? live.options.speed : live.options.stream_hz) = x;
  } else if (a == "--ramp") {
    char* end = nullptr;
    x = std::strtod(v, &end);
    if (end == v || *end != '\0' || !(x >= 0) || x > 10) return error = "--ramp needs a number of seconds from 0 to 10", -1;
    live.options.ramp = x;
  } else if (a == "--port") {
    if (!positive(v, x) || x != static_cast<int>(x) || x > 65535) return error = "--port needs a port number, 1 to 65535", -1;
    live.port = static_cast<int>(x);
  } else if (a == "--bind") {
    live.bind = v;
  } else if (a == "--token") {
    live.token = v;
    if (live.token.size() < 8) return error = "--token needs at least 8 characters", -1;
  } else if (a == "--save-scenario") {
    live.options.save_scenario = v;
  } else {
    live.viewer = v;
  }
  return 1;
}

std::string checkLiveOptions(const LiveCommandLine& live) {
  if (!live.on)
    return live.any_option ? "--speed, --port, --bind, --token, --stream-hz, --ramp, --paused, --save-scenario and --viewer go with --live"
                           : "";
#ifndef STRIDE_SIM_LIVE
  return "--live: this stride-sim was built without the live server (Boost and nlohmann-json3-dev are needed)";
#else
  if (!live::isLoopback(live.bind) && live.token.empty())
    return "--bind " + live.bind + " is not this machine only (127.0.0.1): it needs --token TOKEN, which the page must present";
  return {};
#endif
}

RunSummary runLive(const Scenario& scenario, RunOptions options, LiveCommandLine& cl) {
#ifndef STRIDE_SIM_LIVE
  (void)scenario, (void)options, (void)cl;
  throw std::runtime_error("this stride-sim was built without the live server");
#else
  live::Channel channel;
  live::ServerOptions so;
  so.bind = cl.bind;
  so.port = static_cast<unsigned short>(cl.port);
  so.token = cl.token;
  so.page_dir = cl.viewer.empty() ? STRIDE_VIEWER_DIR : cl.viewer;
  so.stream_hz = cl.options.stream_hz;
  if (!std::filesystem::is_regular_file(so.page_dir / "index.html"))
    throw std::runtime_error(so.page_dir.string() + "/index.html: no such file (expected the viewer built by the stride_viewer target, or --viewer DIR)");
  std::unique_ptr<live::Server> server;
  cl.options.channel = &channel;
  cl.options.ready = [&](const std::string& urdf) {
    so.robot_urdf = urdf;
    server = std::make_unique<live::Server>(channel, so);
    server->start();
    std::printf("Stride live session of %s: %s  (Ctrl-C stops)\n", scenario.name.c_str(), server->url().c_str());
    std::fflush(stdout);
  };
  options.live = cl.options;
  RunSummary sum = runScenario(scenario, options);
  if (server) {
    server->stop();
    spdlog::info("live: {} states sent to pages", server->statesSent());
  }
  return sum;
#endif
}

}  // namespace stride::sim::tool
