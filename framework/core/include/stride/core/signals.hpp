/// \file
/// Named vectors that plugins publish: signals (for logs and plots) and outputs (part of the command,
/// e.g. joint torques τ computed after the solve). The core adds one signal per term, `residual`: the
/// violation of its rows, Ax − clamp(Ax, lb, ub) (0 when the term is satisfied).
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace stride::core {

/// One published vector. Storage is sized to `max_size` at declaration; `size` may change per cycle.
struct NamedVector {
  std::string owner;  ///< term or component name
  std::string name;   ///< signal name, e.g. `residual`, `position_error`, `tau`
  std::string unit;
  bool output = false;  ///< true: part of the command (Controller::output), false: a log signal
  Eigen::VectorXd data;
  int size = 0;
  std::vector<std::string> labels;  ///< a name per element (SignalHandle::setLabels); empty: numbered 0 … n−1
};

/// The names of the signal's elements, as logs name its columns: its labels, else "0" … "n−1" (n: the
/// declared size).
std::vector<std::string> elementNames(const NamedVector& signal);

/// Handle a plugin writes a signal or output through (no allocation).
class SignalHandle {
 public:
  SignalHandle() = default;
  explicit SignalHandle(NamedVector* v) : v_(v) {}
  /// The current value (size() elements).
  Eigen::VectorBlock<Eigen::VectorXd> value() { return v_->data.head(v_->size); }
  /// Changes the size for this cycle (≤ the declared size, else std::out_of_range).
  void resize(int n);
  /// Names the elements, one label per element of the declared size (else std::invalid_argument), for the
  /// logs' column names (`<object>.<signal>_<label>`). At setup only: it allocates.
  void setLabels(std::vector<std::string> labels);
  int size() const { return v_->size; }
  bool valid() const { return v_ != nullptr; }

 private:
  NamedVector* v_ = nullptr;
};

/// Receives every signal every cycle. Implement it to write CSV, a binary log, a plot server...
/// `declare` is called once (before the first cycle, may allocate); `record` is called in the control
/// cycle and should not allocate.
class Logger {
 public:
  virtual ~Logger() = default;
  /// Called once per signal, with the id later passed to record().
  virtual void declare(int id, const NamedVector& signal) { (void)id; (void)signal; }
  virtual void beginCycle(double time) { (void)time; }
  virtual void record(int id, const Eigen::Ref<const Eigen::VectorXd>& value) = 0;
  virtual void endCycle() {}
};

}  // namespace stride::core
