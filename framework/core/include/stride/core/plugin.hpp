/// \file
/// The one header a plugin author includes. Write the types, then register them:
///
/// \code
/// #include <stride/core/plugin.hpp>
///
/// class MyTask final : public stride::core::Term { ... };
///
/// STRIDE_PLUGIN(registry) {
///   registry.addTerm<MyTask>("my_task", "what it constrains or minimises, in one line");
/// }
/// \endcode
///
/// See docs/authoring-plugins.md for a complete walk-through.
#pragma once

#include <stride/core/abi.hpp>
#include <stride/core/errors.hpp>
#include <stride/core/object.hpp>
#include <stride/core/parameters.hpp>
#include <stride/core/registry.hpp>
#include <stride/core/robot.hpp>
#include <stride/core/rows.hpp>
#include <stride/core/signals.hpp>
#include <stride/core/variables.hpp>

/// Defines the library's entry points; the block that follows is the body of the registration function
/// and receives `stride::core::PluginRegistry& <registry>`. Use it once per library.
#define STRIDE_PLUGIN(registry)                                                                        \
  static void stride_plugin_register_types(::stride::core::PluginRegistry& registry);                 \
  extern "C" __attribute__((visibility("default"))) const ::stride::core::PluginAbi* stride_plugin_abi() { \
    static constexpr ::stride::core::PluginAbi abi = ::stride::core::currentAbi();                    \
    return &abi;                                                                                      \
  }                                                                                                   \
  extern "C" __attribute__((visibility("default"))) void stride_plugin_register(                       \
      ::stride::core::PluginRegistry* r) {                                                            \
    stride_plugin_register_types(*r);                                                                 \
  }                                                                                                   \
  static void stride_plugin_register_types(::stride::core::PluginRegistry& registry)
