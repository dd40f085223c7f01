// JSON text of the server's messages, written directly (the state goes out many times a second).
#include "messages.hpp"

#include <cmath>
#include <cstdio>

namespace stride::live::detail {
namespace {

void number(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char b[32];
  const int n = std::snprintf(b, sizeof b, "%.9g", x);
  out.append(b, static_cast<std::size_t>(n));
}

}  // namespace

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      out += b;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string stateMessage(const State& s) {
  std::string out;
  out.reserve(32 + 14 * s.row.size());
  out += "{\"type\":\"state\",\"cycle\":" + std::to_string(s.cycle) + ",\"time\":";
  number(out, s.time);
  out += s.paused ? ",\"paused\":true" : ",\"paused\":false";
  out += s.ended ? ",\"ended\":true,\"row\":[" : ",\"ended\":false,\"row\":[";
  for (std::size_t i = 0; i < s.row.size(); ++i) {
    if (i) out += ',';
    number(out, s.row[i]);
  }
  out += "],\"text\":[";
  for (std::size_t i = 0; i < s.texts.size(); ++i) {
    out += i ? "," : "";
    out += jsonString(s.texts[i].data());
  }
  return out + "]}";
}

std::string replyMessage(const Reply& r) {
  std::string out = std::string("{\"type\":\"") + (r.event ? "event" : r.ok ? "ack" : "error") + "\"";
  if (r.id >= 0) out += ",\"id\":" + std::to_string(r.id);
  out += std::string(",\"command\":\"") + toString(r.kind) + "\",\"ok\":" + (r.ok ? "true" : "false");
  out += ",\"cycle\":" + std::to_string(r.cycle) + ",\"time\":";
  number(out, r.time);
  out += ",\"message\":" + jsonString(r.message.data());
  if (r.kind == CommandKind::Reload) {
    out += ",\"torque_step\":";
    number(out, r.torque_step);
    out += ",\"torque_jump\":";
    number(out, r.torque_jump);
  }
  return out + "}";
}

std::string errorMessage(std::int64_t id, const std::string& message) {
  std::string out = "{\"type\":\"error\"";
  if (id >= 0) out += ",\"id\":" + std::to_string(id);
  return out + ",\"ok\":false,\"message\":" + jsonString(message) + "}";
}

}  // namespace stride::live::detail
