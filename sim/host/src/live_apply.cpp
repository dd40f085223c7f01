// The page's parameter, term and push commands applied to the controller and the engine.
#include "live_apply.hpp"

#include <stdexcept>

namespace stride::sim::detail {

core::ParamValue commandValue(const live::Command& c) {
  switch (c.value_kind) {
    case live::ValueKind::Real: return c.values[0];
    case live::ValueKind::Integer: return static_cast<int>(c.values[0]);
    case live::ValueKind::Boolean: return c.flag;
    case live::ValueKind::Text: return std::string(c.text.data());
    case live::ValueKind::Array:
      if (c.count == 3) return Eigen::Vector3d(c.values[0], c.values[1], c.values[2]);
      return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(c.values.data(), c.count));
  }
  return 0.0;
}

std::string applyCommand(const live::Command& c, core::Controller& controller, Engine& engine, const Model& model,
                         double t) {
  const std::string object = c.object.data();
  switch (c.kind) {
    case live::CommandKind::Set: {
      const std::string parameter = c.parameter.data();
      const core::ParameterSchema& schema = controller.schema(object);
      const int i = schema.find(parameter);
      // A path names a file to read: a page may not point the controller at files (reload is confined).
      if (i >= 0 && schema.specs()[static_cast<std::size_t>(i)].type == core::ParamType::Path)
        throw std::invalid_argument("'" + object + "." + parameter + "' is a path; a live page does not set paths");
      controller.setParameter(object, parameter, commandValue(c));
      return object + "." + parameter + " = " + core::formatParamValue(controller.parameter(object, parameter));
    }
    case live::CommandKind::Active:
      controller.setActive(object, c.flag);
      return object + (c.flag ? " on" : " off");
    case live::CommandKind::Push: {
      const std::string body = c.text.data();
      if (!model.hasFrame(body)) throw std::invalid_argument("push: '" + body + "' is not a frame of " + model.name);
      Push p;
      p.time = t;
      p.body = body;
      p.impulse = Eigen::Vector3d(c.values[0], c.values[1], c.values[2]);
      p.duration = c.duration;
      engine.addPush(p);
      return "push on " + body + " at t = " + std::to_string(t) + " s";
    }
    default: break;
  }
  throw std::logic_error("applyCommand: not a parameter, term or push command");
}

}  // namespace stride::sim::detail
