// Term `collision_avoidance`: one velocity-damper inequality per listed pair of shapes (robot–robot and
// robot–obstacle), every cycle; its signals give each pair's distance and closest points (docs/collision.md).
#include "collision_model.hpp"

#include <stride/collision/damper.hpp>
#include <stride/geometry/distance.hpp>
#include <stride/geometry/shape_text.hpp>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace stride::collision::plugin {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One row: shape a (robot) against shape b (robot, or obstacle slot `obstacle` ≥ 0).
struct Pair {
  int a = 0;
  int b = -1;
  int obstacle = -1;
};

class CollisionAvoidance final : public core::Term {
 public:
  struct Parameters {
    core::ComponentKey<CollisionModel> collision;
    core::ParamKey<std::string> pairs, obstacle_links, inside_floor;
    core::ParamKey<double> margin, influence, approach_speed, period, recovery_speed, recovery_acceleration;
  };
  static Parameters declare(core::ParameterSchema& s) {
    return {
        .collision = s.component<CollisionModel>("collision").value("collision")
                         .doc("the collision_model component (shapes and obstacles)"),
        .pairs = s.string("pairs").value("").doc(
            "robot link pairs, 'A1,A2:B1,B2' entries separated by spaces or ';': every shape of the links before ':' "
            "against every shape of the links after it"),
        .obstacle_links = s.string("obstacle_links").value("")
                              .doc("links whose shapes keep away from every obstacle (comma/space separated)"),
        .inside_floor = s.choice("inside_floor", {"found", "margin"}).value("found").live().doc(
            "what a pair found inside the margin is held above: 'found', the distance it was found at, until it "
            "leaves the margin; 'margin', the margin itself (it only stops approaching, or is pushed out at "
            "recovery_speed)"),
        .margin = s.real("margin").value(0.02).min(0.0).unit("m").live().doc("d_s, the smallest distance allowed"),
        .influence = s.real("influence").value(0.10).min(0.0).unit("m").live()
                         .doc("d_i, the distance below which the damper acts (> margin)"),
        .approach_speed = s.real("approach_speed").value(0.2).positive().unit("m/s").live()
                              .doc("xi, the largest approach speed at d = influence"),
        .period = s.real("period").value(0.005).positive().unit("s").live()
                      .doc("T, the control period over which the damper is discretised"),
        .recovery_speed = s.real("recovery_speed").value(0.0).min(0.0).unit("m/s").live()
                              .doc("below the distance a pair found inside the margin is held above, the separation speed "
                                   "demanded at most (0: the pair only stops approaching; damper.hpp says why)"),
        .recovery_acceleration = s.real("recovery_acceleration").value(10.0).positive().unit("m/s^2").live()
                                     .doc("the largest acceleration of the distance any row demands")};
  }

  CollisionAvoidance(core::SetupContext& ctx, const Parameters& p)
      : model_(ctx.get(p.collision)),
        margin_(ctx.get(p.margin)),
        influence_(ctx.get(p.influence)),
        approach_speed_(ctx.get(p.approach_speed)),
        period_(ctx.get(p.period)),
        recovery_speed_(ctx.get(p.recovery_speed)),
        recovery_acceleration_(ctx.get(p.recovery_acceleration)),
        inside_floor_(ctx.get(p.inside_floor)) {
    readSettings();
    auto shapesOf = [&](const std::string& link, const core::ParamKey<std::string>& param) {
      const std::vector<int> idx = model_.shapesOfLink(link);
      if (idx.empty()) {
        std::string links;
        for (const auto& s : model_.robotShapes())
          if (links.find(s.link) == std::string::npos) links += (links.empty() ? "" : ", ") + s.link;
        ctx.fail(param, "link '" + link + "' has no collision shape; links with shapes: " + links);
      }
      return idx;
    };
    for (const std::string& entry : geometry::splitList(*ctx.get(p.pairs), " \t\n;")) {
      const auto sides = geometry::splitList(entry, ":");
      if (sides.size() != 2 || entry.find(':') != entry.rfind(':'))
        ctx.fail(p.pairs, "'" + entry + "': expected 'A1,A2:B1,B2' (links before and after one ':')");
      for (const std::string& la : geometry::splitList(sides[0], ","))
        for (const std::string& lb : geometry::splitList(sides[1], ","))
          for (int a : shapesOf(la, p.pairs))
            for (int b : shapesOf(lb, p.pairs)) {
              if (a == b) ctx.fail(p.pairs, "'" + entry + "' pairs link '" + la + "' with itself");
              pairs_.push_back({a, b, -1});
            }
    }
    for (const std::string& link : geometry::splitList(*ctx.get(p.obstacle_links), " \t\n,;"))
      for (int a : shapesOf(link, p.obstacle_links))
        for (int k = 0; k < model_.maxObstacles(); ++k) pairs_.push_back({a, -1, k});
    if (pairs_.empty()) ctx.fail("no pair: set 'pairs' and/or 'obstacle_links' (and max_obstacles > 0 on the component)");
    const int nv = model_.robot().model().nv;
    row_.setZero(nv);
    floor_.assign(pairs_.size(), kNaN);
    const int n = static_cast<int>(pairs_.size());
    ctx.declareRows(n);
    declareSignals(ctx, n);
  }

  void onParameterChanged(std::string_view) override { readSettings(); }

  int rowCount(const core::CycleInput&) override { return static_cast<int>(pairs_.size()); }

