// Fuzz target: the robot description file (robots/hrp2/hrp2.robot.xml, format in robots/hrp2/README.md), read
// by the robot component (stride::core::readDescriptionFile: URDF path, postures, against the HRP-2 model)
// and by the whole-body plugins (readRobotDescription: contact surfaces, controller defaults). Contract:
// the values, or std::invalid_argument naming the file.
#include "fuzz_support.hpp"

#include <stride/core/robot_description.hpp>
#include <stride/model/urdf.hpp>

#include "description.hpp"  // plugins/wholebody/plugin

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

void checkPostures(const stride::core::DescriptionFile& d) {
  bool has_default = d.default_posture.empty();
  for (const auto& p : d.postures) {
    require(!p.name.empty(), "a posture without a name was accepted", "");
    require(p.q.size() == hrp2().nq && p.q.allFinite(), "a posture with a bad configuration", p.name);
    has_default = has_default || p.name == d.default_posture;
  }
  require(has_default, "the default posture is not one of the postures", d.default_posture);
}

void checkSurfaces(const stride::wholebody::plugin::RobotDescription& d) {
  for (const auto& s : d.surfaces)
    require(s.x_min < s.x_max && s.y_min < s.y_max && !s.frame.empty(), "a bad contact surface was accepted", s.name);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = stride::fuzz::writeScratch("robot.robot.xml", stride::fuzz::text(data, size));
  readOrRefuse(path, [&] { checkPostures(stride::core::readDescriptionFile(path, &hrp2())); });
  readOrRefuse(path, [&] { checkSurfaces(stride::wholebody::plugin::readRobotDescription(path)); });
  return 0;
}
