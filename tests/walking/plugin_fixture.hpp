// Helpers of the plugin tests: a hierarchy file written from a template, and the library preview rebuilt
// independently of the plugin from the same inputs (the oracle of the terms).
#pragma once

#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/walking/preview.hpp>
#include <stride/walking/step_schedule.hpp>
#include <stride/testing/scratch_file.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace stride::walking::testing {

inline std::string robotDescription() { return std::string(STRIDE_SOURCE_DIR) + "/robots/hrp2/hrp2.robot.xml"; }

/// Writes `xml` to a file in the test process's scratch directory and returns its path.
inline std::string writeConfig(const std::string& name, const std::string& xml) {
  return stride::testing::writeScratchFile(name, xml);
}

/// The message of the error loading `xml` (written as `name`) raises; a test failure and "" when none.
inline std::string loadError(const std::string& name, const std::string& xml) {
  try {
    core::Controller c(writeConfig(name, xml));
  } catch (const core::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << name << ": expected a load error";
  return "";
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

/// The library preview for the controller's state at schedule time t (the oracle).
struct Oracle {
  stride::walking::StepSchedule schedule;
  stride::walking::PreviewHorizon horizon;
  stride::walking::PointMassPreview preview{16};
  stride::walking::PreviewInput input;
  Oracle(const core::RobotModel& robot, double t) {
    schedule.reserve(horizon);
    schedule.horizon(t, horizon);
    const auto& d = robot.data();
    const auto& m = robot.model();
    const Eigen::Vector2d l = d.frame_translation[m.frameId("l_sole")].head<2>();
    const Eigen::Vector2d r = d.frame_translation[m.frameId("r_sole")].head<2>();
    input.com_position = d.com.head<2>();
    input.com_velocity.setZero();
    input.com_height = d.com.z();
    if (horizon.now.support_step == 0) {
      input.support_position = 0.5 * (l + r);
      input.first_step_on_ground = r - input.support_position;  // footstep 1 = right (left swings first)
    } else {
      input.support_position = horizon.now.support_foot == stride::walking::Foot::Left ? l : r;
    }
    input.previous_support_position = input.support_position;
    preview.update(horizon, input);
  }
};

}  // namespace stride::walking::testing
