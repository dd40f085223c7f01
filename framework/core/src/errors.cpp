#include <stride/core/errors.hpp>

#include <utility>

namespace stride::core {

std::string Location::str() const {
  std::string s = file;
  if (!file.empty() && line > 0) {
    s.append(":");
    s.append(std::to_string(line));
  }
  if (!path.empty()) {
    if (!s.empty()) s.append(": ");
    s.append(path);
  }
  return s;
}

namespace {
std::string compose(const Location& where, const std::string& detail) {
  return where.empty() ? detail : where.str() + ": " + detail;
}
std::string joinLines(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += "\n  " + i;
  return s;
}
std::string joinComma(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s.empty() ? "(none)" : s;
}
}  // namespace

Error::Error(Location where, std::string detail)
    : std::runtime_error(compose(where, detail)), where_(std::move(where)), detail_(std::move(detail)) {}

const char* toString(ConfigErrorKind kind) {
  switch (kind) {
    case ConfigErrorKind::Syntax: return "syntax error";
    case ConfigErrorKind::UnknownElement: return "unknown element";
    case ConfigErrorKind::UnknownParameter: return "unknown parameter";
    case ConfigErrorKind::WrongType: return "wrong type";
    case ConfigErrorKind::MissingValue: return "missing value";
    case ConfigErrorKind::DuplicateName: return "duplicate name";
    case ConfigErrorKind::UnknownFrame: return "unknown frame";
    case ConfigErrorKind::EmptyLevel: return "empty level";
    case ConfigErrorKind::UnknownComponent: return "unknown component";
    case ConfigErrorKind::WrongComponentType: return "wrong component type";
    case ConfigErrorKind::DependencyCycle: return "dependency cycle";
    case ConfigErrorKind::UnknownVariable: return "unknown variable";
    case ConfigErrorKind::UnknownName: return "unknown name";
    case ConfigErrorKind::Include: return "include error";
    case ConfigErrorKind::InvalidValue: return "invalid value";
  }
  return "?";
}

ConfigError::ConfigError(ConfigErrorKind kind, Location where, std::string detail)
    : Error(std::move(where), std::string(toString(kind)) + ": " + detail), kind_(kind) {}

LibraryNotFoundError::LibraryNotFoundError(Location where, std::string library, std::vector<std::string> tried)
    : PluginError(std::move(where),
                  "plugin library '" + library + "' not found; tried, in order:" + joinLines(tried) +
                      "\n(hint: set <plugins path=\"...\"> in the XML, or STRIDE_PLUGIN_PATH, or give "
                      "<library file=\"path/to/lib" + library + ".so\"/>)"),
      tried_(std::move(tried)) {}

LibraryLoadError::LibraryLoadError(Location where, std::string file, std::string dlerror_text)
    : PluginError(std::move(where), "cannot load plugin library '" + file + "': " + dlerror_text +
                                        (dlerror_text.find("undefined symbol") != std::string::npos
                                             ? " (unresolved symbol: the library uses a function that "
                                               "neither it nor its dependencies define; relink it)"
                                             : "")),
      dlerror_(std::move(dlerror_text)) {}

NotAPluginError::NotAPluginError(Location where, std::string file, std::string missing_symbol)
    : PluginError(std::move(where), "'" + file + "' is not a Stride plugin: it does not export '" +
                                        missing_symbol +
                                        "' (define the entry points with STRIDE_PLUGIN(registry) { ... })") {}

AbiMismatchError::AbiMismatchError(Location where, std::string file, std::string plugin_abi,
                                   std::string framework_abi)
    : PluginError(std::move(where), "plugin library '" + file + "' was built for an incompatible framework: " +
                                        "plugin [" + plugin_abi + "], framework [" + framework_abi +
                                        "]; rebuild the plugin against this framework (reconfigure its CMake project with "
                                        "-DCMAKE_PREFIX_PATH=<the Stride install prefix> and build it again)") {}

UnknownTypeError::UnknownTypeError(Location where, std::string detail, std::vector<std::string> available)
    : PluginError(std::move(where),
                  // after a "did you mean 'x'?" hint the list starts a sentence of its own
                  detail + (!detail.empty() && detail.back() == '?' ? " Available: " : "; available: ") +
                      joinComma(available)),
      available_(std::move(available)) {}

Error::~Error() = default;
ConfigError::~ConfigError() = default;
PluginError::~PluginError() = default;
LibraryNotFoundError::~LibraryNotFoundError() = default;
LibraryLoadError::~LibraryLoadError() = default;
NotAPluginError::~NotAPluginError() = default;
AbiMismatchError::~AbiMismatchError() = default;
UnknownTypeError::~UnknownTypeError() = default;
ConstructionError::~ConstructionError() = default;

}  // namespace stride::core
