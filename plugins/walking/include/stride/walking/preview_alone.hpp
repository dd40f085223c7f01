/// \file
/// The walking preview solved alone (without the whole body), as hierarchies for stride::hqp::Solver.
///
/// Closed-loop hierarchy (buildPreviewHierarchy), highest priority first:
///   level 0 (simple bounds): ẑ_k in the support rectangle of sample k (eq. 11), Δp̂_j (eq. 12; lb = ub
///            for a foot on the ground or a frozen landing point)
///   level 1: the current CoP ẑ₀ inside the current support (stands in for the whole body's eq. 7)
///   level 2: terminal capturability (eq. 14)
///   level 3 (weighted): CoP centering (eq. 21), CoP velocity (eq. 22), CoM velocity tracking at every
///            sample and a tie c̈₀ = previous c̈ (CoP continuity: the whole body's CoM acceleration does not
///            jump either).
///
/// Feasibility hierarchy (buildFeasibilityHierarchy): the same bounds, then ONE level holding the current
/// CoP box and the capturability rows. The bounds are always satisfiable (lb ≤ ub), so that level's
/// residual is 0 iff the preview has a recovery from its initial state.
#pragma once

#include "stride/walking/preview.hpp"

#include <stride/hqp/hierarchy.hpp>

#include <Eigen/Core>

#include <cmath>

