// Term `footstep_anchor`: the robot holds its place. Nothing else in the walking hierarchy depends on where
// the robot stands (CoP centering, CoP velocity and the swing jerk are invariant under a translation of the
// whole plan), so without it a bias of a few millimetres per step walks the robot away (docs/balance.md,
// "Standing still").
#include "preview_component.hpp"
#include "terms.hpp"

#include <stdexcept>
#include <string>

namespace stride::walking::plugin {

using namespace stride::core;

namespace {

/// 2K rows: (p_j + p_{j−1})/2 − a = 0 for the previewed footsteps j = 1..K (p_0 the current support), a the
/// anchor (world xy). The midpoint of two consecutive footsteps is where the robot stands between them,
/// whichever foot is which; the first row pair places the next footstep opposite the support about a.
class FootstepAnchorTerm final : public Term {
 public:
  struct Parameters {
    ComponentKey<PreviewComponent> preview;
    ParamKey<Eigen::VectorXd> position;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.preview = declarePreview(s),
            .position = s.vector("position").value(Eigen::VectorXd()).unit("m").live()
                            .doc("anchor a (x y, world); empty = the midpoint of both soles when the term becomes active")};
  }

  FootstepAnchorTerm(SetupContext& ctx, const Parameters& p)
      : p_(ctx.get(p.preview)), position_(ctx.get(p.position)), anchor_signal_(ctx.declareSignal("anchor", 2, "m")) {
    if (const std::string e = positionError(); !e.empty()) ctx.fail(p.position, e);
    ctx.declareRows(p_.footsteps().maxSize());
  }

  /// `position` (the only live parameter).
  void onParameterChanged(std::string_view) override {
    if (const std::string e = positionError(); !e.empty()) throw std::invalid_argument(e);
    last_index_ = -2;  // take the new value (or, emptied, the soles' midpoint) at the next cycle
  }

  int rowCount(const CycleInput& in) override {
    // A cycle without this term in between (switched off, then on again): the robot may have moved.
    if (in.index != last_index_ + 1) anchor_ = position_->size() == 2 ? Eigen::Vector2d(*position_) : solesMidpoint();
    last_index_ = in.index;
    return 2 * p_.preview().steps();
  }

  void fillRows(const CycleInput&, Rows& rows) override {
    const PointMassPreview& pv = p_.preview();
    const int K = pv.steps(), first = pv.stepColumn(1);
    auto A = rows.A(p_.footsteps());
    for (int j = 1; j <= K; ++j) {
      const int r = 2 * (j - 1);
      A.middleRows(r, 2) = 0.5 * (pv.footstepMatrix(j) + pv.footstepMatrix(j - 1)).middleCols(first, 2 * K);
      rows.lb().segment<2>(r) = anchor_ - 0.5 * (pv.footstepOffset(j) + pv.footstepOffset(j - 1));
    }
    rows.ub() = rows.lb();
    anchor_signal_.value() = anchor_;
  }

 private:
  /// `position` has 2 numbers or none; the message otherwise (empty if fine).
  std::string positionError() const {
    if (position_->size() == 0 || position_->size() == 2) return {};
    return "needs 2 numbers (x y) or none, got " + std::to_string(position_->size());
  }
  Eigen::Vector2d solesMidpoint() const {
    return 0.5 * (p_.solePosition(Foot::Left) + p_.solePosition(Foot::Right));
  }

  const PreviewComponent& p_;
  Param<Eigen::VectorXd> position_;
  SignalHandle anchor_signal_;
  Eigen::Vector2d anchor_ = Eigen::Vector2d::Zero();
  long last_index_ = -2;
};

}  // namespace

void registerAnchorTerm(PluginRegistry& r) {
  r.addTerm<FootstepAnchorTerm>("footstep_anchor",
                                "holds the robot's place: midpoints of consecutive previewed footsteps at an anchor (2K rows)");
}

}  // namespace stride::walking::plugin
