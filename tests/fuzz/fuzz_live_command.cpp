// Fuzz target: a live page's message (stride::live::parseCommand; docs/viewer.md, "Safety"). Contract: no
// exception leaves the parser; a refusal says which message or field; an accepted command is within what
// the parser promises (zero-terminated names and texts, at most kValueCapacity numbers, a push's impulse
// finite and bounded and its duration in (0, kMaxPushDuration], a step of 1 to kMaxStepCycles cycles).
#include "fuzz_support.hpp"

#include <stride/live/parse_command.hpp>

#include <cmath>
#include <cstring>
#include <string>

namespace {

using stride::fuzz::require;
namespace live = stride::live;

template <std::size_t N>
bool terminated(const std::array<char, N>& text) {
  return std::memchr(text.data(), '\0', N) != nullptr;
}

void checkCommand(const live::Command& c, const std::string& input) {
  require(c.client == 3, "the command lost its connection", input);
  require(terminated(c.object) && terminated(c.parameter) && terminated(c.text), "a name or text without its end", input);
  require(c.count >= 0 && c.count <= static_cast<int>(live::kValueCapacity), "more numbers than the record holds", input);
  switch (c.kind) {
    case live::CommandKind::Set:
      require(c.object[0] && c.parameter[0], "a set without object or parameter", input);
      break;
    case live::CommandKind::Active: require(c.object[0] != '\0', "an active without its term", input); break;
    case live::CommandKind::Push:
      require(c.text[0] != '\0' && c.duration > 0 && c.duration <= live::kMaxPushDuration, "a push out of range", input);
      for (int i = 0; i < 3; ++i)
        require(std::isfinite(c.values[i]) && std::abs(c.values[i]) <= live::kMaxImpulse, "an impulse out of range", input);
      break;
    case live::CommandKind::Step:
      require(c.cycles >= 1 && c.cycles <= live::kMaxStepCycles, "a step out of range", input);
      break;
    default: break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = stride::fuzz::text(data, size);
  try {
    const auto result = live::parseCommand(input, 3);
    if (const auto* c = std::get_if<live::Command>(&result)) {
      checkCommand(*c, input);
    } else {
      const auto& e = std::get<live::ParseError>(result);
      const bool named = stride::fuzz::startsWith(e.message, "message: ") || e.message.find(": field '") != std::string::npos;
      require(named, "a refusal that names neither the message nor a field", e.message);
    }
  } catch (const std::exception& e) {
    require(false, "an exception left the parser", e.what());
  }
  return 0;
}
