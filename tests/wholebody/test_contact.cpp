// Contact model (eq. 3-7): cone edges, wrench maps, CoP and torsion rows against the CoP of the wrench.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "support.hpp"

namespace stride::wholebody::test {
namespace {

TEST(FrictionCone, EdgesAreUnitVectorsOnTheConeSurface) {
  for (const double mu : {0.1, 0.3, 1.0}) {
    const Matrix34 G = frictionConeEdges(mu);
    for (int k = 0; k < kConeEdges; ++k) {
      EXPECT_NEAR(G.col(k).norm(), 1.0, 1e-15);
      EXPECT_NEAR(G.col(k).head<2>().norm(), mu * G(2, k), 1e-15) << "edge " << k << " is not on the cone";
      EXPECT_GT(G(2, k), 0.0);
    }
    // Edges in the snapshot's order: (−,−), (+,−), (+,+), (−,+), at 45° from the axes.
    EXPECT_LT(G(0, 0), 0.0); EXPECT_LT(G(1, 0), 0.0);
    EXPECT_GT(G(0, 1), 0.0); EXPECT_LT(G(1, 1), 0.0);
    EXPECT_GT(G(0, 2), 0.0); EXPECT_GT(G(1, 2), 0.0);
    EXPECT_LT(G(0, 3), 0.0); EXPECT_GT(G(1, 3), 0.0);
    for (int k = 0; k < kConeEdges; ++k) EXPECT_NEAR(std::abs(G(0, k)), std::abs(G(1, k)), 1e-15);
  }
}

TEST(FrictionCone, NonNegativeCombinationsStayInsideTheCone) {
  std::mt19937 rng(7);
  const double mu = 0.3;
  const Matrix34 G = frictionConeEdges(mu);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector4d lambda = uniform(rng, 4, 0.0, 1.0);
    const Vector3 f = G * lambda;
    EXPECT_LE(f.head<2>().norm(), mu * f.z() * (1.0 + 1e-12));
    // The inscribed pyramid: each tangential component within μ f_z / √2.
    EXPECT_LE(std::abs(f.x()), mu * f.z() / std::sqrt(2.0) + 1e-12);
    EXPECT_LE(std::abs(f.y()), mu * f.z() / std::sqrt(2.0) + 1e-12);
  }
}

TEST(FrictionCone, RejectsBadCoefficients) {
  EXPECT_THROW(frictionConeEdges(0.0), std::invalid_argument);
  EXPECT_THROW(frictionConeEdges(-0.3), std::invalid_argument);
  EXPECT_THROW(frictionConeEdges(std::nan("")), std::invalid_argument);
}

TEST(ContactWrench, WorldWrenchIsTheRotatedLocalWrench) {
  std::mt19937 rng(3);
  const ContactParameters p;
  for (int trial = 0; trial < 20; ++trial) {
    const Matrix3 R = expSO3(uniform(rng, 3, -2.0, 2.0));
    const Vector7 w = randomWrenches(rng, 1);
    const Vector6 local = localContactWrench(p, w);
    const Vector6 world = worldContactWrench(R, p, w);
    EXPECT_TRUE(local.head<3>().isApprox(frictionConeEdges(p.friction) * w.head<4>(), 1e-14));
    EXPECT_TRUE(local.tail<3>().isApprox(w.tail<3>(), 1e-14));
    EXPECT_TRUE(world.head<3>().isApprox(R * local.head<3>(), 1e-13));
    EXPECT_TRUE(world.tail<3>().isApprox(R * local.tail<3>(), 1e-13));
  }
}

// The CoP of a moment about the sole origin: a vertical force f_z applied at (p_x, p_y) gives μ = p × f =
// (p_y f_z, −p_x f_z, 0).
TEST(ContactWrench, CenterOfPressureOfAnOffsetForce) {
  const double fz = 400.0, px = 0.05, py = -0.02;
  Vector6 wrench;
  wrench << 0.0, 0.0, fz, py * fz, -px * fz, 0.0;
  Vector2 cop;
  ASSERT_TRUE(centerOfPressure(wrench, cop));
  EXPECT_NEAR(cop.x(), px, 1e-15);
  EXPECT_NEAR(cop.y(), py, 1e-15);
  wrench[2] = 0.0;
  EXPECT_FALSE(centerOfPressure(wrench, cop));
}

TEST(ContactWrenchRows, RowValuesAreNormalForceTimesEdgeDistances) {
  std::mt19937 rng(11);
  ContactParameters p;
  p.x_min = -0.1; p.x_max = 0.13; p.y_min = -0.075; p.y_max = 0.056; p.torsional = 0.1;
  Eigen::MatrixXd A(kContactWrenchRows, kWrenchVariables);
  Eigen::VectorXd lb(kContactWrenchRows), ub(kContactWrenchRows);
  contactWrenchRows(p, A, lb, ub);
  EXPECT_TRUE(lb.isZero());
  EXPECT_TRUE((ub.array() == kInfinity).all());
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Vector7 w;
    w.head<4>() = uniform(rng, 4, 0.0, 100.0);
    w.tail<3>() = uniform(rng, 3, -40.0, 40.0);
    const Vector6 local = localContactWrench(p, w);
    Vector2 cop;
    ASSERT_TRUE(centerOfPressure(local, cop));
    const double fz = local[2];
    Eigen::Matrix<double, 6, 1> expected;
    expected << p.torsional * fz - local[5], p.torsional * fz + local[5], fz * (p.x_max - cop.x()),
        fz * (cop.x() - p.x_min), fz * (p.y_max - cop.y()), fz * (cop.y() - p.y_min);
    const Eigen::VectorXd rows = A * w;
    ASSERT_TRUE(rows.isApprox(expected, 1e-12)) << rows.transpose() << "\n" << expected.transpose();
    const bool feasible = (rows.array() >= 0.0).all();
    const bool in_rectangle = cop.x() >= p.x_min && cop.x() <= p.x_max && cop.y() >= p.y_min && cop.y() <= p.y_max;
    const bool torsion_ok = std::abs(local[5]) <= p.torsional * fz;
    EXPECT_EQ(feasible, in_rectangle && torsion_ok);
    (feasible ? inside : outside) += 1;
  }
  EXPECT_GT(inside, 50);  // the sampling exercised both sides
  EXPECT_GT(outside, 50);
}

