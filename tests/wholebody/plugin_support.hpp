#pragma once
// Helpers of the plugin tests: hierarchy files written on the fly, the HRP-2 model loaded independently of the
// controller (the oracle side), and access to one term's rows in the assembled hierarchy.

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <stride/core/controller.hpp>

#include "stride/model/all.hpp"
#include "stride/testing/hrp2.hpp"
#include "stride/wholebody/all.hpp"

namespace stride::wholebody::plugin_test {

/// Writes `content` to a file of this test process's temporary directory and returns its path.
std::string writeFile(const std::string& name, const std::string& content);

/// Loads the hierarchy `content` written as `name` and expects a core::ConfigError that names the file (its
/// `name:line`) and `parameter`; a file that loads is a test failure.
void expectLocatedLoadError(const std::string& name, const std::string& content, const std::string& parameter);

/// HRP-2 standing on both soles (robot `description`): contact_wrenches named "contacts" with
/// `contacts_attributes`, friction cones, joint acceleration limits (a_max 50, `limits_attributes`), the
/// Newton-Euler, wrench-limit and contact-maintenance rows, a posture and wrench regularization; no
/// torque-limit rows, so the solver ignores the efforts and only the output guard sees them.
std::string standingOnBothSoles(const std::string& description, const std::string& contacts_attributes,
                                const std::string& limits_attributes = "");

/// The HRP-2 robot description of the repository.
inline const std::string kHrp2 = STRIDE_ROBOTS_DIR "/hrp2/hrp2.robot.xml";

/// `<stride>` opening, the plugin libraries (stride_wholebody and the test fixtures), the HRP-2 robot at
/// half-sitting and the given `<components>` body. Close with `</stride>` after the hierarchy.
std::string header(const std::string& components);

/// Components for a support state: `scripted_support` (fixture library) with `support` = both/right/left, and
/// contact_wrenches named "contacts" on it.
std::string scriptedContacts(const std::string& support, const std::string& extra = "");

using stride::testing::hrp2;  // the HRP-2 model loaded from the URDF by the test (not the controller's)

/// A random state: q from randomConfiguration, v uniform in [−0.5, 0.5]^nv.
core::RobotState randomState(const Model& model, std::mt19937& rng);

/// Where one term's rows sit in the hierarchy assembled by `c`.
struct TermRows {
  int level = -1;  ///< index in Hierarchy::levels (general), or −1 for the simple bounds
  int first = 0;   ///< first row (or first bound)
  int rows = 0;
};
TermRows findTerm(const core::Controller& c, const std::string& term);

/// Columns of a block in the last assembled hierarchy.
struct Columns {
  int offset = 0, size = 0;
};
Columns columns(const core::Controller& c, const std::string& block);

/// Rows of a term as (A restricted to the columns of `block`, lb, ub).
Eigen::MatrixXd rowsOf(const core::Controller& c, const TermRows& t, const Columns& block);
Eigen::VectorXd lowerOf(const core::Controller& c, const TermRows& t);
Eigen::VectorXd upperOf(const core::Controller& c, const TermRows& t);

/// The sole contacts of the model with HRP-2's description rectangles and μ = 0.3, γ = 0.1.
Contact rightSole(const Model& model);
Contact leftSole(const Model& model);

}  // namespace stride::wholebody::plugin_test
