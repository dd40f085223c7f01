// stride-hqp-gen: writes random hierarchies (LexLS text files) with controlled sizes, ranks and conflicts,
// the inputs of the cascade oracle.
//
//   stride-hqp-gen --family NAME --count N --seed S --out DIR
//
// Families (n = 2..30 variables, 1..8 levels):
//   equality    equalities only, consistent or not, rank-deficient blocks A = U Σ Vᵀ
//   inequality  mostly inequality rows (boxes and one-sided rows), optional simple-bound level
//   conflict    lower levels contradict higher ones; infeasible levels (disjoint duplicated rows,
//               more equalities than rank)
//   degenerate  low-rank levels, duplicated / scaled / combined rows from this and higher levels
//   bounds      simple-bound level 0 (some fixed, some one-sided), general levels made of e_jᵀ rows,
//               hierarchies that are only a bound level
//   sparse      12..30 variables, rows over random subsets of them (10–60 % dense) with a few dense
//               rows among them: the QR's row patterns, structurally zero columns and the switch to the
//               dense kernels within a level
//   unique      any of the above plus a last level I·x = 0, so the lexicographic x is unique
// Every third file carries a random active-set guess and an x guess (HierType 210 + #SolGuess).
// Files are DIR/<family>_<i>.dat; the same (family, seed) always gives the same files.
#include <stride/hqp/lexls_io.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using stride::hqp::GeneralLevel;
using stride::hqp::Hierarchy;
using stride::hqp::RowStatus;

