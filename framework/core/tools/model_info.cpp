// stride-model-info URDF [ROBOT_DESCRIPTION]: size, mass and half-sitting CoM of a robot model, and the time of one
// dynamics update (computeCycleTerms) as a median over 2000 runs.
//
// The half-sitting posture comes from the robot description's default <posture> (by default the file next to the
// URDF, <name>.robot.xml); without a description the published HRP-2 half-sitting below is used.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "stride/model/all.hpp"

namespace {

struct Posture {
  std::string source;
  Eigen::Vector3d base{0.0, 0.0, 0.0};
  Eigen::Vector4d quaternion_xyzw{0.0, 0.0, 0.0, 1.0};
  std::map<std::string, double> joints;
};

// Published HRP-2 half-sitting (sot-hrp2, hrp2_14/robot.py.in); used only when no robot description is found.
Posture publishedHalfSitting() {
  Posture p;
  p.source = "published HRP-2 half-sitting (no robot description found)";
  p.base = {0.0, 0.0, 0.648702};
  for (const char* side : {"RLEG", "LLEG"}) {
    const double leg[6] = {0.0, 0.0, -0.453786, 0.872665, -0.418879, 0.0};
    for (int i = 0; i < 6; ++i) p.joints[std::string(side) + "_JOINT" + std::to_string(i)] = leg[i];
  }
  const double arm[7] = {0.261799, -0.17453, 0.0, -0.523599, 0.0, 0.0, 0.1};
  for (int i = 0; i < 7; ++i) {
    p.joints["RARM_JOINT" + std::to_string(i)] = arm[i];
    p.joints["LARM_JOINT" + std::to_string(i)] = i == 1 ? -arm[i] : arm[i];
  }
  return p;
}

// Default <posture> of a robot description (format of robots/hrp2/hrp2.robot.xml).
Posture readPosture(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error("robot description '" + path + "': " + doc.ErrorStr());
  const tinyxml2::XMLElement* root = doc.FirstChildElement("robot_description");
  if (!root) throw std::runtime_error("robot description '" + path + "': no <robot_description> element");
  const tinyxml2::XMLElement* chosen = nullptr;
  for (auto* e = root->FirstChildElement("posture"); e; e = e->NextSiblingElement("posture"))
    if (!chosen || e->BoolAttribute("default")) chosen = e;
  if (!chosen) throw std::runtime_error("robot description '" + path + "': no <posture>");
  Posture p;
  p.source = path + ", posture '" + (chosen->Attribute("name") ? chosen->Attribute("name") : "") + "'";
  if (const auto* base = chosen->FirstChildElement("base")) {
    if (const char* xyz = base->Attribute("xyz")) std::sscanf(xyz, "%lf %lf %lf", &p.base[0], &p.base[1], &p.base[2]);
    if (const char* qt = base->Attribute("quaternion_xyzw"))
      std::sscanf(qt, "%lf %lf %lf %lf", &p.quaternion_xyzw[0], &p.quaternion_xyzw[1], &p.quaternion_xyzw[2],
                  &p.quaternion_xyzw[3]);
  }
  for (auto* j = chosen->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    if (!name || j->QueryDoubleAttribute("q", &p.joints[name]) != tinyxml2::XML_SUCCESS)
      throw std::runtime_error("robot description '" + path + "' line " + std::to_string(j->GetLineNum()) +
                               ": <joint> needs name and q");
  }
  return p;
}

Eigen::VectorXd configuration(const stride::Model& model, const Posture& posture) {
  Eigen::VectorXd q = stride::neutralConfiguration(model);
  q.head<3>() = posture.base;
  q.segment<4>(3) = posture.quaternion_xyzw.normalized();
  for (const auto& [name, value] : posture.joints) q[stride::Model::idxQ(model.jointIndex(name))] = value;
  return q;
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
    const Posture posture = description.empty() ? publishedHalfSitting() : readPosture(description);
    const Eigen::VectorXd q = configuration(model, posture);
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
