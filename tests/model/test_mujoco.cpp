// Our dynamics against MuJoCo 2.2.2 at random states. The URDF is copied with a `world` link, a floating joint
// to the root and a <mujoco> compiler block (no fusing of fixed links, no inertia from geoms). Conventions:
// MuJoCo's free joint has qvel = [v world; ω local], so qvel_mj = T v with T = diag(I₃, Rᵀ, joint permutation),
// a_c = Ṫ v = 0, and M = Tᵀ M_mj T, h = Tᵀ h_mj, J = J_mj T.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <unistd.h>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "test_support.hpp"

namespace stride {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
constexpr double kTolerance = 1e-9;
constexpr const char* kFreeJoint = "stride_free_root";

// Writes the MuJoCo-ready copy of `urdf` next to the system's temporary files and returns its path.
std::string mujocoCopy(const std::string& urdf, const std::string& root) {
  std::ifstream in(urdf);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = std::regex_replace(text.str(), std::regex("<mujoco>[\\s\\S]*?</mujoco>"), "");
  const std::string extra = "<link name=\"world\"/>\n<joint name=\"" + std::string(kFreeJoint) +
                            "\" type=\"floating\"><parent link=\"world\"/><child link=\"" + root +
                            "\"/></joint>\n<mujoco><compiler discardvisual=\"true\" fusestatic=\"false\" "
                            "inertiafromgeom=\"false\" balanceinertia=\"false\"/></mujoco>\n</robot>\n";
  const std::size_t end = xml.rfind("</robot>");
  xml.replace(end, std::string("</robot>").size(), extra);
  const auto path = std::filesystem::temp_directory_path() /
                    ("stride_mujoco_" + std::to_string(::getpid()) + "_" + std::filesystem::path(urdf).filename().string());
  std::ofstream(path) << xml;
  return path.string();
}

class MujocoOracle : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    const std::string path = GetParam() == "hrp2" ? test::hrp2Urdf() : test::dataFile(GetParam());
    if (path.empty()) GTEST_SKIP() << "robots/hrp2/hrp2.urdf is not in the source tree";
    model_ = loadUrdf(path);
    copy_ = mujocoCopy(path, model_.bodies[0].name);
    char error[1000] = "";
    mj_ = mj_loadXML(copy_.c_str(), nullptr, error, sizeof(error));
    ASSERT_NE(mj_, nullptr) << "MuJoCo could not load " << copy_ << ": " << error;
    d_ = mj_makeData(mj_);
    ASSERT_EQ(mj_->nv, model_.nv);
    const int free = mj_name2id(mj_, mjOBJ_JOINT, kFreeJoint);
    ASSERT_GE(free, 0);
    free_q_ = mj_->jnt_qposadr[free];
    free_v_ = mj_->jnt_dofadr[free];
    for (const Joint& j : model_.joints) {
      const int id = mj_name2id(mj_, mjOBJ_JOINT, j.name.c_str());
      ASSERT_GE(id, 0) << "MuJoCo has no joint " << j.name;
      joint_q_.push_back(mj_->jnt_qposadr[id]);
      joint_v_.push_back(mj_->jnt_dofadr[id]);
    }
    root_body_ = mj_name2id(mj_, mjOBJ_BODY, model_.bodies[0].name.c_str());
    ASSERT_GE(root_body_, 0);
    EXPECT_NEAR(mj_getTotalmass(mj_), totalMass(model_), 1e-12);
  }
  void TearDown() override {
    if (d_) mj_deleteData(d_);
    if (mj_) mj_deleteModel(mj_);
    if (!copy_.empty()) std::filesystem::remove(copy_);
  }

  // Sets MuJoCo's state from ours and returns T (qvel_mj = T v).
  Eigen::MatrixXd setState(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    const Matrix3 R = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix();
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(model_.nv, model_.nv);
    T.block<3, 3>(free_v_, 0).setIdentity();
    T.block<3, 3>(free_v_ + 3, 3) = R.transpose();
    for (int i = 0; i < 3; ++i) d_->qpos[free_q_ + i] = q[i];
    d_->qpos[free_q_ + 3] = q[6];
    for (int i = 0; i < 3; ++i) d_->qpos[free_q_ + 4 + i] = q[3 + i];
    for (JointIndex j = 0; j < model_.nj; ++j) {
      d_->qpos[joint_q_[j]] = q[Model::idxQ(j)];
      T(joint_v_[j], Model::idxV(j)) = 1.0;
    }
    Eigen::Map<Eigen::VectorXd>(d_->qvel, model_.nv) = T * v;
    mj_forward(mj_, d_);
    return T;
  }

  Model model_;
  std::string copy_;
  mjModel* mj_ = nullptr;
  mjData* d_ = nullptr;
  int free_q_ = 0, free_v_ = 0, root_body_ = 0;
  std::vector<int> joint_q_, joint_v_;
};

