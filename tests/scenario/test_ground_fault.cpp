// stride-sim --fault no_ground@T[+D],FRAME (docs/sim.md, "Faults"): the option's parsing and its errors, the
// ODE engine's hole under one foot (no contact while it is open, contact again after), and the errors of a
// frame the robot does not have and of the ideal engine, which cannot remove the ground. Registered with the
// prefix `scenario_fault.` (`ctest -R fault`).
#include <stride/sim/engine.hpp>
#include <stride/sim/ode_world.hpp>
#include <stride/sim/overrides.hpp>

#include <stride/model/all.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>

namespace {

using namespace stride;
using sim::GroundFault;

std::string parseError(const std::string& text) {
  try {
    sim::parseFaultOption(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(GroundFaultOption, ParsesTheWindowAndTheFrame) {
  const auto fault = sim::parseFaultOption("no_ground@1.5+0.05,r_sole");
  ASSERT_TRUE(std::holds_alternative<GroundFault>(fault));
  const GroundFault& f = std::get<GroundFault>(fault);
  EXPECT_DOUBLE_EQ(f.time, 1.5);
  EXPECT_DOUBLE_EQ(f.duration, 0.05);
  EXPECT_EQ(f.frame, "r_sole");
  EXPECT_TRUE(f.on(1.5));
  EXPECT_TRUE(f.on(1.545));
  EXPECT_FALSE(f.on(1.55));
  EXPECT_FALSE(f.on(1.495));
  const GroundFault forever = std::get<GroundFault>(sim::parseFaultOption("no_ground@2,l_sole"));
  EXPECT_TRUE(std::isinf(forever.duration));
  EXPECT_TRUE(forever.on(1e6));
}

TEST(GroundFaultOption, BadArgumentsSayWhatIsWrong) {
  const std::pair<const char*, const char*> cases[] = {
      {"no_ground@1", "--fault no_ground@1: no_ground needs a FRAME"},
      {"no_ground@1,", "no_ground needs a FRAME"},
      {"no_ground@x,r_sole", "--fault no_ground@x,r_sole: T: 'x' is not a number"},
      {"no_ground@1+y,r_sole", "DURATION: 'y' is not a number"},
      {"no_ground@-1,r_sole", "T must be >= 0 s and DURATION > 0 s"},
      {"no_ground@1+0,r_sole", "T must be >= 0 s and DURATION > 0 s"},
      {"no_ground@nan,r_sole", "T: 'nan' is not a number"},
      {"no_ground@1,r_sole,l_sole", "too many fields for no_ground"},
      {"hole@1,r_sole", "unknown fault 'hole'; expected one of state_nan, state_inf, stuck, noisy, no_ground"},
      {"no_ground", "or no_ground@T[+DURATION],FRAME"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string what = parseError(text);
    EXPECT_NE(what.find(expected), std::string::npos) << text << ": " << what;
  }
}

struct Robot {
  Model model = loadUrdf(STRIDE_HRP2_URDF);
  Data data{model};
};

/// Legs bent symmetrically (half-sitting-like), the soles flat on z = 0.
Eigen::VectorXd onTheGround(Robot& r) {
  Eigen::VectorXd q = neutralConfiguration(r.model);
  for (const char* leg : {"RLEG", "LLEG"}) {
    q[Model::idxQ(r.model.jointIndex(std::string(leg) + "_JOINT2"))] = -0.45;
    q[Model::idxQ(r.model.jointIndex(std::string(leg) + "_JOINT3"))] = 0.87;
    q[Model::idxQ(r.model.jointIndex(std::string(leg) + "_JOINT4"))] = -0.42;
  }
  const FrameIndex sole = r.model.frameId("r_sole");
  forwardKinematics(r.model, r.data, q);
  updateFramePlacement(r.model, r.data, sole);
  q[2] -= r.data.frame_translation[static_cast<std::size_t>(sole)].z();
  return q;
}

std::unique_ptr<sim::Engine> engine(const Robot& r, sim::EngineKind kind) {
  sim::EngineSetup setup;
  setup.urdf = STRIDE_HRP2_URDF;
  setup.model = &r.model;
  setup.feet = {"r_sole", "l_sole"};
  setup.step = 1e-3;
  return kind == sim::EngineKind::Ode ? sim::makeOdeEngine(setup) : sim::makeIdealEngine(setup);
}

TEST(GroundFaultEngine, OdeMakesNoContactUnderTheFootWhileTheHoleIsOpen) {
  Robot r;
  const Eigen::VectorXd q = onTheGround(r), v = Eigen::VectorXd::Zero(r.model.nv);
  const Eigen::VectorXd qdd = Eigen::VectorXd::Zero(r.model.nv), tau = Eigen::VectorXd::Zero(r.model.nj);
  auto ode = engine(r, sim::EngineKind::Ode);
  GroundFault hole;
  hole.time = 0.01;
  hole.duration = 0.02;
  hole.frame = "r_sole";
  ode->addGroundFault(hole);
  ode->reset(q, v);
  // 5 ms periods: [0, 0.01) both feet on the ground, [0.01, 0.03) the right one over the hole (the limp robot
  // sags meanwhile, so where the foot is when the ground returns is not tested here).
  for (int k = 0; k < 6; ++k) {
    const double t = 0.005 * k;
    ode->advance(qdd, tau, 0.005);
    const bool open = t >= 0.01 - 1e-9 && t < 0.03 - 1e-9;
    EXPECT_EQ(ode->feetInContact()[0], !open) << "right foot, period from t = " << t;
    EXPECT_TRUE(ode->feetInContact()[1]) << "left foot, period from t = " << t;
    EXPECT_FALSE(ode->nonFootContact());
  }
}

TEST(GroundFaultEngine, AnUnknownFrameAndTheIdealEngineAreRefused) {
  Robot r;
  GroundFault hole;
  hole.time = 1.0;
  hole.frame = "r_sol";
  try {
    engine(r, sim::EngineKind::Ode)->addGroundFault(hole);
    ADD_FAILURE() << "an unknown frame was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--fault no_ground under r_sol: 'r_sol' is not a frame of"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("r_sole l_sole"), std::string::npos) << e.what();
  }
  hole.frame = "r_sole";
  try {
    engine(r, sim::EngineKind::Ideal)->addGroundFault(hole);
    ADD_FAILURE() << "the ideal engine accepted a hole in the ground";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the ideal engine cannot remove the ground"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("use the ode engine"), std::string::npos) << e.what();
  }
}

TEST(GroundFaultEngine, OdeWorldRefusesAnUnknownLinkAndABadWindow) {
  sim::OdeWorld world = sim::OdeWorld::fromUrdfFile(STRIDE_HRP2_URDF);
  sim::GroundHole hole;
  hole.link = "NO_LINK";
  hole.duration = 1.0;
  EXPECT_THROW(world.addGroundHole(hole), std::invalid_argument);
  hole.link = "r_sole";  // a frame welded to the right ankle's body
  hole.start_time = -1.0;
  EXPECT_THROW(world.addGroundHole(hole), std::invalid_argument);
  hole.start_time = 0.0;
  hole.duration = 0.0;
  EXPECT_THROW(world.addGroundHole(hole), std::invalid_argument);
  hole.duration = 0.003;  // steps 0, 1, 2
  EXPECT_EQ(world.addGroundHole(hole), 0);
  EXPECT_TRUE(world.groundOpenUnder("r_sole"));
  EXPECT_TRUE(world.groundOpenUnder("RLEG_LINK5"));  // the same body
  EXPECT_FALSE(world.groundOpenUnder("LLEG_LINK5"));
  world.step();
  world.step();
  EXPECT_TRUE(world.groundOpenUnder("r_sole"));
  world.step();
  EXPECT_FALSE(world.groundOpenUnder("r_sole"));
  EXPECT_THROW((void)world.groundOpenUnder("NO_LINK"), std::out_of_range);
}

}  // namespace
