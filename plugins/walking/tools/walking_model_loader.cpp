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

/// Parameters of one component of a loaded controller, by name (values as the component received them:
/// checked against its declaration and by the component when the controller was built).
class ControllerParameters {
 public:
  ControllerParameters(const core::Controller& c, const core::ObjectDecl& decl) : c_(c), decl_(decl) {}
  double real(const char* name) const { return get<double>(name); }
  int integer(const char* name) const { return get<int>(name); }
  std::string text(const char* name) const { return get<std::string>(name); }
  Eigen::VectorXd vector(const char* name) const { return get<Eigen::VectorXd>(name); }

 private:
  template <class T>
  T get(const char* name) const {
    const core::ParamValue& v = c_.parameter(decl_.name, name);
    if (const T* t = std::get_if<T>(&v)) return *t;
    throw ConfigError(ConfigErrorKind::WrongType, decl_.where,
                      "component '" + decl_.name + "': parameter '" + name + "' has an unexpected type");
  }
  const core::Controller& c_;
  const core::ObjectDecl& decl_;
};

/// `step_schedule`: step_duration (T_s), double_support (T_d), start_delay (D₀), first_swing [s].
StepTiming stepTiming(const ControllerParameters& s) {
  StepTiming t;
  t.step_duration = s.real("step_duration");
  t.double_support = s.real("double_support");
  t.initial_double_support = s.real("start_delay");
  t.first_swing = footNamed(s.text("first_swing"));
  return t;
}

/// `step_schedule`: samples (N), sampling_period (T) [s], sampling_policy.
PreviewSampling previewSampling(const ControllerParameters& s) {
  PreviewSampling p;
  p.samples = s.integer("samples");
  p.period = s.real("sampling_period");
  p.policy = samplingPolicyNamed(s.text("sampling_policy"));
  return p;
}

/// `point_mass_preview`: gravity, CoP half sizes (eq. 11), footstep bounds (eq. 12) [m], sole_center, max_steps.
PreviewParameters previewParameters(const ControllerParameters& s) {
  PreviewParameters p;
  p.gravity = s.real("gravity");
  p.cop.single_half_length = s.real("cop_half_length");
  p.cop.single_half_width = s.real("cop_half_width");
  p.cop.double_half_length = s.real("cop_double_half_length");
  p.cop.double_half_width = s.real("cop_double_half_width");
  p.footsteps.x_min = s.real("step_x_min");
  p.footsteps.x_max = s.real("step_x_max");
  p.footsteps.lateral_min = s.real("step_lateral_min");
  p.footsteps.lateral_max = s.real("step_lateral_max");
  p.sole_center = s.vector("sole_center").head<2>();
  p.max_steps = s.integer("max_steps");
  return p;
}

/// `point_mass_preview`: step_timing, min_step_remaining and timing_resolution [s].
StepTimingAdaptation stepTimingAdaptation(const ControllerParameters& s) {
  StepTimingAdaptation a;
  a.enabled = adaptiveTimingNamed(s.text("step_timing"));
  a.min_remaining = s.real("min_step_remaining");
  a.resolution = s.real("timing_resolution");
  return a;
}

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
  m.timing = stepTiming(sp);
  m.sampling = previewSampling(sp);
  m.on_demand = onDemandNamed(sp.text("gait"));
  m.step_lead = sp.real("step_lead");
  m.preview = previewParameters(pp);
  m.touchdown_freeze = pp.real("touchdown_freeze");
  m.com_height = pp.real("com_height");
  m.adaptation = stepTimingAdaptation(pp);
  if (!pp.text("heading_frame").empty())
    spdlog::warn("{}: '{}' turns its footsteps toward heading_frame; J* keeps the support's heading",
                 preview.where.str(), preview.name);
  const GaitState g0 = StepSchedule(m.timing, m.sampling).state(0.0);
  initialGeometry(controller, pp.text("robot"), sp.text("left_sole"), sp.text("right_sole"), g0.support_foot, m);
  objectiveGains(doc, m.objectives);
  return out;
}

}  // namespace stride::walking::tools
