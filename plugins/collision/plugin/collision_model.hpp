#pragma once
// Component `collision_model`: the robot's collision shapes per link and the environment's obstacles,
// placed in the world every cycle.

#include <stride/collision/distance_rows.hpp>
#include <stride/core/plugin.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/geometry/shapes.hpp>

#include <string>
#include <vector>

namespace stride::collision::plugin {

/// A robot shape: the link frame it is attached to, its shape in that frame and in the world (this cycle).
struct RobotShape {
  std::string link;
  stride::FrameIndex frame = 0;
  geometry::Shape local;
  geometry::Shape world;
  std::string text;
};

class CollisionModel final : public core::Component {
 public:
  struct Parameters {
    core::ComponentKey<core::RobotModel> robot;
    core::ParamKey<std::string> shapes, obstacles;
    core::ParamKey<int> max_obstacles;
  };
  static Parameters declare(core::ParameterSchema& s);
  CollisionModel(core::SetupContext& ctx, const Parameters& p);

  const core::RobotModel& robot() const { return robot_; }
  const std::vector<RobotShape>& robotShapes() const { return shapes_; }
  /// Indices into robotShapes() of the shapes of `link` (empty when it has none).
  std::vector<int> shapesOfLink(const std::string& link) const;
  /// The obstacles now (world frame), at most maxObstacles().
  const std::vector<geometry::Shape>& obstacles() const { return obstacles_; }
  int maxObstacles() const { return *max_obstacles_; }
  /// Where shape i's points are attached this cycle (Jacobian, bias and origin of its link frame).
  PointAttachment attachment(int i) const;

  void update(const core::CycleInput& in) override;
  void onParameterChanged(std::string_view name) override;

 private:
  void setObstacles(const std::string& text);

  core::RobotModel& robot_;
  core::Param<std::string> shapes_text_, obstacles_text_;
  core::Param<int> max_obstacles_;
  std::vector<RobotShape> shapes_;
  std::vector<geometry::Shape> obstacles_;
};

}  // namespace stride::collision::plugin
