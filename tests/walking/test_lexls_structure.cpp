// The preview rows against the authors' own problem: the LexLS snapshot test_01.dat (HRP-2, N = 16).
// Its level 3 is the capturability constraint and its level 4 holds CoP centering and CoP velocity rows
// over the same variables (51-88, 1-based: c̈₀, ẑ, Δp̂). Row scalings differ, so ratios are compared.
#include "stride/walking/preview.hpp"
#include "stride/walking/step_schedule.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sw = stride::walking;

namespace {

std::string snapshotPath() {
  if (const char* env = std::getenv("STRIDE_LEXLS_DATA")) return std::string(env) + "/test_01.dat";
  return std::string(STRIDE_SOURCE_DIR) + "/../shared/data/lexls/test_01.dat";
}

// Rows of general level `level` (each n + 3 numbers: A, lb, ub, status).
std::vector<std::vector<double>> readLevel(const std::string& path, int level, int n) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::vector<double>> rows;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("#OBJECTIVE", 0) == 0) {
      inside = std::stoi(line.substr(10)) == level;
      continue;
    }
    if (!line.empty() && line[0] == '#') inside = false;
    if (!inside) continue;
    std::istringstream ss(line);
    std::vector<double> r;
    double x;
    while (ss >> x) r.push_back(x);
    if (static_cast<int>(r.size()) == n + 3) rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST(LexlsSnapshot, CapturabilityAndCopVelocityRowsHaveTheSameStructure) {
  const std::string path = snapshotPath();
  if (!std::ifstream(path)) GTEST_SKIP() << "LexLS snapshot not found at " << path << " (set STRIDE_LEXLS_DATA)";
  const int n = 88, acc = 50, cop = 52;  // 0-based columns of c̈₀ˣ and ẑ₁ˣ
  const auto cap = readLevel(path, 3, n);
  const auto obj = readLevel(path, 4, n);
  ASSERT_EQ(cap.size(), 2u);
  ASSERT_GE(obj.size(), 64u);

  // CoP velocity row 1 (x): gain·(ẑ₁ − z₀)/T with z₀ = c₀ − c̈₀/ω² → coefficient ratio c̈₀ : ẑ₁ = 1/ω².
  const double inv_w2 = obj[0][acc] / obj[0][cop];
  const double gain_over_T = obj[0][cop];
  ASSERT_GT(inv_w2, 0.0);
  EXPECT_NEAR(gain_over_T * 0.1, std::sqrt(0.05), 1e-12);  // √0.05 with T = 0.1 s, as in humoto wpg04
  const double com_height = 9.81 * inv_w2;

  // Policy (b): all T_k = 0.1 s, like the snapshot.
  sw::StepSchedule schedule(sw::StepTiming{}, sw::PreviewSampling{16, 0.1, sw::SamplingPolicy::ShiftWholeHorizon});
  sw::PreviewHorizon h;
  schedule.reserve(h);
  schedule.horizon(1.23, h);
  sw::PointMassPreview preview(16);
  sw::PreviewInput in;
  in.com_height = com_height;
  preview.update(h, in);

  // Capturability: our row and the snapshot's are proportional on c̈₀ and ẑ (yaw 0).
  const auto ours = preview.capturability().matrix();
  const double scale = cap[0][acc] / ours(0, sw::PointMassPreview::accelerationColumn());
  for (int k = 1; k <= 16; ++k) {
    const double theirs = cap[0][cop + 2 * (k - 1)];
    const double mine = scale * ours(0, sw::PointMassPreview::copColumn(k));
    EXPECT_NEAR(mine, theirs, 1e-12 * std::abs(theirs)) << "capturability, ẑ_" << k << "ˣ";
    EXPECT_NEAR(scale * ours(1, sw::PointMassPreview::copColumn(k) + 1), cap[1][cop + 1 + 2 * (k - 1)],
                1e-12 * std::abs(theirs)) << "capturability, ẑ_" << k << "ʸ";
  }
  // CoP velocity rows k ≥ 2: ±1/T on ẑ_k, ẑ_{k−1} (the snapshot multiplies by the gain √0.05).
  const auto vel = preview.copVelocity().matrix();
  for (int k = 2; k <= 16; ++k) {
    const int r = 2 * (k - 1);
    EXPECT_NEAR(obj[r][cop + r] / (gain_over_T * 0.1), vel(r, sw::PointMassPreview::copColumn(k)), 1e-9);
    EXPECT_NEAR(obj[r][cop + r - 2] / (gain_over_T * 0.1), vel(r, sw::PointMassPreview::copColumn(k - 1)), 1e-9);
  }
  // CoP centering rows: identity on ẑ (gain √150), nothing else.
  for (int r = 0; r < 32; ++r) {
    const auto& row = obj[32 + r];
    EXPECT_NEAR(row[cop + r], std::sqrt(150.0), 1e-4);
    const auto cen = preview.copCentering().matrix();
    EXPECT_DOUBLE_EQ(cen(r, 2 + r), 1.0);
  }
}

