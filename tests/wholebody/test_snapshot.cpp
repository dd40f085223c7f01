// The contact rows against the published LexLS snapshot test_01.dat (HRP-2 in double support, level 1): its
// Newton–Euler force rows and its 12 contact-moment inequalities must be our rows for the snapshot's parameters
// (friction edges at 45°, μ = 1; sole rectangle ±0.0686 × ±0.029 m; torsional γ read from the file), up to row order
// and the side of the inequality. The file is read from $STRIDE_LEXLS_DATA or the path configured by CMake; the
// test is skipped when it is absent.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "support.hpp"

namespace stride::wholebody::test {
namespace {

std::string snapshotPath() {
  if (const char* dir = std::getenv("STRIDE_LEXLS_DATA")) return std::string(dir) + "/test_01.dat";
  return STRIDE_LEXLS_TEST01;
}

// Rows of level `level` (coefficients, lb, ub) of a LexLS text file; n variables per row.
struct SnapshotLevel {
  Eigen::MatrixXd A;
  Eigen::VectorXd lb, ub;
};

bool readLevel(const std::string& path, int level, SnapshotLevel& out) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  int n = 0;
  std::vector<std::vector<double>> rows;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("#nVar", 0) == 0) {
      std::getline(in, line);
      n = std::stoi(line);
    } else if (line.rfind("#", 0) == 0) {
      inside = line == "#OBJECTIVE " + std::to_string(level);
    } else if (inside) {
      std::istringstream s(line);
      std::vector<double> values;
      double x;
      while (s >> x) values.push_back(x);
      if (!values.empty()) rows.push_back(values);
    }
  }
  if (n == 0 || rows.empty()) return false;
  out.A.resize(static_cast<Eigen::Index>(rows.size()), n);
  out.lb.resize(out.A.rows());
  out.ub.resize(out.A.rows());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r].size(), static_cast<std::size_t>(n + 3)) << "row " << r;
    const auto i = static_cast<Eigen::Index>(r);
    for (int c = 0; c < n; ++c) out.A(i, c) = rows[r][static_cast<std::size_t>(c)];
    out.lb[i] = rows[r][static_cast<std::size_t>(n)];
    out.ub[i] = rows[r][static_cast<std::size_t>(n + 1)];
  }
  return true;
}

// Snapshot layout: q̈ (36: 30 joints, 6 base), then per contact [λ (4); μ (3)] at columns 36 and 43.
constexpr Eigen::Index kSnapshotContact[2] = {36, 43};

class Snapshot : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!readLevel(snapshotPath(), 1, level)) GTEST_SKIP() << "LexLS snapshot not found: " << snapshotPath();
    ASSERT_EQ(level.A.rows(), 33);
  }
  SnapshotLevel level;
};

TEST_F(Snapshot, NewtonEulerForceRowsUseOurConeEdgesAndSigns) {
  // Contact 1's sole is aligned with the world axes (its moment block in rows 3-5 is −I): its λ block of the
  // force rows is −G and its μ block is 0 (A_wrench = −J_{c,2}ᵀ T E with R = I).
  const Matrix34 G = frictionConeEdges(1.0);
  for (int c = 0; c < 2; ++c) {
    const Eigen::Index col = kSnapshotContact[c];
    EXPECT_LT((level.A.block(0, col, 3, 4) + G).norm(), 1e-5) << "contact " << c << "\n" << level.A.block(0, col, 3, 4);
    EXPECT_LT(level.A.block(0, col + 4, 3, 3).norm(), 1e-12);
    EXPECT_LT((level.A.block(3, col + 4, 3, 3) + Matrix3::Identity()).norm(), 1e-5);
  }
}

TEST_F(Snapshot, ContactMomentInequalitiesAreOurRows) {
  ContactParameters p;
  p.friction = 1.0;
  p.x_min = -0.0686; p.x_max = 0.0686; p.y_min = -0.029; p.y_max = 0.029;
  // γ from the snapshot's torsion row (rows 14-17: ∓γ f_z ± μ_z ≤ 0): |coefficient of λ| / G_z.
  p.torsional = std::abs(level.A(14, kSnapshotContact[0])) / frictionConeEdges(1.0)(2, 0);
  EXPECT_NEAR(p.torsional, 0.0745, 1e-4);
  Eigen::MatrixXd ours(kContactWrenchRows, kWrenchVariables);
  Eigen::VectorXd lb(kContactWrenchRows), ub(kContactWrenchRows);
  contactWrenchRows(p, ours, lb, ub);
  for (int c = 0; c < 2; ++c) {
    const Eigen::Index col = kSnapshotContact[c];
    int matched = 0;
    for (Eigen::Index r = 6; r < 18; ++r) {
      const Eigen::RowVectorXd row = level.A.block(r, col, 1, kWrenchVariables);
      if (row.norm() == 0.0) continue;  // the other contact's row
      ASSERT_LT((level.A.row(r).norm() - row.norm()), 1e-12) << "row " << r << " touches other variables";
      // "0 ≤ a w" (lb = 0) keeps the sign, "a w ≤ 0" (ub = 0) flips it.
      const double sign = level.lb[r] == 0.0 ? 1.0 : -1.0;
      ASSERT_TRUE(level.lb[r] == 0.0 || level.ub[r] == 0.0) << "row " << r;
      int found = 0;
      for (Eigen::Index k = 0; k < kContactWrenchRows; ++k) {
        if ((sign * row - ours.row(k)).norm() < 1e-5) ++found;
      }
      EXPECT_EQ(found, 1) << "snapshot row " << r << " (contact " << c << "): " << row;
      matched += found;
    }
    EXPECT_EQ(matched, kContactWrenchRows) << "contact " << c;
  }
}

}  // namespace
}  // namespace stride::wholebody::test
