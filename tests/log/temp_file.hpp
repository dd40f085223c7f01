// The scratch files of the log tests: one folder, created on first use.
#pragma once

#include <filesystem>
#include <string>

namespace stride::log::test {

inline std::filesystem::path tempFile(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "stride_test_log";
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace stride::log::test
