#include <stride/log/signal_logger.hpp>

#include <utility>

namespace stride::log {

SignalLogger::SignalLogger(std::filesystem::path path, LogWriterOptions options)
    : path_(std::move(path)), options_(std::move(options)) {}

void SignalLogger::beginCycle(double time) {
  if (!writer_) writer_.emplace(path_, columns_.registry(), options_);
  columns_.beginCycle(time);
}

void SignalLogger::endCycle() {
  if (writer_) writer_->writeRow();
}

void SignalLogger::flush() {
  if (writer_) writer_->flush();
}

}  // namespace stride::log
