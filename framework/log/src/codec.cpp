#include "codec.hpp"

#include <bit>
#include <cmath>
#include <cstring>

namespace stride::log::detail {

void encodeBlock(std::span<const double> values, std::size_t rows, std::size_t columns, std::span<std::uint8_t> out) {
  const std::size_t words = rows * columns;
  for (std::size_t c = 0; c < columns; ++c) {
    std::uint64_t previous = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t w = c * rows + r;
      const auto bits = std::bit_cast<std::uint64_t>(values[w]);
      const std::uint64_t x = bits ^ previous;
      previous = bits;
      for (std::size_t b = 0; b < 8; ++b) out[b * words + w] = static_cast<std::uint8_t>(x >> (8 * b));
    }
  }
}

void decodeBlock(std::span<const std::uint8_t> in, std::size_t rows, std::size_t columns, std::span<double> values) {
  const std::size_t words = rows * columns;
  for (std::size_t c = 0; c < columns; ++c) {
    std::uint64_t previous = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t w = c * rows + r;
      std::uint64_t x = 0;
      for (std::size_t b = 0; b < 8; ++b) x |= static_cast<std::uint64_t>(in[b * words + w]) << (8 * b);
      previous ^= x;
      values[w] = std::bit_cast<double>(previous);
    }
  }
}

double roundToSignificantBits(double x, int bits) {
  const int drop = 53 - bits;  // of the 52 stored mantissa bits (the leading one is implicit)
  if (drop <= 0 || !std::isfinite(x)) return x;
  const auto w = std::bit_cast<std::uint64_t>(x);
  const std::uint64_t half = std::uint64_t{1} << (drop - 1), mask = ~((std::uint64_t{1} << drop) - 1);
  const double r = std::bit_cast<double>((w + half) & mask);  // a carry into the exponent is the right rounding
  return std::isfinite(r) ? r : x;
}

std::uint32_t readU32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

void writeU32(std::uint8_t* p, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(x >> (8 * i));
}

}  // namespace stride::log::detail
