#include "walking_model_loader.hpp"

#include <stride/core/config.hpp>
#include <stride/core/controller.hpp>
#include <stride/core/errors.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/model/center_of_mass.hpp>
#include <stride/model/kinematics.hpp>
#include <stride/walking/parameters.hpp>

#include <spdlog/spdlog.h>

#include <cmath>
#include <variant>

namespace stride::walking::tools {

namespace {

using core::ConfigError;
using core::ConfigErrorKind;

/// Parameters of one component of a loaded controller (values as the component received them).
class ControllerParameters final : public ParameterSource {
 public:
  ControllerParameters(const core::Controller& c, const core::ObjectDecl& decl) : c_(c), decl_(decl) {}
  double real(const char* name) const override { return get<double>(name); }
  int integer(const char* name) const override { return get<int>(name); }
  std::string text(const char* name) const override { return get<std::string>(name); }
  Eigen::VectorXd vector(const char* name) const override { return get<Eigen::VectorXd>(name); }
  [[noreturn]] void fail(const std::string& message) const override {
    throw ConfigError(ConfigErrorKind::InvalidValue, decl_.where, "component '" + decl_.name + "': " + message);
  }

 private:
  template <class T>
  T get(const char* name) const {
    const core::ParamValue& v = c_.parameter(decl_.name, name);
    if (const T* t = std::get_if<T>(&v)) return *t;
    fail(std::string("parameter '") + name + "' has an unexpected type");
  }
  const core::Controller& c_;
  const core::ObjectDecl& decl_;
};

const core::ObjectDecl& componentOfType(const core::ConfigDocument& doc, const std::string& type) {
  const core::ObjectDecl* found = nullptr;
  for (const core::ObjectDecl& c : doc.components) {
    if (c.type != type) continue;
    if (found)
      throw ConfigError(ConfigErrorKind::DuplicateName, c.where,
                        "two components of type '" + type + "' ('" + found->name + "' and '" + c.name +
                            "'): stride-jstar needs exactly one");
    found = &c;
  }
  if (!found)
    throw ConfigError(ConfigErrorKind::MissingValue, core::Location{doc.file, 0, "/stride/components"},
                      "no component of type '" + type + "': not a walking hierarchy");
  return *found;
}

const core::ObjectDecl& componentNamed(const core::ConfigDocument& doc, const std::string& name) {
  for (const core::ObjectDecl& c : doc.components)
    if (c.name == name) return c;
  throw ConfigError(ConfigErrorKind::UnknownComponent, core::Location{doc.file, 0, "/stride/components"},
                    "no component named '" + name + "'");
}

/// Gains of the preview objectives that the hierarchy itself weights (term weight × level weight).
void objectiveGains(const core::ConfigDocument& doc, PreviewObjectives& o) {
  for (const core::LevelDecl& level : doc.levels)
    for (const core::ObjectDecl& t : level.terms) {
      if (t.type == "cop_centering") o.cop_gain = t.weight * level.weight;
      if (t.type == "cop_velocity") o.cop_velocity_gain = t.weight * level.weight;
    }
}

/// Initial CoM and soles of the robot at its initial state (the state of the controller's first cycle).
void initialGeometry(const core::Controller& c, const std::string& robot_name, const std::string& left,
                     const std::string& right, Foot first_support, WalkingModel& m) {
  const auto& robot = c.component<core::RobotModel>(robot_name);
  const stride::Model& model = robot.model();
  stride::Data data(model);
  const Eigen::VectorXd q = robot.initialState().q;
  const Eigen::Vector3d com = stride::centerOfMass(model, data, q);
  m.mass = data.mass;
  m.com = com.head<2>();
  stride::forwardKinematics(model, data, q);
  const auto sole = [&](const std::string& frame) {
    const stride::FrameIndex f = model.frameId(frame);
    stride::updateFramePlacement(model, data, f);
    return f;
  };
  const stride::FrameIndex l = sole(left), r = sole(right);
  m.left_sole = data.frame_translation[l].head<2>();
  m.right_sole = data.frame_translation[r].head<2>();
  const Eigen::Matrix3d& R = data.frame_rotation[first_support == Foot::Left ? l : r];
  m.yaw = std::atan2(R(1, 0), R(0, 0));
  if (m.com_height == 0.0) m.com_height = com.z();  // the preview's com_height = 0: measured at the first cycle
}

}  // namespace

LoadedModel loadWalkingModel(const std::string& hierarchy_file) {
  core::ConfigDocument doc = core::parseConfigFile(hierarchy_file);
  const core::Controller controller(doc);
  LoadedModel out;
  const core::ObjectDecl& preview = componentOfType(doc, "point_mass_preview");
  out.preview_component = preview.name;
  const ControllerParameters pp(controller, preview);
  out.schedule_component = pp.text("schedule");
  const core::ObjectDecl& schedule = componentNamed(doc, out.schedule_component);
  const ControllerParameters sp(controller, schedule);
  WalkingModel& m = out.model;
  m.timing = stepTimingFrom(sp);
  m.sampling = previewSamplingFrom(sp);
  m.on_demand = sp.text("gait") == "on_demand";  // checked by the component when the controller loaded
  m.step_lead = sp.real("step_lead");
  m.preview = previewParametersFrom(pp);
  m.touchdown_freeze = touchdownFreezeFrom(pp);
  m.com_height = comHeightFrom(pp);
  m.adaptation = stepTimingAdaptationFrom(pp);
  if (!pp.text("heading_frame").empty())
    spdlog::warn("{}: '{}' turns its footsteps toward heading_frame; J* keeps the support's heading",
                 preview.where.str(), preview.name);
  const GaitState g0 = StepSchedule(m.timing, m.sampling).state(0.0);
  initialGeometry(controller, pp.text("robot"), sp.text("left_sole"), sp.text("right_sole"), g0.support_foot, m);
  objectiveGains(doc, m.objectives);
  return out;
}

}  // namespace stride::walking::tools
