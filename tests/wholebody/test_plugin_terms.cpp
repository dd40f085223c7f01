// Every term type of stride_wholebody loaded from a hierarchy file through the Controller: its rows in the
// assembled hierarchy equal the row library's (called by the test on its own model and data), for double and
// both single supports, at random states; the generic residual signal; run-time parameter changes; errors.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "plugin_support.hpp"

namespace stride::wholebody::plugin_test {
namespace {

using core::Controller;
using core::ControllerOptions;
using core::RobotState;

constexpr double kTol = 1e-10;

/// One level per term (weights 1), so each term's rows appear unscaled and alone.
std::string allTerms(const std::string& support) {
  return header(scriptedContacts(support, "    <component name=\"preview\" type=\"com_acc_block\"/>\n")) +
         "  <hierarchy>\n"
         "    <level name=\"bounds\">\n"
         "      <term name=\"cone\" type=\"friction_cone\"/>\n"
         "      <term name=\"limits\" type=\"joint_acceleration_limits\" horizon=\"0.2\" max_acceleration=\"40\"/>\n"
         "    </level>\n"
         "    <level name=\"l1\"><term name=\"dynamics\" type=\"newton_euler\"/></level>\n"
         "    <level name=\"l2\"><term name=\"wrench_limits\" type=\"contact_wrench_limits\"/></level>\n"
         "    <level name=\"l3\"><term name=\"feet\" type=\"contact_maintenance\" kd=\"3\"/></level>\n"
         "    <level name=\"l4\"><term name=\"torques\" type=\"joint_torque_limits\" scale=\"0.8\"/></level>\n"
         "    <level name=\"l5\"><term name=\"com\" type=\"com_coupling\"/></level>\n"
         "    <level name=\"l6\"><term name=\"height\" type=\"com_height\" height=\"0.7\" kp=\"50\" kd=\"14\"/></level>\n"
         "    <level name=\"l7\"><term name=\"hand\" type=\"frame_position\" frame=\"r_hand\" target=\"0.3 -0.2 0.9\""
         " kp=\"16\" kd=\"8\" max_velocity=\"0.5\"/></level>\n"
         "    <level name=\"l8\"><term name=\"torso\" type=\"frame_orientation\" frame=\"torso\" rpy=\"0.1 -0.2 0.3\""
         " kp=\"9\" kd=\"6\"/></level>\n"
         "    <level name=\"l9\"><term name=\"posture\" type=\"joint_pd\" kp=\"10\" kd=\"6\""
         " kp_groups=\"RLEG_=0 LLEG_=0 RARM_=4 RARM_JOINT6=1\" kd_groups=\"RARM_=3\"/></level>\n"
         "    <level name=\"l10\"><term name=\"regularization\" type=\"wrench_regularization\" moment_weight=\"5\"/></level>\n"
         "  </hierarchy>\n</stride>\n";
}

/// The oracle side: the test's own model and data at the controller's state.
struct Oracle {
  const Model& model = hrp2();
  Data data{model};
  std::vector<Contact> supports;
  FrameIndex r_sole = model.frameId("r_sole"), l_sole = model.frameId("l_sole");
  FrameIndex hand = model.frameId("r_hand"), torso = model.frameId("torso");

  Oracle(const RobotState& s, const std::string& support) {
    const std::vector<FrameIndex> frames{r_sole, l_sole, hand, torso};
    computeCycleTerms(model, data, s.q, s.v, frames);
    if (support != "left") supports.push_back(rightSole(model));
    if (support != "right") supports.push_back(leftSole(model));
  }
};

void expectNear(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected, const std::string& what) {
  ASSERT_EQ(actual.rows(), expected.rows()) << what;
  ASSERT_EQ(actual.cols(), expected.cols()) << what;
  const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), kTol * scale) << what;
}

/// lb ≤ A x ≤ ub with an infinite side compared exactly.
void expectBounds(const Eigen::VectorXd& actual, const Eigen::VectorXd& expected, const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (Eigen::Index i = 0; i < actual.size(); ++i) {
    if (std::isinf(expected[i])) EXPECT_EQ(actual[i], expected[i]) << what << " row " << i;
    else EXPECT_NEAR(actual[i], expected[i], kTol * std::max(1.0, std::abs(expected[i]))) << what << " row " << i;
  }
}

/// Rotation about one axis, written out (oracle for the rpy parameter).
Matrix3 rotX(double a) { Matrix3 R; R << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a); return R; }
Matrix3 rotY(double a) { Matrix3 R; R << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a); return R; }
Matrix3 rotZ(double a) { Matrix3 R; R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1; return R; }

class WholebodyTerms : public ::testing::TestWithParam<std::string> {};

