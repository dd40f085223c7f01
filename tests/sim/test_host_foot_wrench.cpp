// The per-foot columns of the host's log.csv on ODE: sole roll/pitch and each foot's measured normal force
// and CoP. Standing on the whole-body hierarchy (tests/sim/scenarios/stand_ode.xml) for 0.5 s, the two
// normal forces carry the weight, each CoP lies in its sole, the soles stay flat, and the feet's CoPs
// combine into the measured CoP of the whole robot that the next row reports (same ODE step). The ideal
// engine measures nothing: NaN.
#include <stride/sim/host.hpp>
#include <stride/testing/scratch_file.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace stride::sim;

/// log.csv as columns by name.
std::map<std::string, std::vector<double>> readLog(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream cells(line); std::getline(cells, line, ',');) names.push_back(line);
  std::map<std::string, std::vector<double>> log;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t i = 0; std::getline(cells, cell, ','); ++i) {
      char* end = nullptr;
      const double value = std::strtod(cell.c_str(), &end);
      log[names[i]].push_back(end == cell.c_str() ? std::nan("") : value);
    }
  }
  return log;
}

fs::path run(EngineKind engine, const std::string& dir) {
  RunOptions o;
  o.engine = engine;
  o.duration = 0.5;
  o.plots = false;
  o.csv_log = true;  // the CSV export's columns (log.stlog holds the same rows)
  o.out_dir = stride::testing::scratchPath(dir).string();
  const RunSummary s = runScenario(loadScenario(STRIDE_SIM_SCENARIOS "/stand_ode.xml"), o);
  EXPECT_FALSE(s.fell);
  return fs::path(o.out_dir) / "log.csv";
}

TEST(HostFootWrench, OdeColumnsBalanceTheWeightAndCombineIntoTheMeasuredCop) {
  auto log = readLog(run(EngineKind::Ode, "ode"));
  const double weight = 58.0 * 9.81;  // the model's 58.0 kg (robots/hrp2/hrp2.urdf)
  const std::size_t rows = log["time"].size();
  ASSERT_EQ(rows, 100u);
  // HRP-2 sole rectangles about the sole frames (robots/hrp2/hrp2.robot.xml), right then left.
  const std::map<std::string, std::array<double, 4>> sole = {{"r_sole", {-0.100, 0.130, -0.075, 0.056}},
                                                              {"l_sole", {-0.100, 0.130, -0.056, 0.075}}};
  for (std::size_t k = 10; k + 1 < rows; ++k) {  // after the first contact transient
    double fz = 0, mx = 0, my = 0;
    for (const auto& [f, r] : sole) {
      const double f_z = log[f + "_fz"][k], x = log[f + "_cop_x"][k], y = log[f + "_cop_y"][k];
      ASSERT_TRUE(std::isfinite(f_z)) << f << " at row " << k;
      EXPECT_NEAR(std::abs(log[f + "_roll"][k]), 0.0, 1e-3) << f << " at row " << k;
      EXPECT_NEAR(std::abs(log[f + "_pitch"][k]), 0.0, 1e-3) << f << " at row " << k;
      // Inside the rectangle around the sole frame (the soles stay level and unrotated here).
      const double dx = x - log[f + "_x"][k], dy = y - log[f + "_y"][k];
      EXPECT_TRUE(dx > r[0] && dx < r[1] && dy > r[2] && dy < r[3]) << f << " CoP (" << dx << ", " << dy << ") at row " << k;
      fz += f_z;
      mx += f_z * x;
      my += f_z * y;
    }
    EXPECT_NEAR(fz, weight, 0.02 * weight) << "row " << k;
    // The next row's cop_x/y is the whole robot's CoP of the same ODE step: Σ f_i p_i / Σ f_i.
    EXPECT_NEAR(mx / fz, log["cop_x"][k + 1], 1e-6) << "row " << k;
    EXPECT_NEAR(my / fz, log["cop_y"][k + 1], 1e-6) << "row " << k;
  }
}

TEST(HostFootWrench, IdealEngineMeasuresNoFootWrench) {
  auto log = readLog(run(EngineKind::Ideal, "ideal"));
  for (const char* c : {"r_sole_fz", "r_sole_cop_x", "l_sole_fz", "l_sole_cop_y"})
    for (double v : log[c]) EXPECT_TRUE(std::isnan(v)) << c;
  for (double v : log["l_sole_pitch"]) EXPECT_NEAR(v, 0.0, 1e-6);
}

}  // namespace
