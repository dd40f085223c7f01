// Entry points of the plugin library stride_wholebody.
#include <stride/core/plugin.hpp>

#include "contact_wrenches.hpp"
#include "terms.hpp"

STRIDE_PLUGIN(registry) {
  stride::wholebody::plugin::registerComponents(registry);
  stride::wholebody::plugin::registerContactTerms(registry);
  stride::wholebody::plugin::registerJointTerms(registry);
  stride::wholebody::plugin::registerTaskTerms(registry);
}
