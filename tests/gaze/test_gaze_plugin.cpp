// The gaze family's terms loaded from a hierarchy file through the Controller (the plugin library as built
// with stride_add_plugin): rows in the assembled hierarchy equal the row functions' on the test's own model,
// the angle signal, a run-time target change from text (as the scenario timeline does), and errors located
// in the file.
#include "stride/gaze/gaze_row.hpp"

#include <gtest/gtest.h>

#include <stride/core/controller.hpp>
#include <stride/core/errors.hpp>
#include <stride/testing/scratch_file.hpp>

#include <filesystem>
#include <fstream>
#include <random>

#include "stride/model/configuration.hpp"
#include "stride/model/cycle_terms.hpp"
#include "stride/model/urdf.hpp"

namespace stride::gaze {
namespace {

using stride::testing::writeScratchFile;

std::string hierarchy(const std::string& gaze_attributes) {
  return std::string("<stride version=\"1\">\n  <plugins path=\"" STRIDE_GAZE_PLUGIN_DIR "\">\n") +
         "    <library name=\"stride_gaze\"/>\n  </plugins>\n"
         "  <robot name=\"robot\" description=\"" STRIDE_ROBOTS_DIR "/hrp2/hrp2.robot.xml\"/>\n"
         "  <hierarchy>\n"
         "    <level name=\"look\"><term name=\"gaze\" type=\"gaze\" " + gaze_attributes + "/></level>\n"
         "    <level name=\"upright\"><term name=\"torso\" type=\"axis_direction\" frame=\"torso\" kp=\"16\" kd=\"8\"/></level>\n"
         "  </hierarchy>\n</stride>\n";
}

TEST(GazePlugin, RowsEqualTheRowFunctionsAndFollowTheTarget) {
  core::Controller c(writeScratchFile("gaze.xml", hierarchy("target=\"1.5 0.8 1.2\" kp=\"36\" kd=\"12\" max_velocity=\"2\"")));
  const Model model = loadUrdf(STRIDE_HRP2_URDF);
  Data data(model);
  const FrameIndex camera = model.frameId("gaze"), torso = model.frameId("torso");
  const std::vector<FrameIndex> frames{camera, torso};
  std::mt19937 rng(3);
  for (int trial = 0; trial < 3; ++trial) {
    core::RobotState s = c.initialState();
    s.q = randomConfiguration(model, rng);
    s.v = Eigen::VectorXd::Random(model.nv);
    if (trial == 2) c.setParameterText("gaze", "target", "-1 -2 0.5");  // the timeline's way
    c.update(s, 0.005 * trial);
    computeCycleTerms(model, data, s.q, s.v, frames);
    GazeTarget t;
    t.position = trial == 2 ? Eigen::Vector3d(-1, -2, 0.5) : Eigen::Vector3d(1.5, 0.8, 1.2);
    GazeKinematics k(model.nv);
    gazeKinematics(model, data, camera, Eigen::Vector3d::UnitX(), t, s.v, k);
    Eigen::MatrixXd A(2, model.nv);
    Eigen::VectorXd b(2);
    gazeTaskRows(k, {36.0, 12.0, 2.0}, A, b);
    const auto& look = c.hierarchy().levels[0];
    EXPECT_TRUE(look.A.topLeftCorner(2, model.nv).isApprox(A, 1e-12));
    EXPECT_TRUE(look.lb.head(2).isApprox(b, 1e-12));
    EXPECT_TRUE(look.ub.head(2).isApprox(b, 1e-12));
    EXPECT_NEAR(c.signal("gaze.angle_error")[0], k.angle, 1e-12);
    EXPECT_TRUE(c.signal("gaze.error").isApprox(k.error, 1e-12));

    axisDirectionKinematics(model, data, torso, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(), s.v, k);
    gazeTaskRows(k, {16.0, 8.0}, A, b);
    const auto& upright = c.hierarchy().levels[1];
    EXPECT_TRUE(upright.A.topLeftCorner(2, model.nv).isApprox(A, 1e-12));
    EXPECT_TRUE(upright.lb.head(2).isApprox(b, 1e-12));
  }
}

TEST(GazePlugin, BadValuesAreLocatedInTheFile) {
  try {
    core::Controller c(writeScratchFile("bad.xml", hierarchy("target=\"1 0 1\" axis=\"0 0 0\"")));
    FAIL() << "a zero axis was accepted";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.xml:7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("axis"), std::string::npos) << e.what();
  }
  core::Controller c(writeScratchFile("ok.xml", hierarchy("target=\"1 0 1\"")));
  EXPECT_THROW(c.setParameterText("gaze", "kp", "-1"), core::Error);
  EXPECT_THROW(c.setParameterText("gaze", "target", "1 0"), core::Error);
}

}  // namespace
}  // namespace stride::gaze
