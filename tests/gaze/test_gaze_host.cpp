// The host's <outputs signals>: parsed from the scenario (a malformed name located in the file), logged as the
// last columns of log.csv (gaze.angle_error_0 at the first cycle equals the angle between the camera's x axis
// and the target, computed here from the model), a missing signal reported by name.
#include <stride/sim/host.hpp>
#include <stride/sim/scenario.hpp>
#include <stride/testing/scratch_file.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "stride/model/kinematics.hpp"
#include "stride/model/urdf.hpp"

namespace {

namespace fs = std::filesystem;
using stride::sim::ScenarioError;

const std::string kScenario = std::string(STRIDE_SCENARIO_DIR) + "/gaze_follow.xml";

std::string withOutputs(const std::string& name, const std::string& signals) {
  std::ifstream in(kScenario);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto at = text.find("signals=\"gaze.angle_error\"");
  text.replace(at, std::string("signals=\"gaze.angle_error\"").size(), "signals=\"" + signals + "\"");
  const std::string hierarchy = "hierarchy=\"../hrp2_gaze.xml\"";
  text.replace(text.find(hierarchy), hierarchy.size(), "hierarchy=\"" STRIDE_CONFIG_DIR "/hrp2_gaze.xml\"");
  return stride::testing::writeScratchFile(name + ".xml", text);
}

stride::sim::RunOptions options(const std::string& dir, double duration) {
  stride::sim::RunOptions o;
  o.engine = stride::sim::EngineKind::Ideal;
  o.duration = duration;
  o.out_dir = stride::testing::scratchPath(dir).string();
  o.plots = false;
  o.csv_log = true;  // the tests read the CSV export
  return o;
}

TEST(GazeHost, SignalsAreParsedAndLoggedAsColumns) {
  const stride::sim::Scenario sc = stride::sim::loadScenario(kScenario);
  ASSERT_EQ(sc.outputs.signals.size(), 1u);
  EXPECT_EQ(sc.outputs.signals[0], "gaze.angle_error");
  const auto summary = stride::sim::runScenario(sc, options("log", 0.02));
  std::ifstream log(fs::path(summary.out_dir) / "log.csv");
  std::string header, row;
  std::getline(log, header);
  std::getline(log, row);
  EXPECT_TRUE(header.ends_with(",ms_sim,gaze.angle_error_0")) << header.substr(header.size() - 80);
  const double logged = std::stod(row.substr(row.rfind(',') + 1));
  // Oracle: the initial posture, the camera frame's x axis against the direction to the first target.
  const stride::Model model = stride::loadUrdf(STRIDE_HRP2_URDF);
  stride::Data data(model);
  std::stringstream r(row);
  std::string cell;
  std::getline(r, cell, ',');  // time
  Eigen::VectorXd q(model.nq);
  for (int i = 0; i < model.nq; ++i) {
    std::getline(r, cell, ',');
    q[i] = std::stod(cell);
  }
  stride::forwardKinematics(model, data, q);
  const auto f = model.frameId("gaze");
  stride::updateFramePlacement(model, data, f);
  const Eigen::Vector3d d = (Eigen::Vector3d(2.0, 0.0, 1.3) - data.frame_translation[f]).normalized();
  EXPECT_NEAR(logged, std::acos(data.frame_rotation[f].col(0).dot(d)), 1e-7);
}

// A term's residual is sized by the rows the term fills, which are known only after the first cycle: the
// log has a column for each row it can fill (the gaze term: 2), and the rows are the residuals of the cycle.
TEST(GazeHost, ATermsResidualIsLoggedWithAColumnPerRow) {
  const auto sc = stride::sim::loadScenario(withOutputs("residual", "gaze.residual"));
  const auto summary = stride::sim::runScenario(sc, options("residual", 0.02));
  std::ifstream log(fs::path(summary.out_dir) / "log.csv");
  std::string header, row;
  std::getline(log, header);
  std::getline(log, row);
  EXPECT_TRUE(header.ends_with(",ms_sim,gaze.residual_0,gaze.residual_1")) << header.substr(header.size() - 80);
  // The last two cells: the residual of each gaze row at the first cycle.
  const std::size_t last = row.rfind(','), before = row.rfind(',', last - 1);
  ASSERT_NE(before, std::string::npos) << row;
  EXPECT_TRUE(std::isfinite(std::stod(row.substr(before + 1, last - before - 1)))) << row.substr(before);
  EXPECT_TRUE(std::isfinite(std::stod(row.substr(last + 1)))) << row.substr(before);
}

TEST(GazeHost, BadOrMissingSignalsAreReported) {
  try {
    stride::sim::loadScenario(withOutputs("bad", "angle_error"));
    FAIL() << "a signal without object was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("signals"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(".xml:"), std::string::npos) << e.what();
  }
  const auto sc = stride::sim::loadScenario(withOutputs("missing", "gaze.nothing"));
  try {
    stride::sim::runScenario(sc, options("missing", 0.01));
    FAIL() << "a missing signal was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("gaze.nothing"), std::string::npos) << e.what();
  }
}

}  // namespace
