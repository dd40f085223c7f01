// The page's messages read into checked commands (nlohmann/json; no exception leaves this file).
#include <stride/live/parse_command.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

namespace stride::live {
namespace {

using nlohmann::json;

/// Throws with a message; caught in parseCommand.
struct Refusal {
  std::string message;
};

[[noreturn]] void refuse(std::string message) { throw Refusal{std::move(message)}; }

const json& field(const json& msg, const char* type, const char* name, const char* expected) {
  const auto it = msg.find(name);
  if (it == msg.end()) refuse(std::string(type) + ": field '" + name + "' missing (expected " + expected + ")");
  return *it;
}

template <std::size_t N>
void name(std::array<char, N>& to, const json& msg, const char* type, const char* key, const char* expected) {
  const json& v = field(msg, type, key, expected);
  if (!v.is_string()) refuse(std::string(type) + ": field '" + key + "' is " + v.type_name() + " (expected " + expected + ")");
  const auto& s = v.get_ref<const std::string&>();
  if (s.empty()) refuse(std::string(type) + ": field '" + key + "' is empty (expected " + expected + ")");
  if (!copyText(to, s.data(), s.size()))
    refuse(std::string(type) + ": field '" + key + "' is " + std::to_string(s.size()) + " bytes long (at most " +
           std::to_string(N - 1) + ")");
}

double number(const json& v, const char* type, const char* key) {
  if (!v.is_number()) refuse(std::string(type) + ": field '" + key + "' is " + v.type_name() + " (expected a number)");
  return v.get<double>();
}

void setValue(Command& c, const json& v) {
  if (v.is_boolean()) {
    c.value_kind = ValueKind::Boolean;
    c.flag = v.get<bool>();
  } else if (v.is_number_integer()) {
    c.value_kind = ValueKind::Integer;
    c.values[0] = v.get<double>();
  } else if (v.is_number()) {
    c.value_kind = ValueKind::Real;
    c.values[0] = v.get<double>();
  } else if (v.is_string()) {
    c.value_kind = ValueKind::Text;
    const auto& s = v.get_ref<const std::string&>();
    if (!copyText(c.text, s.data(), s.size()))
      refuse("set: field 'value' is a text of " + std::to_string(s.size()) + " bytes (at most " +
             std::to_string(kTextCapacity) + ")");
  } else if (v.is_array()) {
    if (v.size() > kValueCapacity)
      refuse("set: field 'value' has " + std::to_string(v.size()) + " numbers (at most " + std::to_string(kValueCapacity) + ")");
    c.value_kind = ValueKind::Array;
    c.count = static_cast<int>(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number())
        refuse("set: field 'value' element " + std::to_string(i) + " is " + v[i].type_name() + " (expected a number)");
      c.values[i] = v[i].get<double>();
    }
  } else {
    refuse(std::string("set: field 'value' is ") + v.type_name() + " (expected a number, true/false, a text or an array of numbers)");
  }
}

void readPush(Command& c, const json& msg) {
  name(c.text, msg, "push", "body", "the name of a frame of the robot");
  const json& j = field(msg, "push", "impulse", "an array of 3 numbers [N·s, world frame]");
  if (!j.is_array() || j.size() != 3) refuse("push: field 'impulse' is not an array of 3 numbers (expected [jx, jy, jz] in N·s)");
  for (std::size_t i = 0; i < 3; ++i) {
    c.values[i] = number(j[i], "push", "impulse");
    if (std::abs(c.values[i]) > kMaxImpulse)
      refuse("push: field 'impulse' element " + std::to_string(i) + " = " + std::to_string(c.values[i]) +
             " N·s (expected at most " + std::to_string(kMaxImpulse) + " in magnitude)");
  }
  c.count = 3;
  c.duration = number(field(msg, "push", "duration", "a number of seconds"), "push", "duration");
  if (!(c.duration > 0) || c.duration > kMaxPushDuration)
    refuse("push: field 'duration' = " + std::to_string(c.duration) + " s (expected more than 0 and at most " +
           std::to_string(kMaxPushDuration) + " s)");
}

Command read(const json& msg, std::uint64_t client) {
  Command c;
  c.client = client;
  const json& type = field(msg, "message", "type", "one of set, active, push, pause, resume, step, reload");
  if (!type.is_string()) refuse(std::string("message: field 'type' is ") + type.type_name() + " (expected a text)");
  const auto& t = type.get_ref<const std::string&>();
  if (t == "set") {
    c.kind = CommandKind::Set;
    name(c.object, msg, "set", "object", "the name of a term or component");
    name(c.parameter, msg, "set", "parameter", "the name of one of its declared parameters");
    setValue(c, field(msg, "set", "value", "the parameter's value"));
  } else if (t == "active") {
    c.kind = CommandKind::Active;
    name(c.object, msg, "active", "term", "the name of a term");
    const json& on = field(msg, "active", "on", "true or false");
    if (!on.is_boolean()) refuse(std::string("active: field 'on' is ") + on.type_name() + " (expected true or false)");
    c.flag = on.get<bool>();
  } else if (t == "push") {
    c.kind = CommandKind::Push;
    readPush(c, msg);
  } else if (t == "pause" || t == "resume") {
    c.kind = t == "pause" ? CommandKind::Pause : CommandKind::Resume;
  } else if (t == "step") {
    c.kind = CommandKind::Step;
    if (msg.contains("cycles")) {
      const json& n = msg["cycles"];
      if (!n.is_number_integer() || n.get<long long>() < 1 || n.get<long long>() > kMaxStepCycles)
        refuse("step: field 'cycles' = " + n.dump() + " (expected a whole number from 1 to " + std::to_string(kMaxStepCycles) + ")");
      c.cycles = n.get<int>();
    }
  } else if (t == "reload") {
    c.kind = CommandKind::Reload;
    if (msg.contains("hierarchy")) {
      const json& h = msg["hierarchy"];
      if (!h.is_string())
        refuse(std::string("reload: field 'hierarchy' is ") + h.type_name() + " (expected a file under the scenario's config directory)");
      const auto& s = h.get_ref<const std::string&>();
      if (!copyText(c.text, s.data(), s.size()))
        refuse("reload: field 'hierarchy' is " + std::to_string(s.size()) + " bytes long (at most " + std::to_string(kTextCapacity) + ")");
    }
  } else {
    refuse("message: unknown command '" + t + "' (expected one of set, active, push, pause, resume, step, reload)");
  }
  return c;
}

}  // namespace

std::variant<Command, ParseError> parseCommand(std::string_view text, std::uint64_t client) {
  const json msg = json::parse(text.begin(), text.end(), nullptr, false);
  if (msg.is_discarded()) return ParseError{"message: not JSON (expected a JSON object with a field 'type')", -1};
  if (!msg.is_object()) return ParseError{std::string("message: a JSON ") + msg.type_name() + " (expected an object with a field 'type')", -1};
  std::int64_t id = -1;
  if (const auto it = msg.find("id"); it != msg.end()) {
    if (!it->is_number_integer()) return ParseError{std::string("message: field 'id' is ") + it->type_name() + " (expected a whole number)", -1};
    id = it->get<std::int64_t>();
  }
  try {
    Command c = read(msg, client);
    c.id = id;
    return c;
  } catch (const Refusal& r) {
    return ParseError{r.message, id};
  } catch (const std::exception& e) {  // a number out of a conversion's range
    return ParseError{std::string("message: ") + e.what(), id};
  }
}

}  // namespace stride::live
