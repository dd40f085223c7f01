// Command-line changes of a scenario (stride/sim/overrides.hpp): the forms they take, the errors they give,
// where they land in the scenario.
#include <stride/sim/ode_world.hpp>
#include <stride/sim/overrides.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <variant>

namespace {

using namespace stride::sim;

std::string errorOf(void (*f)()) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Overrides, APushOptionGivesTimeBodyImpulseAndDuration) {
  const Push p = parsePushOption("2.5,torso,0,-15,0.5,0.1");
  EXPECT_DOUBLE_EQ(p.time, 2.5);
  EXPECT_EQ(p.body, "torso");
  EXPECT_EQ(p.impulse, Eigen::Vector3d(0, -15, 0.5));
  EXPECT_DOUBLE_EQ(p.duration, 0.1);
}

TEST(Overrides, ABadPushOptionSaysWhatWasExpected) {
  EXPECT_NE(errorOf([] { parsePushOption("2.5,torso,0,15"); }).find("TIME,BODY,JX,JY,JZ,DURATION (6 fields, got 4)"),
            std::string::npos);
  EXPECT_NE(errorOf([] { parsePushOption("2.5,torso,0,1x,0,0.1"); }).find("JY: '1x' is not a number"), std::string::npos);
  EXPECT_NE(errorOf([] { parsePushOption("2.5,torso,0,1,0,0"); }).find("DURATION must be > 0"), std::string::npos);
  EXPECT_NE(errorOf([] { parsePushOption("-1,torso,0,1,0,0.1"); }).find("TIME must be"), std::string::npos);
  EXPECT_NE(errorOf([] { parsePushOption("1,,0,1,0,0.1"); }).find("BODY must name a frame"), std::string::npos);
  EXPECT_NE(errorOf([] { parsePushOption("1,torso,0,nan,0,0.1"); }).find("is not a number"), std::string::npos);
}

TEST(Overrides, ASetOptionSplitsAtTheFirstDotAndTheFirstEqualSign) {
  const TimelineEntry e = parseSetOption("preview.cop_bounds=0.1 0.02=x");
  EXPECT_EQ(e.object, "preview");
  EXPECT_EQ(e.parameter, "cop_bounds");
  EXPECT_EQ(e.value, "0.1 0.02=x");
  EXPECT_DOUBLE_EQ(e.time, 0.0);
  EXPECT_EQ(e.line, 0);
  for (const char* bad : {"preview=1", ".x=1", "preview.=1", "preview.x"})
    EXPECT_THROW(parseSetOption(bad), std::invalid_argument) << bad;
}

