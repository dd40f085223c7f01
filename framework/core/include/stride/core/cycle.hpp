/// \file
/// What every plugin sees of the current control cycle, and of the solution after the solve.
#pragma once

#include <stride/core/robot.hpp>
#include <stride/core/variables.hpp>

#include <Eigen/Core>

namespace stride::core {

/// Inputs of one control cycle.
struct CycleInput {
  const RobotState* state = nullptr;  ///< measured state (q, v)
  double time = 0.0;                  ///< s
  double dt = 0.0;                    ///< s since the previous cycle (0 on the first)
  long index = 0;                     ///< 0 on the first cycle
};

/// The solution x of the cycle (or the fallback command), read per block.
class Solution {
 public:
  explicit Solution(const Eigen::VectorXd* x) : x_(x) {}
  /// Values of block v this cycle (v.size() elements).
  Eigen::VectorBlock<const Eigen::VectorXd> value(const VariableRef& v) const {
    return x_->segment(v.offset(), v.size());
  }
  const Eigen::VectorXd& x() const { return *x_; }

 private:
  const Eigen::VectorXd* x_;
};

}  // namespace stride::core
