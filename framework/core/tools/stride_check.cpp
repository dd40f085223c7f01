/// \file
/// stride-check: validates a hierarchy file and prints what it resolves to, describes a plugin type, times
/// the first cycles of a hierarchy, or writes the XML Schema (and the Schematron rules) of the format.
///
///   stride-check FILE.xml [--json] [--plugin-path DIR]... [--no-fork]
///   stride-check --describe TYPE [FILE.xml] [--plugin-path DIR]...
///   stride-check --list [FILE.xml] [--plugin-path DIR]...
///   stride-check --time FILE.xml [--cycles N] [--period S] [--plugin-path DIR]...
///   stride-check --schema [FILE.xml] [--plugin-path DIR]...
///   stride-check --schematron [FILE.xml] [--plugin-path DIR]...
///
/// Exit status: 0 valid, 1 invalid (the error is printed on stderr with file:line), 2 bad usage.
/// The work runs in a child process, so that a plugin that crashes while loading or constructing (a
/// segmentation fault in its constructor) is reported as such instead of killing the check silently.
#include <stride/core/config.hpp>
#include <stride/core/controller.hpp>
#include <stride/core/loader.hpp>
#include <stride/core/suggest.hpp>

#include "cycle_times.hpp"
#include "xml_schema.hpp"
#include "xml_schematron.hpp"

#include <csignal>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace stride::core;

namespace {

int usage() {
  std::cerr << "usage: stride-check FILE.xml [--json] [--plugin-path DIR]... [--no-fork]\n"
               "       stride-check --describe TYPE [FILE.xml] [--plugin-path DIR]...\n"
               "       stride-check --list [FILE.xml] [--plugin-path DIR]...\n"
               "       stride-check --time FILE.xml [--cycles N] [--period S] [--plugin-path DIR]...\n"
               "       stride-check --schema [FILE.xml] [--plugin-path DIR]...\n"
               "       stride-check --schematron [FILE.xml] [--plugin-path DIR]...\n"
               "Validates a Stride hierarchy file and prints its levels, variable blocks and row counts at the\n"
               "robot's initial state; --json prints {\"variables\": n, \"levels\": [...]}; --describe prints the\n"
               "parameters of a term or component type; --list prints every type found; --time runs the first N\n"
               "cycles (default 20, period S = 0.005 s) on the initial state and prints the median and maximum\n"
               "time of each part, level and term; --schema writes the XML Schema of the format with the\n"
               "parameters of every type found, --schematron the rules of each type that XSD cannot express.\n"
               "Plugin libraries are searched in the XML's <plugins path>, --plugin-path, STRIDE_PLUGIN_PATH,\n"
               "then the framework's plugin directory.\n";
  return 2;
}

std::string jsonString(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (c == '\n') o += "\\n";
    else o += c;
  }
  return o + "\"";
}

/// Libraries to describe: those of FILE.xml, or every lib*.so in the search path.
std::vector<std::shared_ptr<Library>> librariesFor(const std::string& file, const std::vector<std::string>& extra) {
  std::vector<std::shared_ptr<Library>> libs{builtinLibrary()};
  if (!file.empty()) {
    const ConfigDocument doc = parseConfigFile(file);
    std::vector<std::string> dirs = doc.plugin_dirs;
    dirs.insert(dirs.end(), extra.begin(), extra.end());
    const auto search = pluginSearchPath(dirs);
    for (const auto& l : doc.libraries) libs.push_back(loadLibrary(l.name, search, doc.base_dir, l.where));
    return libs;
  }
  std::set<std::string> seen;
  for (const auto& dir : pluginSearchPath(extra)) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("lib", 0) != 0 || entry.path().extension() != ".so") continue;
      const std::string lib = name.substr(3, name.size() - 6);
      if (!seen.insert(lib).second) continue;
      try {
        libs.push_back(loadLibrary(entry.path().string(), {}, ""));
      } catch (const PluginError& e) {
        std::cerr << "note: skipped " << entry.path().string() << ": " << e.detail() << "\n";
      }
    }
  }
  return libs;
}

/// What the declaration allows beyond its type: " (>= 0)", " (one of fixed|on_demand)", " (providing X)".
std::string constraints(const ParameterSpec& s) {
  std::string c;
  const bool lo = s.min > -std::numeric_limits<double>::infinity(), hi = s.max < std::numeric_limits<double>::infinity();
  if (lo && hi) c = "in [" + formatParamValue(s.min) + ", " + formatParamValue(s.max) + "]";
  else if (lo) c = ">= " + formatParamValue(s.min);
  else if (hi) c = "<= " + formatParamValue(s.max);
  if (s.infinite) c += std::string(c.empty() ? "" : ", ") + "inf allowed";
  if (s.type == ParamType::Choice) {
    c = "one of ";
    for (std::size_t i = 0; i < s.choices.size(); ++i) c += (i ? "|" : "") + s.choices[i];
  }
  if (s.type == ParamType::Component && !s.interface.empty()) c = "providing " + s.interface;
  if (s.type == ParamType::Component && s.optional) c += ", or none";
  return c.empty() ? c : " (" + c + ")";
}

