#pragma once
/// \file
/// Numbers written as text (command lines, CSV fields): all of the text is the number, or there is none.

#include <cmath>
#include <exception>
#include <optional>
#include <string>

namespace stride::core {

/// `text` as a finite number when the whole of it is one ("2.5", "-1e-3"); nullopt for "", "1x", "2 ",
/// "inf" or "nan".
inline std::optional<double> finiteNumber(const std::string& text) {
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

}  // namespace stride::core
