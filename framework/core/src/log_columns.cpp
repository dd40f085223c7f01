#include <stride/core/log_columns.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace stride::core {

void ColumnRegistry::check(const ColumnSpec& spec) const {
  if (fixed_) throw std::logic_error("log quantity '" + spec.name + "' declared after the log header was written");
  if (spec.columns.empty()) throw std::invalid_argument("log quantity '" + spec.name + "' has no column");
  for (const auto& s : specs_) {
    if (s.name == spec.name) throw std::invalid_argument("log quantity '" + spec.name + "' is declared twice");
    for (const auto& c : spec.columns)
      if (std::find(s.columns.begin(), s.columns.end(), c) != s.columns.end())
        throw std::invalid_argument("log column '" + c + "' of '" + spec.name + "' is already a column of '" + s.name + "'");
  }
  for (std::size_t i = 0; i < spec.columns.size(); ++i)
    if (std::find(spec.columns.begin() + static_cast<long>(i) + 1, spec.columns.end(), spec.columns[i]) != spec.columns.end())
      throw std::invalid_argument("log column '" + spec.columns[i] + "' appears twice in '" + spec.name + "'");
}

void ColumnRegistry::add(ColumnSpec spec, Getter get) {
  check(spec);
  if (spec.format == ColumnFormat::Text) throw std::invalid_argument("log quantity '" + spec.name + "': a text quantity needs addText");
  sources_.push_back({std::move(get), nullptr, values_.size(), ""});
  values_.resize(values_.size() + spec.columns.size(), std::numeric_limits<double>::quiet_NaN());
  specs_.push_back(std::move(spec));
}

void ColumnRegistry::add(std::string name, std::string unit, std::function<double()> get, ColumnFormat format) {
  std::vector<std::string> columns{name};
  add(ColumnSpec{std::move(name), std::move(unit), std::move(columns), format, false},
      [get = std::move(get)](std::span<double> out) { out[0] = get(); });
}

void ColumnRegistry::addText(std::string name, TextGetter get) {
  ColumnSpec spec{name, "", {name}, ColumnFormat::Text, false};
  check(spec);
  sources_.push_back({nullptr, std::move(get), values_.size(), ""});
  values_.push_back(std::numeric_limits<double>::quiet_NaN());
  specs_.push_back(std::move(spec));
}

std::vector<std::string> ColumnRegistry::suffixed(const std::string& name, const std::vector<std::string>& elements) {
  std::vector<std::string> columns;
  columns.reserve(elements.size());
  for (const auto& e : elements) columns.push_back(name + "_" + e);
  return columns;
}

std::vector<std::string> ColumnRegistry::indexed(const std::string& name, int n) {
  std::vector<std::string> columns;
  for (int i = 0; i < n; ++i) columns.push_back(name + "_" + std::to_string(i));
  return columns;
}

void ColumnRegistry::writeHeader(std::FILE* out) {
  bool first = true;
  for (const auto& s : specs_)
    for (const auto& c : s.columns) {
      if (!first) std::fputc(',', out);
      std::fputs(c.c_str(), out);
      first = false;
    }
  std::fputc('\n', out);
  fixed_ = true;
}

void ColumnRegistry::sample() {
  for (std::size_t q = 0; q < specs_.size(); ++q) {
    Source& src = sources_[q];
    if (specs_[q].format == ColumnFormat::Text)
      src.last_text = src.text();
    else
      src.get(std::span<double>(values_.data() + src.first, specs_[q].columns.size()));
  }
}

void ColumnRegistry::writeRow(std::FILE* out) {
  sample();
  writeSampledRow(out);
}

void ColumnRegistry::writeSampledRow(std::FILE* out) const {
  bool first = true;
  for (std::size_t q = 0; q < specs_.size(); ++q) {
    const ColumnFormat format = specs_[q].format;
    if (format == ColumnFormat::Text) {
      if (!first) std::fputc(',', out);
      std::fputs(sources_[q].last_text, out);
      first = false;
      continue;
    }
    for (std::size_t i = 0; i < specs_[q].columns.size(); ++i) {
      if (!first) std::fputc(',', out);
      first = false;
      writeCsvCell(out, values_[sources_[q].first + i], format);
    }
  }
  std::fputc('\n', out);
}

void writeCsvCell(std::FILE* out, double x, ColumnFormat format) {
  switch (format) {
    case ColumnFormat::General: std::fprintf(out, "%.9g", x); break;
    case ColumnFormat::Fixed: std::fprintf(out, "%.6f", x); break;
    case ColumnFormat::Integer: std::fprintf(out, "%d", static_cast<int>(x)); break;
    case ColumnFormat::Exact:
      if (!std::isnan(x)) std::fprintf(out, "%.17g", x);
      break;
    case ColumnFormat::Text: break;
  }
}

namespace {
constexpr std::pair<ColumnFormat, const char*> kFormatNames[] = {
    {ColumnFormat::General, "general"}, {ColumnFormat::Fixed, "fixed"}, {ColumnFormat::Integer, "integer"},
    {ColumnFormat::Exact, "exact"},     {ColumnFormat::Text, "text"}};
}  // namespace

const char* toString(ColumnFormat format) {
  for (const auto& [f, name] : kFormatNames)
    if (f == format) return name;
  return "general";
}

std::optional<ColumnFormat> columnFormatFromString(std::string_view name) {
  for (const auto& [f, n] : kFormatNames)
    if (name == n) return f;
  return std::nullopt;
}

void ColumnRegistry::writeUnits(std::FILE* out) const {
  std::fputs("column,quantity,unit,wall_clock\n", out);
  for (const auto& s : specs_)
    for (const auto& c : s.columns)
      std::fprintf(out, "%s,%s,%s,%d\n", c.c_str(), s.name.c_str(), s.unit.c_str(), s.wall_clock ? 1 : 0);
}

void addSignal(ColumnRegistry& log, const NamedVector& signal, std::vector<std::string> columns, ColumnFormat format) {
  const NamedVector* s = &signal;
  log.add(ColumnSpec{signal.owner + "." + signal.name, signal.unit, std::move(columns), format, false},
          [s](std::span<double> out) {
            const auto n = static_cast<std::size_t>(std::max(0, std::min(s->size, static_cast<int>(s->data.size()))));
            for (std::size_t i = 0; i < out.size(); ++i)
              out[i] = i < n ? s->data[static_cast<Eigen::Index>(i)] : std::numeric_limits<double>::quiet_NaN();
          });
}

}  // namespace stride::core