TEST(Overrides, PerturbOptionsSetTheirFieldAndRejectOutOfRangeValues) {
  Perturbation p;
  EXPECT_FALSE(p.any());
  parsePerturbOption("mass=0.05", p);
  parsePerturbOption("com=0.01", p);
  parsePerturbOption("friction=0.6", p);
  parsePerturbOption("q_noise=0.001", p);
  parsePerturbOption("v_noise=0.02", p);
  parsePerturbOption("latency=2", p);
  parsePerturbOption("seed=7", p);
  EXPECT_DOUBLE_EQ(p.mass, 0.05);
  EXPECT_DOUBLE_EQ(p.com, 0.01);
  ASSERT_TRUE(p.friction.has_value());
  EXPECT_DOUBLE_EQ(*p.friction, 0.6);
  EXPECT_DOUBLE_EQ(p.q_noise, 0.001);
  EXPECT_DOUBLE_EQ(p.v_noise, 0.02);
  EXPECT_EQ(p.latency, 2);
  EXPECT_EQ(p.seed, 7u);
  EXPECT_TRUE(p.changesRobot());
  for (const char* bad : {"mass=1", "mass=-0.1", "friction=0", "latency=1.5", "q_noise=-1", "seed=x", "latency"})
    EXPECT_THROW(parsePerturbOption(bad, p), std::invalid_argument) << bad;
  Perturbation q;
  const std::string unknown = [&] {
    try {
      parsePerturbOption("gravity=1", q);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(unknown.find("unknown key 'gravity'; expected one of mass, com, friction"), std::string::npos);
  Perturbation sensing_only;
  sensing_only.latency = 1;
  EXPECT_TRUE(sensing_only.any());
  EXPECT_FALSE(sensing_only.changesRobot());
}

TEST(Overrides, PushesStayInTimeOrderAndOverridesComeAfterTheFilesOwnStartEntries) {
  Scenario sc;
  sc.pushes = {Push{1.0, "torso", Eigen::Vector3d::UnitX(), 0.1}, Push{3.0, "torso", Eigen::Vector3d::UnitY(), 0.1}};
  addPush(sc, Push{2.0, "chest", Eigen::Vector3d::UnitZ(), 0.001});
  addPush(sc, Push{3.0, "head", Eigen::Vector3d::UnitZ(), 0.001});
  ASSERT_EQ(sc.pushes.size(), 4u);
  EXPECT_EQ(sc.pushes[1].body, "chest");
  EXPECT_EQ(sc.pushes[2].body, "torso");
  EXPECT_EQ(sc.pushes[3].body, "head");  // same time: after the file's own

  sc.timeline = {TimelineEntry{0.0, "a", "x", "1", 3}, TimelineEntry{0.0, "b", "y", "2", 4},
                 TimelineEntry{1.0, "a", "x", "3", 5}};
  addOverride(sc, parseSetOption("a.x=9"));
  ASSERT_EQ(sc.timeline.size(), 4u);
  EXPECT_EQ(sc.timeline[2].value, "9");
  EXPECT_EQ(sc.timeline[3].time, 1.0);
}

TEST(Overrides, APerturbedUrdfChangesMassesAndCentresReproduciblyBySeed) {
  Perturbation p;
  p.mass = 0.1;
  p.com = 0.02;
  p.seed = 3;
  const std::string a = perturbedUrdf(STRIDE_HRP2_URDF, p), b = perturbedUrdf(STRIDE_HRP2_URDF, p);
  EXPECT_EQ(a, b);
  p.seed = 4;
  EXPECT_NE(a, perturbedUrdf(STRIDE_HRP2_URDF, p));
  EXPECT_THROW(perturbedUrdf("/nonexistent.urdf", p), std::runtime_error);
}

TEST(Overrides, ThePerturbedRobotWeighsWithinTheMassBoundAndItsCentreMoves) {
  // Every link mass × (1 + u), |u| ≤ 0.1: the total stays within ±10 % of the nominal and moves (a sum of
  // independent draws is not zero); the CoM moves by at most the per-link bound when only CoMs move.
  const OdeWorld nominal = OdeWorld::fromUrdfFile(STRIDE_HRP2_URDF);
  Perturbation heavy;
  heavy.mass = 0.1;
  const OdeWorld h = OdeWorld::fromUrdfString(perturbedUrdf(STRIDE_HRP2_URDF, heavy));
  EXPECT_LE(std::abs(h.totalMass() - nominal.totalMass()), 0.1 * nominal.totalMass());
  EXPECT_GT(std::abs(h.totalMass() - nominal.totalMass()), 1e-6);
  Perturbation shifted;
  shifted.com = 0.01;
  const OdeWorld c = OdeWorld::fromUrdfString(perturbedUrdf(STRIDE_HRP2_URDF, shifted));
  EXPECT_NEAR(c.totalMass(), nominal.totalMass(), 1e-9);
  const double moved = (c.centerOfMass() - nominal.centerOfMass()).norm();
  EXPECT_GT(moved, 1e-6);
  EXPECT_LE(moved, 0.01 * std::sqrt(3.0));
}

}  // namespace

// stride-sim --fault KIND@T[+DURATION][,JOINT[,Q_STD[,V_STD]]] (docs/sim.md, "Faults").
TEST(Overrides, FaultOptionParsesAndSaysWhatIsWrong) {
  const SensingFault nan = std::get<SensingFault>(parseFaultOption("state_nan@0.5+0.1"));
  EXPECT_EQ(nan.kind, SensingFault::Kind::StateNan);
  EXPECT_DOUBLE_EQ(nan.time, 0.5);
  EXPECT_DOUBLE_EQ(nan.duration, 0.1);
  EXPECT_TRUE(nan.joint.empty());
  EXPECT_TRUE(nan.on(0.55));
  EXPECT_FALSE(nan.on(0.6));
  const SensingFault noisy = std::get<SensingFault>(parseFaultOption("noisy@1,RLEG_JOINT3,0.01,0.2"));
  EXPECT_EQ(noisy.kind, SensingFault::Kind::Noisy);
  EXPECT_EQ(noisy.joint, "RLEG_JOINT3");
  EXPECT_DOUBLE_EQ(noisy.q_std, 0.01);
  EXPECT_DOUBLE_EQ(noisy.v_std, 0.2);
  EXPECT_TRUE(std::isinf(noisy.duration));
  auto message = [](const std::string& text) {
    try {
      parseFaultOption(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message("frozen@1,X").find("unknown fault 'frozen'; expected one of state_nan"), std::string::npos);
  EXPECT_NE(message("stuck@1").find("stuck needs a JOINT"), std::string::npos);
  EXPECT_NE(message("noisy@1,J").find("noisy needs Q_STD"), std::string::npos);
  EXPECT_NE(message("state_nan@x").find("--fault state_nan@x: T: 'x' is not a number"), std::string::npos);
  EXPECT_NE(message("state_nan").find("expected KIND@T"), std::string::npos);
}
