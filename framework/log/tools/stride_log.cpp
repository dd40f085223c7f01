// stride-log: what a Stride log holds, and its rows as CSV or as a smaller log (docs/logs.md).
#include <stride/log/reader.hpp>
#include <stride/log/replay.hpp>
#include <stride/log/writer.hpp>

#include <fnmatch.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

using stride::log::LogFile;
using stride::log::LogSchema;

constexpr const char* kUsage =
    "usage: stride-log info LOG\n"
    "       stride-log columns LOG [PATTERN...]\n"
    "       stride-log csv LOG [-o FILE.csv] [--columns PATTERN,...] [--from T] [--to T] [--exact]\n"
    "       stride-log slice LOG -o FILE.stlog [--columns PATTERN,...] [--from T] [--to T]\n"
    "\n"
    "  info     rows, time span, chunks, columns, metadata; whether the file ends in an incomplete chunk\n"
    "  columns  name, quantity, unit, format and wall-clock flag of each column (those matching a PATTERN)\n"
    "  csv      the rows as CSV (to standard output without -o), cells as the run's CSV log writes them;\n"
    "           PlotJuggler and pandas open it; --exact writes every number with 17 digits (it reads back\n"
    "           to the same double)\n"
    "  slice    the selected rows and columns as a new log\n"
    "\n"
    "A PATTERN is a shell glob on a column's name or on its quantity ('q_*', 'com', 'ms_*'); the time\n"
    "column is always kept. --from/--to select the rows with from <= time <= to [s].\n";

struct Selection {
  std::vector<std::string> patterns;
  std::optional<double> from, to;
  std::string output;
  bool exact = false;  // every number as %.17g
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<std::string> splitCommas(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = s.find(',', start);
    if (comma > start) out.push_back(s.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

double parseTime(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double t = 0;
  try {
    t = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(t)) throw UsageError(option + ": '" + text + "' is not a time in seconds");
  return t;
}

Selection parseSelection(int argc, char** argv, int first) {
  Selection s;
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "-o") s.output = value();
    else if (a == "--columns") for (auto& p : splitCommas(value())) s.patterns.push_back(p);
    else if (a == "--from") s.from = parseTime(a, value());
    else if (a == "--to") s.to = parseTime(a, value());
    else if (a == "--exact") s.exact = true;
    else throw UsageError("unknown argument '" + a + "'");
  }
  return s;
}

bool matches(const stride::log::LogColumn& c, const std::vector<std::string>& patterns) {
  if (patterns.empty()) return true;
  for (const auto& p : patterns)
    if (fnmatch(p.c_str(), c.name.c_str(), 0) == 0 || fnmatch(p.c_str(), c.quantity.c_str(), 0) == 0) return true;
  return false;
}

/// The selected columns (time first), refusing a pattern that matches nothing.
std::vector<std::size_t> selectColumns(const LogSchema& schema, const std::vector<std::string>& patterns) {
  for (const auto& p : patterns) {
    bool any = false;
    for (const auto& c : schema.columns) any = any || matches(c, {p});
    if (!any) throw UsageError("--columns: '" + p + "' matches no column (stride-log columns LOG lists them)");
  }
  std::vector<std::size_t> out;
  const int time = schema.find("time");
  if (time >= 0) out.push_back(static_cast<std::size_t>(time));
  for (std::size_t c = 0; c < schema.columns.size(); ++c)
    if (static_cast<int>(c) != time && matches(schema.columns[c], patterns)) out.push_back(c);
  return out;
}

std::vector<std::size_t> selectRows(const LogFile& log, const Selection& s) {
  std::vector<std::size_t> rows;
  const int time = log.schema.find("time");
  if ((s.from || s.to) && time < 0) throw UsageError("--from/--to: the log has no 'time' column");
  for (std::size_t r = 0; r < log.rows.rows; ++r) {
    const double t = time >= 0 ? log.rows.value(r, static_cast<std::size_t>(time)) : 0.0;
    if ((s.from && t < *s.from) || (s.to && t > *s.to)) continue;
    rows.push_back(r);
  }
  return rows;
}

int info(const std::string& path) {
  const LogFile log = stride::log::readLog(path);
  const int time = log.schema.find("time");
  std::printf("%s: Stride log version %u\n", path.c_str(), log.schema.version);
  for (const auto& [k, v] : log.schema.metadata) std::printf("  %-16s %s\n", k.c_str(), v.c_str());
  std::printf("  %zu columns, %zu rows in %zu chunks\n", log.schema.columns.size(), log.rows.rows, log.chunks);
  if (time >= 0 && log.rows.rows > 0)
    std::printf("  time %.6f .. %.6f s\n", log.rows.value(0, static_cast<std::size_t>(time)),
                log.rows.value(log.rows.rows - 1, static_cast<std::size_t>(time)));
  if (log.trailing_bytes > 0)
    std::printf("  ends in an incomplete chunk (%llu bytes not read): the run was cut or is still writing\n",
                static_cast<unsigned long long>(log.trailing_bytes));
  return 0;
}

int columns(const std::string& path, const std::vector<std::string>& patterns) {
  const stride::log::LogReader reader(path);
  std::printf("column\tquantity\tunit\tformat\twall_clock\n");
  for (const auto& c : reader.schema().columns)
    if (matches(c, patterns))
      std::printf("%s\t%s\t%s\t%s\t%d\n", c.name.c_str(), c.quantity.c_str(), c.unit.c_str(),
                  stride::core::toString(c.format), c.wall_clock ? 1 : 0);
  return 0;
}

void writeCsv(std::FILE* out, const LogFile& log, const std::vector<std::size_t>& cols, const std::vector<std::size_t>& rows,
              bool exact) {
  for (std::size_t i = 0; i < cols.size(); ++i) std::fprintf(out, "%s%s", i ? "," : "", log.schema.columns[cols[i]].name.c_str());
  std::fputc('\n', out);
  for (std::size_t r : rows) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      if (i) std::fputc(',', out);
      const auto& c = log.schema.columns[cols[i]];
      const double x = log.rows.value(r, cols[i]);
      if (c.format == stride::core::ColumnFormat::Text) std::fputs(c.labels[static_cast<std::size_t>(x)].c_str(), out);
      else if (exact && c.format != stride::core::ColumnFormat::Integer) std::fprintf(out, "%.17g", x);
      else stride::core::writeCsvCell(out, x, c.format);
    }
    std::fputc('\n', out);
  }
}

