// The hello message of a live session.
#include "live_describe.hpp"

#include "summary_json.hpp"

#include <filesystem>

namespace stride::sim::detail {
namespace {

std::string specJson(const core::ParameterSpec& spec, const core::ParamValue& value) {
  std::string js = "{\"name\": " + jsonString(spec.name) + ", \"type\": " + jsonString(core::toString(spec.type)) +
                   ", \"unit\": " + jsonString(spec.unit) + ", \"doc\": " + jsonString(spec.doc) +
                   ", \"min\": " + jsonNumber(spec.min) + ", \"max\": " + jsonNumber(spec.max) +
                   ", \"size\": " + std::to_string(spec.size) + (spec.live ? ", \"live\": true" : ", \"live\": false") +
                   ", \"choices\": [";
  for (std::size_t i = 0; i < spec.choices.size(); ++i) {
    js += i ? ", " : "";
    js += jsonString(spec.choices[i]);
  }
  return js + "], \"value\": " + parameterJson(value) + "}";
}

std::string objectJson(const core::Controller& c, const std::string& name, const char* kind) {
  const core::ParameterSchema& schema = c.schema(name);
  std::string js = "{\"name\": " + jsonString(name) + ", \"type\": " + jsonString(c.typeName(name)) +
                   ", \"kind\": \"" + kind + "\", \"parameters\": [";
  for (std::size_t i = 0; i < schema.specs().size(); ++i) {
    const auto& spec = schema.specs()[i];
    js += i ? ", " : "";
    js += specJson(spec, c.parameter(name, spec.name));
  }
  return js + "]}";
}

std::string columnsJson(const core::ColumnRegistry& columns) {
  std::string js = "[";
  bool first = true;
  for (const auto& spec : columns.specs())
    for (const auto& name : spec.columns) {
      js += first ? "" : ", ";
      js += std::string("{\"name\": ") + jsonString(name) + ", \"quantity\": " + jsonString(spec.name) +
            ", \"unit\": " + jsonString(spec.unit) + ", \"format\": " + jsonString(core::toString(spec.format)) + "}";
      first = false;
    }
  return js + "]";
}

}  // namespace

std::string parameterJson(const core::ParamValue& value) {
  if (const auto* x = std::get_if<double>(&value)) return jsonNumber(*x);
  if (const auto* i = std::get_if<int>(&value)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* s = std::get_if<std::string>(&value)) return jsonString(*s);
  auto array = [](const auto& v) {
    std::string js = "[";
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      js += i ? ", " : "";
      js += jsonNumber(v[i]);
    }
    return js + "]";
  };
  if (const auto* v = std::get_if<Eigen::Vector3d>(&value)) return array(*v);
  return array(std::get<Eigen::VectorXd>(value));
}

std::string describeSession(const SessionFacts& f, const core::Controller& c) {
  namespace fs = std::filesystem;
  const fs::path config_dir = fs::path(f.sc.hierarchy).parent_path();
  std::string js = "{\"type\": \"hello\", \"scenario\": " + jsonString(f.sc.name) + ", \"engine\": " +
                   jsonString(toString(f.engine)) + ", \"control_period_s\": " + jsonNumber(f.period) +
                   ", \"speed\": " + jsonNumber(f.live.speed) + ", \"ramp_s\": " + jsonNumber(f.live.ramp) +
                   ", \"hierarchy\": " + jsonString(fs::path(f.sc.hierarchy).filename().string()) +
                   ", \"config_dir\": " + jsonString(config_dir.string()) +
                   ", \"target\": " + jsonString(f.sc.outputs.target) + ", \"hand\": " + jsonString(f.sc.outputs.hand_frame) +
                   ", \"columns\": " + columnsJson(f.columns) + ", \"soles\": " + solesJson(f.support) +
                   ", \"obstacles\": " + obstaclesJson(f.obstacles) + ", \"levels\": [";
  const auto levels = c.levels();
  for (std::size_t l = 0; l < levels.size(); ++l) {
    js += l ? ", " : "";
    js += std::string("{\"name\": ") + jsonString(levels[l].name) + ", \"terms\": [";
    for (std::size_t t = 0; t < levels[l].terms.size(); ++t) {
      const auto& term = levels[l].terms[t];
      js += t ? ", " : "";
      js += std::string("{\"name\": ") + jsonString(term.name) + ", \"type\": " + jsonString(term.type) +
            (term.active ? ", \"active\": true}" : ", \"active\": false}");
    }
    js += "]}";
  }
  js += "], \"objects\": [";
  bool first = true;
  for (const auto& name : c.componentOrder()) {
    js += first ? "" : ", ";
    js += objectJson(c, name, "component");
    first = false;
  }
  for (const auto& level : levels)
    for (const auto& term : level.terms) {
      js += first ? "" : ", ";
      js += objectJson(c, term.name, "term");
      first = false;
    }
  return js + "]}";
}

}  // namespace stride::sim::detail
