// Entry points of the plugin library stride_gaze.
#include <stride/core/plugin.hpp>

#include "register.hpp"

STRIDE_PLUGIN(registry) { stride::gaze::registerTerms(registry); }