int csv(const std::string& path, const Selection& s) {
  const LogFile log = stride::log::readLog(path);
  const auto cols = selectColumns(log.schema, s.patterns);
  const auto rows = selectRows(log, s);
  std::FILE* out = s.output.empty() ? stdout : std::fopen(s.output.c_str(), "w");
  if (!out) throw std::runtime_error("cannot write " + s.output + ": " + std::strerror(errno));
  writeCsv(out, log, cols, rows, s.exact);
  if (out != stdout && std::fclose(out) != 0) throw std::runtime_error("cannot write " + s.output);
  return 0;
}

int slice(const std::string& path, const Selection& s) {
  if (s.output.empty()) throw UsageError("slice needs -o FILE");
  const LogFile log = stride::log::readLog(path);
  const auto cols = selectColumns(log.schema, s.patterns);
  const auto rows = selectRows(log, s);
  stride::core::ColumnRegistry reg;
  std::size_t row = 0;
  stride::log::declareReplay(reg, log, cols, row);
  stride::log::LogWriterOptions options;
  options.metadata = log.schema.metadata;
  // What the slice is, by the source's file name (a folder path says where it was, not what it is).
  std::string what = std::filesystem::path(path).filename().string();
  if (s.from || s.to)
    what += ", time " + (s.from ? std::to_string(*s.from) : std::string("start")) + " .. " +
            (s.to ? std::to_string(*s.to) : std::string("end")) + " s";
  if (!s.patterns.empty()) what += ", " + std::to_string(cols.size()) + " columns";
  options.metadata.emplace_back("sliced_from", what);
  stride::log::LogWriter writer(s.output, reg, options);
  for (std::size_t r : rows) {
    row = r;
    writer.writeRow();
  }
  writer.close();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 3) throw UsageError("expected a command and a log");
    const std::string command = argv[1], path = argv[2];
    if (command == "info" && argc == 3) return info(path);
    if (command == "columns") return columns(path, std::vector<std::string>(argv + 3, argv + argc));
    if (command == "csv") return csv(path, parseSelection(argc, argv, 3));
    if (command == "slice") return slice(path, parseSelection(argc, argv, 3));
    throw UsageError("unknown command '" + command + "'");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "stride-log: %s\n\n%s", e.what(), kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stride-log: %s\n", e.what());
    return 1;
  }
}
