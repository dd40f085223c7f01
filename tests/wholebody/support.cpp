#include "support.hpp"

namespace stride::wholebody::test {

State randomState(const Model& model, std::mt19937& rng) {
  return State{randomConfiguration(model, rng), uniform(rng, model.nv, -1.0, 1.0), uniform(rng, model.nv, -2.0, 2.0)};
}

std::vector<Contact> soles(const Model& model) {
  return {Contact{model.frameId("r_sole"), ContactParameters{}}, Contact{model.frameId("l_sole"), ContactParameters{}}};
}

Eigen::VectorXd randomWrenches(std::mt19937& rng, std::size_t contacts) {
  Eigen::VectorXd w(static_cast<Eigen::Index>(kWrenchVariables * contacts));
  for (std::size_t i = 0; i < contacts; ++i) {
    const auto at = static_cast<Eigen::Index>(kWrenchVariables * i);
    w.segment<kConeEdges>(at) = uniform(rng, kConeEdges, 0.0, 300.0);
    w.segment<3>(at + kConeEdges) = uniform(rng, 3, -20.0, 20.0);
  }
  return w;
}

void framePlacement(const Model& model, Data& data, const Eigen::VectorXd& q, FrameIndex frame, Vector3& x,
                    Matrix3& R) {
  forwardKinematics(model, data, q);
  updateFramePlacement(model, data, frame);
  x = data.frame_translation[static_cast<std::size_t>(frame)];
  R = data.frame_rotation[static_cast<std::size_t>(frame)];
}

namespace {

// Placement of `frame` at integrate(q, v t + a t²/2, 1), returned relative to (x0, R0): [x − x0; log(R R0ᵀ)].
Vector6 relativePlacement(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                          const Eigen::VectorXd& a, double t, FrameIndex frame, const Vector3& x0, const Matrix3& R0) {
  const Eigen::VectorXd qt = integrate(model, q, v * t + a * (0.5 * t * t), 1.0);
  Vector3 x;
  Matrix3 R;
  framePlacement(model, data, qt, frame, x, R);
  Vector6 out;
  out << x - x0, logSO3(R * R0.transpose());
  return out;
}

Vector3 comAt(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
              const Eigen::VectorXd& a, double t) {
  return centerOfMass(model, data, integrate(model, q, v * t + a * (0.5 * t * t), 1.0));
}

}  // namespace

Vector6 frameVelocityFD(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                        FrameIndex frame, double dt) {
  Vector3 x0;
  Matrix3 R0;
  framePlacement(model, data, q, frame, x0, R0);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv);
  return (relativePlacement(model, data, q, v, zero, dt, frame, x0, R0) -
          relativePlacement(model, data, q, v, zero, -dt, frame, x0, R0)) /
         (2.0 * dt);
}

Vector6 frameAccelerationFD(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                            const Eigen::VectorXd& a, FrameIndex frame, double dt) {
  Vector3 x0;
  Matrix3 R0;
  framePlacement(model, data, q, frame, x0, R0);
  return (relativePlacement(model, data, q, v, a, dt, frame, x0, R0) +
          relativePlacement(model, data, q, v, a, -dt, frame, x0, R0)) /
         (dt * dt);
}

Vector3 comVelocityFD(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double dt) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv);
  return (comAt(model, data, q, v, zero, dt) - comAt(model, data, q, v, zero, -dt)) / (2.0 * dt);
}

Vector3 comAccelerationFD(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                          const Eigen::VectorXd& a, double dt) {
  const Vector3 c0 = comAt(model, data, q, v, a, 0.0);
  return (comAt(model, data, q, v, a, dt) - 2.0 * c0 + comAt(model, data, q, v, a, -dt)) / (dt * dt);
}

Eigen::VectorXd satisfy(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& guess) {
  return guess + A.completeOrthogonalDecomposition().solve(b - A * guess);
}

std::vector<FrameIndex> cycleFrames(const Model& model) {
  return {model.frameId("r_sole"), model.frameId("l_sole"), model.frameId("r_hand"), model.frameId("torso")};
}

}  // namespace stride::wholebody::test
