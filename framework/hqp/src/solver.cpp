// Primal active-set HQP solver: working-set loop (hot start, ratio test, lexicographic multiplier test).
// The factorisation of the working set lives in solver_factor.cpp, the input checks in solver_validate.cpp.
#include "solver_internal.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

namespace stride::hqp {

const char* toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::Solved: return "Solved";
    case SolveStatus::IterationLimit: return "IterationLimit";
    case SolveStatus::TimeLimit: return "TimeLimit";
    case SolveStatus::InvalidInput: return "InvalidInput";
  }
  return "Unknown";
}

Solver::Solver(SolverSettings settings)
    : settings_(std::move(settings)), ws_(std::make_unique<SolverWorkspace>()) {}
Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;
SolverSettings& Solver::settings() { return settings_; }
const SolverSettings& Solver::settings() const { return settings_; }
const char* Solver::lastMessage() const { return ws_->message; }

void Solver::reserve(const Hierarchy& shape) {
  SolverWorkspace& w = *ws_;
  int nv = shape.n;
  for (const GeneralLevel& lev : shape.levels) nv = std::max(nv, static_cast<int>(lev.A.cols()));
  const int L = static_cast<int>(shape.levels.size());
  w.nv_cap = nv;
  w.bounds_cap = shape.has_bounds ? shape.bounds.capacity() : 0;
  w.level_cap.assign(L, 0);
  w.rows_cap = 0;
  for (int k = 0; k < L; ++k) {
    w.level_cap[k] = shape.levels[k].capacity();
    w.rows_cap += w.level_cap[k];
  }
  w.perm.assign(nv, 0);
  w.pos_of.assign(nv, 0);
  w.fixed_by.assign(nv, -1);
  w.bound_of.assign(nv, -1);
  w.M.setZero(std::max(w.rows_cap, 1), std::max(nv, 1));
  w.rhs.setZero(std::max(w.rows_cap, 1));
  w.tau.setZero(std::max(w.rows_cap, 1));
  w.colnorm.setZero(nv + 1);
  w.colnorm0.setZero(nv + 1);
  w.col_pen.setZero(nv + 1);
  w.rowmap.assign(std::max(w.rows_cap, 1), 0);
  w.lf.assign(L, LevelFactor{});
  w.valid_levels = 0;
  w.N.setZero(std::max(nv, 1), std::max(nv, 1));
  w.ng.setZero(nv + 1);
  w.gram.setZero(std::max(nv, 1), std::max(nv, 1));
  w.gram_g.setZero(nv + 1);
  w.gram_valid = false;
  w.gram_only = false;
  w.nd.setZero(nv + 1);
  w.nperm.assign(nv + 1, 0);
  w.St.setZero(std::max(nv, 1), std::max(nv, 1));
  w.sp.setZero(nv + 1);
  w.pivot_level.assign(nv + 1, 0);
  w.pm_cols.assign(static_cast<std::size_t>(std::max(L, 1)) * nv + 1, 0);
  w.pm_count.assign(std::max(L, 1), 0);
  w.pm_at.assign(nv + 1, -1);
  w.C.setZero(std::max(nv, 1), std::max(nv, 1));
  w.Bt.setZero(std::max(nv, 1), std::max(L > 0 ? w.level_cap[L - 1] : 1, 1));
  w.gpos.setZero(nv + 1);
  w.blocks_used = false;
  w.piv_rows.assign(nv + 1, 0);
  w.piv_cnt.assign(nv + 1, 0);
  w.piv_nz.assign(static_cast<std::size_t>(nv + 1) * nv + 1, 0);
  w.hub_of.assign(nv + 1, -1);
  w.hubs.assign(kMaxHubs, 0);
  for (auto* v : {&w.uf, &w.comp_of, &w.loc, &w.comp_size, &w.comp_rows, &w.comp_off, &w.comp_col, &w.comp_fill, &w.var_at})
    v->assign(nv + 1, 0);
  w.blk_fixed.assign(nv + 1, 0);
  w.blk_p.setZero(kMaxHubs);
  w.row_first.assign(std::max(L > 0 ? w.level_cap[L - 1] : 1, 1), -1);
  w.blk_b.setZero(std::max(L > 0 ? w.level_cap[L - 1] : 1, 1));
  w.blk_g.setZero(nv + 1);
  w.blkN.setZero(nv + 1, nv + 1);
  w.blk_z.setZero(nv + 1);
  w.blk_x.setZero(nv + 1);
  w.blk_inv.setZero(nv + 1);
  w.row_base.assign(L + 1, 0);
  for (int k = 0; k < L; ++k) w.row_base[k + 1] = w.row_base[k] + w.level_cap[k];
  w.nz_count.assign(w.rows_cap + 1, 0);
  w.nz_var.assign(static_cast<std::size_t>(w.rows_cap) * nv + 1, 0);
  w.nz_val.assign(static_cast<std::size_t>(w.rows_cap) * nv + 1, 0.0);
  int max_level_cap = 1;
  for (int c : w.level_cap) max_level_cap = std::max(max_level_cap, c);
  w.act.assign(max_level_cap, 0);
  w.cols.assign(nv + 1, 0);
  w.rpos.assign(max_level_cap, 0);
  w.flag.assign(max_level_cap, 0);
  w.bval.assign(max_level_cap, 0.0);
  w.step_b.assign(w.bounds_cap + 1, 0.0);
  w.side_b.assign(w.bounds_cap + 1, RowStatus::Inactive);
  w.step.assign(L, std::vector<double>());
  w.side.assign(L, std::vector<RowStatus>());
  for (int k = 0; k < L; ++k) {
    w.step[k].assign(w.level_cap[k] + 1, 0.0);
    w.side[k].assign(w.level_cap[k] + 1, RowStatus::Inactive);
  }
  w.x.setZero(nv);
  w.xs.setZero(nv);
  w.dx.setZero(nv);
  w.xpos.setZero(nv);
  w.g.setZero(nv);
  w.ytmp.setZero(std::max({w.rows_cap, nv, 1}));  // backSubstitute: one entry per pivot of the last level
  w.s.assign(L, Eigen::VectorXd());
  w.ds.assign(L, Eigen::VectorXd());
  w.vh.assign(L, Eigen::VectorXd());
  for (int k = 0; k < L; ++k) {
    w.s[k].setZero(w.level_cap[k]);
    w.ds[k].setZero(w.level_cap[k]);
    w.vh[k].setZero(w.level_cap[k]);
  }
  const int P = L + (shape.has_bounds ? 1 : 0);
  w.levels_out = P;
  w.viol.assign(P, Eigen::VectorXd());
  w.mult.assign(P, Eigen::VectorXd());
  w.lam_lex.assign(P, Eigen::MatrixXd());
  w.decided.assign(P, std::vector<char>());
  w.dropped.assign(P, std::vector<char>());
  w.held.assign(P, std::vector<char>());
  w.drops.assign(P, std::vector<int>());
  w.viol_norm2.assign(P, 0.0);
  for (int q = 0; q < P; ++q) {
    const int cap = (shape.has_bounds && q == 0) ? w.bounds_cap : w.level_cap[q - (shape.has_bounds ? 1 : 0)];
    w.viol[q].setZero(cap);
    w.mult[q].setZero(cap);
    w.lam_lex[q].setZero(cap, P);
    w.decided[q].assign(cap, 0);
    w.dropped[q].assign(cap, 0);
    w.held[q].assign(cap, 0);
    w.drops[q].assign(cap, 0);
  }
  w.out_rows.assign(P, 0);
  w.reserved_bounds = shape.has_bounds;
  w.sign_level.assign(w.bounds_cap + w.rows_cap + 1, 0);
  w.sign_row.assign(w.bounds_cap + w.rows_cap + 1, 0);
  w.sign_upper.assign(w.bounds_cap + w.rows_cap + 1, 0);
  w.sign_end.assign(L + 1, 0);
  w.lam_all.setZero(std::max(w.rows_cap, 1), std::max(L, 1));
  w.best_f.setZero(std::max(L, 1));
  w.cur_f.setZero(std::max(L, 1));
  w.cur_eps.setZero(std::max(L, 1));
  w.level_satisfied.assign(std::max(L, 1), 0);
  w.mu_all.setZero(std::max(w.rows_cap, 1), std::max(L, 1));
  detail::reservePath(w, shape);
  DescentWorkspace& c = w.descent;
  const int generators = 2 * (w.rows_cap + w.bounds_cap) + 1;
  detail::reserveNonNegativeLeastSquares(c, nv, generators);
  c.d.setZero(nv + 1);
  c.t.setZero(max_level_cap);
  c.forced_b.assign(w.bounds_cap + 1, RowStatus::Inactive);
  c.forced.assign(L, std::vector<RowStatus>());
  for (int k = 0; k < L; ++k) c.forced[k].assign(w.level_cap[k] + 1, RowStatus::Inactive);
  c.saved_x.setZero(nv + 1);
  c.saved_bounds.assign(w.bounds_cap + 1, RowStatus::Inactive);
  c.saved_status.assign(L, std::vector<RowStatus>());
  for (int k = 0; k < L; ++k) c.saved_status[k].assign(w.level_cap[k] + 1, RowStatus::Inactive);
}

