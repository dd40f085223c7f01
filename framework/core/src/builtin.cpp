#include "builtin.hpp"

#ifdef STRIDE_CORE_HAVE_MODEL
#include <stride/core/robot_model.hpp>
#endif

namespace stride::core {

void registerBuiltinTypes(PluginRegistry& registry) {
#ifdef STRIDE_CORE_HAVE_MODEL
  registry.addComponent<RobotModel>("robot_model", "the robot's model (URDF + description) and state; block qdd (nv)");
#else
  (void)registry;
#endif
}

}  // namespace stride::core
