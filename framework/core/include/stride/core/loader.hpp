/// \file
/// Finding and loading plugin libraries (dlopen).
///
/// A library is named in the XML as `<library name="stride_contacts"/>` (file `libstride_contacts.so`)
/// or by file, `<library file="path/to/libx.so"/>`. A name is looked up, in this order, in
///   1. the directories of the XML's `<plugins path="dir1:dir2">` (relative to that XML file),
///   2. the directories of the environment variable STRIDE_PLUGIN_PATH (colon-separated),
///   3. the framework's plugin directory: `build/plugins` when the framework runs from its build tree,
///      `<prefix>/lib/stride/plugins` when it runs from an install prefix.
/// The first existing file wins. Every failure is a distinct PluginError (see errors.hpp).
/// Libraries stay loaded as long as an object of theirs or a `Library` handle is alive.
#pragma once

#include <stride/core/abi.hpp>
#include <stride/core/errors.hpp>
#include <stride/core/registry.hpp>

#include <memory>
#include <string>
#include <vector>

namespace stride::core {

/// A loaded plugin library and the types it registered.
class Library {
 public:
  Library(std::string name, std::string path, void* handle, PluginAbi abi);
  ~Library();
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;

  const std::string& name() const { return name_; }
  /// File it was loaded from ("" for the framework's built-in types).
  const std::string& path() const { return path_; }
  const PluginAbi& abi() const { return abi_; }
  const PluginRegistry& registry() const { return registry_; }
  PluginRegistry& registry() { return registry_; }
  /// Comma-separated type names, for messages.
  std::string typeNames() const;

 private:
  std::string name_, path_;
  void* handle_;
  PluginAbi abi_;
  PluginRegistry registry_;
};

/// The directories searched for a library name, in order (see the file comment).
std::vector<std::string> pluginSearchPath(const std::vector<std::string>& config_dirs);
/// Directory 3 of the search (build tree or install prefix), "" if it cannot be determined.
std::string defaultPluginDirectory();

/// Loads a library by name (searched in `dirs`) or by path (`name` contains '/' or ends in ".so"; a
/// relative path is taken relative to `base_dir`). `where` is put in every error.
std::shared_ptr<Library> loadLibrary(const std::string& name, const std::vector<std::string>& dirs,
                                     const std::string& base_dir, const Location& where = {});

/// The types compiled into the framework itself (library name "builtin").
std::shared_ptr<Library> builtinLibrary();

}  // namespace stride::core
