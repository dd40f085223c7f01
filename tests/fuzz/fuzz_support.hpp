/// \file
/// What every fuzz target of tests/fuzz shares: the input's bytes as a file for the readers that take a
/// path, the input split into parts, and the check that aborts (so that libFuzzer, or the replay, reports
/// the input) when a reader breaks a promise of its documentation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace stride::fuzz {

/// The input as text (any bytes, NULs included).
std::string text(const std::uint8_t* data, std::size_t size);

/// A folder of this process for its scratch files, /tmp/stride-fuzz-<pid>, created on first use and removed
/// at exit. One per process: the targets run millions of inputs and must not create a file for each.
const std::string& scratchDir();

/// Writes `bytes` to `scratchDir()/name` (replacing what the last input left there) and returns the path.
std::string writeScratch(const std::string& name, std::string_view bytes);

/// `text` split at every line that is exactly `separator` (without it); at least one part.
std::vector<std::string> splitParts(std::string_view text, std::string_view separator);

/// Aborts with `what` and `detail` on stderr unless `ok`: the reader broke its contract for this input.
void require(bool ok, std::string_view what, std::string_view detail);

/// True when `message` starts with `prefix`.
bool startsWith(std::string_view message, std::string_view prefix);

}  // namespace stride::fuzz