// The whole preview structure of the snapshot, including the footstep columns, is reproduced by policy
// (b) with sliding transition frames at the instant that matches it: a standing start of D₀ = 0.4 s and
// t = 5 ms, so that sample 3 is 5 ms into the slide from the midway frame to the first support foot and
// sample 11 is 5 ms into the double support after the first touchdown (the snapshot's 0.05 weights).
TEST(LexlsSnapshot, WholePreviewStructureWithSlidingTransitions) {
  const std::string path = snapshotPath();
  if (!std::ifstream(path)) GTEST_SKIP() << "LexLS snapshot not found at " << path << " (set STRIDE_LEXLS_DATA)";
  const int n = 88, first = 50;  // 0-based column of c̈₀ˣ; the preview block is columns 50..87
  const auto cap = readLevel(path, 3, n);
  const auto obj = readLevel(path, 4, n);
  ASSERT_EQ(cap.size(), 2u);
  const double inv_w2 = obj[0][first] / obj[0][first + 2];

  sw::StepTiming timing;
  timing.initial_double_support = 0.4;
  timing.first_swing = sw::Foot::Left;
  sw::StepSchedule schedule(timing, sw::PreviewSampling{16, 0.1, sw::SamplingPolicy::ShiftWholeHorizon});
  sw::PreviewHorizon h;
  schedule.reserve(h);
  schedule.horizon(0.005, h);
  sw::PointMassPreview preview(16);
  sw::PreviewInput in;
  in.com_height = 9.81 * inv_w2;
  in.first_step_on_ground = Eigen::Vector2d(0.0, -0.095);
  preview.update(h, in);
  ASSERT_EQ(preview.variables(), 38);
  ASSERT_EQ(preview.steps(), 2);

  // Capturability: proportional on all 38 preview columns.
  const auto ours = preview.capturability().matrix();
  for (int a = 0; a < 2; ++a) {
    const double scale = cap[a][first + a] / ours(a, a);
    for (int c = 0; c < 38; ++c)
      EXPECT_NEAR(scale * ours(a, c), cap[a][first + c], 1e-10 * std::max(1.0, std::abs(cap[a][first + c])))
          << "capturability row " << a << ", preview column " << c;
  }
  // CoP velocity rows: all 38 columns, the snapshot's rows are ours times √0.05.
  const auto vel = preview.copVelocity().matrix();
  for (int r = 0; r < 32; ++r)
    for (int c = 0; c < 38; ++c)
      EXPECT_NEAR(std::sqrt(0.05) * vel(r, c), obj[r][first + c], 1e-10) << "CoP velocity row " << r << ", column " << c;
  // Simple bounds of the preview variables (level 0 of the snapshot).
  for (int k = 1; k <= 16; ++k) {
    const int c = sw::PointMassPreview::copColumn(k);
    EXPECT_DOUBLE_EQ(preview.upperBounds()(c + 1), k <= 2 ? 0.124 : 0.029) << k;
  }
  EXPECT_DOUBLE_EQ(preview.lowerBounds()(preview.stepColumn(1) + 1), -0.095);
  EXPECT_DOUBLE_EQ(preview.upperBounds()(preview.stepColumn(1) + 1), -0.095);
  EXPECT_DOUBLE_EQ(preview.lowerBounds()(preview.stepColumn(2) + 1), 0.19);
  EXPECT_DOUBLE_EQ(preview.upperBounds()(preview.stepColumn(2) + 1), 0.30);
}
