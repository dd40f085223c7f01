#include "plugin_support.hpp"

#include <stride/testing/scratch_file.hpp>

namespace stride::wholebody::plugin_test {

std::string writeFile(const std::string& name, const std::string& content) {
  return stride::testing::writeScratchFile(name, content);
}

void expectLocatedLoadError(const std::string& name, const std::string& content, const std::string& parameter) {
  try {
    core::Controller c(writeFile(name, content));
    ADD_FAILURE() << name << " loaded";
  } catch (const core::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(name + ":"), std::string::npos) << what;  // file:line
    EXPECT_NE(what.find(parameter), std::string::npos) << what;
  }
}

/// Standing on both soles, no torque-limit rows: the solver ignores the efforts, only the guard sees them.
std::string standingOnBothSoles(const std::string& description, const std::string& contacts_attributes,
                                const std::string& limits_attributes) {
  return std::string("<stride version=\"1\">\n") +
         "  <plugins path=\"" STRIDE_WHOLEBODY_PLUGIN_DIR "\"><library name=\"stride_wholebody\"/></plugins>\n" +
         "  <robot name=\"robot\" description=\"" + description + "\"/>\n" +
         "  <components>\n    <component name=\"contacts\" type=\"contact_wrenches\" surfaces=\"both\" " +
         contacts_attributes + "/>\n  </components>\n" +
         "  <hierarchy>\n"
         "    <level name=\"bounds\">\n"
         "      <term type=\"friction_cone\"/>\n"
         "      <term name=\"joint_limits\" type=\"joint_acceleration_limits\" max_acceleration=\"50\" " +
         limits_attributes + "/>\n" +
         "    </level>\n"
         "    <level name=\"whole_body\">\n"
         "      <term type=\"newton_euler\"/>\n"
         "      <term type=\"contact_wrench_limits\"/>\n"
         "      <term type=\"contact_maintenance\"/>\n"
         "    </level>\n"
         "    <level name=\"objectives\">\n"
         "      <term name=\"posture\" type=\"joint_pd\"/>\n"
         "      <term type=\"wrench_regularization\" weight=\"1e-3\"/>\n"
         "    </level>\n"
         "  </hierarchy>\n</stride>\n";
}


std::string header(const std::string& components) {
  return std::string("<stride version=\"1\">\n") +
         "  <plugins path=\"" STRIDE_WHOLEBODY_PLUGIN_DIR ":" STRIDE_WHOLEBODY_FIXTURE_DIR "\">\n" +
         "    <library name=\"stride_wholebody\"/>\n" + "    <library name=\"stride_wholebody_fixtures\"/>\n" +
         "  </plugins>\n" + "  <robot name=\"robot\" description=\"" STRIDE_ROBOTS_DIR "/hrp2/hrp2.robot.xml\"/>\n" +
         "  <components>\n" + components + "  </components>\n";
}

std::string scriptedContacts(const std::string& support, const std::string& extra) {
  return "    <component name=\"schedule\" type=\"scripted_support\" support=\"" + support + "\"/>\n" +
         "    <component name=\"contacts\" type=\"contact_wrenches\" schedule=\"schedule\"/>\n" + extra;
}

core::RobotState randomState(const Model& model, std::mt19937& rng) {
  core::RobotState s;
  s.q = randomConfiguration(model, rng);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  s.v.resize(model.nv);
  for (Eigen::Index i = 0; i < s.v.size(); ++i) s.v[i] = u(rng);
  return s;
}

TermRows findTerm(const core::Controller& c, const std::string& term) {
  const auto levels = c.levels();
  const bool has_bounds = c.hierarchy().has_bounds;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    int first = 0;
    for (const auto& t : levels[k].terms) {
      if (t.name == term) {
        TermRows r;
        r.level = has_bounds ? static_cast<int>(k) - 1 : static_cast<int>(k);
        r.first = first;
        r.rows = t.rows;
        return r;
      }
      first += t.rows;
    }
  }
  ADD_FAILURE() << "no term " << term;
  return {};
}

Columns columns(const core::Controller& c, const std::string& block) {
  for (const auto& v : c.variables())
    if (v.name == block) return {v.offset, v.size};
  ADD_FAILURE() << "no block " << block;
  return {};
}

Eigen::MatrixXd rowsOf(const core::Controller& c, const TermRows& t, const Columns& block) {
  return c.hierarchy().levels[static_cast<std::size_t>(t.level)].A.block(t.first, block.offset, t.rows, block.size);
}
Eigen::VectorXd lowerOf(const core::Controller& c, const TermRows& t) {
  return c.hierarchy().levels[static_cast<std::size_t>(t.level)].lb.segment(t.first, t.rows);
}
Eigen::VectorXd upperOf(const core::Controller& c, const TermRows& t) {
  return c.hierarchy().levels[static_cast<std::size_t>(t.level)].ub.segment(t.first, t.rows);
}

Contact rightSole(const Model& model) {
  Contact c;
  c.frame = model.frameId("r_sole");
  c.parameters = {0.3, 0.1, -0.100, 0.130, -0.075, 0.056};
  return c;
}
Contact leftSole(const Model& model) {
  Contact c;
  c.frame = model.frameId("l_sole");
  c.parameters = {0.3, 0.1, -0.100, 0.130, -0.056, 0.075};
  return c;
}

}  // namespace stride::wholebody::plugin_test
