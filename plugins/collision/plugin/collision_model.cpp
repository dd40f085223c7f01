// Component `collision_model` (see collision_model.hpp).
#include "collision_model.hpp"

#include <stride/geometry/shape_text.hpp>

#include <stdexcept>

namespace stride::collision::plugin {

CollisionModel::Parameters CollisionModel::declare(core::ParameterSchema& s) {
  return {.robot = s.component<core::RobotModel>("robot").value("robot").doc("the robot"),
          .shapes = s.string("shapes").doc(
              "robot collision shapes, one per entry (';' or new line): '<link> sphere cx cy cz r', "
              "'<link> capsule ax ay az bx by bz r' or '<link> box cx cy cz roll pitch yaw sx sy sz', in the link frame"),
          .obstacles = s.string("obstacles").value("").live().doc(
              "world-fixed obstacles, same entries without the link (the host sets them from the scenario)"),
          .max_obstacles = s.integer("max_obstacles").value(4).min(0)
                               .doc("most obstacles at a time (sizes the rows of the terms)")};
}

CollisionModel::CollisionModel(core::SetupContext& ctx, const Parameters& p)
    : robot_(ctx.get(p.robot)),
      shapes_text_(ctx.get(p.shapes)),
      obstacles_text_(ctx.get(p.obstacles)),
      max_obstacles_(ctx.get(p.max_obstacles)) {
  const std::vector<geometry::NamedShape> parsed =
      ctx.locatedAt(p.shapes, [&] { return geometry::parseShapes(*shapes_text_, true); });
  if (parsed.empty()) ctx.fail(p.shapes, "lists no shape");
  const auto& model = robot_.model();
  for (const geometry::NamedShape& n : parsed) {
    if (!model.hasFrame(n.link)) {
      std::string links;
      for (const auto& f : model.frames) links += (links.empty() ? "" : ", ") + f.name;
      ctx.fail(p.shapes, "'" + n.text + "': the robot has no link '" + n.link + "'; links: " + links);
    }
    RobotShape r;
    r.link = n.link;
    r.frame = robot_.useFrame(n.link);
    r.local = n.shape;
    r.world = n.shape;
    r.text = n.text;
    shapes_.push_back(std::move(r));
  }
  obstacles_.reserve(static_cast<std::size_t>(*max_obstacles_));
  ctx.locatedAt(p.obstacles, [&] { setObstacles(*obstacles_text_); });
}

void CollisionModel::setObstacles(const std::string& text) {
  std::vector<geometry::NamedShape> parsed;
  try {
    parsed = geometry::parseShapes(text, false);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("parameter 'obstacles': ") + e.what());
  }
  if (static_cast<int>(parsed.size()) > *max_obstacles_)
    throw std::invalid_argument("parameter 'obstacles': " + std::to_string(parsed.size()) + " obstacles, at most " +
                                std::to_string(*max_obstacles_) + " (max_obstacles)");
  obstacles_.clear();
  for (const auto& p : parsed) obstacles_.push_back(p.shape);
}

void CollisionModel::onParameterChanged(std::string_view name) {
  if (name == "obstacles") setObstacles(*obstacles_text_);
}

std::vector<int> CollisionModel::shapesOfLink(const std::string& link) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < shapes_.size(); ++i)
    if (shapes_[i].link == link) out.push_back(static_cast<int>(i));
  return out;
}

PointAttachment CollisionModel::attachment(int i) const {
  const auto f = static_cast<std::size_t>(shapes_[static_cast<std::size_t>(i)].frame);
  const auto& d = robot_.data();
  PointAttachment a;
  a.jacobian = &d.frame_jacobian[f];
  a.bias = d.frame_bias[f];
  a.origin = d.frame_translation[f];
  return a;
}

void CollisionModel::update(const core::CycleInput&) {
  const auto& d = robot_.data();
  for (RobotShape& s : shapes_) {
    const auto f = static_cast<std::size_t>(s.frame);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = d.frame_rotation[f];
    T.translation() = d.frame_translation[f];
    s.world = geometry::transformed(s.local, T);
  }
}

}  // namespace stride::collision::plugin
