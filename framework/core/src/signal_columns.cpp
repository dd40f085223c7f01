#include <stride/core/signal_columns.hpp>

#include <algorithm>
#include <limits>
#include <string>

namespace stride::core {

SignalColumns::SignalColumns() { columns_.add("time", "s", [this] { return time_; }, ColumnFormat::Exact); }

void SignalColumns::declare(int id, const NamedVector& s) {
  const auto i = static_cast<std::size_t>(id);
  if (value_.size() <= i) value_.resize(i + 1);
  const int n = static_cast<int>(s.data.size());
  if (n == 0) return;  // no column
  const std::string name = s.owner + "." + s.name;
  std::vector<std::string> cells;
  for (const std::string& e : elementNames(s)) cells.push_back(n > 1 || !s.labels.empty() ? name + "[" + e + "]" : name);
  value_[i] = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  columns_.add(ColumnSpec{name, s.unit, std::move(cells), ColumnFormat::Exact, false},
               [this, i](std::span<double> out) { std::copy(value_[i].begin(), value_[i].end(), out.begin()); });
}

void SignalColumns::beginCycle(double time) {
  for (auto& v : value_) v.setConstant(std::numeric_limits<double>::quiet_NaN());
  time_ = time;
}

void SignalColumns::record(int id, const Eigen::Ref<const Eigen::VectorXd>& value) {
  const auto i = static_cast<std::size_t>(id);
  if (i >= value_.size()) return;
  const auto n = std::min(value.size(), value_[i].size());
  value_[i].head(n) = value.head(n);
}

}  // namespace stride::core
