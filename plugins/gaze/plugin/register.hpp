#pragma once
// The types of the gaze family, registered by the library's entry point (register.cpp).
#include <stride/core/registry.hpp>

namespace stride::gaze {
/// gaze, axis_direction (terms.cpp).
void registerTerms(core::PluginRegistry& registry);
}  // namespace stride::gaze
