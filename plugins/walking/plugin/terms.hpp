// Registration of the walking family's types (one function per source file).
#pragma once

#include <stride/core/registry.hpp>

namespace stride::walking::plugin {
void registerPreviewTerms(core::PluginRegistry& registry);
void registerSwingTerms(core::PluginRegistry& registry);
void registerAnchorTerm(core::PluginRegistry& registry);
}  // namespace stride::walking::plugin