TEST(ContactWrenchRows, RectangleRowsImplyAPositiveNormalForce) {
  // Rows 2 + 3 sum to (x_max − x_min) f_z: a wrench pulling on the ground violates at least one.
  const ContactParameters p;
  Eigen::MatrixXd A(kContactWrenchRows, kWrenchVariables);
  Eigen::VectorXd lb(kContactWrenchRows), ub(kContactWrenchRows);
  contactWrenchRows(p, A, lb, ub);
  const Eigen::RowVectorXd sum = A.row(2) + A.row(3);
  const Eigen::RowVectorXd fz = (p.x_max - p.x_min) * localWrenchMap(p.friction).row(2);
  EXPECT_TRUE(sum.isApprox(fz, 1e-14));
}

TEST(ContactWrenchRows, ConeCoefficientBoundsAreNonNegativity) {
  Eigen::VectorXd lb(4), ub(4);
  coneCoefficientBounds(lb, ub);
  EXPECT_TRUE(lb.isZero());
  EXPECT_TRUE((ub.array() == kInfinity).all());
}

// With a margin d the rows hold exactly when the CoP is at least d from every edge of the sole (and the
// torsion is within its limit); the row values are f_z times the distance to the shrunk edges.
TEST(ContactWrenchRows, CopMarginKeepsTheCopThatFarFromEveryEdge) {
  std::mt19937 rng(12);
  ContactParameters p;
  p.x_min = -0.1; p.x_max = 0.13; p.y_min = -0.075; p.y_max = 0.056;
  const double d = 0.02;
  const ContactParameters shrunk = withCopMargin(p, d);
  EXPECT_DOUBLE_EQ(shrunk.x_min, -0.08);
  EXPECT_DOUBLE_EQ(shrunk.x_max, 0.11);
  EXPECT_DOUBLE_EQ(shrunk.y_min, -0.055);
  EXPECT_DOUBLE_EQ(shrunk.y_max, 0.036);
  EXPECT_EQ(shrunk.friction, p.friction);
  EXPECT_EQ(shrunk.torsional, p.torsional);
  Eigen::MatrixXd A(kContactWrenchRows, kWrenchVariables);
  Eigen::VectorXd lb(kContactWrenchRows), ub(kContactWrenchRows);
  contactWrenchRows(shrunk, A, lb, ub);
  int inside = 0, near_edge = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Vector7 w;
    w.head<4>() = uniform(rng, 4, 0.0, 100.0);
    w.tail<3>() = uniform(rng, 3, -40.0, 40.0);
    w[6] = 0.0;  // no torsion: only the CoP rows decide
    const Vector6 local = localContactWrench(p, w);
    Vector2 cop;
    ASSERT_TRUE(centerOfPressure(local, cop));
    const double edge_distance =
        std::min({p.x_max - cop.x(), cop.x() - p.x_min, p.y_max - cop.y(), cop.y() - p.y_min});
    const bool feasible = ((A * w).array() >= 0.0).all();
    EXPECT_EQ(feasible, edge_distance >= d) << "CoP " << cop.transpose() << " at " << edge_distance << " m from an edge";
    if (feasible) ++inside;
    else if (edge_distance > 0.0) ++near_edge;  // inside the sole but within the margin: rejected
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(near_edge, 50);
  // Zero margin is eq. 7 itself.
  const ContactParameters same = withCopMargin(p, 0.0);
  EXPECT_EQ(same.x_min, p.x_min);
  EXPECT_EQ(same.y_max, p.y_max);
}

