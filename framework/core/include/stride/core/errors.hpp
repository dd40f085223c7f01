/// \file
/// Typed errors of the plugin framework. Every error a user can cause by a configuration file or a plugin
/// is one of these, and its message says where (file:line, element path) and what was expected.
///
/// Catch `stride::core::Error` for all of them; catch a subclass to react to one cause.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace stride::core {

/// Where in a configuration file something was written. Empty file = not from a file (API call).
struct Location {
  std::string file;   ///< path of the XML file as given (include files carry their own path)
  int line = 0;       ///< 1-based line number, 0 = unknown
  std::string path;   ///< element path, e.g. `/stride/hierarchy/level[balance]/term[hand]`

  /// `file:line: path` (parts that are unknown are left out).
  std::string str() const;
  bool empty() const { return file.empty() && path.empty(); }
};

/// Base of every Stride framework error. `what()` is the full message: `file:line: path: detail`.
class Error : public std::runtime_error {
 public:
  Error(Location where, std::string detail);
  // Out of line: the code of every error type lives in stride_core, so an error thrown by a plugin stays
  // valid after that plugin's library is unloaded.
  ~Error() override;
  const Location& where() const { return where_; }
  /// The message without the location prefix.
  const std::string& detail() const { return detail_; }

 private:
  Location where_;
  std::string detail_;
};

/// What is wrong with a configuration (an XML file, or a parameter set through the API).
enum class ConfigErrorKind {
  Syntax,              ///< the XML is not well formed (tinyxml2's message and line)
  UnknownElement,      ///< an element or attribute that has no meaning at this place
  UnknownParameter,    ///< a parameter name the plugin type does not declare
  WrongType,           ///< a value that does not parse as the declared type (or a vector of the wrong size)
  MissingValue,        ///< a required parameter or attribute is absent
  DuplicateName,       ///< two levels, terms, components or libraries with the same name
  UnknownFrame,        ///< a frame-name parameter names no frame of the robot
  EmptyLevel,          ///< a level with no terms, or whose terms can produce no rows
  UnknownComponent,    ///< a reference to a component that is not declared
  WrongComponentType,  ///< a component exists but does not provide the interface the user needs
  DependencyCycle,     ///< components depend on each other in a cycle
  UnknownVariable,     ///< a term uses a variable block that no component or term declares
  UnknownName,         ///< a run-time call or an override names no term / component / level
  Include,             ///< an include file cannot be read, or includes itself
  InvalidValue,        ///< a value of the right type that the plugin rejects (range, consistency)
};
const char* toString(ConfigErrorKind kind);

/// An error in a configuration file or in a value given through the API.
class ConfigError : public Error {
 public:
  ConfigError(ConfigErrorKind kind, Location where, std::string detail);
  ~ConfigError() override;
  ConfigErrorKind kind() const { return kind_; }

 private:
  ConfigErrorKind kind_;
};

/// Base of the errors raised while finding, loading or using a plugin library.
class PluginError : public Error {
 public:
  using Error::Error;
  ~PluginError() override;
};

/// No file for the library was found. `tried()` lists every path that was looked at, in order.
class LibraryNotFoundError : public PluginError {
 public:
  LibraryNotFoundError(Location where, std::string library, std::vector<std::string> tried);
  ~LibraryNotFoundError() override;
  const std::vector<std::string>& tried() const { return tried_; }

 private:
  std::vector<std::string> tried_;
};

/// The file exists but dlopen() refused it: usually an unresolved symbol. `dlerror()` holds the loader's text.
class LibraryLoadError : public PluginError {
 public:
  LibraryLoadError(Location where, std::string file, std::string dlerror_text);
  ~LibraryLoadError() override;
  const std::string& dlerrorText() const { return dlerror_; }

 private:
  std::string dlerror_;
};

/// The library loaded but has no Stride entry point (`stride_plugin_abi` / `stride_plugin_register`).
class NotAPluginError : public PluginError {
 public:
  NotAPluginError(Location where, std::string file, std::string missing_symbol);
  ~NotAPluginError() override;
};

/// The library was built against an incompatible framework ABI.
class AbiMismatchError : public PluginError {
 public:
  AbiMismatchError(Location where, std::string file, std::string plugin_abi, std::string framework_abi);
  ~AbiMismatchError() override;
};

/// A term or component type that no loaded library provides. `available()` lists what is provided.
class UnknownTypeError : public PluginError {
 public:
  UnknownTypeError(Location where, std::string detail, std::vector<std::string> available);
  ~UnknownTypeError() override;
  const std::vector<std::string>& available() const { return available_; }

 private:
  std::vector<std::string> available_;
};

/// A plugin's constructor (or its registration function) threw; the message carries its `what()`.
class ConstructionError : public PluginError {
 public:
  using PluginError::PluginError;
  ~ConstructionError() override;
};

}  // namespace stride::core