constexpr double kInfiniteBound = 1e12;  // LexLS files mark a missing side this way

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(engine_); }
  double normal() { return std::normal_distribution<double>(0.0, 1.0)(engine_); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(engine_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  double logUniform(double a, double b) { return std::exp(uniform(std::log(a), std::log(b))); }
  Eigen::MatrixXd gaussian(int rows, int cols) {
    Eigen::MatrixXd m(rows, cols);
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < rows; ++i) m(i, j) = normal();
    return m;
  }
  /// An m × n matrix of rank r (r ≤ min(m, n)): U Σ Vᵀ, U and V orthonormal, σ log-uniform in [0.1, 10].
  Eigen::MatrixXd ofRank(int m, int n, int r) {
    if (r == 0) return Eigen::MatrixXd::Zero(m, n);
    Eigen::HouseholderQR<Eigen::MatrixXd> qu(gaussian(m, r)), qv(gaussian(n, r));
    const Eigen::MatrixXd U = qu.householderQ() * Eigen::MatrixXd::Identity(m, r);
    const Eigen::MatrixXd V = qv.householderQ() * Eigen::MatrixXd::Identity(n, r);
    Eigen::VectorXd s(r);
    for (int k = 0; k < r; ++k) s[k] = logUniform(0.1, 10.0);
    return U * s.asDiagonal() * V.transpose();
  }
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

/// Knobs of one hierarchy, drawn per family.
struct Recipe {
  double p_equality = 0.3;     // probability that a row is an equality
  double p_inconsistent = 0.5; // probability that an equality level has noisy right-hand sides
  double p_low_rank = 0.3;     // probability that a level is rank-deficient
  double p_duplicate = 0.0;    // probability that a row is copied (scaled) from earlier rows
  double p_conflict = 0.0;     // probability that a level targets another reference point
  double p_disjoint = 0.0;     // probability that an inequality row gets a disjoint duplicate
  double p_unit_rows = 0.0;    // probability that a general level is made of e_jᵀ rows
  double p_sparse_rows = 0.0;  // probability that a general level's rows get random sparsity patterns
  bool wide = false;           // 12..30 variables (levels of several rows over many columns)
  double p_bounds = 0.4;       // probability of a simple-bound level 0
  bool bounds_only = false;    // the hierarchy is a single bound level
  // Degenerate on purpose ("vertex"): bounds passing exactly through the reference point, so that many
  // rows (more than the variables) are active together at the optimum, weakly or strongly.
  double p_tight = 0.0;        // probability that a simple bound or an inequality row is tight at the reference
  double p_unit_row = 0.0;     // probability that a row of a general level is e_jᵀ of a bounded variable
  double scale_lo = 0.3, scale_hi = 3.0;  // rows of levels satisfied at the reference scaled by a log-uniform
                                          // factor in [scale_lo, scale_hi] (the others: [0.3, 3])
};

/// Bounds of a row whose reference value is r: an equality, a two-sided box or a one-sided row. A tight
/// row has its bound (one side of its box) exactly at r.
void rowBounds(Random& rnd, double r, bool equality, bool noisy, bool tight, double& lb, double& ub) {
  if (equality) {
    lb = ub = r + (noisy ? rnd.normal() : 0.0);
    return;
  }
  if (tight) {
    const int kind = rnd.integer(0, 3);
    const double width = rnd.uniform(0.1, 2.0) * std::max(1.0, std::abs(r));
    lb = kind == 0 ? -kInfiniteBound : kind == 1 ? r : kind == 2 ? r - width : r;
    ub = kind == 0 ? r : kind == 1 ? kInfiniteBound : kind == 2 ? r : r + width;
    return;
  }
  const double centre = r + rnd.normal();
  const int kind = rnd.integer(0, 3);
  if (kind == 0) {
    lb = -kInfiniteBound;
    ub = centre;
  } else if (kind == 1) {
    lb = centre;
    ub = kInfiniteBound;
  } else {
    const double width = rnd.chance(0.1) ? rnd.logUniform(1e-3, 1e-1) : rnd.uniform(0.1, 2.0);
    lb = centre - width / 2;
    ub = centre + width / 2;
  }
}

Hierarchy generate(Random& rnd, const Recipe& recipe, bool append_identity) {
  const int n = recipe.wide ? rnd.integer(12, 30) : rnd.chance(0.6) ? rnd.integer(2, 10) : rnd.integer(11, 30);
  Hierarchy h;
  h.n = n;
  const Eigen::VectorXd x_ref = rnd.gaussian(n, 1);

  h.has_bounds = recipe.bounds_only || rnd.chance(recipe.p_bounds);
  if (h.has_bounds) {
    std::vector<int> vars(static_cast<std::size_t>(n));
    std::iota(vars.begin(), vars.end(), 0);
    std::shuffle(vars.begin(), vars.end(), rnd.engine());
    const int count = rnd.integer(1, n);
    h.bounds.reserve(count);
    h.bounds.count = count;
    for (int i = 0; i < count; ++i) {
      const int j = vars[static_cast<std::size_t>(i)];
      h.bounds.index[static_cast<std::size_t>(i)] = j;
      const bool tight = recipe.p_tight > 0.0 && rnd.chance(recipe.p_tight);  // (no draw: same files as before)
      const double centre = x_ref[j] + (!tight && rnd.chance(0.5) ? rnd.normal() : 0.0);
      const int kind = rnd.integer(0, 5);
      double lb, ub;
      if (kind == 0) {
        lb = ub = centre;  // fixed variable
      } else if (kind == 1) {
        lb = -kInfiniteBound, ub = centre;
      } else if (kind == 2) {
        lb = centre, ub = kInfiniteBound;
      } else if (tight) {  // a box with one side at the reference
        const double width = rnd.uniform(0.05, 2.0);
        lb = kind == 3 ? centre : centre - width, ub = kind == 3 ? centre + width : centre;
      } else {
        const double width = rnd.uniform(0.05, 2.0);
        lb = centre - width / 2, ub = centre + width / 2;
      }
      h.bounds.lb[i] = lb;
      h.bounds.ub[i] = ub;
      h.bounds.status[static_cast<std::size_t>(i)] = lb == ub ? RowStatus::Equality : RowStatus::Inactive;
    }
  }

  const int general = recipe.bounds_only ? 0 : rnd.integer(h.has_bounds ? 0 : 1, h.has_bounds ? 7 : 8);
  std::vector<Eigen::RowVectorXd> earlier;  // rows so far, for duplicates
  for (int g = 0; g < general; ++g) {
    const int m = rnd.integer(1, std::max(1, std::min(2 * n, 3 * n / std::max(1, general) + 2)));
    const bool all_equality = rnd.chance(recipe.p_equality >= 1.0 ? 1.0 : 0.2 * recipe.p_equality);
    const bool noisy = rnd.chance(recipe.p_inconsistent);
    const bool conflict = rnd.chance(recipe.p_conflict);
    const Eigen::VectorXd target = conflict ? Eigen::VectorXd(rnd.gaussian(n, 1) * 2.0) : x_ref;
    // Wide row scales on the levels satisfied at the reference only (as in the controller, whose badly
    // scaled first level is feasible): on a level that pulls elsewhere they would make its optimal value
    // (and so the tolerance of every comparison below it) huge.
    const bool pulls = conflict || noisy;
    const double scale_lo = pulls ? 0.3 : recipe.scale_lo, scale_hi = pulls ? 3.0 : recipe.scale_hi;
    Eigen::MatrixXd A;
    if (rnd.chance(recipe.p_unit_rows)) {
      A.setZero(m, n);
      for (int i = 0; i < m; ++i) A(i, rnd.integer(0, n - 1)) = 1.0;
    } else if (rnd.chance(recipe.p_low_rank)) {
      A = rnd.ofRank(m, n, rnd.integer(0, std::max(0, std::min(m, n) - 1)));
    } else {
      A = rnd.gaussian(m, n);
    }
    // Rows as a controller writes them: each over a random subset of the variables (density 10–60 %, at
    // least one entry), a few dense ones among them (dynamics-like rows that couple every column).
    if (recipe.p_sparse_rows > 0.0 && rnd.chance(recipe.p_sparse_rows)) {
      for (int i = 0; i < m; ++i) {
        if (rnd.chance(0.15)) continue;
        const double density = rnd.uniform(0.1, 0.6);
        const int keep = rnd.integer(0, n - 1);
        for (int j = 0; j < n; ++j)
          if (j != keep && !rnd.chance(density)) A(i, j) = 0.0;
      }
    }
    for (int i = 0; i < m; ++i) {
      if (!earlier.empty() && rnd.chance(recipe.p_duplicate)) {
        const auto& src = earlier[static_cast<std::size_t>(rnd.integer(0, static_cast<int>(earlier.size()) - 1))];
        A.row(i) = rnd.chance(0.5) ? Eigen::RowVectorXd(src) : Eigen::RowVectorXd(src * rnd.uniform(-2.0, 2.0));
        if (earlier.size() > 1 && rnd.chance(0.3))
          A.row(i) += earlier[static_cast<std::size_t>(rnd.integer(0, static_cast<int>(earlier.size()) - 1))];
      }
      if (h.has_bounds && recipe.p_unit_row > 0.0 && rnd.chance(recipe.p_unit_row)) {  // a general row on a bounded variable
        A.row(i).setZero();
        A(i, h.bounds.index[static_cast<std::size_t>(rnd.integer(0, h.bounds.count - 1))]) = 1.0;
      }
      A.row(i) *= rnd.logUniform(scale_lo, scale_hi);
    }
    GeneralLevel level;
    level.reserve(m, n);
    level.rows = m;
    level.A = A;
    level.name = "level " + std::to_string(g);
    for (int i = 0; i < m; ++i) {
      const bool eq = all_equality || rnd.chance(recipe.p_equality);
      const double r = A.row(i).dot(target);
      const bool tight = !eq && recipe.p_tight > 0.0 && rnd.chance(recipe.p_tight);
      rowBounds(rnd, r, eq, noisy, tight, level.lb[i], level.ub[i]);
      level.status[static_cast<std::size_t>(i)] = eq ? RowStatus::Equality : RowStatus::Inactive;
    }
    // infeasible level: a row repeated with an interval disjoint from its own
    for (int i = 0; i + 1 < m; ++i) {
      if (!rnd.chance(recipe.p_disjoint)) continue;
      const int j = i + 1;
      const double c = rnd.uniform(0.5, 2.0);
      level.A.row(j) = level.A.row(i) * c;
      const double gap = rnd.uniform(0.1, 1.0), width = rnd.uniform(0.1, 1.0);
      const bool open_end = rnd.chance(0.5);
      if (level.ub[i] < kInfiniteBound) {  // above row i's interval
        level.lb[j] = c * (level.ub[i] + gap);
        level.ub[j] = open_end ? kInfiniteBound : c * (level.ub[i] + gap + width);
      } else {  // below it
        level.ub[j] = c * (level.lb[i] - gap);
        level.lb[j] = open_end ? -kInfiniteBound : c * (level.lb[i] - gap - width);
      }
      level.status[static_cast<std::size_t>(j)] = RowStatus::Inactive;
      ++i;
    }
    for (int i = 0; i < m; ++i) earlier.emplace_back(level.A.row(i));
    h.levels.push_back(std::move(level));
  }

  if (append_identity) {
    GeneralLevel level;
    level.reserve(n, n);
    level.rows = n;
    level.A = Eigen::MatrixXd::Identity(n, n);
    level.lb.setZero();
    level.ub.setZero();
    level.status.assign(static_cast<std::size_t>(n), RowStatus::Equality);
    level.name = "minimal norm";
    h.levels.push_back(std::move(level));
  }
  return h;
}

/// A random active-set guess (equalities stay Equality; a bound at ±1e12 is never guessed active).
void randomGuess(Random& rnd, Hierarchy& h) {
  auto guess = [&](double lb, double ub) {
    if (lb == ub) return RowStatus::Equality;
    const int k = rnd.integer(0, 4);
    if (k == 1 && lb > -kInfiniteBound) return RowStatus::Lower;
    if (k == 2 && ub < kInfiniteBound) return RowStatus::Upper;
    return RowStatus::Inactive;
  };
  for (int i = 0; i < h.bounds.count; ++i) h.bounds.status[static_cast<std::size_t>(i)] = guess(h.bounds.lb[i], h.bounds.ub[i]);
  for (auto& level : h.levels)
    for (int i = 0; i < level.rows; ++i) level.status[static_cast<std::size_t>(i)] = guess(level.lb[i], level.ub[i]);
}

Recipe recipeFor(const std::string& family, Random& rnd) {
  Recipe r;
  if (family == "equality") {
    r.p_equality = 1.0;
    r.p_low_rank = 0.4;
    r.p_duplicate = 0.1;
    r.p_bounds = 0.0;
  } else if (family == "inequality") {
    r.p_equality = 0.15;
    r.p_duplicate = 0.05;
  } else if (family == "conflict") {
    r.p_conflict = 0.6;
    r.p_disjoint = 0.25;
    r.p_equality = 0.4;
  } else if (family == "degenerate") {
    r.p_low_rank = 0.8;
    r.p_duplicate = 0.35;
    r.p_equality = 0.35;
  } else if (family == "bounds") {
    r.p_bounds = 1.0;
    r.p_unit_rows = 0.6;
    r.p_equality = 0.2;
    r.bounds_only = rnd.chance(0.15);
  } else if (family == "sparse") {
    r.p_sparse_rows = 0.85;
    r.wide = true;
    r.p_low_rank = 0.2;
    r.p_duplicate = 0.1;
    r.p_equality = 0.35;
  } else if (family == "vertex") {
    // Many inequalities active together at the optimum (tight rows and bounds, more than the variables),
    // duplicated and combined rows, general rows on bounded variables, rows of the feasible levels scaled
    // over four decades (the walking controller's first level spans five, 6e-3 to 7e2; at six the cascade
    // oracle itself is no longer certified), levels pulling elsewhere (strong activity) next to levels
    // satisfied at the reference (weak activity).
    r.p_tight = 0.7;
    r.p_unit_row = 0.15;
    r.scale_lo = 1e-2;
    r.scale_hi = 1e2;
    r.p_duplicate = 0.3;
    r.p_conflict = 0.3;
    r.p_equality = 0.15;
    r.p_sparse_rows = 0.5;
    r.p_low_rank = 0.2;
    r.wide = true;
    r.p_bounds = 0.7;
  } else if (family == "unique") {
    const char* names[] = {"equality", "inequality", "conflict", "degenerate", "bounds"};
    return recipeFor(names[rnd.integer(0, 4)], rnd);
  } else {
    throw std::invalid_argument("unknown family '" + family + "'");
  }
  return r;
}

int usage() {
  std::fputs("usage: stride-hqp-gen --family equality|inequality|conflict|degenerate|bounds|sparse|vertex|unique --count N "
             "--seed S --out DIR\n", stderr);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string family, out;
  int count = -1;
  long long seed = -1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--family") family = value;
    else if (key == "--count") count = std::atoi(value.c_str());
    else if (key == "--seed") seed = std::atoll(value.c_str());
    else if (key == "--out") out = value;
    else return usage();
  }
  if (argc % 2 == 0 || family.empty() || out.empty() || count < 0 || seed < 0) return usage();
  try {
    std::filesystem::create_directories(out);
    Random rnd(static_cast<std::uint64_t>(seed));
    for (int i = 0; i < count; ++i) {
      const Recipe recipe = recipeFor(family, rnd);
      Hierarchy h = generate(rnd, recipe, family == "unique");
      char name[64];
      std::snprintf(name, sizeof name, "%s_%04d.dat", family.c_str(), i);
      const std::string path = (std::filesystem::path(out) / name).string();
      if (i % 3 == 2) {
        randomGuess(rnd, h);
        const Eigen::VectorXd guess = rnd.gaussian(h.n, 1);
        stride::hqp::writeLexls(path, h, &guess, nullptr);
      } else {
        stride::hqp::writeLexls(path, h);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stride-hqp-gen: %s\n", e.what());
    return 2;
  }
  return 0;
}
