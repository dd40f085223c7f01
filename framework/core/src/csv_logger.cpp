#include <stride/core/csv_logger.hpp>

#include <stride/core/errors.hpp>

#include <cerrno>
#include <cstring>

namespace stride::core {

CsvLogger::CsvLogger(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw Error(Location{path, 0, ""}, std::string("cannot open the log file: ") + std::strerror(errno));
}

CsvLogger::~CsvLogger() {
  if (file_) std::fclose(file_);
}

void CsvLogger::declare(int id, const NamedVector& s) { columns_.declare(id, s); }

void CsvLogger::beginCycle(double time) {
  if (!columns_.registry().headerWritten()) columns_.registry().writeHeader(file_);
  columns_.beginCycle(time);
}

void CsvLogger::record(int id, const Eigen::Ref<const Eigen::VectorXd>& value) { columns_.record(id, value); }

void CsvLogger::endCycle() { columns_.registry().writeRow(file_); }

}  // namespace stride::core
