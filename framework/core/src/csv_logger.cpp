#include <stride/core/csv_logger.hpp>

#include <stride/core/errors.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

namespace stride::core {

CsvLogger::CsvLogger(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw Error(Location{path, 0, ""}, std::string("cannot open the log file: ") + std::strerror(errno));
  columns_.add("time", "s", [this] { return time_; }, ColumnFormat::Exact);
}

CsvLogger::~CsvLogger() {
  if (file_) std::fclose(file_);
}

void CsvLogger::declare(int id, const NamedVector& s) {
  const auto i = static_cast<std::size_t>(id);
  if (value_.size() <= i) value_.resize(i + 1);
  const int n = static_cast<int>(s.data.size());
  const std::string name = s.owner + "." + s.name;
  std::vector<std::string> cells;
  for (int k = 0; k < n; ++k) cells.push_back(n > 1 ? name + "[" + std::to_string(k) + "]" : name);
  if (n == 0) return;  // no column
  value_[i] = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  columns_.add(ColumnSpec{name, s.unit, std::move(cells), ColumnFormat::Exact, false},
               [this, i](std::span<double> out) { std::copy(value_[i].begin(), value_[i].end(), out.begin()); });
}

void CsvLogger::beginCycle(double time) {
  if (!columns_.headerWritten()) columns_.writeHeader(file_);
  for (auto& v : value_) v.setConstant(std::numeric_limits<double>::quiet_NaN());
  time_ = time;
}

void CsvLogger::record(int id, const Eigen::Ref<const Eigen::VectorXd>& value) {
  const auto i = static_cast<std::size_t>(id);
  if (i >= value_.size()) return;
  const auto n = std::min(value.size(), value_[i].size());
  value_[i].head(n) = value.head(n);
}

void CsvLogger::endCycle() { columns_.writeRow(file_); }

}  // namespace stride::core
