/// \file
/// The binary contract between the framework and a plugin library.
///
/// A plugin library exports two `extern "C"` symbols (the STRIDE_PLUGIN macro of plugin.hpp writes them):
///
///   const stride::core::PluginAbi* stride_plugin_abi();             // checked first, before any C++ call
///   void stride_plugin_register(stride::core::PluginRegistry*);     // then called to list the types
///
/// Because plugins exchange C++ objects (std::string, std::function, Eigen vectors) with the framework,
/// the record holds everything that changes their layout. The loader refuses a library whose record
/// differs in `abi_version`, the C++ ABI or Eigen's version (AbiMismatchError, both values in the message),
/// and logs a warning when only the framework's minor/patch version differs.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>

/// Incremented whenever a header of stride::core changes in a way that breaks built plugins.
/// 2: typed parameter keys (declare returns them; ranges, choices, paths, live()), checked row blocks.
#define STRIDE_PLUGIN_ABI_VERSION 2
#define STRIDE_VERSION_MAJOR 0
#define STRIDE_VERSION_MINOR 2
#define STRIDE_VERSION_PATCH 0

namespace stride::core {

inline constexpr std::uint32_t kPluginMagic = 0x53545244u;  // "STRD"

/// Identity card of a plugin library (plain C layout; read before anything else of the library).
struct PluginAbi {
  std::uint32_t magic;            ///< kPluginMagic
  std::uint32_t abi_version;      ///< STRIDE_PLUGIN_ABI_VERSION the library was built with
  std::uint32_t version_major, version_minor, version_patch;  ///< framework version it was built with
  std::uint32_t cxx_abi;          ///< __GXX_ABI_VERSION
  std::uint32_t cxx11_strings;    ///< _GLIBCXX_USE_CXX11_ABI
  std::uint32_t eigen_version;    ///< EIGEN_WORLD_VERSION·10000 + EIGEN_MAJOR_VERSION·100 + EIGEN_MINOR_VERSION
  const char* compiler;           ///< __VERSION__, for messages
};

/// The record of the code being compiled now (the framework's own, or a plugin's).
constexpr PluginAbi currentAbi() {
  return PluginAbi{kPluginMagic,
                   STRIDE_PLUGIN_ABI_VERSION,
                   STRIDE_VERSION_MAJOR,
                   STRIDE_VERSION_MINOR,
                   STRIDE_VERSION_PATCH,
                   static_cast<std::uint32_t>(__GXX_ABI_VERSION),
#ifdef _GLIBCXX_USE_CXX11_ABI
                   static_cast<std::uint32_t>(_GLIBCXX_USE_CXX11_ABI),
#else
                   0u,
#endif
                   static_cast<std::uint32_t>(EIGEN_WORLD_VERSION * 10000 + EIGEN_MAJOR_VERSION * 100 +
                                              EIGEN_MINOR_VERSION),
                   __VERSION__};
}

/// Human-readable form: "abi 1, stride 0.1.0, C++ ABI 1018 (cxx11 strings), Eigen 3.4.0, gcc 12.2".
std::string describe(const PluginAbi& abi);
/// Empty if a library with record `plugin` can be used by this framework, else what differs.
std::string incompatibility(const PluginAbi& plugin, const PluginAbi& framework);

}  // namespace stride::core

/// Symbol names the loader looks up.
#define STRIDE_PLUGIN_ABI_SYMBOL "stride_plugin_abi"
#define STRIDE_PLUGIN_REGISTER_SYMBOL "stride_plugin_register"
