// Fuzz target: the LexLS text format (stride/hqp/lexls_io.hpp): readLexls from memory, the multi-cycle
// reader from a file, and the writer. Contract: a hierarchy that writeLexls writes and readLexls reads back
// bit for bit (an infinite bound as ±kLexlsInfinity), or a FormatError naming the source and a line of it.
#include "fuzz_support.hpp"

#include <stride/hqp/lexls_io.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace {

using stride::fuzz::require;

constexpr const char* kSource = "fuzz.dat";

/// The bounds as written: bit for bit, an infinite one as ±kLexlsInfinity (the writer's documented stand-in).
bool sameBounds(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int n) {
  for (int i = 0; i < n; ++i)
    if (!(a[i] == b[i] || (std::isinf(a[i]) && b[i] == std::copysign(stride::hqp::kLexlsInfinity, a[i])))) return false;
  return true;
}

/// Same sizes, values (bit for bit: the writer's promise) and statuses.
bool sameHierarchy(const stride::hqp::Hierarchy& a, const stride::hqp::Hierarchy& b) {
  if (a.n != b.n || a.has_bounds != b.has_bounds || a.levels.size() != b.levels.size()) return false;
  if (a.has_bounds) {
    const int c = a.bounds.count;
    if (c != b.bounds.count || !sameBounds(a.bounds.lb, b.bounds.lb, c) || !sameBounds(a.bounds.ub, b.bounds.ub, c) ||
        !std::equal(a.bounds.index.begin(), a.bounds.index.begin() + c, b.bounds.index.begin()) ||
        !std::equal(a.bounds.status.begin(), a.bounds.status.begin() + c, b.bounds.status.begin()))
      return false;
  }
  for (std::size_t k = 0; k < a.levels.size(); ++k) {
    const auto& x = a.levels[k];
    const auto& y = b.levels[k];
    const int r = x.rows;
    if (r != y.rows || x.A.topLeftCorner(r, a.n) != y.A.topLeftCorner(r, a.n) || !sameBounds(x.lb, y.lb, r) ||
        !sameBounds(x.ub, y.ub, r) || !std::equal(x.status.begin(), x.status.begin() + r, y.status.begin()))
      return false;
  }
  return true;
}

void checkRoundTrip(const stride::hqp::Hierarchy& h, const stride::hqp::LexlsExtras& extras) {
  std::stringstream text;
  const Eigen::VectorXd* guess = extras.sol_guess ? &*extras.sol_guess : nullptr;
  const Eigen::VectorXd* solution = extras.solution ? &*extras.solution : nullptr;
  stride::hqp::writeLexls(text, h, guess, solution);
  stride::hqp::LexlsExtras again_extras;
  try {
    const auto again = stride::hqp::readLexls(text, "written", &again_extras);
    require(sameHierarchy(h, again), "the written hierarchy reads back different", text.str());
    require(again_extras.sol_guess == extras.sol_guess && again_extras.solution == extras.solution,
            "#SolGuess or #Solution reads back different", text.str());
  } catch (const stride::hqp::FormatError& e) {
    require(false, "the writer's output does not read back", std::string(e.what()) + "\n" + text.str());
  }
}

/// A FormatError must name the source and a line within it (or the one after its end).
void checkError(const stride::hqp::FormatError& e, const std::string& source, std::size_t lines) {
  require(e.file() == source && stride::fuzz::startsWith(e.what(), source + ":"), "the error does not name the source", e.what());
  require(e.line() >= 1 && static_cast<std::size_t>(e.line()) <= lines + 1, "the error names a line outside the file", e.what());
}

template <class Read>
void readOrRefuse(const std::string& source, std::size_t lines, Read&& read) {
  try {
    read();
  } catch (const stride::hqp::FormatError& e) {
    checkError(e, source, lines);
  } catch (const std::exception& e) {
    require(false, "an exception that is not a FormatError", e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = stride::fuzz::text(data, size);
  const std::size_t lines = static_cast<std::size_t>(std::count(input.begin(), input.end(), '\n')) + 1;
  readOrRefuse(kSource, lines, [&] {
    std::istringstream in(input);
    stride::hqp::LexlsExtras extras;
    const auto h = stride::hqp::readLexls(in, kSource, &extras);
    checkRoundTrip(h, extras);
  });
  // A multi-cycle dump: its cycles, and the first one read on its own.
  const std::string path = stride::fuzz::writeScratch("dump.dat", input);
  readOrRefuse(path, lines, [&] {
    const auto cycles = stride::hqp::lexlsCycles(path);
    if (!cycles.empty()) stride::hqp::readLexlsCycle(path, cycles.front());
  });
  return 0;
}