TEST_P(MujocoOracle, AgreesAtRandomStates) {
  Data data(model_);
  std::vector<FrameIndex> frames(model_.frameCount());
  for (FrameIndex f = 0; f < model_.frameCount(); ++f) frames[f] = f;
  const int nv = model_.nv;
  RowMatrix M(nv, nv), jacp(3, nv), jacr(3, nv);
  std::mt19937 rng(41);
  double worst_H = 0, worst_h = 0, worst_J = 0, worst_com = 0, worst_tau = 0, worst_bias = 0;
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd q = randomConfiguration(model_, rng);
    const Eigen::VectorXd v = test::randomVector(nv, rng, 2.0);
    const Eigen::VectorXd a = test::randomVector(nv, rng, 5.0);
    const Eigen::MatrixXd T = setState(q, v);
    computeCycleTerms(model_, data, q, v, frames);

    mj_fullM(mj_, M.data(), d_->qM);
    const Eigen::MatrixXd H_mj = T.transpose() * M * T;
    worst_H = std::max(worst_H, test::relativeError(data.H, H_mj));
    const Eigen::VectorXd h_mj = T.transpose() * Eigen::Map<const Eigen::VectorXd>(d_->qfrc_bias, nv);
    worst_h = std::max(worst_h, test::relativeError(data.h, h_mj));

    for (FrameIndex f = 0; f < model_.frameCount(); ++f) {
      const int body = mj_name2id(mj_, mjOBJ_BODY, model_.frames[f].name.c_str());
      ASSERT_GE(body, 0) << "MuJoCo has no body " << model_.frames[f].name;
      const Vector3 x_mj(d_->xpos + 3 * body);
      const Matrix3 R_mj = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->xmat + 9 * body);
      ASSERT_LT((data.frame_translation[f] - x_mj).cwiseAbs().maxCoeff(), 1e-12) << model_.frames[f].name;
      ASSERT_LT((data.frame_rotation[f] - R_mj).cwiseAbs().maxCoeff(), 1e-12) << model_.frames[f].name;
      mj_jac(mj_, d_, jacp.data(), jacr.data(), d_->xpos + 3 * body, body);
      Matrix6X J_mj(6, nv);
      J_mj.topRows<3>() = jacp * T;
      J_mj.bottomRows<3>() = jacr * T;
      worst_J = std::max(worst_J, test::relativeError(data.frame_jacobian[f], J_mj));
    }

    const Vector3 com_mj(d_->subtree_com + 3 * root_body_);
    worst_com = std::max(worst_com, test::relativeError(data.com, com_mj));
    mj_jacSubtreeCom(mj_, d_, jacp.data(), root_body_);
    worst_com = std::max(worst_com, test::relativeError(data.com_jacobian, jacp * T));

    // Inverse dynamics: qacc_mj = T a (a_c = 0).
    Eigen::Map<Eigen::VectorXd>(d_->qacc, nv) = T * a;
    Eigen::VectorXd tau_mj(nv);
    mj_rne(mj_, d_, 1, tau_mj.data());
    worst_tau = std::max(worst_tau, test::relativeError(rnea(model_, data, q, v, a), T.transpose() * tau_mj));

    // J̇q̇ from MuJoCo's body accelerations at qacc = 0 (mj_rnePostConstraint: cacc, com-based [rot; tran] at the
    // root subtree's CoM c₀, gravity folded in as a −g acceleration of the world): for a point x of the body,
    // a_x = a_c₀ + α × (x − c₀) + ω × v_x + g with v_x = v_c₀ + ω × (x − c₀).
    Eigen::Map<Eigen::VectorXd>(d_->qacc, nv).setZero();
    mj_rnePostConstraint(mj_, d_);
    for (FrameIndex f = 0; f < model_.frameCount(); ++f) {
      const int body = mj_name2id(mj_, mjOBJ_BODY, model_.frames[f].name.c_str());
      const Vector3 c0(d_->subtree_com + 3 * mj_->body_rootid[body]);
      const Vector3 x = data.frame_translation[f] - c0;
      const Vector3 w(d_->cvel + 6 * body), v0(d_->cvel + 6 * body + 3);
      const Vector3 alpha(d_->cacc + 6 * body), a0(d_->cacc + 6 * body + 3);
      Vector6 bias_mj;
      bias_mj.head<3>() = a0 + alpha.cross(x) + w.cross(v0 + w.cross(x)) + model_.gravity;
      bias_mj.tail<3>() = alpha;
      worst_bias = std::max(worst_bias, test::relativeError(data.frame_bias[f], bias_mj));
    }
  }
  EXPECT_LT(worst_H, kTolerance);
  EXPECT_LT(worst_h, kTolerance);
  EXPECT_LT(worst_J, kTolerance);
  EXPECT_LT(worst_com, kTolerance);
  EXPECT_LT(worst_tau, kTolerance);
  EXPECT_LT(worst_bias, kTolerance);
  std::printf("[ mujoco ] %s: worst relative errors H %.2e, h %.2e, J %.2e, CoM %.2e, RNEA %.2e, Jdot qdot %.2e\n",
              GetParam().c_str(), worst_H, worst_h, worst_J, worst_com, worst_tau, worst_bias);
}

// free_body.urdf is left to its closed form: its full inertia tensor would be diagonalized by MuJoCo to ~1e-10.
INSTANTIATE_TEST_SUITE_P(Models, MujocoOracle,
                         ::testing::Values("pendulum.urdf", "double_pendulum.urdf",
                                           "floating_tree.urdf", "hrp2"),
                         [](const auto& info) {
                           std::string name = info.param.substr(0, info.param.find('.'));
                           return name;
                         });

}  // namespace
}  // namespace stride