  void fillRows(const core::CycleInput& in, core::Rows& rows) override {
    const auto& shapes = model_.robotShapes();
    const auto& obstacles = model_.obstacles();
    const Eigen::VectorXd& v = in.state->v;
    auto A = rows.A(model_.robot().qdd());
    auto lb = rows.lb();
    auto ub = rows.ub();
    auto dist = distance_.value();
    auto witness_a = witness_a_.value();
    auto witness_b = witness_b_.value();
    zone_.value() << settings_.margin, settings_.influence;
    for (std::size_t i = 0; i < pairs_.size(); ++i) {
      const Pair& p = pairs_[i];
      const auto r = static_cast<Eigen::Index>(i);
      ub[r] = kInf;
      lb[r] = -kInf;
      if (p.obstacle >= static_cast<int>(obstacles.size())) {  // empty obstacle slot
        dist[r] = kInf;
        witness_a.segment<3>(3 * r).setConstant(kNaN);
        witness_b.segment<3>(3 * r).setConstant(kNaN);
        floor_[i] = kNaN;
        continue;
      }
      const geometry::Shape& sa = shapes[static_cast<std::size_t>(p.a)].world;
      const geometry::Shape& sb = p.obstacle >= 0 ? obstacles[static_cast<std::size_t>(p.obstacle)]
                                        : shapes[static_cast<std::size_t>(p.b)].world;
      const geometry::Distance d = geometry::distance(sa, sb);
      dist[r] = d.distance;
      witness_a.segment<3>(3 * r) = d.point_a;
      witness_b.segment<3>(3 * r) = d.point_b;
      floor_[i] = updateFloor(d.distance, floor_[i], settings_);
      if (d.distance >= settings_.influence) continue;  // no constraint: the row stays, with infinite bounds
      const PointAttachment at_a = model_.attachment(p.a);
      const PointAttachment at_b = p.obstacle >= 0 ? PointAttachment{} : model_.attachment(p.b);
      const double bias = distanceRow(at_a, d.point_a, at_b, d.point_b, d.normal, v, row_);
      const double d_dot = row_.dot(v);
      A.row(r) = row_;
      const double held_above = hold_at_margin_ ? settings_.margin : floor_[i];
      lb[r] = damperAccelerationLowerBound(d.distance, d_dot, settings_, held_above) - bias;
    }
  }

 private:
  // Per pair its distance and closest points, named after the pair (pairLabel); the term's margin and
  // influence distance. Before the first cycle: +∞ and NaN points; while the term is inactive, NaN (the
  // core's rule for an inactive term's signals).
  void declareSignals(core::SetupContext& ctx, int n) {
    distance_ = ctx.declareSignal("distance", n, "m");
    witness_a_ = ctx.declareSignal("witness_a", 3 * n, "m");
    witness_b_ = ctx.declareSignal("witness_b", 3 * n, "m");
    zone_ = ctx.declareSignal("zone", 2, "m");
    std::vector<std::string> labels, points;
    for (const Pair& p : pairs_) {
      labels.push_back(pairLabel(p));
      for (const char* axis : {"_x", "_y", "_z"}) points.push_back(labels.back() + axis);
    }
    distance_.setLabels(labels);
    witness_a_.setLabels(points);
    witness_b_.setLabels(points);
    zone_.setLabels({"margin", "influence"});
    distance_.value().setConstant(kInf);
    witness_a_.value().setConstant(kNaN);
    witness_b_.value().setConstant(kNaN);
  }

  // `<link>` of a link's only shape, `<link>.<k>` of its k-th shape when it has several.
  std::string shapeLabel(int i) const {
    const std::string& link = model_.robotShapes()[static_cast<std::size_t>(i)].link;
    const std::vector<int> same = model_.shapesOfLink(link);
    if (same.size() == 1) return link;
    return link + "." + std::to_string(std::find(same.begin(), same.end(), i) - same.begin());
  }

  // `A-B` for two robot shapes, `A-obstacle<k>` for obstacle slot k.
  std::string pairLabel(const Pair& p) const {
    return shapeLabel(p.a) + "-" + (p.obstacle >= 0 ? "obstacle" + std::to_string(p.obstacle) : shapeLabel(p.b));
  }

  void readSettings() {
    DamperSettings s{*margin_, *influence_, *approach_speed_, *period_, *recovery_speed_, *recovery_acceleration_};
    validate(s);
    settings_ = s;
    hold_at_margin_ = *inside_floor_ == "margin";
  }

  const CollisionModel& model_;
  core::Param<double> margin_, influence_, approach_speed_, period_, recovery_speed_, recovery_acceleration_;
  core::Param<std::string> inside_floor_;
  DamperSettings settings_;
  bool hold_at_margin_ = false;
  std::vector<Pair> pairs_;
  Eigen::RowVectorXd row_;
  std::vector<double> floor_;  ///< per row, the distance it is held above (damper.hpp, updateFloor)
  core::SignalHandle distance_, witness_a_, witness_b_, zone_;
};

}  // namespace

void registerCollisionAvoidance(core::PluginRegistry& registry) {
  registry.addTerm<CollisionAvoidance>(
      "collision_avoidance",
      "keeps listed shape pairs (robot-robot, robot-obstacle) apart: d'' >= velocity damper bound, one inequality per pair");
}

}  // namespace stride::collision::plugin
