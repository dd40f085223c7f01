#pragma once
/// \file
/// Reads one message of the page (a JSON object, docs/viewer.md "Live protocol") into a checked Command.

#include <stride/live/command.hpp>

#include <string>
#include <string_view>
#include <variant>

namespace stride::live {

/// A refused message: why, naming the message type and the field and what was expected; the request id
/// when the message carried one (−1 otherwise).
struct ParseError {
  std::string message;
  std::int64_t id = -1;
};

/// Parses `text` (from connection `client`). Checks the JSON, the command type, every field's presence,
/// type, size and range (a push's impulse finite and at most kMaxImpulse, its duration in (0, kMaxPushDuration],
/// step cycles 1–kMaxStepCycles, names and texts within their capacity); what only the controller knows (that
/// an object or parameter exists, a value's declared range) is checked when the command is applied.
std::variant<Command, ParseError> parseCommand(std::string_view text, std::uint64_t client);

inline constexpr double kMaxImpulse = 200.0;       ///< N·s, each component
inline constexpr double kMaxPushDuration = 1.0;    ///< s
inline constexpr int kMaxStepCycles = 10000;

}  // namespace stride::live
