// The walking parameters (stride/walking/parameters.hpp) read from a component's setup context.
#pragma once

#include <stride/core/object.hpp>
#include <stride/walking/parameters.hpp>

#include <cstdlib>

namespace stride::walking::plugin {

class ContextParameters final : public ParameterSource {
 public:
  explicit ContextParameters(core::SetupContext& ctx) : ctx_(ctx) {}
  double real(const char* name) const override { return *ctx_.param<double>(name); }
  int integer(const char* name) const override { return *ctx_.param<int>(name); }
  std::string text(const char* name) const override { return *ctx_.param<std::string>(name); }
  Eigen::VectorXd vector(const char* name) const override { return *ctx_.param<Eigen::VectorXd>(name); }
  [[noreturn]] void fail(const std::string& message) const override {
    ctx_.fail(message);
    std::abort();  // not reached: SetupContext::fail throws (GCC does not carry [[noreturn]] through the virtual call)
  }

 private:
  core::SetupContext& ctx_;
};

}  // namespace stride::walking::plugin