namespace {

double nowSeconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Now on the budget's clock.
double budgetNow(SolverSettings::BudgetClock c) {
  return c == SolverSettings::BudgetClock::ThreadCpu ? threadCpuSeconds() : nowSeconds();
}

using detail::isActive;

// Descents past held rows in one solve: each is progress, but steps along a first-order direction can
// zig-zag towards an optimum the active set then reaches in one; past this many, the solve ends with the
// held rows reported (SolveInfo::held_wrong_sign).
constexpr int kMaxDescents = 8;

// Rows whose step length is within this of the smallest one are added together.
constexpr double kTieTolerance = 1e-12;

}  // namespace

SolveInfo Solver::solve(Hierarchy& h, Eigen::Ref<Eigen::VectorXd> x_io, bool warm) {
  const double t0 = nowSeconds();
  SolveInfo info;
  const double budget_t0 = settings_.time_budget_s > 0.0 ? budgetNow(settings_.budget_clock) : 0.0;
  SolverWorkspace& w = *ws_;
  const SolverSettings& st = settings_;

  if (!detail::validate(w, h, x_io, warm, st)) {
    info.status = SolveStatus::InvalidInput;
    info.message = w.message;  // the only allocation: on the error path
    info.time_s = nowSeconds() - t0;
    return info;
  }
  w.message[0] = '\0';

  const int n = h.n;
  const int L = static_cast<int>(h.levels.size());
  const int hb = h.has_bounds ? 1 : 0;

  // --- initial working set and point -------------------------------------------------------------
  detail::initialWorkingSet(h, warm);
  if (warm) w.x.head(n) = x_io;
  else w.x.head(n).setZero();
  detail::setupVariables(w, h);  // fixes variables of active bounds, clamps x into the bounds
  detail::startHomotopy(w, h);
  w.valid_levels = 0;
  w.gram_valid = false;
  w.gram_only = false;
  w.updates = 0;
  w.block_solves = 0;
  w.any_dropped = true;
  detail::clearCyclingMarks(w);
  w.have_best = false;
  for (auto& c : w.drops) std::fill(c.begin(), c.end(), 0);
  w.path.on = warm && st.parametric_start && detail::startPath(w, h);

  const int max_iter = st.max_iterations;
  // Adding every row that ties at the smallest step length (frequent at α = 0) was measured to cost more
  // active-set changes than it saves factorisations on test_01 and on random hierarchies: one at a time.
  constexpr int max_batch = 1;
  const double ftol = st.feasibility_tolerance;
  info.status = SolveStatus::Solved;
  bool s_current = false;  // w.s = A x on every row in use (after a full step)
  int descents_left = kMaxDescents;
  bool descended = false;  // x jumped along a descent since the last full step

  for (;;) {
    // --- x* of the equality problem on the working set ---------------------------------------------
    if (w.valid_levels < L) {
      detail::factorize(w, h, st, w.valid_levels);
      ++info.factorizations;
    } else if (w.gram_only) {
      detail::refactorLastLevel(w, h, st);
      ++info.factorizations;
    }
    detail::backSubstitute(w, h);
    w.dx.head(n) = w.xs.head(n) - w.x.head(n);

    // --- ratio test along x + α dx, v = (1 − α) v_h --------------------------------------------------
    // Step length of each candidate (∞ when not blocking) and the bound it would reach.
    constexpr double kNone = 2.0;
    double alpha = 1.0;
    bool blocked = false;
    if (hb) {
      const SimpleBounds& b = h.bounds;
      for (int i = 0; i < b.count; ++i) {
        w.step_b[i] = kNone;
        if (isActive(b.status[i])) continue;
        const int j = b.index[i];
        const double xj = w.x[j], d = w.dx[j];
        if (d > 0.0 && xj + d > b.ub[i] + ftol) {
          w.step_b[i] = std::max(0.0, (b.ub[i] - xj) / d);
          w.side_b[i] = RowStatus::Upper;
        } else if (d < 0.0 && xj + d < b.lb[i] - ftol) {
          w.step_b[i] = std::max(0.0, (b.lb[i] - xj) / d);
          w.side_b[i] = RowStatus::Lower;
        }
        if (w.step_b[i] < alpha) { alpha = w.step_b[i]; blocked = true; }
      }
    }
    for (int k = 0; k < L; ++k) {
      const GeneralLevel& lev = h.levels[k];
      const int m = lev.rows;
      if (m == 0) continue;
      detail::rowProducts(w, h, k, w.dx, w.ds[k], detail::Rows::Inactive);  // active rows: ds unused, s refreshed below
      for (int i = 0; i < m; ++i) {
        w.step[k][i] = kNone;
        if (isActive(lev.status[i])) continue;
        const double base = w.s[k][i] - w.vh[k][i];  // in [lb, ub]
        const double full = w.s[k][i] + w.ds[k][i];
        const double slope = w.ds[k][i] + w.vh[k][i];
        if (full > lev.ub[i] + ftol && slope > 0.0) {
          w.step[k][i] = std::max(0.0, (lev.ub[i] - base) / slope);
          w.side[k][i] = RowStatus::Upper;
        } else if (full < lev.lb[i] - ftol && slope < 0.0) {
          w.step[k][i] = std::max(0.0, (lev.lb[i] - base) / slope);
          w.side[k][i] = RowStatus::Lower;
        }
        if (w.step[k][i] < alpha) { alpha = w.step[k][i]; blocked = true; }
      }
    }

    // On the path from the previous solve's data: a row of the guess whose multiplier turns wrong before
    // the step is blocked (or ends) leaves there.
    detail::Crossing cross;
    if (w.path.on) {
      cross = detail::findCrossing(w, h, st);
      if (cross.level == -2 || cross.t >= (blocked ? alpha : 1.0)) {
        cross.level = -2;
        if (blocked) {
          detail::advancePath(w, h, alpha);
          w.path.signs_ready = false;
        } else {
          w.path.on = false;  // the full step ends the path; its sign test is the one just made
        }
      }
    }

    if (cross.level != -2) {
      w.x.head(n) += cross.t * w.dx.head(n);
      for (int k = 0; k < L; ++k) {
        detail::rowProducts(w, h, k, w.x, w.s[k], detail::Rows::All);
        w.vh[k].head(h.levels[k].rows) *= (1.0 - cross.t);
      }
      detail::leavePath(w, h, cross);
      detail::dropRow(w, h, cross.level - hb, cross.row);
      s_current = false;
      ++info.iterations;
    } else if (blocked) {
      // Blocked: move to the blocking point and add the first blocking row (up to max_batch tied rows).
      w.x.head(n) += alpha * w.dx.head(n);
      s_current = false;
      for (int k = 0; k < L; ++k) {
        const int m = h.levels[k].rows;
        detail::rowProducts(w, h, k, w.x, w.s[k], detail::Rows::Inactive);  // the ratio test reads the inactive rows only
        w.vh[k].head(m) *= (1.0 - alpha);
      }
      const double tie = alpha + kTieTolerance;
      bool bounds_changed = false;
      int added = 0, last_bound = -1;
      for (int i = 0; hb && i < h.bounds.count && info.iterations < max_iter && added < max_batch; ++i) {
        if (w.step_b[i] > tie) continue;
        ++added;
        h.bounds.status[i] = w.side_b[i];
        w.x[h.bounds.index[i]] = w.side_b[i] == RowStatus::Upper ? h.bounds.ub[i] : h.bounds.lb[i];
        bounds_changed = true;
        last_bound = i;
        ++info.iterations;
      }
      for (int k = 0; k < L; ++k) {
        const int m = h.levels[k].rows;
        for (int i = 0; i < m && info.iterations < max_iter && added < max_batch; ++i) {
          if (w.step[k][i] > tie) continue;
          ++added;
          h.levels[k].status[i] = w.side[k][i];
          w.vh[k][i] = 0.0;
          w.valid_levels = std::min(w.valid_levels, k);
          ++info.iterations;
        }
      }
      if (bounds_changed) {
        if (added == 1 && last_bound >= 0) {
          // One variable fixed: levels above the one that pivots on it keep their factors.
          w.valid_levels = std::min(w.valid_levels, detail::fixVariable(w, h, st, last_bound));
        } else {
          detail::setupVariables(w, h);
          w.valid_levels = 0;
        }
      }
    } else {
      // Full step: x = x*, every inactive row feasible; test the lexicographic multipliers.
      w.x.head(n) = w.xs.head(n);
      const bool at_xs = w.path.signs_ready;  // the path's sign test left A xs and the level objectives
      for (int k = 0; k < L; ++k) {
        const int m = h.levels[k].rows;
        if (!at_xs) detail::rowProducts(w, h, k, w.x, w.s[k], detail::Rows::All);
        w.vh[k].head(m).setZero();
      }
      s_current = true;
      // Anti-cycling (docs/hqp-solver.md): the drops since the best working-set optimum so far paid only
      // if this one is lexicographically better; otherwise the dropped rows that came back are held.
      const detail::Progress progress = detail::compareWithBest(w, h, /*objectives_ready=*/at_xs);
      const bool futile_descent = descended && progress != detail::Progress::Better;
      descended = false;
      if (futile_descent) {
        // The descent's working set did not reach a better optimum at once: its gain was roundoff's. Back
        // to the point before it (whose optimum the next full step finds again), and no more descents.
        descents_left = 0;
        detail::undoDescent(w, h);
        s_current = false;
      } else {
        if (progress == detail::Progress::Better) detail::clearCyclingMarks(w);
        else detail::holdReturnedRows(w, h);
        int drop_level = -2, drop_row = -1;
        if (w.path.signs_ready) {
          drop_level = w.path.drop_level;
          drop_row = w.path.drop_row;
          w.path.signs_ready = false;
        } else {
          detail::findWrongSign(w, h, st, drop_level, drop_row);
        }
        if (drop_level == -2) {
          // Rows held on a wrong sign: the sign test cannot tell this optimum from where the hold stopped
          // the descent. Each problem's first-order test on the cone of the levels above decides, and
          // descends where it finds one not optimal (a jump of x, the working set of the rows at their
          // bounds there).
          if (descents_left == 0 || w.held_wrong_sign + w.weak_wrong_sign == 0 ||
              !detail::descendWhereNotOptimal(w, h))
            break;
          --descents_left;
          descended = true;
          s_current = false;
          ++info.descents;
        } else {
          detail::dropRow(w, h, drop_level, drop_row);
        }
      }
      ++info.iterations;
    }

    if (info.iterations >= max_iter) {
      info.status = SolveStatus::IterationLimit;
      detail::describeCap(w, h, "iteration cap");
      break;
    }
    if (st.time_budget_s > 0.0 && budgetNow(st.budget_clock) - budget_t0 > st.time_budget_s) {
      info.status = SolveStatus::TimeLimit;
      detail::describeCap(w, h, "time budget");
      break;
    }
  }

  detail::rememberPathEnd(w, h, info.status == SolveStatus::Solved);
  x_io = w.x.head(n);
  info.held_wrong_sign = info.status == SolveStatus::Solved ? w.held_wrong_sign : 0;
  info.updates = w.updates;
  info.block_solves = w.block_solves;
  if (!s_current)
    for (int k = 0; k < L; ++k) detail::rowProducts(w, h, k, w.x, w.s[k], detail::Rows::All);
  detail::computeOutputs(w, h);
  info.time_s = nowSeconds() - t0;
  return info;
}

Eigen::Ref<const Eigen::VectorXd> Solver::violation(int level) const {
  return ws_->viol[level].head(ws_->out_rows[level]);
}
double Solver::violationNormSq(int level) const { return ws_->viol_norm2[level]; }
Eigen::Ref<const Eigen::VectorXd> Solver::multipliers(int level) const {
  return ws_->mult[level].head(ws_->out_rows[level]);
}
Eigen::Ref<const Eigen::MatrixXd> Solver::lexicographicMultipliers(int level) const {
  return ws_->lam_lex[level].topRows(ws_->out_rows[level]);
}

}  // namespace stride::hqp
