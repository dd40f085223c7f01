// The C++ side of tests/python/test_model.py: prints, as JSON, what framework/model computes for a robot at a
// seeded random state (q, v, a), so that the test compares stride.Model's results with the C++ ones.
// Usage: test_python_model_values URDF FRAME SEED
#include <stride/model/all.hpp>

#include <cstdio>
#include <random>
#include <string>

namespace {

void print(const char* name, const Eigen::Ref<const Eigen::MatrixXd>& m, bool last = false) {
  std::printf("\"%s\": [", name);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::printf("%s[", i ? ", " : "");
    for (Eigen::Index j = 0; j < m.cols(); ++j) std::printf("%s%.17g", j ? ", " : "", m(i, j));
    std::printf("]");
  }
  std::printf("]%s\n", last ? "" : ",");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s URDF FRAME SEED\n", argv[0]);
    return 2;
  }
  const stride::Model model = stride::loadUrdf(argv[1]);
  stride::Data data(model);
  std::mt19937 rng(static_cast<unsigned>(std::stoul(argv[3])));
  const Eigen::VectorXd q = stride::randomConfiguration(model, rng);
  std::normal_distribution<double> normal;
  Eigen::VectorXd v(model.nv), a(model.nv);
  for (Eigen::Index i = 0; i < model.nv; ++i) v[i] = normal(rng);
  for (Eigen::Index i = 0; i < model.nv; ++i) a[i] = normal(rng);
  const stride::FrameIndex f = model.frameId(argv[2]);

  std::printf("{\n");
  print("q", q.transpose());
  print("v", v.transpose());
  print("a", a.transpose());
  stride::computeFrameJacobian(model, data, q, f);
  print("frame_rotation", data.frame_rotation[static_cast<std::size_t>(f)]);
  print("frame_translation", data.frame_translation[static_cast<std::size_t>(f)].transpose());
  print("frame_jacobian", data.frame_jacobian[static_cast<std::size_t>(f)]);
  print("com", stride::centerOfMass(model, data, q).transpose());
  print("com_jacobian", stride::jacobianCenterOfMass(model, data, q));
  print("mass_matrix", stride::crba(model, data, q));
  print("nonlinear_effects", stride::nonLinearEffects(model, data, q, v).transpose());
  print("inverse_dynamics", stride::rnea(model, data, q, v, a).transpose(), true);
  std::printf("}\n");
  return 0;
}
