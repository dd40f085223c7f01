#include <stride/core/loader.hpp>

#include "builtin.hpp"

#include <spdlog/spdlog.h>

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>

namespace fs = std::filesystem;

namespace stride::core {

Library::Library(std::string name, std::string path, void* handle, PluginAbi abi)
    : name_(std::move(name)), path_(std::move(path)), handle_(handle), abi_(abi) {}

Library::~Library() {
  // The factories live in the library's code: drop them before unmapping it.
  registry_ = PluginRegistry();
  if (handle_) dlclose(handle_);
}

std::string Library::typeNames() const {
  std::string s;
  for (const auto& t : registry_.types()) s += (s.empty() ? "" : ", ") + t.name + " (" + toString(t.kind) + ")";
  return s.empty() ? "(no types)" : s;
}

namespace {

std::vector<std::string> splitPath(const char* list) {
  std::vector<std::string> dirs;
  if (!list) return dirs;
  std::string cur;
  for (const char* c = list;; ++c) {
    if (*c == ':' || *c == '\0') {
      if (!cur.empty()) dirs.push_back(cur);
      cur.clear();
      if (*c == '\0') break;
    } else {
      cur += *c;
    }
  }
  return dirs;
}

bool sameDirectory(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

}  // namespace

std::string defaultPluginDirectory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&defaultPluginDirectory), &info) == 0 || !info.dli_fname) return {};
  const fs::path lib_dir = fs::path(info.dli_fname).parent_path();
#ifdef STRIDE_BUILD_LIBRARY_DIR
  if (sameDirectory(lib_dir, STRIDE_BUILD_LIBRARY_DIR)) return STRIDE_BUILD_PLUGIN_DIR;
#endif
  return (lib_dir / "stride" / "plugins").string();
}

std::vector<std::string> pluginSearchPath(const std::vector<std::string>& config_dirs) {
  std::vector<std::string> dirs = config_dirs;
  for (auto& d : splitPath(std::getenv("STRIDE_PLUGIN_PATH"))) dirs.push_back(d);
  const std::string def = defaultPluginDirectory();
  if (!def.empty()) dirs.push_back(def);
  return dirs;
}

std::shared_ptr<Library> loadLibrary(const std::string& name, const std::vector<std::string>& dirs,
                                     const std::string& base_dir, const Location& where) {
  if (name == "builtin") return builtinLibrary();
  std::vector<std::string> candidates;
  const bool is_path = name.find('/') != std::string::npos || fs::path(name).extension() == ".so";
  if (is_path) {
    fs::path p(name);
    if (p.is_relative() && !base_dir.empty()) p = fs::path(base_dir) / p;
    candidates.push_back(p.lexically_normal().string());
  } else {
    for (const auto& d : dirs) candidates.push_back((fs::path(d) / ("lib" + name + ".so")).lexically_normal().string());
  }
  std::string file;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) {
      file = c;
      break;
    }
  }
  if (file.empty()) throw LibraryNotFoundError(where, name, candidates);

  dlerror();
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* e = dlerror();
    throw LibraryLoadError(where, file, e ? e : "unknown dlopen error");
  }
  using AbiFn = const PluginAbi* (*)();
  using RegisterFn = void (*)(PluginRegistry*);
  auto abi_fn = reinterpret_cast<AbiFn>(dlsym(handle, STRIDE_PLUGIN_ABI_SYMBOL));
  if (!abi_fn) {
    dlclose(handle);
    throw NotAPluginError(where, file, STRIDE_PLUGIN_ABI_SYMBOL);
  }
  auto register_fn = reinterpret_cast<RegisterFn>(dlsym(handle, STRIDE_PLUGIN_REGISTER_SYMBOL));
  if (!register_fn) {
    dlclose(handle);
    throw NotAPluginError(where, file, STRIDE_PLUGIN_REGISTER_SYMBOL);
  }
  const PluginAbi* abi = abi_fn();
  constexpr PluginAbi mine = currentAbi();
  if (!abi || abi->magic != kPluginMagic) {
    dlclose(handle);
    throw AbiMismatchError(where, file, "no valid ABI record (bad magic number)", describe(mine));
  }
  const std::string why = incompatibility(*abi, mine);
  if (!why.empty()) {
    std::string plugin = describe(*abi) + "; " + why;  // before dlclose: the record lives in the library
    if (abi->abi_version == 1 && mine.abi_version >= 2)
      plugin += "; it was written for the first plugin API: declare its parameters as typed keys "
                "(static Parameters declare(ParameterSchema&), constructor T(SetupContext&, const Parameters&); "
                "docs/authoring-plugins.md) and rebuild it";
    dlclose(handle);
    throw AbiMismatchError(where, file, std::move(plugin), describe(mine));
  }
  if (abi->version_minor != mine.version_minor || abi->version_patch != mine.version_patch)
    spdlog::warn("plugin library '{}' was built with stride {}.{}.{}, running {}.{}.{}: it is ABI-compatible, "
                 "but rebuilding it is recommended",
                 file, abi->version_major, abi->version_minor, abi->version_patch, mine.version_major,
                 mine.version_minor, mine.version_patch);
  std::string lib_name = is_path ? fs::path(file).stem().string() : name;
  if (is_path && lib_name.rfind("lib", 0) == 0) lib_name = lib_name.substr(3);
  auto lib = std::make_shared<Library>(lib_name, file, handle, *abi);
  try {
    register_fn(&lib->registry());
  } catch (const std::exception& e) {
    throw ConstructionError(where, "registration function of plugin library '" + file + "' threw: " + e.what());
  } catch (...) {
    throw ConstructionError(where, "registration function of plugin library '" + file + "' threw a non-standard exception");
  }
  spdlog::debug("loaded plugin library '{}' from {}: {}", lib_name, file, lib->typeNames());
  return lib;
}

std::shared_ptr<Library> builtinLibrary() {
  // Shared by the controllers alive; controllers may be built on several threads at once.
  static std::mutex mutex;
  static std::weak_ptr<Library> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  if (auto lib = cache.lock()) return lib;
  auto lib = std::make_shared<Library>("builtin", "", nullptr, currentAbi());
  registerBuiltinTypes(lib->registry());
  cache = lib;
  return lib;
}

}  // namespace stride::core
