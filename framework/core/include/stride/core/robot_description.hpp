/// \file
/// What the built-in robot component reads from a robot description file (robots/<robot>/<robot>.robot.xml,
/// format in robots/hrp2/README.md): the URDF it names and its named postures.
#pragma once

#include <stride/model/model.hpp>

#include <string>
#include <vector>

namespace stride::core {

/// A named posture of a robot description: the initial state when the robot is at rest.
struct Posture {
  std::string name;
  Eigen::VectorXd q;  ///< nq
};

/// The parts of a robot description file the robot component uses.
struct DescriptionFile {
  std::string urdf;                ///< `<urdf file>`, resolved against the description's folder; "" if absent
  std::vector<Posture> postures;   ///< `<posture>` elements in file order (only read when a model is given)
  std::string default_posture;     ///< name of the `<posture default="true">` ("" if none)
};

/// Reads the description at `file`. Without `model` only the URDF path is read; with it every `<posture>` is
/// also converted to a configuration of `model` (joints not listed keep their neutral value).
/// Throws std::invalid_argument naming the file (and, for a bad element, its line and what was expected):
/// unreadable or malformed XML, a root other than `<robot_description>`, a posture without a name, a joint
/// the model does not have, a value that is not a finite number.
DescriptionFile readDescriptionFile(const std::string& file, const stride::Model* model);

}  // namespace stride::core
