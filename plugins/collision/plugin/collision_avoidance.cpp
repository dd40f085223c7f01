// Term `collision_avoidance`: one velocity-damper inequality per listed pair of shapes (robot–robot and
// robot–obstacle), every cycle; see docs/collision.md.
#include "collision_model.hpp"

#include <stride/collision/damper.hpp>
#include <stride/geometry/distance.hpp>
#include <stride/geometry/shape_text.hpp>

#include <limits>
#include <stdexcept>

namespace stride::collision::plugin {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One row: shape a (robot) against shape b (robot, or obstacle slot `obstacle` ≥ 0).
struct Pair {
  int a = 0;
  int b = -1;
  int obstacle = -1;
};

class CollisionAvoidance final : public core::Term {
 public:
  static void declare(core::ParameterSchema& s) {
    s.component("collision").value("collision").doc("the collision_model component (shapes and obstacles)");
    s.string("pairs").value("").doc(
        "robot link pairs, 'A1,A2:B1,B2' entries separated by spaces or ';': every shape of the links before ':' "
        "against every shape of the links after it");
    s.string("obstacle_links").value("").doc("links whose shapes keep away from every obstacle (comma/space separated)");
    s.real("margin").value(0.02).unit("m").doc("d_s, the smallest distance allowed");
    s.real("influence").value(0.10).unit("m").doc("d_i, the distance below which the damper acts (> margin)");
    s.real("approach_speed").value(0.2).unit("m/s").doc("xi, the largest approach speed at d = influence");
    s.real("period").value(0.005).unit("s").doc("T, the control period over which the damper is discretised");
  }

  explicit CollisionAvoidance(core::SetupContext& ctx)
      : model_(ctx.component<CollisionModel>("collision")),
        margin_(ctx.param<double>("margin")),
        influence_(ctx.param<double>("influence")),
        approach_speed_(ctx.param<double>("approach_speed")),
        period_(ctx.param<double>("period")) {
    try {
      readSettings();
    } catch (const std::invalid_argument& e) {
      ctx.fail(e.what());
    }
    auto shapesOf = [&](const std::string& link, const std::string& param) {
      const std::vector<int> idx = model_.shapesOfLink(link);
      if (idx.empty()) {
        std::string links;
        for (const auto& s : model_.robotShapes())
          if (links.find(s.link) == std::string::npos) links += (links.empty() ? "" : ", ") + s.link;
        ctx.fail("parameter '" + param + "': link '" + link + "' has no collision shape; links with shapes: " + links);
      }
      return idx;
    };
    for (const std::string& entry : geometry::splitList(*ctx.param<std::string>("pairs"), " \t\n;")) {
      const auto sides = geometry::splitList(entry, ":");
      if (sides.size() != 2 || entry.find(':') != entry.rfind(':'))
        ctx.fail("parameter 'pairs': '" + entry + "': expected 'A1,A2:B1,B2' (links before and after one ':')");
      for (const std::string& la : geometry::splitList(sides[0], ","))
        for (const std::string& lb : geometry::splitList(sides[1], ","))
          for (int a : shapesOf(la, "pairs"))
            for (int b : shapesOf(lb, "pairs")) {
              if (a == b) ctx.fail("parameter 'pairs': '" + entry + "' pairs link '" + la + "' with itself");
              pairs_.push_back({a, b, -1});
            }
    }
    for (const std::string& link : geometry::splitList(*ctx.param<std::string>("obstacle_links"), " \t\n,;"))
      for (int a : shapesOf(link, "obstacle_links"))
        for (int k = 0; k < model_.maxObstacles(); ++k) pairs_.push_back({a, -1, k});
    if (pairs_.empty()) ctx.fail("no pair: set 'pairs' and/or 'obstacle_links' (and max_obstacles > 0 on the component)");
    const int nv = model_.robot().model().nv;
    row_.setZero(nv);
    ctx.declareRows(static_cast<int>(pairs_.size()));
    distance_ = ctx.declareSignal("distance", static_cast<int>(pairs_.size()), "m");
  }

  void onParameterChanged(std::string_view name) override {
    if (name == "pairs" || name == "obstacle_links")
      throw std::invalid_argument("parameter '" + std::string(name) + "' cannot change at run time (it sizes the rows)");
    readSettings();
  }

  int rowCount(const core::CycleInput&) override { return static_cast<int>(pairs_.size()); }

  void fillRows(const core::CycleInput& in, core::Rows& rows) override {
    const auto& shapes = model_.robotShapes();
    const auto& obstacles = model_.obstacles();
    const Eigen::VectorXd& v = in.state->v;
    auto A = rows.A(model_.robot().qdd());
    auto lb = rows.lb();
    auto ub = rows.ub();
    auto dist = distance_.value();
    for (std::size_t i = 0; i < pairs_.size(); ++i) {
      const Pair& p = pairs_[i];
      const auto r = static_cast<Eigen::Index>(i);
      ub[r] = kInf;
      lb[r] = -kInf;
      dist[r] = kInf;
      if (p.obstacle >= static_cast<int>(obstacles.size())) continue;  // empty obstacle slot
      const geometry::Shape& sa = shapes[static_cast<std::size_t>(p.a)].world;
      const geometry::Shape& sb = p.obstacle >= 0 ? obstacles[static_cast<std::size_t>(p.obstacle)]
                                        : shapes[static_cast<std::size_t>(p.b)].world;
      const geometry::Distance d = geometry::distance(sa, sb);
      dist[r] = d.distance;
      if (d.distance >= settings_.influence) continue;  // no constraint: the row stays, with infinite bounds
      const PointAttachment at_a = model_.attachment(p.a);
      const PointAttachment at_b = p.obstacle >= 0 ? PointAttachment{} : model_.attachment(p.b);
      const double bias = distanceRow(at_a, d.point_a, at_b, d.point_b, d.normal, v, row_);
      const double d_dot = row_.dot(v);
      A.row(r) = row_;
      lb[r] = damperAccelerationLowerBound(d.distance, d_dot, settings_) - bias;
    }
  }

 private:
  void readSettings() {
    DamperSettings s{*margin_, *influence_, *approach_speed_, *period_};
    validate(s);
    settings_ = s;
  }

  const CollisionModel& model_;
  core::Param<double> margin_, influence_, approach_speed_, period_;
  DamperSettings settings_;
  std::vector<Pair> pairs_;
  Eigen::RowVectorXd row_;
  core::SignalHandle distance_;
};

}  // namespace

void registerCollisionAvoidance(core::PluginRegistry& registry) {
  registry.addTerm<CollisionAvoidance>(
      "collision_avoidance",
      "keeps listed shape pairs (robot-robot, robot-obstacle) apart: d'' >= velocity damper bound, one inequality per pair");
}

}  // namespace stride::collision::plugin
