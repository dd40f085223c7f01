// The batch form of stride-jstar: cells read from and written to CSV.
#pragma once

#include <string>
#include <vector>

namespace stride::walking::tools {

/// One cell of a push map.
struct Cell {
  double time_s = 0.0;         ///< scenario time of the push [s]
  double direction_deg = 0.0;  ///< from +x towards +y [deg]
  double pulse_s = 0.0;        ///< pulse length [s], 0 = impulse
  std::vector<std::string> fields;  ///< the row as read (copied through)
  int line = 0;                ///< line in the input file
};

struct CellTable {
  std::string header;  ///< the input header line
  std::vector<Cell> cells;
};

/// Reads IN.csv: a header naming time_s, direction_deg and pulse_s (in any order, other columns allowed),
/// then one cell per line (blank lines skipped). Throws std::runtime_error "file:line: ..." on bad input.
CellTable readCells(const std::string& file);
/// Writes the rows of `table` with the column jstar_Ns appended. Throws std::runtime_error.
void writeCells(const std::string& file, const CellTable& table, const std::vector<double>& jstar);

/// `text` with JSON's special characters escaped.
std::string jsonEscape(const std::string& text);

}  // namespace stride::walking::tools
