#include <stride/core/csv_logger.hpp>

#include <stride/core/errors.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>

namespace stride::core {

CsvLogger::CsvLogger(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw Error(Location{path, 0, ""}, std::string("cannot open the log file: ") + std::strerror(errno));
  columns_.push_back("time");
}

CsvLogger::~CsvLogger() {
  if (file_) std::fclose(file_);
}

void CsvLogger::declare(int id, const NamedVector& s) {
  const auto i = static_cast<std::size_t>(id);
  if (first_.size() <= i) first_.resize(i + 1, -1), max_.resize(i + 1, 0);
  first_[i] = static_cast<int>(columns_.size());
  max_[i] = static_cast<int>(s.data.size());
  for (int k = 0; k < max_[i]; ++k) {
    std::string column = s.owner;
    column.append(".").append(s.name);
    if (max_[i] > 1) column.append("[").append(std::to_string(k)).append("]");
    columns_.push_back(std::move(column));
  }
  row_.assign(columns_.size(), std::numeric_limits<double>::quiet_NaN());
}

void CsvLogger::beginCycle(double time) {
  if (!header_written_) {
    for (std::size_t c = 0; c < columns_.size(); ++c) std::fprintf(file_, "%s%s", c ? "," : "", columns_[c].c_str());
    std::fputc('\n', file_);
    header_written_ = true;
  }
  std::fill(row_.begin(), row_.end(), std::numeric_limits<double>::quiet_NaN());
  row_[0] = time;
}

void CsvLogger::record(int id, const Eigen::Ref<const Eigen::VectorXd>& value) {
  const auto i = static_cast<std::size_t>(id);
  if (i >= first_.size() || first_[i] < 0) return;
  const int n = std::min(static_cast<int>(value.size()), max_[i]);
  for (int k = 0; k < n; ++k) row_[static_cast<std::size_t>(first_[i] + k)] = value[k];
}

void CsvLogger::endCycle() {
  for (std::size_t c = 0; c < row_.size(); ++c) {
    if (c) std::fputc(',', file_);
    if (!std::isnan(row_[c])) std::fprintf(file_, "%.17g", row_[c]);
  }
  std::fputc('\n', file_);
}

}  // namespace stride::core
