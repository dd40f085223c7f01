// stride-jstar's command line on the shipped walking hierarchy: output shape, agreement of the single-cell
// and batch forms, the model read from the file, and the failure paths (usage 2, errors 1 naming where).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

const std::string kTool = STRIDE_JSTAR;
const std::string kHierarchy = std::string(STRIDE_SOURCE_DIR) + "/configs/hrp2_walking.xml";

struct ToolRun {
  int status = -1;
  std::string out, err;
};

ToolRun run(const std::string& args) {
  // One stderr file per test program and call: ctest runs the tests of this program in parallel.
  static int calls = 0;
  const std::string err_file = ::testing::TempDir() + "jstar_stderr_" + std::to_string(getpid()) + "_" +
                               std::to_string(calls++) + ".txt";
  ToolRun r;
  FILE* p = popen((kTool + " " + args + " 2>" + err_file).c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int s = pclose(p);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  std::ifstream e(err_file);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  return r;
}

double jsonNumber(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\": (-?[0-9.eE+-]+)");
  std::smatch m;
  if (!std::regex_search(json, m, re)) ADD_FAILURE() << "no " << key << " in " << json;
  return m.empty() ? 0.0 : std::stod(m[1]);
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + std::to_string(getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(JstarTool, SingleCellPrintsOneJsonObjectWithTheModelOfTheFile) {
  // 1.0 s scenario time = 0.8 s schedule time: single support on the right foot, 0.1 s before touchdown.
  const ToolRun r = run(kHierarchy + " --start-time 0.2 --time 1.0 --direction 90 --pulse 0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.front(), '{');
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1);  // one line
  EXPECT_DOUBLE_EQ(jsonNumber(r.out, "time_s"), 1.0);
  EXPECT_DOUBLE_EQ(jsonNumber(r.out, "direction_deg"), 90.0);
  EXPECT_DOUBLE_EQ(jsonNumber(r.out, "pulse_s"), 0.0);
  EXPECT_NE(r.out.find("\"phase\": \"single\""), std::string::npos) << r.out;
  EXPECT_NEAR(jsonNumber(r.out, "schedule_time_s"), 0.8, 1e-12);
  // The robot model of the file: HRP-2's 58 kg, its half-sitting CoM height, ω = √(g/c_z).
  EXPECT_NEAR(jsonNumber(r.out, "mass_kg"), 58.0, 0.5);
  const double cz = jsonNumber(r.out, "com_height_m");
  EXPECT_NEAR(cz, 0.8145, 0.005);
  EXPECT_NEAR(jsonNumber(r.out, "omega_per_s"), std::sqrt(9.81 / cz), 1e-5);
  // Sanity: at least what standing over the support sole allows along y would be of the order of
  // m ω b = 5.8 N·s; with a step about to land, more, but far below the 100 N·s cap.
  const double j = jsonNumber(r.out, "jstar_Ns");
  EXPECT_GT(j, 3.0);
  EXPECT_LT(j, 60.0);
}

TEST(JstarTool, BatchAddsJstarToEveryRowAndAgreesWithSingleCells) {
  const std::string in = writeFile("jstar_cells.csv",
                                   "time_s,direction_deg,pulse_s,label\n0.5,0,0,a\n\n1.35,225,0.1,b\n2.0,90,0.3,c\n");
  const std::string out = ::testing::TempDir() + std::to_string(getpid()) + "_jstar_out.csv";
  const ToolRun r = run(kHierarchy + " --start-time 0.2 --cells " + in + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream f(out);
  std::string line;
  std::getline(f, line);
  EXPECT_EQ(line, "time_s,direction_deg,pulse_s,label,jstar_Ns");
  const std::array<std::string, 3> cells = {"--time 0.5 --direction 0 --pulse 0", "--time 1.35 --direction 225 --pulse 0.1",
                                            "--time 2.0 --direction 90 --pulse 0.3"};
  const std::array<std::string, 3> labels = {"a", "b", "c"};
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(std::getline(f, line));
    const auto comma = line.rfind(',');
    EXPECT_EQ(line.substr(0, comma).substr(line.substr(0, comma).rfind(',') + 1), labels[i]);
    const ToolRun one = run(kHierarchy + " --start-time 0.2 " + cells[i]);
    ASSERT_EQ(one.status, 0) << one.err;
    EXPECT_NEAR(std::stod(line.substr(comma + 1)), jsonNumber(one.out, "jstar_Ns"), 1e-6) << cells[i];
  }
  EXPECT_FALSE(std::getline(f, line));
}

TEST(JstarTool, ParametersComeFromTheHierarchy) {
  // A wider CoP box set by an override in the file raises J*: the tool reads the file, not defaults.
  const std::string wider = writeFile("jstar_wider.xml", "<stride version=\"1\"><include file=\"" + kHierarchy +
                                                              "\"/><override name=\"preview\" cop_half_width=\"0.04\"/></stride>");
  const std::string args = " --start-time 0.2 --time 2.0 --direction 270 --pulse 0";
  const ToolRun base = run(kHierarchy + args), more = run(wider + args);
  ASSERT_EQ(base.status, 0) << base.err;
  ASSERT_EQ(more.status, 0) << more.err;
  EXPECT_GT(jsonNumber(more.out, "jstar_Ns"), jsonNumber(base.out, "jstar_Ns") + 1.0);
}

TEST(JstarTool, UsageErrorsExitWith2) {
  for (const std::string& args :
       {std::string(""), kHierarchy, kHierarchy + " --time 1 --direction 0 --pulse 0",          // no --start-time
        kHierarchy + " --start-time 0.2 --time 1 --direction 0",                                  // no --pulse
        kHierarchy + " --start-time x --time 1 --direction 0 --pulse 0",                           // not a number
        kHierarchy + " --start-time 0.2 --time 1 --direction 0 --pulse 0 --cells a.csv --out b.csv",  // both forms
        kHierarchy + " --start-time 0.2 --cells a.csv",                                            // no --out
        kHierarchy + " --start-time 0.2 --time 1 --direction 0 --pulse 0 --resolution 0",
        kHierarchy + " --start-time 0.2 --time 1 --direction 0 --pulse 0 --bogus 1"}) {
    const ToolRun r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find("usage: stride-jstar"), std::string::npos) << args;
  }
}

TEST(JstarTool, BadInputExitsWith1NamingWhere) {
  const ToolRun missing = run("/nonexistent/h.xml --start-time 0 --time 1 --direction 0 --pulse 0");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("/nonexistent/h.xml"), std::string::npos) << missing.err;
  // A value the preview component rejects: the message names the file, the component and the parameter.
  const std::string bad = writeFile("jstar_bad.xml", "<stride version=\"1\">\n<include file=\"" + kHierarchy +
                                                         "\"/>\n<override name=\"preview\" cop_half_width=\"-0.01\"/>\n</stride>\n");
  const ToolRun r = run(bad + " --start-time 0.2 --time 1 --direction 0 --pulse 0");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("parameter 'cop_half_width'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("must be >= 1e-09, got -0.01"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("preview"), std::string::npos) << r.err;
  // A hierarchy without a walking preview.
  const ToolRun stand = run(std::string(STRIDE_SOURCE_DIR) + "/configs/hrp2_stand.xml --start-time 0 --time 1 --direction 0 --pulse 0");
  EXPECT_EQ(stand.status, 1);
  EXPECT_NE(stand.err.find("point_mass_preview"), std::string::npos) << stand.err;
  // A pulse that outlasts the preview horizon, and a cell file with a bad number: file:line.
  const ToolRun longp = run(kHierarchy + " --start-time 0.2 --time 1 --direction 0 --pulse 5");
  EXPECT_EQ(longp.status, 1);
  EXPECT_NE(longp.err.find("outlasts the preview horizon"), std::string::npos) << longp.err;
  const std::string cells = writeFile("jstar_bad.csv", "time_s,direction_deg,pulse_s\n1.0,0,0\n1.0,east,0\n");
  const ToolRun c = run(kHierarchy + " --start-time 0.2 --cells " + cells + " --out " + ::testing::TempDir() + "x.csv");
  EXPECT_EQ(c.status, 1);
  EXPECT_NE(c.err.find("_jstar_bad.csv:3: direction_deg is not a number"), std::string::npos) << c.err;
  const std::string header = writeFile("jstar_header.csv", "time,direction_deg,pulse_s\n1.0,0,0\n");
  const ToolRun h = run(kHierarchy + " --start-time 0.2 --cells " + header + " --out " + ::testing::TempDir() + "x.csv");
  EXPECT_EQ(h.status, 1);
  EXPECT_NE(h.err.find("jstar_header.csv:1:"), std::string::npos) << h.err;
}
