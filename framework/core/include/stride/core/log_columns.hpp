/// \file
/// A column registry for per-cycle logs (the binary log of stride/log, CSV). Each logged quantity is declared once: its name, its unit, one
/// header cell per element and how to get its value (a getter). The header and every row are written from
/// the same entries, so a row cannot drift from its header. A host's own quantities and the signals the
/// plugins publish (`addSignal`) are registered the same way. Once the header is written the shape is fixed
/// and writing a row does not allocate.
#pragma once

#include <stride/core/signals.hpp>

#include <cstdio>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace stride::core {

/// How the elements of a quantity are written in a row.
enum class ColumnFormat {
  General,  ///< `%.9g` (NaN written `nan`)
  Fixed,    ///< `%.6f`: times [s], durations [ms]
  Integer,  ///< `%d` of the value cast to int: flags, counts
  Exact,    ///< `%.17g` (round-trips a double); NaN left empty
  Text,     ///< one element, the text getter's string
};

/// What a quantity is: everything but its getter.
struct ColumnSpec {
  std::string name;                  ///< quantity name, unique in the registry (e.g. `com`, `dynamics.tau`)
  std::string unit;                  ///< unit of every element (`m`, `rad`, `N`, `ms`; empty: none)
  std::vector<std::string> columns;  ///< header cell of each element, unique in the registry; size = the quantity's size
  ColumnFormat format = ColumnFormat::General;
  bool wall_clock = false;           ///< measured computing time: differs from run to run
};

/// The quantities of one log, in column order.
class ColumnRegistry {
 public:
  /// Fills the quantity's elements (span of its size) for this row. Must not allocate.
  using Getter = std::function<void(std::span<double>)>;
  /// The text of a Text quantity for this row (a string that outlives the call). Must not allocate.
  using TextGetter = std::function<const char*()>;

  /// Declares a numeric quantity (format not Text). Throws std::invalid_argument for a name or column
  /// already declared, std::logic_error once the header is written.
  void add(ColumnSpec spec, Getter get);
  /// Declares a scalar, one column called `name`.
  void add(std::string name, std::string unit, std::function<double()> get, ColumnFormat format = ColumnFormat::General);
  /// Declares a Text quantity, one column called `name`.
  void addText(std::string name, TextGetter get);

  /// `name_<element>` for each element: the header cells of a vector quantity.
  static std::vector<std::string> suffixed(const std::string& name, const std::vector<std::string>& elements);
  /// `name_0` … `name_<n−1>`.
  static std::vector<std::string> indexed(const std::string& name, int n);

  /// Fixes the shape: no quantity can be declared after it. writeHeader and a log writer call it.
  void fix() { fixed_ = true; }
  /// Calls every getter once, in declaration order, into the row (row(), text()). No allocation.
  void sample();
  /// The numeric elements of the last sample, one per column (a Text quantity's element is NaN).
  std::span<const double> row() const { return values_; }
  /// The text of Text quantity `quantity` (index into specs()) at the last sample.
  const char* text(std::size_t quantity) const { return sources_[quantity].last_text; }
  /// Index into row() of the first element of quantity `quantity`.
  std::size_t firstColumn(std::size_t quantity) const { return sources_[quantity].first; }

  /// Writes the CSV header line (every quantity's columns, in declaration order) and fixes the shape.
  void writeHeader(std::FILE* out);
  /// Samples (as sample()) and writes the row as one CSV line. No allocation.
  void writeRow(std::FILE* out);
  /// Writes the last sample as one CSV line (another file's row of the same cycle). No allocation.
  void writeSampledRow(std::FILE* out) const;
  /// Writes `column,quantity,unit,wall_clock`, one line per column: what each header cell is.
  void writeUnits(std::FILE* out) const;

  /// The declared quantities, in column order.
  const std::vector<ColumnSpec>& specs() const { return specs_; }
  /// Whether writeHeader ran (the shape is fixed).
  bool headerWritten() const { return fixed_; }
  /// Number of columns (sum of the quantities' sizes).
  int columnCount() const { return static_cast<int>(values_.size()); }

 private:
  struct Source {
    Getter get;
    TextGetter text;
    std::size_t first = 0;            // first element in values_
    const char* last_text = "";       // a Text quantity's string at the last sample
  };
  void check(const ColumnSpec& spec) const;

  std::vector<ColumnSpec> specs_;
  std::vector<Source> sources_;
  std::vector<double> values_;  // one row, sized as quantities are declared
  bool fixed_ = false;
};

/// Writes one element as a CSV cell in the quantity's format (the cell of writeRow; a Text quantity's
/// string is written by the caller). No allocation.
void writeCsvCell(std::FILE* out, double value, ColumnFormat format);

/// The format's name in the log schema (`general`, `fixed`, `integer`, `exact`, `text`), and back
/// (std::nullopt for a name that is none of them).
const char* toString(ColumnFormat format);
std::optional<ColumnFormat> columnFormatFromString(std::string_view name);

/// Declares a plugin's signal or output (`Controller::namedVector`) as the quantity `<owner>.<name>` with
/// the given header cells: each row holds its first `columns.size()` elements, NaN beyond this cycle's size.
/// `signal` must outlive the registry (the controller's signals do, for the controller's life).
void addSignal(ColumnRegistry& log, const NamedVector& signal, std::vector<std::string> columns,
               ColumnFormat format = ColumnFormat::General);

}  // namespace stride::core
