// Helpers shared by the core tests.
#pragma once

#include <stride/core/errors.hpp>
#include <stride/testing/scratch_file.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace stride::core::test {

/// This test process's directory (stride/testing/scratch_file.hpp).
inline const std::filesystem::path& tempDir() { return stride::testing::scratchDirectory(); }

/// Writes `content` to `<tempDir>/<name>` and returns the path.
inline std::string writeFile(const std::string& name, const std::string& content) {
  return stride::testing::writeScratchFile(name, content);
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
