#include <stride/core/object.hpp>

#include <algorithm>

namespace stride::core {

// Out of line so that the type information of these bases lives in stride_core (one copy for every plugin).
PluginObject::~PluginObject() = default;
Component::~Component() = default;
Term::~Term() = default;
SetupContext::~SetupContext() = default;

void PluginObject::shiftGuess(const VariableRef& block, const Eigen::Ref<const Eigen::VectorXd>& previous,
                              Eigen::Ref<Eigen::VectorXd> guess) const {
  (void)block;
  const Eigen::Index common = std::min(previous.size(), guess.size());
  guess.head(common) = previous.head(common);
  guess.tail(guess.size() - common).setZero();
}

void PluginObject::safeValue(const VariableRef& block, const CycleInput& in, Eigen::Ref<Eigen::VectorXd> out) const {
  (void)block;
  (void)in;
  out.setZero();
}

}  // namespace stride::core