TEST_P(WholebodyTerms, RowsEqualTheRowLibrary) {
  const std::string support = GetParam();
  Controller c(writeFile("all_" + support + ".xml", allTerms(support)));
  const Model& model = hrp2();
  const int nj = model.nj, nv = model.nv;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 3; ++trial) {
    const RobotState s = randomState(model, rng);
    c.assemble(s, 0.01 * trial);
    Oracle o(s, support);
    const int M = static_cast<int>(o.supports.size());
    const Columns qdd = columns(c, "qdd"), wrench = columns(c, "wrench"), com = columns(c, "com_acc");
    ASSERT_EQ(qdd.size, nv);
    ASSERT_EQ(wrench.size, 7 * M);
    ASSERT_EQ(com.size, 2);

    // Simple bounds: λ ≥ 0 for each support, then eq. 9 for every joint.
    const auto& B = c.hierarchy().bounds;
    ASSERT_TRUE(c.hierarchy().has_bounds);
    ASSERT_EQ(B.count, 4 * M + nj);
    for (int k = 0; k < M; ++k)
      for (int e = 0; e < 4; ++e) {
        EXPECT_EQ(B.index[static_cast<std::size_t>(4 * k + e)], wrench.offset + 7 * k + e);
        EXPECT_EQ(B.lb[4 * k + e], 0.0);
        EXPECT_EQ(B.ub[4 * k + e], std::numeric_limits<double>::infinity());
      }
    Eigen::VectorXd lb(nj), ub(nj);
    // The velocity limits are held for h = max(velocity_horizon, the cycle's Δt): 5 ms, then Δt = 10 ms.
    const double h = std::max(0.005, trial > 0 ? 0.01 : 0.0);
    jointAccelerationBounds(model, s.q, s.v, {.horizon = 0.2, .max_acceleration = 40.0, .velocity_horizon = h}, lb, ub);
    for (int j = 0; j < nj; ++j) {
      EXPECT_EQ(B.index[static_cast<std::size_t>(4 * M + j)], qdd.offset + 6 + j);
      EXPECT_NEAR(B.lb[4 * M + j], lb[j], kTol);
      EXPECT_NEAR(B.ub[4 * M + j], ub[j], kTol);
    }

    {  // eq. 2
      Eigen::MatrixXd Aq(6, nv), Aw(6, 7 * M);
      Eigen::VectorXd b(6);
      newtonEulerRows(model, o.data, o.supports, Aq, Aw, b);
      const TermRows t = findTerm(c, "dynamics");
      expectNear(rowsOf(c, t, qdd), Aq, "newton_euler qdd");
      expectNear(rowsOf(c, t, wrench), Aw, "newton_euler wrench");
      expectBounds(lowerOf(c, t), b, "newton_euler lb");
      expectBounds(upperOf(c, t), b, "newton_euler ub");
    }
    {  // eq. 6-7: block diagonal over the supports
      Eigen::MatrixXd Aw = Eigen::MatrixXd::Zero(6 * M, 7 * M);
      Eigen::VectorXd l(6 * M), u(6 * M);
      for (int k = 0; k < M; ++k) {
        Eigen::MatrixXd A(6, 7);
        Eigen::VectorXd lk(6), uk(6);
        contactWrenchRows(o.supports[static_cast<std::size_t>(k)].parameters, A, lk, uk);
        Aw.block(6 * k, 7 * k, 6, 7) = A;
        l.segment(6 * k, 6) = lk;
        u.segment(6 * k, 6) = uk;
      }
      const TermRows t = findTerm(c, "wrench_limits");
      ASSERT_EQ(t.rows, 6 * M);
      expectNear(rowsOf(c, t, wrench), Aw, "contact_wrench_limits wrench");
      expectNear(rowsOf(c, t, qdd), Eigen::MatrixXd::Zero(6 * M, nv), "contact_wrench_limits qdd");
      expectBounds(lowerOf(c, t), l, "contact_wrench_limits lb");
      expectBounds(upperOf(c, t), u, "contact_wrench_limits ub");
    }
    {  // eq. 8 with a_c = −3 v_c
      Eigen::MatrixXd Aq(6 * M, nv);
      Eigen::VectorXd b(6 * M);
      for (int k = 0; k < M; ++k) {
        const FrameIndex f = o.supports[static_cast<std::size_t>(k)].frame;
        Eigen::MatrixXd A(6, nv);
        Eigen::VectorXd bk(6);
        const Vector6 a_c = -3.0 * o.data.frame_jacobian[static_cast<std::size_t>(f)] * s.v;
        contactMaintenanceRows(model, o.data, f, A, bk, a_c);
        Aq.middleRows(6 * k, 6) = A;
        b.segment(6 * k, 6) = bk;
      }
      const TermRows t = findTerm(c, "feet");
      expectNear(rowsOf(c, t, qdd), Aq, "contact_maintenance qdd");
      expectBounds(lowerOf(c, t), b, "contact_maintenance lb");
      expectBounds(upperOf(c, t), b, "contact_maintenance ub");
    }
    {  // torque limits, scale 0.8
      Eigen::MatrixXd Aq(nj, nv), Aw(nj, 7 * M);
      Eigen::VectorXd l(nj), u(nj);
      torqueLimitRows(model, o.data, o.supports, Aq, Aw, l, u, 0.8);
      const TermRows t = findTerm(c, "torques");
      expectNear(rowsOf(c, t, qdd), Aq, "joint_torque_limits qdd");
      expectNear(rowsOf(c, t, wrench), Aw, "joint_torque_limits wrench");
      expectBounds(lowerOf(c, t), l, "joint_torque_limits lb");
      expectBounds(upperOf(c, t), u, "joint_torque_limits ub");
    }
    {  // eq. 15
      Eigen::MatrixXd Aq(2, nv), Ac(2, 2);
      Eigen::VectorXd b(2);
      comCouplingRows(model, o.data, Aq, Ac, b);
      const TermRows t = findTerm(c, "com");
      expectNear(rowsOf(c, t, qdd), Aq, "com_coupling qdd");
      expectNear(rowsOf(c, t, com), Ac, "com_coupling com_acc");
      expectBounds(lowerOf(c, t), b, "com_coupling lb");
    }
    {  // CoM height
      Eigen::MatrixXd Aq(1, nv);
      Eigen::VectorXd b(1);
      comHeightRow(model, o.data, s.v, {0.7, 50.0, 14.0}, Aq, b);
      const TermRows t = findTerm(c, "height");
      expectNear(rowsOf(c, t, qdd), Aq, "com_height qdd");
      expectBounds(lowerOf(c, t), b, "com_height lb");
      expectBounds(upperOf(c, t), b, "com_height ub");
    }
    {  // eq. 17
      Eigen::MatrixXd Aq(3, nv);
      Eigen::VectorXd b(3);
      PositionReference ref;
      ref.position = Vector3(0.3, -0.2, 0.9);
      framePositionTaskRows(model, o.data, o.hand, s.v, ref, {16.0, 8.0, 0.5, kInfinity}, Aq, b);
      const TermRows t = findTerm(c, "hand");
      expectNear(rowsOf(c, t, qdd), Aq, "frame_position qdd");
      expectBounds(lowerOf(c, t), b, "frame_position lb");
    }
    {  // eq. 18 with R* = Rz(0.3) Ry(−0.2) Rx(0.1)
      Eigen::MatrixXd Aq(3, nv);
      Eigen::VectorXd b(3);
      OrientationReference ref;
      ref.rotation = rotZ(0.3) * rotY(-0.2) * rotX(0.1);
      ref.kp = 9.0;
      ref.kd = 6.0;
      frameOrientationTaskRows(model, o.data, o.torso, s.v, ref, Aq, b);
      const TermRows t = findTerm(c, "torso");
      expectNear(rowsOf(c, t, qdd), Aq, "frame_orientation qdd");
      expectBounds(lowerOf(c, t), b, "frame_orientation lb");
    }
    {  // λ = 0, 5 μ = 0 per support (the row weights are applied to the rows)
      Eigen::VectorXd d(7 * M);
      for (int k = 0; k < M; ++k) d.segment<7>(7 * k) << 1, 1, 1, 1, 5, 5, 5;
      const TermRows t = findTerm(c, "regularization");
      expectNear(rowsOf(c, t, wrench), Eigen::MatrixXd(d.asDiagonal()), "wrench_regularization wrench");
      expectNear(rowsOf(c, t, qdd), Eigen::MatrixXd::Zero(7 * M, nv), "wrench_regularization qdd");
      expectBounds(lowerOf(c, t), Eigen::VectorXd::Zero(7 * M), "wrench_regularization lb");
    }
    {  // eq. 19, gains by prefix (longest wins), reference = half-sitting
      Eigen::VectorXd kp = Eigen::VectorXd::Constant(nj, 10.0), kd = Eigen::VectorXd::Constant(nj, 6.0);
      for (int j = 0; j < nj; ++j) {
        const std::string& n = model.joints[static_cast<std::size_t>(j)].name;
        if (n.starts_with("RLEG_") || n.starts_with("LLEG_")) kp[j] = 0.0;
        if (n.starts_with("RARM_")) kp[j] = 4.0, kd[j] = 3.0;
        if (n == "RARM_JOINT6") kp[j] = 1.0;
      }
      const Eigen::VectorXd q_ref = c.initialState().q.tail(nj);
      EXPECT_NEAR(q_ref[model.jointIndex("RLEG_JOINT3")], 0.872665, 1e-12);  // half-sitting knee
      Eigen::MatrixXd Aq(nj, nv);
      Eigen::VectorXd b(nj);
      jointPDRows(model, s.q, s.v, q_ref, kp, kd, Aq, b);
      const TermRows t = findTerm(c, "posture");
      expectNear(rowsOf(c, t, qdd), Aq, "joint_pd qdd");
      expectBounds(lowerOf(c, t), b, "joint_pd lb");
    }
  }
}

