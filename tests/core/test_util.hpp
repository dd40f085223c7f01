// Helpers shared by the core tests.
#pragma once

#include <stride/core/errors.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace stride::core::test {

/// A fresh directory for this test process.
inline std::filesystem::path tempDir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("stride_core_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Writes `content` to `<tempDir>/<name>` and returns the path.
inline std::string writeFile(const std::string& name, const std::string& content) {
  const auto p = tempDir() / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p) << content;
  return p.string();
}

/// The usual header of a toy hierarchy file (plugins + robot + blocks component).
inline std::string toyHeader() {
  return std::string("<stride>\n") +                                   // line 1
         "  <plugins path=\"" STRIDE_TEST_PLUGIN_DIR "\">\n" +          // line 2
         "    <library name=\"stride_toy\"/>\n" +                       // line 3
         "  </plugins>\n" +                                             // line 4
         "  <robot name=\"robot\" type=\"toy_robot\" dofs=\"3\"/>\n" +   // line 5
         "  <components>\n" +                                           // line 6
         "    <component name=\"blocks\" type=\"toy_blocks\"/>\n" +     // line 7
         "  </components>\n";                                           // line 8
}

}  // namespace stride::core::test