void describe(const TypeInfo& t, const Library& lib) {
  std::cout << t.name << " (" << toString(t.kind) << ", library " << lib.name();
  if (!lib.path().empty()) std::cout << " at " << lib.path();
  std::cout << ")\n  " << t.doc << "\n";
  if (t.schema.specs().empty()) {
    std::cout << "  no parameters\n";
    return;
  }
  std::cout << "  parameters:\n";
  for (const auto& s : t.schema.specs()) {
    std::string type = toString(s.type);
    if (s.type == ParamType::Vector && s.size >= 0) type.append("[").append(std::to_string(s.size)).append("]");
    std::string def = "required";
    if (!s.required()) {
      const std::string v = formatParamValue(*s.default_value);
      def = "default ";
      def.append(v.empty() ? "(empty)" : v);
    }
    def += def.size() < 22 ? std::string(22 - def.size(), ' ') : std::string("  ");
    // A name as long as its column still gets a space before the type.
    const std::string name = s.name.size() >= 18 ? s.name + " " : s.name;
    std::cout << "    " << std::left << std::setw(18) << name << std::setw(12) << type << std::setw(10)
              << (s.unit.empty() ? "-" : s.unit) << std::setw(6) << (s.live ? "live" : "load") << def << s.doc
              << constraints(s) << "\n";
  }
}

/// --list: every type; --describe TYPE: that type, or an error listing the types (with a hint).
int describeOrList(const std::vector<std::shared_ptr<Library>>& libs, bool list, const std::string& type,
                   bool from_file) {
  std::vector<std::string> available, names;
  for (const auto& lib : libs)
    for (const auto& t : lib->registry().types()) {
      if (list) std::cout << t.name << " (" << toString(t.kind) << ", " << lib->name() << "): " << t.doc << "\n";
      else if (t.name == type) {
        describe(t, *lib);
        return 0;
      }
      available.push_back(t.name + " (" + lib->name() + ")");
      names.push_back(t.name);
    }
  if (list) return 0;
  // Without a file only the default plugin directories are searched; a plugin of the user's own is elsewhere.
  const std::string where = from_file ? "" : " in the default plugin directories (a plugin of your own: give the hierarchy "
                                             "file that loads it, stride-check --describe " + type + " FILE.xml)";
  throw UnknownTypeError({}, "no loaded library provides the type '" + type + "'" + where + didYouMean(type, names), available);
}

/// --time: the first `cycles` cycles on the initial state, the time of each part, level and term.
int timeCycles(const std::string& file, const std::vector<std::string>& extra, int cycles, double period) {
  ControllerOptions options;
  options.plugin_dirs = extra;
  Controller c(file, options);
  const CycleTimes times = runCycles(c, cycles, period);
  std::cout << file << ": " << cycles << " cycles on the initial state, period " << period * 1e3 << " ms\n";
  printCycleTimes(std::cout, times);
  return 0;
}

