// Types compiled into the framework (library "builtin").
#pragma once

#include <stride/core/registry.hpp>

namespace stride::core {
void registerBuiltinTypes(PluginRegistry& registry);
}
