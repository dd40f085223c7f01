/// \file
/// MuJoCo 2.2.2 as an independent reader of robots/hrp2/hrp2.urdf: it must accept every mass and inertia
/// (its compiler checks positivity and the triangle inequality) and agree with our own kinematics.

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "urdf_tree.hpp"

namespace {

const std::string kUrdf = std::string(STRIDE_HRP2_DIR) + "/hrp2.urdf";

/// Copy of the URDF for MuJoCo: compiler options that keep our inertias and fixed frames as written,
/// plus a world link and a floating joint (MuJoCo welds a URDF root to the world otherwise).
std::string mujocoUrdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto robot = s.find("<robot");
  const auto open_end = robot == std::string::npos ? robot : s.find('>', robot);
  if (open_end == std::string::npos) throw std::runtime_error(path + ": no <robot> element");
  s.insert(open_end + 1, R"(
  <mujoco><compiler discardvisual="true" fusestatic="false" inertiafromgeom="false" balanceinertia="false"/></mujoco>
  <link name="world"/>
  <joint name="root_free" type="floating"><parent link="world"/><child link="BODY"/></joint>
)");
  return s;
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

class Hrp2Mujoco : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string path = std::string(STRIDE_TEST_TMP_DIR) + "/hrp2_mujoco.urdf";
    std::ofstream(path) << mujocoUrdf(kUrdf);
    char error[1000] = "";
    model_.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
    load_error_ = error;
    urdf_ = stride::test::loadUrdf(kUrdf);
  }
  void SetUp() override { ASSERT_TRUE(model_) << "MuJoCo rejected the URDF: " << load_error_; }

  static std::unique_ptr<mjModel, ModelDeleter> model_;
  static std::string load_error_;
  static urdf::ModelInterfaceSharedPtr urdf_;
};
std::unique_ptr<mjModel, ModelDeleter> Hrp2Mujoco::model_;
std::string Hrp2Mujoco::load_error_;
urdf::ModelInterfaceSharedPtr Hrp2Mujoco::urdf_;

TEST_F(Hrp2Mujoco, AcceptsEveryInertiaAndWeighs58Kilograms) {
  const mjModel* m = model_.get();
  EXPECT_EQ(m->nq, 7 + 30);
  EXPECT_EQ(m->nv, 6 + 30);
  EXPECT_NEAR(mj_getTotalmass(m), 58.0, 1e-9);
  // Every URDF link survives as a body (fusestatic off) with the mass the URDF gives it.
  for (const auto& [name, link] : urdf_->links_) {
    const int b = mj_name2id(m, mjOBJ_BODY, name.c_str());
    ASSERT_GE(b, 0) << name;
    EXPECT_NEAR(m->body_mass[b], link->inertial ? link->inertial->mass : 0.0, 1e-12) << name;
  }
  for (int i = 0; i < m->nv; ++i) {
    EXPECT_EQ(m->dof_armature[i], 0.0);
    EXPECT_EQ(m->dof_damping[i], 0.0);
    EXPECT_EQ(m->dof_frictionloss[i], 0.0);
  }
}

TEST_F(Hrp2Mujoco, JointsHaveTheUrdfAxesAndRanges) {
  const mjModel* m = model_.get();
  for (const auto& [name, joint] : urdf_->joints_) {
    if (joint->type == urdf::Joint::FIXED) continue;
    SCOPED_TRACE(name);
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    ASSERT_GE(j, 0);
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_NEAR(m->jnt_axis[3 * j + 0], joint->axis.x, 1e-12);
    EXPECT_NEAR(m->jnt_axis[3 * j + 1], joint->axis.y, 1e-12);
    EXPECT_NEAR(m->jnt_axis[3 * j + 2], joint->axis.z, 1e-12);
    EXPECT_NEAR(m->jnt_range[2 * j + 0], joint->limits->lower, 1e-12);
    EXPECT_NEAR(m->jnt_range[2 * j + 1], joint->limits->upper, 1e-12);
  }
}

TEST_F(Hrp2Mujoco, HalfSittingAgreesWithOurKinematics) {
  const mjModel* m = model_.get();
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  mjData* d = data.get();
  const auto q = stride::test::publishedHalfSitting();
  const double base_z = stride::test::kPublishedHalfSittingBaseZ;
  // Free joint: position of the BODY origin, then a w-first quaternion.
  const double free[7] = {0.0, 0.0, base_z, 1.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < 7; ++i) d->qpos[i] = free[i];
  for (const auto& [name, value] : q) d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, name.c_str())]] = value;
  mj_forward(m, d);

  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = base_z;
  const auto poses = stride::test::linkPoses(*urdf_, base, q);
  const auto mp = stride::test::massProperties(*urdf_, poses);
  const Eigen::Map<const Eigen::Vector3d> mj_com(d->subtree_com);  // body 0 = world: the whole robot
  EXPECT_TRUE(mj_com.isApprox(mp.com, 1e-9)) << mj_com.transpose() << " vs " << mp.com.transpose();
  EXPECT_GE(mj_com.z(), 0.80);
  EXPECT_LE(mj_com.z(), 0.82);

  for (const auto& [name, pose] : poses) {
    const int b = mj_name2id(m, mjOBJ_BODY, name.c_str());
    const Eigen::Map<const Eigen::Vector3d> x(d->xpos + 3 * b);
    EXPECT_LT((x - pose.translation()).norm(), 1e-9) << name;
  }
  for (const char* sole : {"r_sole", "l_sole"})
    EXPECT_NEAR(d->xpos[3 * mj_name2id(m, mjOBJ_BODY, sole) + 2], 0.0, 1e-6) << sole;

  // The 8 corner spheres rest on the ground; nothing else reaches it.
  int on_ground = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_SPHERE || m->geom_size[3 * g] != 0.005) continue;
    EXPECT_NEAR(d->geom_xpos[3 * g + 2] - 0.005, 0.0, 1e-6);
    ++on_ground;
  }
  EXPECT_EQ(on_ground, 8);

  // The joint-space mass matrix is symmetric positive definite.
  Eigen::MatrixXd mass(m->nv, m->nv);
  mj_fullM(m, mass.data(), d->qM);
  EXPECT_TRUE(mass.isApprox(mass.transpose(), 1e-12));
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(mass).info(), Eigen::Success);
  EXPECT_NEAR(mass(0, 0), 58.0, 1e-9);  // translational block = total mass
}

}  // namespace
