#include "builtin.hpp"

namespace stride::core {

// The robot model component (type "robot_model") registers here once framework/model is available.
void registerBuiltinTypes(PluginRegistry& registry) { (void)registry; }

}  // namespace stride::core
