/// \file
/// The robot description (robots/<robot>/<robot>.robot.xml, format in robots/hrp2/README.md): what a
/// controller needs beside the URDF — the URDF's path, contact surfaces, named frames, postures and
/// controller defaults. Read once, by the robot component (robot_model.hpp), which hands it to every plugin
/// (`RobotModel::description()`) and to the host; nobody else parses the file.
///
/// One error policy: every problem is a std::invalid_argument that names the file, the line and the element
/// (`robot.robot.xml:12: <rectangle>: needs x_min < x_max`): malformed XML, an element or attribute the format
/// does not have, a missing or non-numeric value, a duplicate name; and, once the model is known
/// (checkAgainst), a frame, link or joint the URDF does not have.
#pragma once

#include <stride/model/model.hpp>

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace stride::core {

/// A vertex of a contact surface, in the surface's frame (z = 0), and the URDF collision body touching there.
struct DescriptionCorner {
  std::string name;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  std::string collision;  ///< "" if not given
  int line = 0;
};

/// `<contacts><surface>`: a flat contact patch; the frame's z = 0 plane is the contact plane, +z into the robot.
struct DescriptionSurface {
  std::string name, frame;
  std::string link;  ///< the moving link that carries the frame ("" if not given)
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  ///< `<rectangle>`, in the frame [m]
  std::vector<DescriptionCorner> corners;
  int line = 0;
};

/// A named frame of `<frames>`: `<hand side frame>`, `<torso frame>`, `<camera name frame optical_axis>`,
/// `<imu frame>`, `<force_sensor name frame>`.
struct DescriptionFrame {
  std::string kind;  ///< element name: hand, torso, camera, imu, force_sensor
  std::string name;  ///< `side` of a hand, `name` of a camera or force sensor, else the kind
  std::string frame;
  std::string optical_axis;  ///< cameras only: x, y or z, optionally with a leading '-'
  int line = 0;
};

/// `<posture><joint name q>`.
struct DescriptionJoint {
  std::string name;
  double q = 0.0;
  int line = 0;
};

/// `<posture>`: the root link's pose and joint angles by name, as written (joints not listed are neutral).
struct DescriptionPosture {
  std::string name;
  bool is_default = false;
  std::optional<Eigen::Vector3d> base_xyz;
  std::optional<Eigen::Vector4d> base_quaternion_xyzw;
  std::vector<DescriptionJoint> joints;  ///< in file order
  int line = 0;
};

/// A robot description file, as read.
struct RobotDescription {
  std::string file;  ///< the path it was read from ("" for the empty description of a URDF-only robot)
  std::string name;  ///< `<robot_description name>`
  std::string urdf;  ///< `<urdf file>`, resolved against the description's folder; "" if absent
  std::vector<DescriptionSurface> surfaces;
  std::vector<DescriptionFrame> frames;
  std::vector<DescriptionPosture> postures;
  std::optional<double> contact_friction;    ///< `<controller_defaults><contact_friction force>`
  std::optional<double> torsional_friction;  ///< `<controller_defaults><contact_friction torsional>`
  std::optional<double> com_height;          ///< `<controller_defaults><com_height value>` [m]

  /// The surface whose frame is `frame`; nullptr if none.
  const DescriptionSurface* surfaceOnFrame(const std::string& frame) const;
  /// The posture named `name`; nullptr if none.
  const DescriptionPosture* posture(const std::string& name) const;
  /// The posture marked default="true"; nullptr if none.
  const DescriptionPosture* defaultPosture() const;
  /// "file:line: <element>" for messages about an entry read at `line`.
  std::string where(int line, const std::string& element) const;
};

/// Reads the description at `file`. Throws std::invalid_argument naming the file, line and element for every
/// problem of the file itself (see the file comment).
RobotDescription readRobotDescription(const std::string& file);

/// Checks every frame, link and joint the description names against `model` (the URDF it names); throws
/// std::invalid_argument at the element's line, with the closest names the model has. (Corner collision
/// bodies are URDF collision elements, which the model does not keep: the ODE host checks them.)
void checkAgainst(const RobotDescription& description, const stride::Model& model);

/// The configuration (nq) of `posture` on `model`: neutral, then the base pose and each listed joint.
Eigen::VectorXd postureConfiguration(const DescriptionPosture& posture, const stride::Model& model);

}  // namespace stride::core
