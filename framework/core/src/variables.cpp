#include <stride/core/signals.hpp>
#include <stride/core/variables.hpp>

#include <stdexcept>
#include <string>
#include <utility>

namespace stride::core {

int VariableTable::declare(std::string name, std::string owner, int max_size, int initial_size) {
  if (find(name) >= 0)
    throw std::invalid_argument("variable block '" + name + "' is already declared by '" +
                                blocks_[static_cast<std::size_t>(find(name))].owner + "'");
  if (max_size < 0 || initial_size < 0 || initial_size > max_size)
    throw std::invalid_argument("variable block '" + name + "': need 0 <= initial size (" +
                                std::to_string(initial_size) + ") <= max size (" + std::to_string(max_size) + ")");
  blocks_.push_back(VariableBlock{std::move(name), std::move(owner), max_size, initial_size, 0});
  layout();
  return count() - 1;
}

int VariableTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < blocks_.size(); ++i)
    if (blocks_[i].name == name) return static_cast<int>(i);
  return -1;
}

int VariableTable::layout() {
  int offset = 0;
  for (auto& b : blocks_) {
    b.offset = offset;
    offset += b.size;
  }
  total_ = offset;
  return total_;
}

int VariableTable::maxTotal() const {
  int n = 0;
  for (const auto& b : blocks_) n += b.max_size;
  return n;
}

std::string VariableTable::names() const {
  std::string s;
  for (const auto& b : blocks_) s += (s.empty() ? "" : ", ") + b.name;
  return s.empty() ? "(none)" : s;
}

void VariableHandle::resize(int n) {
  VariableBlock& b = (*mutable_)[id_];
  if (n < 0 || n > b.max_size)
    throw std::out_of_range("variable block '" + b.name + "': size " + std::to_string(n) + " outside [0, " +
                            std::to_string(b.max_size) + "]");
  b.size = n;
}

void SignalHandle::resize(int n) {
  if (n < 0 || n > v_->data.size())
    throw std::out_of_range("signal '" + v_->owner + "." + v_->name + "': size " + std::to_string(n) +
                            " outside [0, " + std::to_string(v_->data.size()) + "]");
  v_->size = n;
}

void SignalHandle::setLabels(std::vector<std::string> labels) {
  if (static_cast<Eigen::Index>(labels.size()) != v_->data.size())
    throw std::invalid_argument("signal '" + v_->owner + "." + v_->name + "': " + std::to_string(labels.size()) +
                                " labels for " + std::to_string(v_->data.size()) + " elements");
  v_->labels = std::move(labels);
}

std::vector<std::string> elementNames(const NamedVector& signal) {
  if (!signal.labels.empty()) return signal.labels;
  std::vector<std::string> names;
  for (Eigen::Index i = 0; i < signal.data.size(); ++i) names.push_back(std::to_string(i));
  return names;
}

}  // namespace stride::core
