#pragma once
/// \file
/// The scratch files of a test process. ctest runs the tests of one executable side by side as separate
/// processes (-j), so a file name shared by two tests must not be a shared path: every process writes under
/// its own directory, `<temp>/stride_test_<pid>`, emptied when the process first asks for it (a pid is
/// reused; a stale file of an earlier process must not pass for this one's).

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace stride::testing {

/// This process's scratch directory, created (empty) on first use.
inline const std::filesystem::path& scratchDirectory() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("stride_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// `<scratchDirectory>/<name>` (`name` may hold sub-directories; they are created).
inline std::filesystem::path scratchPath(const std::string& name) {
  const auto p = scratchDirectory() / name;
  std::filesystem::create_directories(p.parent_path());
  return p;
}

/// Writes `content` to scratchPath(name) and returns that path.
inline std::string writeScratchFile(const std::string& name, const std::string& content) {
  const auto p = scratchPath(name);
  std::ofstream(p) << content;
  return p.string();
}

}  // namespace stride::testing
