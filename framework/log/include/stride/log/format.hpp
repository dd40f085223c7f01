/// \file
/// The Stride log format, version 1: one file per run, one row per control cycle, written as it runs.
///
/// A file is a sequence of records, each `tag (4 bytes) | length (u32, little-endian) | payload (length bytes)`:
/// - one `SLOG` record first: `version (u32)` then the schema, UTF-8 text, one entry per line, fields
///   separated by tabs: `meta <key> <value>` (what the run was: scenario, engine, control period, …), then
///   `column <name> <quantity> <unit> <format> <wall_clock> <bits>` for every column in row order (format:
///   `general`, `fixed`, `integer`, `exact` or `text`, the CSV cell format of core::ColumnFormat; wall_clock
///   `0`/`1`; bits: the significant bits the writer kept of each value, 53 = all, fewer = rounded to nearest).
/// - then `CHNK` records, each a run of consecutive rows: `rows (u32)` then one zstd frame with its content
///   checksum, holding
///     `additions (u32)`, then per addition `column (u32) | code (u32) | length (u32) | bytes`: the text
///       values a text column takes for the first time in this chunk, each given the next code of its column;
///     `rows × columns` doubles, column by column (a text column holds its value's code): each column's
///       64-bit words XORed with the previous row's (the first with 0), then split into 8 byte planes (the
///       lowest byte of every word, then the next, …). Slowly changing signals leave long runs of zero bytes
///       that zstd folds.
///
/// A writer appends and flushes whole records, so a run killed at any moment leaves a file whose complete
/// records read back; a reader stops at a record that is not complete yet (the tail of a killed run, or a
/// chunk being written: a growing file can be followed). docs/logs.md has the format with an example.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace stride::log {

inline constexpr std::uint32_t kFormatVersion = 1;
inline constexpr std::array<char, 4> kHeaderTag{'S', 'L', 'O', 'G'};
inline constexpr std::array<char, 4> kChunkTag{'C', 'H', 'N', 'K'};
/// Bytes of a record's tag and length.
inline constexpr std::size_t kRecordHeaderSize = 8;
/// A record longer than this is refused as corrupt (a chunk of 4 096 rows × 4 096 columns is 128 MiB).
inline constexpr std::uint32_t kMaxRecordLength = 1u << 30;
/// A chunk's new text values take at most this many bytes (a reader refuses a chunk that claims more
/// before it allocates for it; a writer never comes near: a status text is a few bytes, taken once).
inline constexpr std::size_t kMaxChunkTextBytes = 1u << 24;

}  // namespace stride::log
