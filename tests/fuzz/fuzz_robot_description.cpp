// Fuzz target: the robot description file (robots/hrp2/hrp2.robot.xml, format in robots/hrp2/README.md), read
// once by stride::core::readRobotDescription and checked against the HRP-2 model (checkAgainst, then every
// posture as a configuration). Contract: a description whose surfaces, frames and postures are consistent
// with the model, or std::invalid_argument naming the file.
#include "fuzz_support.hpp"

#include <stride/core/robot_description.hpp>
#include <stride/model/urdf.hpp>

#include <cmath>

namespace {

using stride::fuzz::require;

const stride::Model& hrp2() {
  static const stride::Model model = stride::loadUrdf(STRIDE_FUZZ_HRP2_URDF);
  return model;
}

/// Runs `read`; an error must be std::invalid_argument naming `file`.
template <class Read>
void readOrRefuse(const std::string& file, Read&& read) {
  try {
    read();
  } catch (const std::invalid_argument& e) {
    require(std::string(e.what()).find(file) != std::string::npos, "the error does not name the file", e.what());
  } catch (const std::exception& e) {
    require(false, "an exception that is not std::invalid_argument", e.what());
  }
}

void check(const stride::core::RobotDescription& d) {
  stride::core::checkAgainst(d, hrp2());
  int defaults = 0;
  for (const auto& p : d.postures) {
    require(!p.name.empty(), "a posture without a name was accepted", "");
    const Eigen::VectorXd q = stride::core::postureConfiguration(p, hrp2());
    require(q.size() == hrp2().nq && q.allFinite(), "a posture with a bad configuration", p.name);
    defaults += p.is_default;
  }
  require(defaults <= 1, "two default postures were accepted", d.file);
  for (const auto& s : d.surfaces)
    require(s.x_min < s.x_max && s.y_min < s.y_max && !s.frame.empty() && hrp2().hasFrame(s.frame),
            "a bad contact surface was accepted", s.name);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = stride::fuzz::writeScratch("robot.robot.xml", stride::fuzz::text(data, size));
  readOrRefuse(path, [&] { check(stride::core::readRobotDescription(path)); });
  return 0;
}
