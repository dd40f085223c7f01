/// \file
/// A log's rows as the entries of a ColumnRegistry, for writing them again (a slice, a benchmark of the
/// writer on a recorded run).
#pragma once

#include <stride/core/log_columns.hpp>
#include <stride/log/reader.hpp>

#include <cstddef>
#include <span>

namespace stride::log {

/// Declares columns `columns` (indices into the schema, in that order) of `log` on `registry`, each getter
/// reading row `row` of the log (set it before sampling). Consecutive columns of one quantity stay one
/// quantity, named as in the log (or as its first column, when that name is declared already); a text
/// column gives its label. `log` and `row` must outlive the registry.
void declareReplay(core::ColumnRegistry& registry, const LogFile& log, std::span<const std::size_t> columns,
                   const std::size_t& row);

}  // namespace stride::log
