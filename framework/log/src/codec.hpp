// The byte layout of a chunk's numeric block (format.hpp): XOR with the previous row, then byte planes.
// Shared by the writer and the reader so the two cannot disagree.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace stride::log::detail {

/// values: `columns` runs of `rows` doubles (column-major); out: rows × columns × 8 bytes.
void encodeBlock(std::span<const double> values, std::size_t rows, std::size_t columns, std::span<std::uint8_t> out);
/// The inverse of encodeBlock.
void decodeBlock(std::span<const std::uint8_t> in, std::size_t rows, std::size_t columns, std::span<double> values);

/// `x` rounded to nearest with `bits` significant bits (1 … 53; half away from zero); NaN, ±∞ and a
/// value that would round to ±∞ are returned as they are.
double roundToSignificantBits(double x, int bits);

/// Little-endian u32 at p / into p.
std::uint32_t readU32(const std::uint8_t* p);
void writeU32(std::uint8_t* p, std::uint32_t x);

}  // namespace stride::log::detail
