// stride-hqp: solves the hierarchy of a LexLS text file and prints the outcome.
//
//   stride-hqp FILE.dat [--cold] [--json] [--max-iterations N] [--rank-tolerance T] [--cycle K] [--after J]
//              [--plain-start] [--save OUT.dat]
//
// Warm start (default) uses the file's active-set guess (HierType 210) and #SolGuess when it has them;
// --cold ignores both. Exit codes: 0 solved, 1 usage error, 2 unreadable or malformed file (or data the
// solver rejects), 3 solver stopped early (iteration or time limit; the output is still printed).
#include <stride/hqp/lexls_io.hpp>
#include <stride/hqp/solver.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr int kExitSolved = 0;
constexpr int kExitUsage = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitNotConverged = 3;

void usage(std::FILE* to) {
  std::fputs(
      "usage: stride-hqp FILE.dat [--cold] [--json] [--max-iterations N] [--rank-tolerance T] [--cycle K]\n"
      "                  [--after J] [--plain-start] [--save OUT.dat]\n"
      "  Solves the hierarchy stored in FILE.dat (LexLS text format) with the Stride active-set HQP solver.\n"
      "  --cold   ignore the file's active-set guess and #SolGuess (default: warm start from them if present)\n"
      "  --json   print one JSON object: status, iterations, factorizations, time_us, level_norms_sq, x\n"
      "  --max-iterations N   active-set changes allowed (default: the solver's, 200)\n"
      "  --rank-tolerance T   the levels' QR rank threshold on squared remaining column norms, absolute\n"
      "                       (default: the solver's, 1e-14)\n"
      "  --cycle K   read cycle K of a multi-cycle dump (lines '# stride cycle K ...' of Controller::setProblemDump)\n"
      "  --after J   first solve cycle J of the dump (warm from its guesses) with the same solver, then start\n"
      "              cycle K from J's final active set and x, as a control loop does (K's own guesses are\n"
      "              ignored; J and K must have the same shape)\n"
      "  --plain-start   no parametric warm start (SolverSettings::parametric_start = false)\n"
      "  --save OUT.dat   write the hierarchy with the final active set and x as its guesses (to restart from)\n"
      "exit codes: 0 solved, 1 usage error, 2 unreadable/malformed file or invalid data,\n"
      "            3 iteration or time limit reached (results are still printed)\n",
      to);
}

/// Shortest representation that reads back to the same double; JSON has no NaN/inf, so those become null.
std::string number(double v, bool json) {
  if (json && !std::isfinite(v)) return "null";
  std::array<char, 64> buf{};
  auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  (void)ec;
  return std::string(buf.data(), ptr);
}

std::string jsonArray(const std::vector<double>& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + number(values[i], true);
  return s + "]";
}

/// Whether b's rows continue a's: the same variables, levels, rows per level and bounded variables.
bool sameShape(const stride::hqp::Hierarchy& a, const stride::hqp::Hierarchy& b) {
  if (a.n != b.n || a.has_bounds != b.has_bounds || a.levels.size() != b.levels.size()) return false;
  if (a.has_bounds && (a.bounds.count != b.bounds.count ||
                       !std::equal(a.bounds.index.begin(), a.bounds.index.begin() + a.bounds.count, b.bounds.index.begin())))
    return false;
  for (std::size_t k = 0; k < a.levels.size(); ++k)
    if (a.levels[k].rows != b.levels[k].rows) return false;
  return true;
}

/// The final active set of `from` as the guess of `to` (same shape), as a control loop carries it.
void continueFrom(const stride::hqp::Hierarchy& from, stride::hqp::Hierarchy& to) {
  if (from.has_bounds) std::copy_n(from.bounds.status.begin(), from.bounds.count, to.bounds.status.begin());
  for (std::size_t k = 0; k < from.levels.size(); ++k)
    std::copy_n(from.levels[k].status.begin(), from.levels[k].rows, to.levels[k].status.begin());
}

}  // namespace

