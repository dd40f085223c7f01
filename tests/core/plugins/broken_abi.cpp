// Fixture: a plugin built for another ABI version (entry points written by hand).
#include <stride/core/plugin.hpp>

extern "C" __attribute__((visibility("default"))) const stride::core::PluginAbi* stride_plugin_abi() {
  static stride::core::PluginAbi abi = stride::core::currentAbi();
  abi.abi_version = STRIDE_PLUGIN_ABI_VERSION + 41;
  return &abi;
}
extern "C" __attribute__((visibility("default"))) void stride_plugin_register(stride::core::PluginRegistry*) {}
