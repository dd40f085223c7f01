// The standing hierarchy configs/hrp2_stand.xml on HRP-2 in half-sitting, double support:
//  - it loads, solves, and its solution satisfies eq. 2 (Newton–Euler) and eq. 8 (soles fixed) to 1e-8;
//  - the torques published by contact_wrenches (eq. 1) reproduce q̈ through forwardDynamics with the contact
//    forces as external generalized forces: H q̈ + h = [0; τ] + J_cᵀ f;
//  - on an ideal integrator (q̈ integrated exactly over 5 ms steps for 1 s) the robot stays still;
//  - stride-check accepts the file and reports its sizes; --describe documents every type.
#include <array>
#include <cstdio>
#include <memory>
#include <regex>
#include <sstream>

#include "plugin_support.hpp"

namespace stride::wholebody::plugin_test {
namespace {

using core::Controller;
using core::ControllerOptions;
using core::CycleStatus;
using core::RobotState;

const std::string kStand = STRIDE_CONFIGS_DIR "/hrp2_stand.xml";

ControllerOptions options() {
  ControllerOptions o;
  o.plugin_dirs = {STRIDE_WHOLEBODY_PLUGIN_DIR};
  return o;
}

/// The oracle side of one cycle: dynamics and sole terms of the test's own model at the state.
struct Cycle {
  const Model& model = hrp2();
  Data data{model};
  std::array<Contact, 2> soles{rightSole(model), leftSole(model)};
  explicit Cycle(const RobotState& s) {
    const std::vector<FrameIndex> frames{soles[0].frame, soles[1].frame};
    computeCycleTerms(model, data, s.q, s.v, frames);
  }
  /// J_cᵀ f (nv) of the wrench block (7 per sole, right then left).
  Eigen::VectorXd contactForce(const Eigen::VectorXd& w) const {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(model.nv);
    for (int k = 0; k < 2; ++k) {
      const auto f = static_cast<std::size_t>(soles[static_cast<std::size_t>(k)].frame);
      const Vector6 wrench = worldContactWrench(data.frame_rotation[f], soles[static_cast<std::size_t>(k)].parameters,
                                                w.segment<7>(7 * k));
      g += data.frame_jacobian[f].transpose() * wrench;
    }
    return g;
  }
};

/// Checks eq. 2, eq. 8, the unilateral contact, and eq. 1 through forward dynamics for the last command of `c`.
void checkSolution(const Controller& c, const RobotState& s) {
  Cycle o(s);
  const Model& model = o.model;
  const Eigen::VectorXd qdd = c.value("qdd"), w = c.value("wrench");
  ASSERT_EQ(w.size(), 14);
  const Eigen::VectorXd Jf = o.contactForce(w);

  // Eq. 2: the unactuated rows of the inverse dynamics equal those of the contact forces.
  Data d(model);
  const Eigen::VectorXd tau_id = rnea(model, d, s.q, s.v, qdd);
  EXPECT_LE((tau_id.head<6>() - Jf.head<6>()).cwiseAbs().maxCoeff(), 1e-8) << "eq. 2";
  // The soles carry the weight (at rest, up to the small CoM height correction).
  const double weight = totalMass(model) * 9.81;
  EXPECT_NEAR(Jf[2], weight, 0.05 * weight);

  // Eq. 8: the soles do not accelerate.
  for (const Contact& k : o.soles) {
    const auto f = static_cast<std::size_t>(k.frame);
    const Vector6 a = o.data.frame_jacobian[f] * qdd + o.data.frame_bias[f];
    EXPECT_LE(a.cwiseAbs().maxCoeff(), 1e-8) << "eq. 8 at " << model.frames[f].name;
  }
  // Eq. 5-7: λ ≥ 0, CoP inside the sole, torsion bounded.
  for (int k = 0; k < 2; ++k) {
    const auto& p = o.soles[static_cast<std::size_t>(k)].parameters;
    EXPECT_GE(w.segment<4>(7 * k).minCoeff(), -1e-9);
    const Vector6 local = localContactWrench(p, w.segment<7>(7 * k));
    Vector2 cop;
    ASSERT_TRUE(centerOfPressure(local, cop));
    EXPECT_GE(cop.x(), p.x_min - 1e-9);
    EXPECT_LE(cop.x(), p.x_max + 1e-9);
    EXPECT_GE(cop.y(), p.y_min - 1e-9);
    EXPECT_LE(cop.y(), p.y_max + 1e-9);
    EXPECT_LE(std::abs(local[5]), p.torsional * local[2] + 1e-9);
  }

  // Eq. 1: τ with the contact forces as external generalized forces gives back q̈.
  const Eigen::VectorXd tau = c.output("contacts.tau");
  ASSERT_EQ(tau.size(), model.nj);
  Eigen::VectorXd generalized = Jf;
  generalized.tail(model.nj) += tau;
  const Eigen::VectorXd qdd_fd = forwardDynamics(model, d, s.q, s.v, generalized);
  EXPECT_LE((qdd_fd - qdd).cwiseAbs().maxCoeff(), 1e-8 * std::max(1.0, qdd.cwiseAbs().maxCoeff())) << "eq. 1";

  // The per-surface signals agree with the wrench.
  const Eigen::Vector3d fr = c.signal("contacts.right_sole_force"), fl = c.signal("contacts.left_sole_force");
  EXPECT_LE((fr + fl - Jf.head<3>()).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(WholebodyStanding, SolvesAndSatisfiesTheDynamicsAndTheContacts) {
  Controller c(kStand, options());
  const RobotState s = c.initialState();
  const auto& r = c.update(s, 0.0);
  ASSERT_EQ(r.status, CycleStatus::Solved) << r.message;
  checkSolution(c, s);
  // wrench_regularization: at rest in half-sitting (symmetric) both soles carry half the weight, no tangential
  // force between them.
  const double weight = totalMass(hrp2()) * 9.81;
  const Eigen::Vector3d fr = c.signal("contacts.right_sole_force"), fl = c.signal("contacts.left_sole_force");
  EXPECT_NEAR(fr.z(), fl.z(), 1e-3 * weight);
  EXPECT_LE(std::max(fr.head<2>().norm(), fl.head<2>().norm()), 1e-3 * weight);
  // Every whole-body term is satisfied (its residual, published by the core, is 0).
  for (const std::string term : {"dynamics", "wrench_limits", "feet", "com_height"})
    EXPECT_LE(c.signal(term + ".residual").cwiseAbs().maxCoeff(), 1e-8) << term;
}

TEST(WholebodyStanding, SolvesFromPerturbedStates) {
  Controller c(kStand, options());
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    RobotState s = c.initialState();
    const Model& model = hrp2();
    for (int j = 0; j < model.nj; ++j) s.v[6 + j] = 0.2 * u(rng);  // joints moving
    for (int i = 0; i < 6; ++i) s.v[i] = 0.02 * u(rng);           // base drifting a little
    const auto& r = c.update(s, 0.005 * trial);
    ASSERT_EQ(r.status, CycleStatus::Solved) << r.message;
    checkSolution(c, s);
  }
}

TEST(WholebodyStanding, StaysStillOnAnIdealIntegrator) {
  Controller c(kStand, options());
  const Model& model = hrp2();
  RobotState s = c.initialState();
  Data d(model);
  const FrameIndex r_sole = model.frameId("r_sole"), l_sole = model.frameId("l_sole");
  auto placement = [&](FrameIndex f, Vector3& x, Matrix3& R) {
    forwardKinematics(model, d, s.q);
    updateFramePlacement(model, d, f);
    x = d.frame_translation[static_cast<std::size_t>(f)];
    R = d.frame_rotation[static_cast<std::size_t>(f)];
  };
  const Vector3 com0 = centerOfMass(model, d, s.q);
  Vector3 xr0, xl0;
  Matrix3 Rr0, Rl0;
  placement(r_sole, xr0, Rr0);
  placement(l_sole, xl0, Rl0);

  const double dt = 0.005;
  double com_drift = 0.0, foot_drift = 0.0, foot_turn = 0.0;
  Eigen::VectorXd q_next(model.nq);
  for (int k = 0; k < 200; ++k) {
    const auto& r = c.update(s, k * dt);
    ASSERT_EQ(r.status, CycleStatus::Solved) << "cycle " << k << ": " << r.message;
    const Eigen::VectorXd a = c.value("qdd");
    // Exact for a constant acceleration over the step: q ⊕ (v + a dt/2) dt, v + a dt.
    integrate(model, s.q, s.v + 0.5 * dt * a, dt, q_next);
    s.q = q_next;
    s.v += dt * a;
    com_drift = std::max(com_drift, (centerOfMass(model, d, s.q) - com0).norm());
    Vector3 xr, xl;
    Matrix3 Rr, Rl;
    placement(r_sole, xr, Rr);
    placement(l_sole, xl, Rl);
    foot_drift = std::max({foot_drift, (xr - xr0).norm(), (xl - xl0).norm()});
    foot_turn = std::max({foot_turn, logSO3(Rr * Rr0.transpose()).norm(), logSO3(Rl * Rl0.transpose()).norm()});
  }
  EXPECT_LT(com_drift, 1e-3) << "CoM drift (m)";
  EXPECT_LT(foot_drift, 1e-6) << "sole drift (m)";
  EXPECT_LT(foot_turn, 1e-6) << "sole rotation (rad)";
  EXPECT_LT(s.v.cwiseAbs().maxCoeff(), 1e-2) << "the robot comes to rest";
  std::ostringstream report;
  report << std::scientific << "CoM drift " << com_drift << " m, sole drift " << foot_drift << " m, sole rotation "
         << foot_turn << " rad, max |v| " << s.v.cwiseAbs().maxCoeff();
  RecordProperty("drift", report.str());
}

/// The standing levels plus a term that fails on demand, under failure policy `policy`.
std::string standingWithFault(const std::string& policy) {
  return header("    <component name=\"contacts\" type=\"contact_wrenches\" surfaces=\"both\"/>\n") +
         "  <failure policy=\"" + policy + "\"/>\n"
         "  <hierarchy>\n"
         "    <level name=\"bounds\"><term type=\"friction_cone\"/><term type=\"joint_acceleration_limits\"/></level>\n"
         "    <level name=\"whole_body\"><term type=\"newton_euler\"/><term type=\"contact_wrench_limits\"/>"
         "<term type=\"contact_maintenance\"/><term type=\"com_height\"/></level>\n"
         "    <level name=\"objectives\"><term type=\"frame_orientation\" frame=\"torso\"/><term type=\"joint_pd\"/>"
         "<term name=\"fault\" type=\"fail_on_demand\"/></level>\n"
         "  </hierarchy>\n</stride>\n";
}

/// Static share of the weight of one of M flat soles: λ_k = (m g / M) √(1 + μ²) / 4, no moment.
Eigen::VectorXd staticShare(int M) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(7);
  w.head<4>().setConstant(totalMass(hrp2()) * 9.81 / M * std::sqrt(1.0 + 0.3 * 0.3) / 4.0);
  return w;
}

TEST(WholebodyStanding, HotStartKeepsTheWrenchOfASoleThatStaysInSupport) {
  // Policy "last": a failed cycle sends the hot-start guess, so the command shows what shiftGuess built.
  Controller c(writeFile("fault_last.xml", standingWithFault("last")));
  const RobotState s = c.initialState();
  ASSERT_EQ(c.update(s, 0.0).status, CycleStatus::Solved);
  const Eigen::VectorXd w0 = c.value("wrench");
  ASSERT_EQ(w0.size(), 14);
  EXPECT_GT((w0.head<7>() - staticShare(2)).cwiseAbs().maxCoeff(), 1e-6);  // the solution is not the static share

  c.setParameter("fault", "fail", true);
  c.setParameterText("contacts", "surfaces", "right_sole");  // the left sole lifts
  ASSERT_EQ(c.update(s, 0.005).status, CycleStatus::Fallback);
  EXPECT_LE((c.value("wrench") - w0.head<7>()).cwiseAbs().maxCoeff(), 1e-12) << "the right sole keeps its wrench";

  c.setParameterText("contacts", "surfaces", "both");  // the left sole lands
  ASSERT_EQ(c.update(s, 0.01).status, CycleStatus::Fallback);
  const Eigen::VectorXd w2 = c.value("wrench");
  ASSERT_EQ(w2.size(), 14);
  EXPECT_LE((w2.head<7>() - w0.head<7>()).cwiseAbs().maxCoeff(), 1e-12) << "the right sole keeps its wrench";
  EXPECT_LE((w2.tail<7>() - staticShare(2)).cwiseAbs().maxCoeff(), 1e-9) << "the landing sole starts at its share";

  c.setParameterText("contacts", "surfaces", "left_sole");
  ASSERT_EQ(c.update(s, 0.015).status, CycleStatus::Fallback);
  EXPECT_LE((c.value("wrench") - w2.tail<7>()).cwiseAbs().maxCoeff(), 1e-12) << "the left sole keeps its wrench";
}

TEST(WholebodyStanding, SafeValueIsTheStaticShareOfTheWeight) {
  Controller c(writeFile("fault_safe.xml", standingWithFault("safe")));
  c.setParameter("fault", "fail", true);
  const RobotState s = c.initialState();
  ASSERT_EQ(c.update(s, 0.0).status, CycleStatus::Fallback);
  const Eigen::VectorXd w = c.value("wrench");
  ASSERT_EQ(w.size(), 14);
  EXPECT_LE((w.head<7>() - staticShare(2)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((w.tail<7>() - staticShare(2)).cwiseAbs().maxCoeff(), 1e-9);
  // The two soles together carry the weight, vertically.
  const Eigen::Vector3d f = c.signal("contacts.right_sole_force") + c.signal("contacts.left_sole_force");
  EXPECT_NEAR(f.z(), totalMass(hrp2()) * 9.81, 1e-9 * totalMass(hrp2()) * 9.81);
  EXPECT_LE(f.head<2>().cwiseAbs().maxCoeff(), 1e-9);
}

std::string run(const std::string& arguments, int* status) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((std::string(STRIDE_CHECK_EXE) + " " + arguments + " 2>&1").c_str(), "r"),
                                             pclose);
  std::array<char, 4096> buffer{};
  while (pipe && fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  *status = pclose(pipe.release());
  return out;
}

TEST(WholebodyStanding, StrideCheckAcceptsTheFile) {
  int status = -1;
  const std::string json = run(kStand + " --json --plugin-path " STRIDE_WHOLEBODY_PLUGIN_DIR, &status);
  ASSERT_EQ(status, 0) << json;
  // 36 accelerations + 2 × 7 wrench variables; bounds 2 × 4 λ + 30 joints; whole body 6 + 12 + 1 equalities,
  // 12 inequalities; objectives 3 + 30 + 14 equalities.
  EXPECT_NE(json.find("\"variables\": 50"), std::string::npos) << json;
  const std::regex level("\\{\"name\": \"([a-z_]+)\", \"equalities\": ([0-9]+), \"inequalities\": ([0-9]+), \"bounds\": ([0-9]+)\\}");
  std::vector<std::string> found;
  for (auto it = std::sregex_iterator(json.begin(), json.end(), level); it != std::sregex_iterator(); ++it)
    found.push_back((*it)[1].str() + " " + (*it)[2].str() + " " + (*it)[3].str() + " " + (*it)[4].str());
  EXPECT_EQ(found, (std::vector<std::string>{"bounds 0 0 38", "whole_body 19 12 0", "objectives 47 0 0"})) << json;
}

TEST(WholebodyStanding, EveryTypeIsDescribedWithUnitsAndDocs) {
  struct Described {
    std::string type;
    std::vector<std::string> load, live;  // parameters read at load time, parameters that change between cycles
  };
  const std::vector<Described> types = {
      {"contact_wrenches", {"robot", "schedule"}, {"surfaces", "friction", "torsional", "effort_guard", "max_torque_rate",
                                              "missing_contact_speed", "missing_contact_cycles"}},
      {"fixed_support", {"robot"}, {"surfaces"}},
      {"newton_euler", {"contacts"}, {}},
      {"friction_cone", {"contacts"}, {}},
      {"contact_wrench_limits", {"contacts"}, {"cop_margin"}},
      {"contact_maintenance", {"contacts"}, {"kd"}},
      {"wrench_regularization", {"contacts"}, {"moment_weight"}},
      {"joint_acceleration_limits", {"robot"}, {"horizon", "max_acceleration", "velocity_limits", "velocity_horizon"}},
      {"joint_torque_limits", {"contacts"}, {"scale"}},
      {"com_coupling", {"robot", "variable"}, {}},
      {"com_height", {"robot"}, {"height", "kp", "kd"}},
      {"frame_position", {"robot", "frame"},
       {"target", "target_velocity", "target_acceleration", "kp", "kd", "max_velocity", "max_acceleration"}},
      {"frame_orientation", {"robot", "frame"}, {"rpy", "quaternion", "kp", "kd"}},
      {"joint_pd", {"robot"}, {"kp", "kd", "kp_groups", "kd_groups", "joints", "posture", "reference"}},
  };
  // The constraints the declarations give, printed after the doc.
  const std::vector<std::array<std::string, 3>> constraints = {
      {"contact_wrenches", "friction", "(>= 1e-09)"},
      {"contact_wrenches", "torsional", "(>= 0)"},
      {"contact_wrench_limits", "cop_margin", "(>= 0)"},
      {"joint_torque_limits", "scale", "(in [1e-09, 1])"},
      {"joint_acceleration_limits", "max_acceleration", "(>= 1e-09, inf allowed)"},
      {"joint_acceleration_limits", "velocity_horizon", "(>= 1e-09)"},
      {"contact_wrenches", "max_torque_rate", "(>= 1e-09, inf allowed)"},
      {"contact_wrenches", "missing_contact_speed", "(>= 1e-09, inf allowed)"},
      {"contact_wrenches", "missing_contact_cycles", "(>= 1)"},
      {"frame_position", "max_velocity", "(>= 1e-09, inf allowed)"},
      {"joint_pd", "kp", "(>= 0)"},
      {"newton_euler", "contacts", "(providing stride::wholebody::plugin::ContactWrenches)"},
  };
  for (const auto& [type, load, live] : types) {
    int status = -1;
    const std::string text = run("--describe " + type + " --plugin-path " STRIDE_WHOLEBODY_PLUGIN_DIR, &status);
    ASSERT_EQ(status, 0) << text;
    EXPECT_NE(text.find("stride_wholebody"), std::string::npos) << text;
    const auto expectLine = [&](const std::string& p, const std::string& when) {
      // name, type, unit, load/live, default and doc on one line (a long name may touch the type column)
      const std::regex line("\n    " + p + " *(component|real|int|bool|string|vector|vec3|frame) +[^ ]+ +" + when +
                            " +(default|required)[^\n]*[a-z]{3}");
      EXPECT_TRUE(std::regex_search(text, line)) << type << ": " << p << " (" << when << ")\n" << text;
    };
    for (const auto& p : load) expectLine(p, "load");
    for (const auto& p : live) expectLine(p, "live");
    for (const auto& [t, p, constraint] : constraints) {
      if (t != type) continue;
      const std::regex line("\n    " + p + " [^\n]*" + std::regex_replace(constraint, std::regex(R"([()\[\].])"), R"(\$&)") + "\n");
      EXPECT_TRUE(std::regex_search(text, line)) << type << ": " << p << " " << constraint << "\n" << text;
    }
  }
}

}  // namespace
}  // namespace stride::wholebody::plugin_test
