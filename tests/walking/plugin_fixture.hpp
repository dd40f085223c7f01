// Helpers of the plugin tests: a hierarchy file written from a template, and the library preview rebuilt
// independently of the plugin from the same inputs (the oracle of the terms).
#pragma once

#include <stride/core/controller.hpp>
#include <stride/walking/preview.hpp>
#include <stride/walking/step_schedule.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace stride::walking::testing {

inline std::string robotDescription() { return std::string(STRIDE_SOURCE_DIR) + "/robots/hrp2/hrp2.robot.xml"; }

/// Writes `xml` to a file in the test's temporary directory and returns its path.
inline std::string writeConfig(const std::string& name, const std::string& xml) {
  const auto dir = std::filesystem::temp_directory_path() / "stride_walking_plugin_tests";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << xml;
  return path.string();
}

/// The walking plugin alone on the HRP-2 model: bounds / swing coupling / capturability / objectives.
inline std::string previewOnlyXml() {
  return R"(<?xml version="1.0"?>
<stride version="1">
  <plugins><library name="stride_walking"/></plugins>
  <robot name="robot" description=")" + robotDescription() + R"(" posture="half_sitting"/>
  <components>
    <component name="schedule" type="step_schedule"/>
    <component name="preview" type="point_mass_preview"/>
  </components>
  <hierarchy>
    <level name="bounds">
      <term name="cop_bounds" type="cop_bounds"/>
      <term name="footstep_bounds" type="footstep_bounds"/>
    </level>
    <level name="coupling">
      <term name="swing_foot" type="swing_foot_coupling"/>
    </level>
    <level name="capturability">
      <term name="capturability" type="capturability"/>
    </level>
    <level name="objectives">
      <term name="cop_centering" type="cop_centering"/>
      <term name="cop_velocity" type="cop_velocity"/>
      <term name="swing_foot_jerk" type="swing_foot_jerk"/>
      <term name="swing_foot_orientation" type="swing_foot_orientation"/>
    </level>
  </hierarchy>
</stride>
)";
}

}  // namespace stride::walking::testing