int check(const std::string& file, bool json, const std::vector<std::string>& extra) {
  ControllerOptions options;
  options.plugin_dirs = extra;
  Controller c(file, options);
  const RobotState state = c.robot() ? c.initialState() : RobotState{};
  c.assemble(state, 0.0);
  const auto levels = c.levels();
  const auto vars = c.variables();
  int n = 0, nmax = 0;
  for (const auto& v : vars) n += v.size, nmax += v.max_size;
  if (json) {
    std::cout << "{\"variables\": " << n << ", \"levels\": [";
    for (std::size_t i = 0; i < levels.size(); ++i) {
      const auto& l = levels[i];
      std::cout << (i ? ", " : "") << "{\"name\": " << jsonString(l.name) << ", \"equalities\": " << l.equalities
                << ", \"inequalities\": " << l.inequalities << ", \"bounds\": " << l.bounds << "}";
    }
    std::cout << "]}\n";
    return 0;
  }
  std::cout << file << ": valid\n";
  if (const RobotInterface* r = c.robot())
    std::cout << "robot: nq " << r->nq() << ", nv " << r->nv() << ", " << r->frameNames().size() << " frames\n";
  std::cout << "components (update order):";
  for (const auto& name : c.componentOrder()) std::cout << " " << name;
  std::cout << "\nvariables: n = " << n << " at the initial state (at most " << nmax << ")\n";
  for (const auto& v : vars)
    std::cout << "  " << std::left << std::setw(20) << v.name << std::right << std::setw(4) << v.size << " / "
              << std::left << std::setw(4) << v.max_size << " columns " << v.offset << ".." << v.offset + v.size - 1
              << "   (declared by " << v.owner << ")\n";
  std::cout << "levels (highest priority first):\n";
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const auto& l = levels[i];
    std::cout << "  " << i << " " << std::left << std::setw(18) << l.name;
    if (l.bounds > 0 || (l.equalities == 0 && l.inequalities == 0 && !l.terms.empty() && l.terms[0].bounds))
      std::cout << "simple bounds " << l.bounds;
    else
      std::cout << "equalities " << l.equalities << ", inequalities " << l.inequalities;
    if (l.weight != 1.0) std::cout << ", weight " << l.weight;
    std::cout << "\n";
    for (const auto& t : l.terms) {
      std::cout << "      " << std::left << std::setw(20) << t.name << std::setw(24) << t.type << std::right
                << std::setw(4) << t.rows << " " << (t.bounds ? "bounds" : "rows  ") << " (max " << t.max_rows << ")";
      if (t.weight != 1.0) std::cout << "  weight " << t.weight;
      if (!t.active) std::cout << "  inactive";
      std::cout << "\n";
    }
  }
  return 0;
}

}  // namespace

int run(const std::vector<std::string>& args);

/// Runs the check in a child process and reports a crash of the child (usually a plugin's fault).
int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  bool fork_child = true;
  for (auto it = args.begin(); it != args.end();)
    if (*it == "--no-fork") fork_child = false, it = args.erase(it);
    else ++it;
  if (!fork_child) return run(args);
  std::cout.flush();
  const pid_t pid = ::fork();
  if (pid < 0) return run(args);
  if (pid == 0) {
    const int rc = run(args);
    std::cout.flush();
    std::cerr.flush();
    std::_Exit(rc);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    std::cerr << "stride-check: the check crashed with signal " << sig << " (" << ::strsignal(sig)
              << ") while loading or assembling; a plugin library (its registration, a constructor or a hook) "
                 "is the likely cause: run with --no-fork under a debugger to see where\n";
    return 1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

int run(const std::vector<std::string>& args) {
  std::string file, describe_type;
  bool json = false, list = false, want_describe = false, time = false, schema = false, schematron = false;
  int cycles = 20;
  double period = 0.005;
  std::vector<std::string> extra;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--json") json = true;
    else if (a == "--list") list = true;
    else if (a == "--time") time = true;
    else if (a == "--schema") schema = true;
    else if (a == "--schematron") schematron = true;
    else if (a == "--cycles" || a == "--period") {
      if (++i >= args.size()) return usage();
      char* end = nullptr;
      const double v = std::strtod(args[i].c_str(), &end);
      if (*end != '\0' || !(v > 0) || (a == "--cycles" && (v != static_cast<int>(v) || v > 1e6))) {
        std::cerr << "stride-check: " << a << " needs a positive " << (a == "--cycles" ? "integer" : "number") << "\n";
        return usage();
      }
      if (a == "--cycles") cycles = static_cast<int>(v);
      else period = v;
    }
    else if (a == "--describe") {
      if (++i >= args.size()) return usage();
      describe_type = args[i];
      want_describe = true;
    } else if (a == "--plugin-path") {
      if (++i >= args.size()) return usage();
      extra.push_back(args[i]);
    } else if (a == "-h" || a == "--help") {
      usage();
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "stride-check: unknown option " << a << "\n";
      return usage();
    } else if (file.empty()) {
      file = a;
    } else {
      return usage();
    }
  }
  try {
    if (want_describe + list + time + schema + schematron > 1) {
      std::cerr << "stride-check: give one of --describe, --list, --time, --schema, --schematron\n";
      return usage();
    }
    if (schema) {
      std::cout << hierarchySchema(librariesFor(file, extra));
      return 0;
    }
    if (schematron) {
      std::cout << hierarchySchematron(librariesFor(file, extra));
      return 0;
    }
    if (want_describe || list) return describeOrList(librariesFor(file, extra), list, describe_type, !file.empty());
    if (file.empty()) return usage();
    if (time) return timeCycles(file, extra, cycles, period);
    return check(file, json, extra);
  } catch (const Error& e) {
    std::cerr << "stride-check: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "stride-check: error: " << e.what() << "\n";
    return 1;
  }
}
