// Entry points of libstride_collision: the component collision_model and the term collision_avoidance.
#include "collision_model.hpp"

namespace stride::collision::plugin {
void registerCollisionAvoidance(core::PluginRegistry& registry);
}

STRIDE_PLUGIN(registry) {
  registry.addComponent<stride::collision::plugin::CollisionModel>(
      "collision_model", "robot collision shapes per link and world obstacles, placed every cycle");
  stride::collision::plugin::registerCollisionAvoidance(registry);
}
