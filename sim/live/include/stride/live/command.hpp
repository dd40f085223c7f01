#pragma once
/// \file
/// The commands a live session's page sends (docs/viewer.md, "Live sessions"), parsed and checked on the
/// server's thread into fixed-size records, and the replies the control thread sends back. Both are plain
/// values of a fixed size: they cross between threads through stride::live::Channel without allocating.

#include <array>
#include <cstddef>
#include <cstdint>

namespace stride::live {

/// What a command asks for.
enum class CommandKind : std::uint8_t {
  Set,     ///< a declared parameter of a term or component (object, parameter, value): a target too
  Active,  ///< a term on or off (object, flag)
  Push,    ///< a push on a body (text: the body frame, values: the impulse [N·s, world], duration [s])
  Pause,   ///< stop the clock after the cycle that runs
  Resume,  ///< run paced again
  Step,    ///< while paused: run `cycles` cycles, then pause again
  Reload,  ///< load the hierarchy again (text: a file under the scenario's config directory; empty: the running one)
};
/// The command's name in the protocol: "set", "active", "push", "pause", "resume", "step", "reload".
const char* toString(CommandKind kind);

/// The JSON type of a Set command's value.
enum class ValueKind : std::uint8_t {
  Real,     ///< values[0]
  Integer,  ///< values[0], a whole number
  Boolean,  ///< flag
  Text,     ///< text
  Array,    ///< values[0 .. count)
};

/// Longest object, parameter and frame name a command carries (bytes, without the terminating zero).
inline constexpr std::size_t kNameCapacity = 63;
/// Longest text value or path (bytes, without the terminating zero).
inline constexpr std::size_t kTextCapacity = 255;
/// Most numbers of an array value.
inline constexpr std::size_t kValueCapacity = 32;

/// One checked command. Strings are zero-terminated.
struct Command {
  CommandKind kind = CommandKind::Pause;
  std::uint64_t client = 0;  ///< the connection it came from (replies go back there)
  std::int64_t id = -1;      ///< the page's request id (echoed in the reply; −1: none given)
  std::array<char, kNameCapacity + 1> object{}, parameter{};
  std::array<char, kTextCapacity + 1> text{};
  ValueKind value_kind = ValueKind::Real;
  std::array<double, kValueCapacity> values{};
  int count = 0;         ///< Array: the number of values
  bool flag = false;     ///< Active: on; Boolean value
  double duration = 0;   ///< Push [s]
  int cycles = 1;        ///< Step
};

/// Longest reply message (bytes, without the terminating zero); a longer one is cut.
inline constexpr std::size_t kMessageCapacity = 1023;

/// The control thread's answer to one command, or an event of the session (client 0: to every page).
struct Reply {
  std::uint64_t client = 0;  ///< 0: every connected page
  std::int64_t id = -1;
  bool ok = true;
  CommandKind kind = CommandKind::Pause;
  bool event = false;     ///< not an answer: something that happened (a reload taken or refused)
  long cycle = 0;         ///< the cycle before which the command was applied
  double time = 0;        ///< its simulated time [s]
  std::array<char, kMessageCapacity + 1> message{};  ///< the error, or what was done (may be empty)
  /// A reload's torque steps [N·m]: the largest step the switch added over its ramp, and what a switch
  /// without ramp would have added over the same cycles (NaN when the event reports no ramp).
  double torque_step = 0, torque_jump = 0;
};

/// Copies `text` into a fixed buffer, cut to its capacity; returns false when it had to be cut.
template <std::size_t N>
bool copyText(std::array<char, N>& to, const char* text, std::size_t length) {
  const bool fits = length < N;
  const std::size_t n = fits ? length : N - 1;
  for (std::size_t i = 0; i < n; ++i) to[i] = text[i];
  to[n] = '\0';
  return fits;
}

}  // namespace stride::live
