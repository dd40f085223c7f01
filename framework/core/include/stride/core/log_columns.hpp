/// \file
/// A column registry for per-cycle CSV logs. Each logged quantity is declared once: its name, its unit, one
/// header cell per element and how to get its value (a getter). The header and every row are written from
/// the same entries, so a row cannot drift from its header. A host's own quantities and the signals the
/// plugins publish (`addSignal`) are registered the same way. Once the header is written the shape is fixed
/// and writing a row does not allocate.
#pragma once

#include <stride/core/signals.hpp>

#include <cstdio>
#include <functional>
#include <span>
#include <string>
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

  /// Writes the header line (every quantity's columns, in declaration order) and fixes the shape.
  void writeHeader(std::FILE* out);
  /// Writes one row: every getter called once, in declaration order. No allocation.
  void writeRow(std::FILE* out);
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
    std::size_t first = 0;  // first element in values_
  };
  void check(const ColumnSpec& spec) const;

  std::vector<ColumnSpec> specs_;
  std::vector<Source> sources_;
  std::vector<double> values_;  // one row, sized as quantities are declared
  bool fixed_ = false;
};

/// Declares a plugin's signal or output (`Controller::namedVector`) as the quantity `<owner>.<name>` with
/// the given header cells: each row holds its first `columns.size()` elements, NaN beyond this cycle's size.
/// `signal` must outlive the registry (the controller's signals do, for the controller's life).
void addSignal(ColumnRegistry& log, const NamedVector& signal, std::vector<std::string> columns,
               ColumnFormat format = ColumnFormat::General);

}  // namespace stride::core