int main(int argc, char** argv) {
  std::string path, save;
  bool cold = false, json = false;
  long cycle = -1, after = -1;
  stride::hqp::SolverSettings settings;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--max-iterations") {
      char* end = nullptr;
      const long value = i + 1 < argc ? std::strtol(argv[i + 1], &end, 10) : -1;
      if (i + 1 >= argc || *end != '\0' || value < 1 || value > 1000000000) {
        std::fprintf(stderr, "stride-hqp: --max-iterations expects a positive integer, found '%s'\n",
                     i + 1 < argc ? argv[i + 1] : "");
        usage(stderr);
        return kExitUsage;
      }
      settings.max_iterations = static_cast<int>(value);
      ++i;
    } else if (arg == "--rank-tolerance") {
      char* end = nullptr;
      const double value = i + 1 < argc ? std::strtod(argv[i + 1], &end) : -1.0;
      if (i + 1 >= argc || *end != '\0' || !(value > 0.0) || !(value < 1.0)) {
        std::fprintf(stderr, "stride-hqp: --rank-tolerance expects a number in (0, 1), found '%s'\n",
                     i + 1 < argc ? argv[i + 1] : "");
        usage(stderr);
        return kExitUsage;
      }
      settings.rank_tolerance = value;
      ++i;
    } else if (arg == "--cycle" || arg == "--after") {
      char* end = nullptr;
      const long value = i + 1 < argc ? std::strtol(argv[i + 1], &end, 10) : -1;
      if (i + 1 >= argc || *end != '\0' || value < 0) {
        std::fprintf(stderr, "stride-hqp: %s expects a cycle index >= 0, found '%s'\n", argv[i], i + 1 < argc ? argv[i + 1] : "");
        usage(stderr);
        return kExitUsage;
      }
      (arg == "--cycle" ? cycle : after) = value;
      ++i;
    } else if (arg == "--plain-start") {
      settings.parametric_start = false;
    } else if (arg == "--save") {
      if (i + 1 >= argc) {
        std::fputs("stride-hqp: --save expects an output file\n", stderr);
        usage(stderr);
        return kExitUsage;
      }
      save = argv[++i];
    } else if (arg == "--cold") {
      cold = true;
    } else if (arg == "--json") {
      json = true;
    } else if (arg == "-h" || arg == "--help") {
      usage(stdout);
      return kExitSolved;
    } else if (!arg.empty() && arg[0] == '-') {
      std::fprintf(stderr, "stride-hqp: unknown option '%s'\n", argv[i]);
      usage(stderr);
      return kExitUsage;
    } else if (!path.empty()) {
      std::fprintf(stderr, "stride-hqp: expected one FILE.dat, found a second one '%s'\n", argv[i]);
      usage(stderr);
      return kExitUsage;
    } else {
      path = arg;
    }
  }
  if (path.empty()) {
    std::fputs("stride-hqp: expected FILE.dat\n", stderr);
    usage(stderr);
    return kExitUsage;
  }

  if (after >= 0 && cycle < 0) {
    std::fputs("stride-hqp: --after J needs --cycle K\n", stderr);
    usage(stderr);
    return kExitUsage;
  }
  stride::hqp::LexlsExtras extras, before_extras;
  stride::hqp::Hierarchy h, before;
  try {
    if (after >= 0) before = stride::hqp::readLexlsCycle(path, after, &before_extras);
    if (cycle >= 0) {
      h = stride::hqp::readLexlsCycle(path, cycle, &extras);
    } else {
      const std::vector<long> cycles = stride::hqp::lexlsCycles(path);
      if (cycles.size() > 1) {
        std::fprintf(stderr, "stride-hqp: %s holds %zu cycles (%ld .. %ld): choose one with --cycle K\n", path.c_str(),
                     cycles.size(), cycles.front(), cycles.back());
        return kExitUsage;
      }
      h = stride::hqp::readLexls(path, &extras);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stride-hqp: %s\n", e.what());
    return kExitBadInput;
  }

  const bool warm = after >= 0 || (!cold && (extras.has_active_set || extras.sol_guess.has_value()));
  Eigen::VectorXd x = warm && extras.sol_guess ? *extras.sol_guess : Eigen::VectorXd::Zero(h.n);

  stride::hqp::Solver solver(settings);
  solver.reserve(h);
  if (after >= 0) {
    if (!sameShape(before, h)) {
      std::fprintf(stderr, "stride-hqp: %s: cycles %ld and %ld differ in shape (variables, levels, rows or bounds)\n",
                   path.c_str(), after, cycle);
      return kExitBadInput;
    }
    Eigen::VectorXd xb = before_extras.sol_guess ? *before_extras.sol_guess : Eigen::VectorXd::Zero(before.n);
    const stride::hqp::SolveInfo first = solver.solve(before, xb, true);
    if (first.status == stride::hqp::SolveStatus::InvalidInput) {
      std::fprintf(stderr, "stride-hqp: %s, cycle %ld: the solver rejected the data: %s\n", path.c_str(), after,
                   first.message.c_str());
      return kExitBadInput;
    }
    continueFrom(before, h);
    x = xb;
  }
  const stride::hqp::SolveInfo info = solver.solve(h, x, warm);
  if (info.status == stride::hqp::SolveStatus::InvalidInput) {
    std::fprintf(stderr, "stride-hqp: %s: the solver rejected the data: %s\n", path.c_str(), info.message.c_str());
    return kExitBadInput;
  }

  if (!save.empty()) {
    try {
      stride::hqp::writeLexls(save, h, &x, &x);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "stride-hqp: %s\n", e.what());
      return kExitBadInput;
    }
  }

  std::vector<double> norms;
  for (int k = 0; k < h.levelCount(); ++k) norms.push_back(solver.violationNormSq(k));
  const std::vector<double> xs(x.data(), x.data() + x.size());
  const double time_us = info.time_s * 1e6;

  if (json) {
    std::printf(
        "{\"status\": \"%s\", \"reason\": \"%s\", \"iterations\": %d, \"factorizations\": %d, "
        "\"held_wrong_sign\": %d, \"descents\": %d, \"time_us\": %s, \"level_norms_sq\": %s, \"x\": %s}\n",
        stride::hqp::toString(info.status), solver.lastMessage(), info.iterations, info.factorizations,
        info.held_wrong_sign, info.descents, number(time_us, true).c_str(), jsonArray(norms).c_str(), jsonArray(xs).c_str());
  } else {
    std::printf("file            %s (HierType %d, %d variables, %d levels)\n", path.c_str(), extras.hier_type, h.n,
                h.levelCount());
    std::printf("start           %s\n", after >= 0 ? "warm (the earlier cycle's final active set and x)"
                                       : !warm ? "cold"
                                       : extras.has_active_set && extras.sol_guess ? "warm (active-set and x guesses)"
                                       : extras.has_active_set                     ? "warm (active-set guess)"
                                                                                   : "warm (x guess)");
    std::printf("status          %s\n", stride::hqp::toString(info.status));
    if (solver.lastMessage()[0] != '\0') std::printf("reason          %s\n", solver.lastMessage());
    if (info.held_wrong_sign > 0)
      std::printf("held rows       %d with a wrong-sign multiplier (kept by the anti-cycling rule)\n",
                  info.held_wrong_sign);
    std::printf("iterations      %d (factorizations %d, descents past held rows %d)\n", info.iterations,
                info.factorizations, info.descents);
    std::printf("solve time      %.1f us\n", time_us);
    for (int k = 0; k < h.levelCount(); ++k) {
      const bool bounds = h.has_bounds && k == 0;
      const int rows = bounds ? h.bounds.count : h.levels[static_cast<std::size_t>(k - (h.has_bounds ? 1 : 0))].rows;
      std::printf("level %-3d       |v|^2 = %-24s (%d %s)\n", k, number(norms[static_cast<std::size_t>(k)], false).c_str(),
                  rows, bounds ? "simple bounds" : "rows");
    }
    std::printf("x              ");
    for (std::size_t i = 0; i < xs.size(); ++i)
      std::printf("%s%s", (i % 6 == 0 && i ? "\n                " : " "), number(xs[i], false).c_str());
    std::printf("\n");
  }
  return info.status == stride::hqp::SolveStatus::Solved ? kExitSolved : kExitNotConverged;
}
