// stride-model-info URDF [ROBOT_DESCRIPTION]: size, mass and half-sitting CoM of a robot model, and the time of one
// dynamics update (computeCycleTerms) as a median over 2000 runs.
//
// The half-sitting posture comes from the robot description's default <posture> (by default the file next to the
// URDF, <name>.robot.xml), read and checked by the core's reader; without a description the published HRP-2
// half-sitting below is used.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <stride/core/robot_description.hpp>

#include "stride/model/all.hpp"

namespace {

struct Posture {
  std::string source;
  Eigen::VectorXd q;
};

// Published HRP-2 half-sitting (sot-hrp2, hrp2_14/robot.py.in); used only when no robot description is found.
Posture publishedHalfSitting(const stride::Model& model) {
  stride::core::DescriptionPosture p;
  p.base_xyz = Eigen::Vector3d(0.0, 0.0, 0.648702);
  for (const char* side : {"RLEG", "LLEG"}) {
    const double leg[6] = {0.0, 0.0, -0.453786, 0.872665, -0.418879, 0.0};
    for (int i = 0; i < 6; ++i) p.joints.push_back({std::string(side) + "_JOINT" + std::to_string(i), leg[i], 0});
  }
  const double arm[7] = {0.261799, -0.17453, 0.0, -0.523599, 0.0, 0.0, 0.1};
  for (int i = 0; i < 7; ++i) {
    p.joints.push_back({"RARM_JOINT" + std::to_string(i), arm[i], 0});
    p.joints.push_back({"LARM_JOINT" + std::to_string(i), i == 1 ? -arm[i] : arm[i], 0});
  }
  return {"published HRP-2 half-sitting (no robot description found)", stride::core::postureConfiguration(p, model)};
}

/// The default posture of the description at `path` (the first one if none is marked default).
Posture descriptionPosture(const std::string& path, const stride::Model& model) {
  const stride::core::RobotDescription d = stride::core::readRobotDescription(path);
  stride::core::checkAgainst(d, model);
  const stride::core::DescriptionPosture* p = d.defaultPosture();
  if (!p && !d.postures.empty()) p = &d.postures.front();
  if (!p) throw std::runtime_error("robot description '" + path + "': no <posture>");
  return {path + ", posture '" + p->name + "'", stride::core::postureConfiguration(*p, model)};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s URDF [ROBOT_DESCRIPTION]\n", argv[0]);
    return 2;
  }
  try {
    const stride::Model model = stride::loadUrdf(argv[1]);
    std::string description = argc == 3 ? argv[2] : "";
    if (description.empty()) {
      const auto guess = std::filesystem::path(argv[1]).replace_extension(".robot.xml");
      if (std::filesystem::exists(guess)) description = guess.string();
    }
    const Posture posture = description.empty() ? publishedHalfSitting(model) : descriptionPosture(description, model);
    const Eigen::VectorXd& q = posture.q;
    const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);

    stride::Data data(model);
    std::vector<stride::FrameIndex> frames;
    for (const char* name : {"r_sole", "l_sole", "r_hand", "torso", "gaze"})
      if (model.hasFrame(name)) frames.push_back(model.frameId(name));
    stride::computeCycleTerms(model, data, q, v, frames);
    const Eigen::Vector3d com = data.com;

    constexpr int kRuns = 2000;
    std::vector<double> ns(kRuns);
    for (int k = 0; k < kRuns; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      stride::computeCycleTerms(model, data, q, v, frames);
      ns[static_cast<std::size_t>(k)] = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    }
    std::nth_element(ns.begin(), ns.begin() + kRuns / 2, ns.end());

    std::printf("model            %s (%s)\n", model.name.c_str(), argv[1]);
    std::printf("nq, nv           %d, %d  (%d actuated joints, %d frames)\n", model.nq, model.nv, model.nj,
                model.frameCount());
    std::printf("total mass       %.3f kg\n", stride::totalMass(model));
    std::printf("posture          %s\n", posture.source.c_str());
    std::printf("CoM              (%.4f, %.4f, %.4f) m, height %.4f m\n", com.x(), com.y(), com.z(), com.z());
    std::printf("dynamics update  %.2f us median over %d runs (H, h, %zu frame Jacobians and biases, CoM)\n",
                ns[kRuns / 2] * 1e-3, kRuns, frames.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stride-model-info: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