TEST_P(WholebodyTerms, ResidualSignalIsTheViolationOfTheRows) {
  const std::string support = GetParam();
  Controller c(writeFile("res_" + support + ".xml", allTerms(support)));
  std::mt19937 rng(11);
  RobotState s = c.initialState();
  s.v = 0.05 * Eigen::VectorXd::Random(s.v.size());
  const auto& r = c.update(s, 0.0);
  ASSERT_NE(r.status, core::CycleStatus::Fallback) << r.message;
  const Eigen::VectorXd x = c.command();
  for (const std::string term : {"dynamics", "wrench_limits", "feet", "torques", "com", "height", "hand", "torso", "posture",
                                 "regularization"}) {
    const TermRows t = findTerm(c, term);
    const auto& level = c.hierarchy().levels[static_cast<std::size_t>(t.level)];
    const Eigen::VectorXd Ax = level.A.block(t.first, 0, t.rows, x.size()) * x;
    const Eigen::VectorXd lo = level.lb.segment(t.first, t.rows), hi = level.ub.segment(t.first, t.rows);
    Eigen::VectorXd expected = Ax - Ax.cwiseMax(lo).cwiseMin(hi);
    if (term == "regularization")  // residuals are reported in the term's units: the moment rows' weight 5 out
      for (Eigen::Index i = 0; i < expected.size(); ++i) expected[i] /= (i % 7 < 4 ? 1.0 : 5.0);
    const auto residual = c.signal(term + ".residual");
    ASSERT_EQ(residual.size(), t.rows) << term;
    EXPECT_LE((residual - expected).cwiseAbs().maxCoeff(), 1e-9) << term;
  }
  // Simple-bound terms: x_j − clamp(x_j, lb, ub) per bound, in the order the term set them.
  const auto& B = c.hierarchy().bounds;
  int first = 0;
  for (const std::string term : {"cone", "limits"}) {
    const auto residual = c.signal(term + ".residual");
    const TermRows t = findTerm(c, term);
    ASSERT_EQ(residual.size(), t.rows) << term;
    for (int i = 0; i < t.rows; ++i) {
      const auto k = static_cast<std::size_t>(first + i);
      const double v = x[B.index[k]];
      EXPECT_NEAR(residual[i], v - std::clamp(v, B.lb[first + i], B.ub[first + i]), 1e-12) << term << " " << i;
    }
    first += t.rows;
  }
  // The first level (eq. 2 alone) is always satisfiable: its residual is zero.
  EXPECT_LE(c.signal("dynamics.residual").cwiseAbs().maxCoeff(), 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Supports, WholebodyTerms, ::testing::Values("both", "right", "left"));

TEST(WholebodyTermDefaults, ComHeightFromTheDescriptionAndOrientationFromTheFirstCycle) {
  const std::string xml = header("    <component name=\"support\" type=\"fixed_support\"/>\n"
                                 "    <component name=\"contacts\" type=\"contact_wrenches\" schedule=\"support\"/>\n") +
                          "  <hierarchy>\n"
                          "    <level name=\"a\"><term name=\"height\" type=\"com_height\"/></level>\n"
                          "    <level name=\"b\"><term name=\"torso\" type=\"frame_orientation\" frame=\"torso\"/></level>\n"
                          "  </hierarchy>\n</stride>\n";
  Controller c(writeFile("defaults.xml", xml));
  const Model& model = hrp2();
  std::mt19937 rng(3);
  const RobotState s0 = randomState(model, rng);
  c.assemble(s0, 0.0);
  Oracle o0(s0, "both");
  {
    Eigen::MatrixXd Aq(1, model.nv);
    Eigen::VectorXd b(1);
    comHeightRow(model, o0.data, s0.v, {0.8145, 100.0, 20.0}, Aq, b);  // hrp2.robot.xml <com_height value>
    expectBounds(lowerOf(c, findTerm(c, "height")), b, "com_height from the description");
  }
  // The orientation target is the torso's orientation at the first cycle, held afterwards.
  const RobotState s1 = randomState(model, rng);
  c.assemble(s1, 0.005);
  Oracle o1(s1, "both");
  OrientationReference ref;
  ref.rotation = o0.data.frame_rotation[static_cast<std::size_t>(o0.torso)];
  Eigen::MatrixXd Aq(3, model.nv);
  Eigen::VectorXd b(3);
  frameOrientationTaskRows(model, o1.data, o1.torso, s1.v, ref, Aq, b);
  expectBounds(lowerOf(c, findTerm(c, "torso")), b, "frame_orientation holds the first orientation");
  // Both soles of the description are in support.
  EXPECT_EQ(columns(c, "wrench").size, 14);
}

TEST(WholebodyTermDefaults, JointPdReferenceIsHalfSittingUnlessGiven) {
  const std::string xml = header("") +
                          "  <hierarchy>\n    <level name=\"a\"><term name=\"posture\" type=\"joint_pd\" kp=\"4\" kd=\"0\"/></level>\n"
                          "  </hierarchy>\n</stride>\n";
  Controller c(writeFile("joint_pd_reference.xml", xml));
  const Model& model = hrp2();
  RobotState s = c.initialState();
  s.q.tail(model.nj).setZero();  // away from half-sitting, at rest
  auto b = [&] {
    c.assemble(s, 0.0);
    return Eigen::VectorXd(lowerOf(c, findTerm(c, "posture")));
  };
  // Default: the description's default posture (half_sitting): b = kp (q_half_sitting − 0).
  const int knee = model.jointIndex("RLEG_JOINT3");
  EXPECT_NEAR(b()[knee], 4.0 * 0.872665, 1e-12);
  c.setParameterText("posture", "posture", "half_sitting");
  EXPECT_NEAR(b()[knee], 4.0 * 0.872665, 1e-12);
  EXPECT_THROW(c.setParameterText("posture", "posture", "crouching"), core::ConfigError);
  // An explicit reference overrides the posture.
  Eigen::VectorXd reference = Eigen::VectorXd::LinSpaced(model.nj, -0.3, 0.3);
  c.setParameter("posture", "reference", reference);
  expectBounds(b(), 4.0 * reference, "joint_pd with an explicit reference");
  EXPECT_THROW(c.setParameter("posture", "reference", Eigen::VectorXd(Eigen::VectorXd::Zero(3))), core::ConfigError);
}

TEST(WholebodyContactsStandalone, ContactWrenchesWithFixedSurfacesNeedNoSchedule) {
  const auto xml = [](const std::string& surfaces) {
    return header("    <component name=\"contacts\" type=\"contact_wrenches\" surfaces=\"" + surfaces + "\"/>\n") +
           "  <hierarchy>\n    <level name=\"a\"><term name=\"feet\" type=\"contact_maintenance\"/>"
           "<term name=\"dynamics\" type=\"newton_euler\"/></level>\n  </hierarchy>\n</stride>\n";
  };
  const Model& model = hrp2();
  std::mt19937 rng(23);
  const RobotState s = randomState(model, rng);
  for (const std::string surfaces : {"both", "right_sole", "left_sole"}) {
    Controller c(writeFile("standalone_" + surfaces + ".xml", xml(surfaces)));
    c.assemble(s, 0.0);
    Oracle o(s, surfaces == "both" ? "both" : surfaces == "right_sole" ? "right" : "left");
    const int M = static_cast<int>(o.supports.size());
    ASSERT_EQ(columns(c, "wrench").size, 7 * M) << surfaces;
    Eigen::MatrixXd Aq(6, model.nv), Aw(6, 7 * M);
    Eigen::VectorXd b(6);
    newtonEulerRows(model, o.data, o.supports, Aq, Aw, b);
    const TermRows t = findTerm(c, "dynamics");
    expectNear(rowsOf(c, t, columns(c, "wrench")), Aw, "newton_euler wrench, surfaces=" + surfaces);
    EXPECT_EQ(findTerm(c, "feet").rows, 6 * M);
  }
  // The fixed set changes between cycles.
  Controller c(writeFile("standalone_switch.xml", xml("both")));
  c.setParameterText("contacts", "surfaces", "left_sole");
  c.assemble(s, 0.0);
  EXPECT_EQ(columns(c, "wrench").size, 7);
  EXPECT_THROW(c.setParameterText("contacts", "surfaces", "left_foot"), core::ConfigError);
  EXPECT_EQ(std::get<std::string>(c.parameter("contacts", "surfaces")), "left_sole");
  // With a schedule, surfaces is not the contact_wrenches' to change.
  Controller with_schedule(writeFile("with_schedule.xml", allTerms("both")));
  EXPECT_THROW(with_schedule.setParameterText("contacts", "surfaces", "both"), core::ConfigError);
}

TEST(WholebodyTermsHotStart, RowStatusesFollowTheirSole) {
  // A strong forward lean of the torso pushes the CoPs to the front edges of the soles: some CoP rows and some
  // cone bounds are active in the final active set, which is the next cycle's guess.
  const std::string xml =
      header("    <component name=\"contacts\" type=\"contact_wrenches\" surfaces=\"both\"/>\n") +
      "  <hierarchy>\n"
      "    <level name=\"bounds\"><term name=\"cone\" type=\"friction_cone\"/></level>\n"
      "    <level name=\"whole_body\"><term name=\"dynamics\" type=\"newton_euler\"/>"
      "<term name=\"wrench_limits\" type=\"contact_wrench_limits\"/><term name=\"feet\" type=\"contact_maintenance\"/></level>\n"
      "    <level name=\"objectives\"><term name=\"torso\" type=\"frame_orientation\" frame=\"torso\" rpy=\"0 0.8 0.3\" kp=\"400\" kd=\"40\"/>"
      "<term name=\"posture\" type=\"joint_pd\" weight=\"0.01\"/></level>\n"
      "  </hierarchy>\n</stride>\n";
  Controller c(writeFile("hot_start.xml", xml));
  const RobotState s = c.initialState();
  auto statuses = [&](int count) {
    const TermRows t = findTerm(c, "wrench_limits");
    const auto& st = c.hierarchy().levels[static_cast<std::size_t>(t.level)].status;
    std::vector<hqp::RowStatus> rows(st.begin() + t.first, st.begin() + t.first + count);
    const auto& b = c.hierarchy().bounds.status;
    std::vector<hqp::RowStatus> bounds(b.begin(), b.begin() + 2 * count / 3);  // 4 bounds per 6 rows
    return std::make_pair(rows, bounds);
  };
  auto active = [](const std::vector<hqp::RowStatus>& v, std::size_t from, std::size_t to) {
    return std::any_of(v.begin() + from, v.begin() + to, [](hqp::RowStatus r) { return r != hqp::RowStatus::Inactive; });
  };
  const auto& r = c.update(s, 0.0);
  ASSERT_EQ(r.status, core::CycleStatus::Solved) << r.message;
  const auto both = statuses(12);
  ASSERT_TRUE(active(both.first, 6, 12)) << "precondition: an active CoP row of the left sole";
  ASSERT_TRUE(active(both.first, 0, 6)) << "precondition: an active CoP row of the right sole";
  ASSERT_FALSE(std::equal(both.first.begin(), both.first.begin() + 6, both.first.begin() + 6))
      << "precondition: the soles' statuses differ, so keeping row i as row i would be caught";

  c.setParameterText("contacts", "surfaces", "left_sole");  // the right sole lifts: the left rows move up
  c.assemble(s, 0.005);
  const auto left = statuses(6);
  EXPECT_TRUE(std::equal(left.first.begin(), left.first.end(), both.first.begin() + 6));
  EXPECT_TRUE(std::equal(left.second.begin(), left.second.end(), both.second.begin() + 4));

  Controller d(writeFile("hot_start_2.xml", xml));
  ASSERT_EQ(d.update(s, 0.0).status, core::CycleStatus::Solved);
  d.setParameterText("contacts", "surfaces", "right_sole");  // the left sole lifts: the right rows stay
  d.assemble(s, 0.005);
  const TermRows t = findTerm(d, "wrench_limits");
  const auto& st = d.hierarchy().levels[static_cast<std::size_t>(t.level)].status;
  EXPECT_TRUE(std::equal(st.begin() + t.first, st.begin() + t.first + 6, both.first.begin()));
}

TEST(WholebodyTermsRuntime, TargetsAndSupportsChangeBetweenCycles) {
  Controller c(writeFile("runtime.xml", allTerms("both")));
  const Model& model = hrp2();
  std::mt19937 rng(5);
  const RobotState s = randomState(model, rng);
  Oracle o(s, "both");

  c.setParameter("hand", "target", Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_THROW(c.setParameterText("torso", "quaternion", "0 0 0.38268343 0.92387953"), core::ConfigError);  // and rpy
  c.setParameterText("torso", "rpy", "");
  Eigen::VectorXd quaternion(4);
  quaternion << 0.0, 0.0, std::sin(M_PI / 8), std::cos(M_PI / 8);  // 45° about z
  c.setParameter("torso", "quaternion", quaternion);
  EXPECT_THROW(c.setParameterText("torso", "rpy", "0 0 1"), core::ConfigError);  // both given
  c.assemble(s, 0.0);
  {
    PositionReference ref;
    ref.position = Vector3(0.1, 0.2, 0.3);
    Eigen::MatrixXd Aq(3, model.nv);
    Eigen::VectorXd b(3);
    framePositionTaskRows(model, o.data, o.hand, s.v, ref, {16.0, 8.0, 0.5, kInfinity}, Aq, b);
    expectBounds(lowerOf(c, findTerm(c, "hand")), b, "frame_position after a new target");
  }
  {
    OrientationReference ref;
    ref.rotation = rotZ(M_PI / 4);
    ref.kp = 9.0;
    ref.kd = 6.0;
    Eigen::MatrixXd Aq(3, model.nv);
    Eigen::VectorXd b(3);
    frameOrientationTaskRows(model, o.data, o.torso, s.v, ref, Aq, b);
    expectBounds(lowerOf(c, findTerm(c, "torso")), b, "frame_orientation after a new quaternion");
    // A saturation below the PD's demand (9 · π/4 rad/s² at rest) reaches the rows.
    c.setParameter("torso", "max_acceleration", 0.5);
    c.assemble(s, 0.0);
    ref.max_acceleration = 0.5;
    Eigen::VectorXd saturated(3);
    frameOrientationTaskRows(model, o.data, o.torso, s.v, ref, Aq, saturated);
    ASSERT_GT((saturated - b).norm(), 1.0);
    expectBounds(lowerOf(c, findTerm(c, "torso")), saturated, "frame_orientation with a saturation");
    EXPECT_THROW(c.setParameter("torso", "max_acceleration", 0.0), core::ConfigError);
    c.setParameterText("torso", "max_acceleration", "inf");
  }
  // Single support: one wrench, fewer rows; back to double support.
  c.setParameterText("schedule", "support", "left");
  c.assemble(s, 0.005);
  EXPECT_EQ(columns(c, "wrench").size, 7);
  EXPECT_EQ(findTerm(c, "feet").rows, 6);
  EXPECT_EQ(findTerm(c, "wrench_limits").rows, 6);
  EXPECT_EQ(c.hierarchy().bounds.count, 4 + model.nj);
  c.setParameterText("schedule", "support", "both");
  c.assemble(s, 0.01);
  EXPECT_EQ(columns(c, "wrench").size, 14);
  EXPECT_EQ(findTerm(c, "feet").rows, 12);

  // A CoP margin shrinks every support's rectangle in eq. 7 (withCopMargin of the row library).
  c.setParameter("wrench_limits", "cop_margin", 0.02);
  c.assemble(s, 0.0125);
  {
    Eigen::MatrixXd Aw = Eigen::MatrixXd::Zero(12, 14);
    Eigen::VectorXd l(12), u(12);
    for (int k = 0; k < 2; ++k) {
      Eigen::MatrixXd A(6, 7);
      Eigen::VectorXd lk(6), uk(6);
      contactWrenchRows(withCopMargin(o.supports[static_cast<std::size_t>(k)].parameters, 0.02), A, lk, uk);
      Aw.block(6 * k, 7 * k, 6, 7) = A;
      l.segment(6 * k, 6) = lk;
      u.segment(6 * k, 6) = uk;
    }
    const TermRows t = findTerm(c, "wrench_limits");
    expectNear(rowsOf(c, t, columns(c, "wrench")), Aw, "contact_wrench_limits with cop_margin");
    expectBounds(lowerOf(c, t), l, "contact_wrench_limits lb with cop_margin");
  }
  EXPECT_THROW(c.setParameter("wrench_limits", "cop_margin", 0.07), core::ConfigError);  // > half the sole width
  EXPECT_DOUBLE_EQ(std::get<double>(c.parameter("wrench_limits", "cop_margin")), 0.02);

  // Rejected values keep the old ones.
  EXPECT_THROW(c.setParameter("contacts", "friction", -1.0), core::ConfigError);
  EXPECT_DOUBLE_EQ(std::get<double>(c.parameter("contacts", "friction")), 0.3);
  EXPECT_THROW(c.setParameterText("posture", "kp_groups", "XLEG_=1"), core::ConfigError);
  EXPECT_THROW(c.setParameterText("posture", "joints", "NOPE_"), core::ConfigError);
  c.setParameterText("posture", "joints", "RARM_ LARM_");
  c.assemble(s, 0.015);
  EXPECT_EQ(findTerm(c, "posture").rows, 14);
}

TEST(WholebodyTermsRuntime, LoadTimeParametersAreRefusedByName) {
  Controller c(writeFile("load_time.xml", allTerms("both")));
  const auto refusal = [&](const std::string& object, const std::string& parameter, const core::ParamValue& value) {
    try {
      c.setParameter(object, parameter, value);
    } catch (const core::ConfigError& e) {
      EXPECT_EQ(e.kind(), core::ConfigErrorKind::InvalidValue) << e.what();
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // The frame's Jacobian and the CoM block are set up at load: neither changes between cycles.
  const std::string frame = refusal("hand", "frame", std::string("l_hand"));
  EXPECT_NE(frame.find("'hand.frame'"), std::string::npos) << frame;
  EXPECT_NE(frame.find("live"), std::string::npos) << frame;
  EXPECT_EQ(std::get<std::string>(c.parameter("hand", "frame")), "r_hand");
  const std::string variable = refusal("com", "variable", std::string("other"));
  EXPECT_NE(variable.find("'com.variable'"), std::string::npos) << variable;
  EXPECT_EQ(std::get<std::string>(c.parameter("com", "variable")), "com_acc");
  // Another parameter of the same term is live.
  c.setParameter("hand", "kd", 9.0);
  EXPECT_DOUBLE_EQ(std::get<double>(c.parameter("hand", "kd")), 9.0);
}

core::ConfigError loadError(const std::string& name, const std::string& xml) {
  try {
    Controller c(writeFile(name, xml));
  } catch (const core::ConfigError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ConfigError: " << e.what();
    return core::ConfigError(core::ConfigErrorKind::Syntax, {}, "");
  }
  ADD_FAILURE() << name << " loaded";
  return core::ConfigError(core::ConfigErrorKind::Syntax, {}, "");
}

std::string oneTerm(const std::string& components, const std::string& term) {
  return header(components) + "  <hierarchy>\n    <level name=\"a\">\n      " + term +
         "\n    </level>\n  </hierarchy>\n</stride>\n";
}

TEST(WholebodyTermErrors, AreLocatedAndSayWhatIsExpected) {
  const std::string contacts = scriptedContacts("both");
  {
    const auto e = loadError("no_com_acc.xml", oneTerm(contacts, "<term name=\"com\" type=\"com_coupling\"/>"));
    EXPECT_EQ(e.kind(), core::ConfigErrorKind::UnknownVariable);
    EXPECT_NE(std::string(e.what()).find("no_com_acc.xml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("com_acc"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("point_mass_preview"), std::string::npos) << e.what();
  }
  {
    const auto e = loadError("schedule_and_surfaces.xml",
                             oneTerm("    <component name=\"schedule\" type=\"scripted_support\"/>\n"
                                     "    <component name=\"contacts\" type=\"contact_wrenches\" schedule=\"schedule\" surfaces=\"both\"/>\n",
                                     "<term type=\"newton_euler\"/>"));
    EXPECT_EQ(e.kind(), core::ConfigErrorKind::InvalidValue);
    EXPECT_NE(std::string(e.what()).find("not both"), std::string::npos) << e.what();
  }
  {
    const auto e = loadError("bad_schedule.xml",
                             oneTerm("    <component name=\"contacts\" type=\"contact_wrenches\" schedule=\"robot\"/>\n",
                                     "<term type=\"newton_euler\"/>"));
    EXPECT_EQ(e.kind(), core::ConfigErrorKind::WrongComponentType);
    EXPECT_NE(std::string(e.what()).find("component 'robot' is of type 'robot_model'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("SupportState"), std::string::npos) << e.what();
  }
  {
    // schedule is optional (none by default): without it the supports must be given.
    const auto e = loadError("no_supports.xml", oneTerm("    <component name=\"contacts\" type=\"contact_wrenches\"/>\n",
                                                        "<term type=\"newton_euler\"/>"));
    EXPECT_EQ(e.kind(), core::ConfigErrorKind::InvalidValue);
    EXPECT_NE(std::string(e.what()).find("no_supports.xml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("surfaces=\"both\""), std::string::npos) << e.what();
  }
  {
    const auto e = loadError("bad_friction.xml",
                             oneTerm("    <component name=\"schedule\" type=\"scripted_support\"/>\n"
                                     "    <component name=\"contacts\" type=\"contact_wrenches\" friction=\"-1\"/>\n",
                                     "<term type=\"newton_euler\"/>"));
    EXPECT_EQ(e.kind(), core::ConfigErrorKind::InvalidValue);
    EXPECT_NE(std::string(e.what()).find("friction"), std::string::npos) << e.what();
  }
  {
    const auto e = loadError("bad_margin.xml", oneTerm(contacts, "<term type=\"contact_wrench_limits\" cop_margin=\"0.1\"/>"));
    EXPECT_EQ(e.kind(), core::ConfigErrorKind::InvalidValue);
    EXPECT_NE(std::string(e.what()).find("cop_margin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("right_sole"), std::string::npos) << e.what();
  }
  {
    const auto e = loadError("bad_groups.xml", oneTerm(contacts, "<term type=\"joint_pd\" kp_groups=\"XLEG_=1\"/>"));
    EXPECT_EQ(e.kind(), core::ConfigErrorKind::InvalidValue);
    EXPECT_NE(std::string(e.what()).find("XLEG_"), std::string::npos) << e.what();
  }
  {
    const auto e = loadError("bad_syntax.xml", oneTerm(contacts, "<term type=\"joint_pd\" kp_groups=\"RLEG_\"/>"));
    EXPECT_NE(std::string(e.what()).find("PREFIX=value"), std::string::npos) << e.what();
  }
  {
    const auto e = loadError("bad_surface.xml",
                             oneTerm("    <component name=\"support\" type=\"fixed_support\" surfaces=\"right_foot\"/>\n",
                                     "<term type=\"joint_pd\"/>"));
    EXPECT_NE(std::string(e.what()).find("right_sole"), std::string::npos) << e.what();  // lists the surfaces
  }
  {
    const auto e = loadError("bad_frame.xml", oneTerm(contacts, "<term type=\"frame_position\" frame=\"r_hnad\" target=\"0 0 1\"/>"));
    EXPECT_EQ(e.kind(), core::ConfigErrorKind::UnknownFrame);
  }
  {
    const auto e = loadError("bad_kd.xml", oneTerm(contacts, "<term type=\"frame_position\" frame=\"r_hand\" target=\"0 0 1\" kd=\"0\" max_velocity=\"1\"/>"));
    EXPECT_EQ(e.kind(), core::ConfigErrorKind::InvalidValue);
  }
}

}  // namespace
}  // namespace stride::wholebody::plugin_test
