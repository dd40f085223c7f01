// Fixture: a plugin built for the first plugin API (ABI 1, parameters read by name).
#include <stride/core/plugin.hpp>

extern "C" __attribute__((visibility("default"))) const stride::core::PluginAbi* stride_plugin_abi() {
  static stride::core::PluginAbi abi = stride::core::currentAbi();
  abi.abi_version = 1;
  abi.version_minor = 1;
  return &abi;
}
extern "C" __attribute__((visibility("default"))) void stride_plugin_register(stride::core::PluginRegistry*) {}