TEST(ContactWrenchRows, CopMarginMustLeaveARectangle) {
  ContactParameters p;
  p.x_min = -0.1; p.x_max = 0.13; p.y_min = -0.075; p.y_max = 0.056;  // smaller side 0.131: half 0.0655
  for (const double bad : {-0.01, 0.0655, 0.1, std::nan("")}) {
    try {
      withCopMargin(p, bad);
      FAIL() << "no exception for margin " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("margin"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(withCopMargin(p, 0.065));
}

TEST(ContactWrenchRows, BadParametersAndSizesAreNamed) {
  Eigen::MatrixXd A(kContactWrenchRows, kWrenchVariables);
  Eigen::VectorXd lb(kContactWrenchRows), ub(kContactWrenchRows);
  ContactParameters p;
  p.x_max = p.x_min;
  try {
    contactWrenchRows(p, A, lb, ub);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("x_max"), std::string::npos) << e.what();
  }
  Eigen::MatrixXd small(5, kWrenchVariables);
  try {
    contactWrenchRows(ContactParameters{}, small, lb, ub);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("A is 5x7, expected 6x7"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stride::wholebody::test

namespace stride::wholebody::test {
namespace {

// The world CoP is the point of the sole plane about which the world moment has no horizontal (in-plane) part.
TEST(ContactReport, WorldCopIsWhereTheTangentialMomentVanishes) {
  const Model& model = hrp2();
  Data data(model);
  std::mt19937 rng(8);
  const std::vector<Contact> contacts = soles(model);
  for (int trial = 0; trial < 10; ++trial) {
    const State s = randomState(model, rng);
    const std::vector<FrameIndex> frames = cycleFrames(model);
    computeCycleTerms(model, data, s.q, s.v, frames);
    const Vector7 w = randomWrenches(rng, 1);
    const ContactReport report = evaluateContact(data, contacts[0], w);
    ASSERT_TRUE(report.has_cop);
    const auto f = static_cast<std::size_t>(contacts[0].frame);
    const Matrix3& R = data.frame_rotation[f];
    EXPECT_TRUE(report.world_wrench.isApprox(worldContactWrench(R, contacts[0].parameters, w), 1e-13));
    // Moment about the CoP: n − (c − x) × f; its components along the sole's x and y axes vanish.
    const Vector3 n_cop = report.world_wrench.tail<3>() -
                          (report.cop_world - data.frame_translation[f]).cross(report.world_wrench.head<3>());
    EXPECT_NEAR(R.col(0).dot(n_cop), 0.0, 1e-10);
    EXPECT_NEAR(R.col(1).dot(n_cop), 0.0, 1e-10);
    EXPECT_NEAR(R.col(2).dot(report.cop_world - data.frame_translation[f]), 0.0, 1e-14);
  }
}

}  // namespace
}  // namespace stride::wholebody::test