namespace stride::walking {

/// Gains (square roots of weights) of the objectives of a preview solved alone. Defaults: humoto wpg04
/// (CoP centering √150, CoP velocity √0.05, CoM velocity √0.5), tie 0.1.
struct PreviewObjectives {
  double cop_gain = std::sqrt(150.0);
  double cop_velocity_gain = std::sqrt(0.05);
  double com_velocity_gain = std::sqrt(0.5);
  double acceleration_tie_gain = 0.1;
  Eigen::Vector2d com_velocity_reference = Eigen::Vector2d::Zero();  ///< [m/s], world
  Eigen::Vector2d previous_acceleration = Eigen::Vector2d::Zero();   ///< c̈ of the previous cycle [m/s²]
};

// Declarations with their docs; definitions below (header-only: the walking tests and benchmarks use it).
/// Sizes `h` for the closed-loop hierarchy of N samples and up to max_steps footsteps (allocates).
void reservePreviewHierarchy(int N, int max_steps, hqp::Hierarchy& h);
/// Fills the closed-loop hierarchy from this cycle's maps (no allocation once reserved).
void buildPreviewHierarchy(const PointMassPreview& p, const PreviewObjectives& o, hqp::Hierarchy& h);

/// Sizes `h` for the feasibility hierarchy (allocates).
void reserveFeasibilityHierarchy(int N, int max_steps, hqp::Hierarchy& h);
/// Fills the feasibility hierarchy. The capturability rows are set to ċ_N + c̈_N/ω = `capture_target`
/// [m/s] (0 for the controller's eq. 14; a known external force adds a term, see recoverable_impulse.hpp).
void buildFeasibilityHierarchy(const PointMassPreview& p, const Eigen::Vector2d& capture_target,
                               hqp::Hierarchy& h);

/// Simple bounds of the preview into h.bounds (ẑ and Δp̂; c̈₀ is unbounded).
void writePreviewBounds(const PointMassPreview& p, hqp::Hierarchy& h);


// ---- definitions ----------------------------------------------------------------------------


namespace detail {

/// Rows r (value = A v + b) as equalities A v = target − b with weight `gain`, from row `row` of L.
inline void copyRows(const AffineRows& r, double gain, const Eigen::Vector2d* target, hqp::GeneralLevel& L, int& row) {
  L.A.block(row, 0, r.rows, r.cols) = r.matrix();
  for (int i = 0; i < r.rows; ++i) {
    const double t = (target ? (*target)(i) : 0.0) - r.b(i);
    L.lb(row + i) = L.ub(row + i) = t;
    L.weight(row + i) = gain;
  }
  row += r.rows;
}

/// The current CoP box lb ≤ ẑ₀ ≤ ub as two inequality rows from row `row` of L.
inline void copyCurrentCop(const PointMassPreview& p, hqp::GeneralLevel& L, int& row) {
  const AffineRows& cur = p.currentCop();
  L.A.block(row, 0, 2, cur.cols) = cur.matrix();
  L.lb.segment<2>(row) = p.currentCopLower() - cur.b.head<2>();
  L.ub.segment<2>(row) = p.currentCopUpper() - cur.b.head<2>();
  L.weight.segment<2>(row).setOnes();
  row += 2;
}

}  // namespace detail

inline void writePreviewBounds(const PointMassPreview& p, hqp::Hierarchy& h) {
  const int n = p.variables();
  h.n = n;
  int b = 0;
  for (int j = 2; j < n; ++j, ++b) {
    h.bounds.index[static_cast<std::size_t>(b)] = j;
    h.bounds.lb(b) = p.lowerBounds()(j);
    h.bounds.ub(b) = p.upperBounds()(j);
  }
  h.bounds.count = b;
}

inline void reservePreviewHierarchy(int N, int max_steps, hqp::Hierarchy& h) {
  const int nmax = 2 + 2 * N + 2 * max_steps;
  h.has_bounds = true;
  h.bounds.reserve(2 * N + 2 * max_steps);
  h.levels.resize(3);
  h.levels[0].reserve(2, nmax);
  h.levels[0].name = "current CoP";
  h.levels[1].reserve(2, nmax);
  h.levels[1].name = "capturability";
  h.levels[2].reserve(6 * N + 2, nmax);
  h.levels[2].name = "preview objectives";
}

inline void buildPreviewHierarchy(const PointMassPreview& p, const PreviewObjectives& o, hqp::Hierarchy& h) {
  const int n = p.variables(), N = p.samples();
  writePreviewBounds(p, h);
  for (auto& L : h.levels) L.A.leftCols(n).setZero();
  int row = 0;
  detail::copyCurrentCop(p, h.levels[0], row);
  h.levels[0].rows = row;
  row = 0;
  detail::copyRows(p.capturability(), 1.0, nullptr, h.levels[1], row);
  h.levels[1].rows = row;
  row = 0;
  hqp::GeneralLevel& L = h.levels[2];
  detail::copyRows(p.copCentering(), o.cop_gain, nullptr, L, row);
  detail::copyRows(p.copVelocity(), o.cop_velocity_gain, nullptr, L, row);
  const AffineRows& X = p.comStates();
  for (int k = 0; k < N; ++k)
    for (int a = 0; a < 2; ++a, ++row) {
      const int r = 6 * k + 3 * a + 1;  // ċ
      L.A.row(row).head(n) = X.A.row(r).head(n);
      L.lb(row) = L.ub(row) = o.com_velocity_reference(a) - X.b(r);
      L.weight(row) = o.com_velocity_gain;
    }
  for (int a = 0; a < 2; ++a, ++row) {
    L.A(row, a) = 1.0;
    L.lb(row) = L.ub(row) = o.previous_acceleration(a);
    L.weight(row) = o.acceleration_tie_gain;
  }
  L.rows = row;
}

inline void reserveFeasibilityHierarchy(int N, int max_steps, hqp::Hierarchy& h) {
  const int nmax = 2 + 2 * N + 2 * max_steps;
  h.has_bounds = true;
  h.bounds.reserve(2 * N + 2 * max_steps);
  h.levels.resize(1);
  h.levels[0].reserve(4, nmax);
  h.levels[0].name = "recovery (current CoP, capturability)";
}

inline void buildFeasibilityHierarchy(const PointMassPreview& p, const Eigen::Vector2d& capture_target,
                               hqp::Hierarchy& h) {
  writePreviewBounds(p, h);
  hqp::GeneralLevel& L = h.levels[0];
  L.A.leftCols(p.variables()).setZero();
  int row = 0;
  detail::copyCurrentCop(p, L, row);
  detail::copyRows(p.capturability(), 1.0, &capture_target, L, row);
  L.rows = row;
}

}  // namespace stride::walking
