// Terms on the preview variables: simple bounds (eq. 11, 12), terminal capturability (eq. 14), CoP
// centering (eq. 21) and CoP velocity (eq. 22). Each reads the maps of the point_mass_preview component.
#include "preview_component.hpp"
#include "terms.hpp"

#include <stride/hqp/hierarchy.hpp>

#include <span>

namespace stride::walking::plugin {

using namespace stride::core;

namespace {

/// Moves bound statuses with the samples (or footsteps) they belong to: entry i now was entry i + offset.
void shiftStatuses(std::span<hqp::RowStatus> status, int previous_rows, int rows, int offset) {
  for (int i = 0; i < rows; ++i) {
    const int from = i + offset;
    status[static_cast<std::size_t>(i)] =
        from < previous_rows ? status[static_cast<std::size_t>(from)] : hqp::RowStatus::Inactive;
  }
}

/// The one parameter of a term on the preview variables.
struct PreviewTermParameters {
  ComponentKey<PreviewComponent> preview;
};
PreviewTermParameters declarePreviewTerm(ParameterSchema& s) { return {.preview = declarePreview(s)}; }

/// eq. 11: ẑ_k inside the support rectangle of sample k, as simple bounds on the `cop` block.
class CopBoundsTerm final : public Term {
 public:
  static PreviewTermParameters declare(ParameterSchema& s) { return declarePreviewTerm(s); }
  CopBoundsTerm(SetupContext& ctx, const PreviewTermParameters& p) : p_(ctx.get(p.preview)) {
    ctx.declareBounds(p_.cop().maxSize());
  }
  int rowCount(const CycleInput&) override { return p_.cop().size(); }
  void fillBounds(const CycleInput&, Bounds& b) override {
    const auto lb = p_.preview().lowerBounds(), ub = p_.preview().upperBounds();
    for (int i = 0; i < b.size(); ++i) b.set(i, p_.cop(), i, lb(2 + i), ub(2 + i));
  }
  /// Sample k now was sample k + dropped_samples last cycle.
  void shiftActiveSet(std::span<hqp::RowStatus> status, int previous_rows, int rows) override {
    shiftStatuses(status, previous_rows, rows, 2 * p_.shift().dropped_samples);
  }

 private:
  const PreviewComponent& p_;
};

/// eq. 12: Δp̂_j in the footstep box relative to the previous foot (lb = ub for a foot on the ground or a
/// frozen landing point), as simple bounds on the `footsteps` block.
class FootstepBoundsTerm final : public Term {
 public:
  static PreviewTermParameters declare(ParameterSchema& s) { return declarePreviewTerm(s); }
  FootstepBoundsTerm(SetupContext& ctx, const PreviewTermParameters& p) : p_(ctx.get(p.preview)) {
    ctx.declareBounds(p_.footsteps().maxSize());
  }
  int rowCount(const CycleInput&) override { return p_.footsteps().size(); }
  void fillBounds(const CycleInput&, Bounds& b) override {
    const int first = 2 + 2 * p_.preview().samples();
    const auto lb = p_.preview().lowerBounds(), ub = p_.preview().upperBounds();
    for (int i = 0; i < b.size(); ++i) b.set(i, p_.footsteps(), i, lb(first + i), ub(first + i));
  }
  /// Footstep j now was footstep j + dropped_steps last cycle.
  void shiftActiveSet(std::span<hqp::RowStatus> status, int previous_rows, int rows) override {
    shiftStatuses(status, previous_rows, rows, 2 * p_.shift().dropped_steps);
  }

 private:
  const PreviewComponent& p_;
};

/// value(v) = target rows of an affine preview map: A v = −b (equalities). Shared by eq. 14, 21, 22.
/// `Terminal`: the map has 2 rows (the horizon's end), else 2 per sample (2N). A flag rather than a
/// comparison of Map in a constant expression, which GCC does not fold under -fsanitize=undefined.
template <const AffineRows& (PointMassPreview::*Map)() const, bool Terminal>
class PreviewEquality final : public Term {
 public:
  static PreviewTermParameters declare(ParameterSchema& s) { return declarePreviewTerm(s); }
  PreviewEquality(SetupContext& ctx, const PreviewTermParameters& p) : p_(ctx.get(p.preview)) {
    ctx.declareRows(maxRows(p_));
  }
  int rowCount(const CycleInput&) override { return (p_.preview().*Map)().rows; }
  void fillRows(const CycleInput&, Rows& rows) override {
    const AffineRows& r = (p_.preview().*Map)();
    writePreviewRows(p_, r, 0, r.rows, rows);
    rows.setEqual(-r.b.head(r.rows));
  }

 private:
  static int maxRows(const PreviewComponent& p) {
    if constexpr (Terminal) return 2;
    else return 2 * p.preview().samples();
  }
  const PreviewComponent& p_;
};

}  // namespace

void registerPreviewTerms(PluginRegistry& r) {
  r.addTerm<CopBoundsTerm>("cop_bounds", "eq. 11: previewed CoP inside the support sole (simple bounds on cop, foot frames)");
  r.addTerm<FootstepBoundsTerm>("footstep_bounds",
                                "eq. 12: footstep displacement inside its box relative to the previous foot (simple bounds on footsteps)");
  r.addTerm<PreviewEquality<&PointMassPreview::capturability, true>>(
      "capturability", "eq. 14: terminal capturability of the preview, dc_N + ddc_N / omega = 0 (2 rows)");
  r.addTerm<PreviewEquality<&PointMassPreview::copCentering, false>>(
      "cop_centering", "eq. 21: previewed CoP at the sole centre, in foot frames (2N rows)");
  r.addTerm<PreviewEquality<&PointMassPreview::copVelocity, false>>(
      "cop_velocity", "eq. 22: previewed CoP velocity (z_k - z_{k-1}) / T_k = 0, world (2N rows)");
}

}  // namespace stride::walking::plugin
