#include <stride/log/replay.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace stride::log {
namespace {

bool declared(const core::ColumnRegistry& registry, const std::string& name) {
  return std::any_of(registry.specs().begin(), registry.specs().end(), [&](const auto& s) { return s.name == name; });
}

}  // namespace

void declareReplay(core::ColumnRegistry& registry, const LogFile& log, std::span<const std::size_t> columns,
                   const std::size_t& row) {
  const auto& schema = log.schema.columns;
  const std::size_t* at = &row;
  for (std::size_t i = 0; i < columns.size();) {
    const std::size_t c0 = columns[i];
    const LogColumn& first = schema[c0];
    if (first.format == core::ColumnFormat::Text) {
      registry.addText(first.name, [&log, c0, at] {
        return log.schema.columns[c0].labels[static_cast<std::size_t>(log.rows.value(*at, c0))].c_str();
      });
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < columns.size() && columns[j] == columns[j - 1] + 1 && schema[columns[j]].quantity == first.quantity &&
           schema[columns[j]].format == first.format)
      ++j;
    std::vector<std::string> names;
    for (std::size_t k = i; k < j; ++k) names.push_back(schema[columns[k]].name);
    registry.add({declared(registry, first.quantity) ? first.name : first.quantity, first.unit, std::move(names),
                  first.format, first.wall_clock},
                 [&log, c0, at](std::span<double> out) {
                   for (std::size_t k = 0; k < out.size(); ++k) out[k] = log.rows.value(*at, c0 + k);
                 });
    i = j;
  }
}

}  // namespace stride::log
