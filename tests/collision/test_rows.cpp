// Distance rows on the HRP-2 model against central finite differences along q(t) = q ⊕ (v t + a t²/2):
//  - g q̈ + β is the second derivative of nᵀ (p_b − p_a) for body-fixed points and a frozen normal;
//  - g v is the rate of the true distance between a capsule on the forearm and a box on the chest, and
//    between the forearm and a world-fixed pole (envelope theorem).
#include <stride/collision/distance_rows.hpp>
#include <stride/geometry/distance.hpp>
#include <stride/model/all.hpp>

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace stride::collision;
using namespace stride::geometry;
using Eigen::Vector3d;

struct Fixture {
  stride::Model model = stride::loadUrdf(STRIDE_HRP2_URDF);
  stride::Data data{model};
  std::vector<stride::FrameIndex> frames{model.frameId("RARM_LINK3"), model.frameId("CHEST_LINK1")};

  Eigen::Isometry3d pose(stride::FrameIndex f) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = data.frame_rotation[static_cast<std::size_t>(f)];
    T.translation() = data.frame_translation[static_cast<std::size_t>(f)];
    return T;
  }
  PointAttachment attachment(stride::FrameIndex f) const {
    PointAttachment a;
    a.jacobian = &data.frame_jacobian[static_cast<std::size_t>(f)];
    a.bias = data.frame_bias[static_cast<std::size_t>(f)];
    a.origin = data.frame_translation[static_cast<std::size_t>(f)];
    return a;
  }
  void at(const Eigen::VectorXd& q, const Eigen::VectorXd& v) { stride::computeCycleTerms(model, data, q, v, frames); }
  Eigen::VectorXd path(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a, double t) const {
    return stride::integrate(model, q, Eigen::VectorXd(v * t + a * (0.5 * t * t)), 1.0);
  }
};

TEST(CollisionRows, AccelerationRowMatchesFiniteDifferences) {
  Fixture fx;
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = stride::randomConfiguration(fx.model, rng);
    const Eigen::VectorXd v = Eigen::VectorXd::NullaryExpr(fx.model.nv, [&] { return n01(rng); });
    const Eigen::VectorXd a = Eigen::VectorXd::NullaryExpr(fx.model.nv, [&] { return n01(rng); });
    fx.at(q, v);
    const Vector3d la(0.02, -0.01, -0.15), lb(-0.1, -0.17, 0.2);  // points in the two link frames
    const Vector3d n = Vector3d(0.3, -0.8, 0.5).normalized();
    const Vector3d pa = fx.pose(fx.frames[0]) * la, pb = fx.pose(fx.frames[1]) * lb;
    Eigen::RowVectorXd g(fx.model.nv);
    const double beta = distanceRow(fx.attachment(fx.frames[0]), pa, fx.attachment(fx.frames[1]), pb, n, v, g);
    auto phi = [&](double t) {
      fx.at(fx.path(q, v, a, t), v);
      return n.dot(fx.pose(fx.frames[1]) * lb - fx.pose(fx.frames[0]) * la);
    };
    const double h = 1e-4;
    const double f0 = phi(0.0), fp = phi(h), fm = phi(-h);
    EXPECT_NEAR(g.dot(v), (fp - fm) / (2 * h), 1e-6) << "trial " << trial;
    EXPECT_NEAR(g.dot(a) + beta, (fp - 2 * f0 + fm) / (h * h), 1e-4) << "trial " << trial;
    // A world-fixed B: the row is −nᵀ J_{p_a}.
    fx.at(q, v);
    Eigen::RowVectorXd g_world(fx.model.nv);
    const double beta_world = distanceRow(fx.attachment(fx.frames[0]), pa, PointAttachment{}, pb, n, v, g_world);
    auto psi = [&](double t) {
      fx.at(fx.path(q, v, a, t), v);
      return n.dot(pb - fx.pose(fx.frames[0]) * la);
    };
    const double s0 = psi(0.0), sp = psi(h), sm = psi(-h);
    EXPECT_NEAR(g_world.dot(v), (sp - sm) / (2 * h), 1e-6);
    EXPECT_NEAR(g_world.dot(a) + beta_world, (sp - 2 * s0 + sm) / (h * h), 1e-4);
  }
}

TEST(CollisionRows, RateRowIsTheRateOfTheTrueDistance) {
  Fixture fx;
  std::mt19937 rng(5);
  std::normal_distribution<double> n01;
  Shape forearm;
  forearm.kind = ShapeKind::Capsule;
  forearm.capsule = {Vector3d(0, 0, -0.04), Vector3d(0, 0, -0.21), 0.04};
  Shape chest;
  chest.kind = ShapeKind::Box;
  chest.box.pose.translation() = Vector3d(-0.03, 0, 0.13);
  chest.box.half = Vector3d(0.15, 0.175, 0.13);
  Shape pole;
  pole.kind = ShapeKind::Capsule;
  pole.capsule = {Vector3d(0.4, -0.4, 0.0), Vector3d(0.4, -0.4, 1.5), 0.05};
  int checked = 0;
  for (int trial = 0; trial < 40 && checked < 10; ++trial) {
    Eigen::VectorXd q = stride::randomConfiguration(fx.model, rng);
    q.head<7>() << 0, 0, 0.6, 0, 0, 0, 1;
    const Eigen::VectorXd v = 0.5 * Eigen::VectorXd::NullaryExpr(fx.model.nv, [&] { return n01(rng); });
    const Eigen::VectorXd a = Eigen::VectorXd::Zero(fx.model.nv);
    fx.at(q, v);
    const Distance d = distance(transformed(forearm, fx.pose(fx.frames[0])), transformed(chest, fx.pose(fx.frames[1])));
    const Distance e = distance(transformed(forearm, fx.pose(fx.frames[0])), pole);
    if (d.distance < 1e-3 || e.distance < 1e-3) continue;  // the rate of a distance at contact is not defined
    Eigen::RowVectorXd g(fx.model.nv), g_pole(fx.model.nv);
    distanceRow(fx.attachment(fx.frames[0]), d.point_a, fx.attachment(fx.frames[1]), d.point_b, d.normal, v, g);
    distanceRow(fx.attachment(fx.frames[0]), e.point_a, PointAttachment{}, e.point_b, e.normal, v, g_pole);
    auto dist = [&](double t, const Shape& other, bool world) {
      fx.at(fx.path(q, v, a, t), v);
      return distance(transformed(forearm, fx.pose(fx.frames[0])), world ? other : transformed(other, fx.pose(fx.frames[1]))).distance;
    };
    const double h = 1e-6;
    EXPECT_NEAR(g.dot(v), (dist(h, chest, false) - dist(-h, chest, false)) / (2 * h), 1e-5) << "trial " << trial;
    EXPECT_NEAR(g_pole.dot(v), (dist(h, pole, true) - dist(-h, pole, true)) / (2 * h), 1e-5) << "trial " << trial;
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

}  // namespace
