// Preview-only hierarchy (no whole body) for the closed-loop tests of the walking preview:
//   level 0 (simple bounds): ẑ (eq. 11), Δp̂ (eq. 12)
//   level 1: the current CoP ẑ₀ inside the current support (stands in for the whole body's eq. 7)
//   level 2: terminal capturability (eq. 14)
//   level 3 (weighted): CoP centering (eq. 21, √150), CoP velocity (eq. 22, √0.05), CoM velocity tracking
//            at every sample (√0.5, humoto wpg04's weights) and a tie c̈₀ = previous c̈ (CoP continuity).
#pragma once

#include "stride/hqp/hierarchy.hpp"
#include "stride/walking/preview.hpp"

#include <cmath>

namespace stride::walking::testing {

struct PreviewObjectives {
  double cop_gain = std::sqrt(150.0);
  double cop_velocity_gain = std::sqrt(0.05);
  double com_velocity_gain = std::sqrt(0.5);
  double acceleration_tie_gain = 0.1;
  Eigen::Vector2d com_velocity_reference = Eigen::Vector2d::Zero();
  Eigen::Vector2d previous_acceleration = Eigen::Vector2d::Zero();
};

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

inline void copyRows(const AffineRows& r, double gain, const Eigen::VectorXd* target, hqp::GeneralLevel& L,
                     int& row) {
  L.A.block(row, 0, r.rows, r.cols) = r.matrix();
  for (int i = 0; i < r.rows; ++i) {
    const double t = (target ? (*target)(i) : 0.0) - r.b(i);
    L.lb(row + i) = L.ub(row + i) = t;
    L.weight(row + i) = gain;
  }
  row += r.rows;
}

inline void buildPreviewHierarchy(const PointMassPreview& p, const PreviewObjectives& o, hqp::Hierarchy& h) {
  const int n = p.variables(), N = p.samples();
  h.n = n;
  int b = 0;
  for (int j = 2; j < n; ++j, ++b) {
    h.bounds.index[b] = j;
    h.bounds.lb(b) = p.lowerBounds()(j);
    h.bounds.ub(b) = p.upperBounds()(j);
  }
  h.bounds.count = b;
  for (auto& L : h.levels) L.A.leftCols(n).setZero();
  const AffineRows& cur = p.currentCop();
  hqp::GeneralLevel& C = h.levels[0];
  C.A.block(0, 0, 2, n) = cur.matrix();
  C.lb.head<2>() = p.currentCopLower() - cur.b.head<2>();
  C.ub.head<2>() = p.currentCopUpper() - cur.b.head<2>();
  C.weight.head<2>().setOnes();
  C.rows = 2;
  int row = 0;
  copyRows(p.capturability(), 1.0, nullptr, h.levels[1], row);
  h.levels[1].rows = row;
  row = 0;
  hqp::GeneralLevel& L = h.levels[2];
  copyRows(p.copCentering(), o.cop_gain, nullptr, L, row);
  copyRows(p.copVelocity(), o.cop_velocity_gain, nullptr, L, row);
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

}  // namespace stride::walking::testing
