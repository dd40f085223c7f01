/// \file
/// The hierarchy file, parsed (structure only; values are checked against the plugin schemas when the
/// Controller is built). The format is documented in docs/hierarchy-xml.md.
#pragma once

#include <stride/core/errors.hpp>

#include <optional>
#include <string>
#include <vector>

namespace stride::core {

/// A parameter value as written (attribute or `<param>` element), not yet converted.
struct ParamEntry {
  std::string name;
  std::string text;
  Location where;
};

/// A `<robot>`, `<component>` or `<term>` element.
struct ObjectDecl {
  std::string name;
  std::string type;
  std::string library;  ///< optional: which library provides the type
  std::vector<ParamEntry> params;
  double weight = 1.0;  ///< terms only
  bool active = true;   ///< terms only
  Location where;
};

/// A `<level>` element.
struct LevelDecl {
  std::string name;
  double weight = 1.0;
  std::vector<ObjectDecl> terms;
  Location where;
};

/// A `<library>` element.
struct LibraryDecl {
  std::string name;  ///< library name (file lib<name>.so) or path
  Location where;
};

/// `<solver>`: settings of the HQP solver.
struct SolverDecl {
  int max_iterations = 200;
  double time_budget = 0.0;        ///< s, 0 = none
  std::string budget_clock = "wall";  ///< "wall" or "thread" (the solving thread's CPU time)
  std::string warm_start = "path";    ///< "path" (hqp::SolverSettings::parametric_start) or "plain"
  std::vector<double> regularization;  ///< per general level, empty = none
  std::optional<double> rank_tolerance;  ///< the levels' QR rank threshold (hqp::SolverSettings::rank_tolerance); none: its default
  Location where;
};

/// `<latency>`: how many control periods after the state was measured its command reaches the robot. The
/// controller predicts the state that far ahead with its own last commands (Controller::update).
struct LatencyDecl {
  static constexpr int max_periods = 8;
  int periods = 0;  ///< 0 = the command acts at once; at most max_periods
  Location where;
};

/// `<failure>`: what the controller does when the solver fails or hits its cap (see controller.hpp).
struct FailureDecl {
  std::string policy = "last";     ///< "last" or "safe"
  int critical_levels = 1;         ///< levels that must be satisfied to keep the solver's point
  double tolerance = 1e-6;         ///< on ‖v_k‖² of those levels
  double cycle_budget = 0.0;       ///< s, 0 = none: a cycle that takes longer is marked over budget
  Location where;
};

/// A file an `<include>` read: where (absolute, symbolic links resolved) and its text as read.
struct IncludedFile {
  std::string path;
  std::string text;
};

/// The whole configuration after includes and overrides.
struct ConfigDocument {
  std::string file;                       ///< the top file
  std::vector<std::string> plugin_dirs;   ///< absolute, from `<plugins path>` of every file, in order
  std::string base_dir;                   ///< directory of the top file (for relative library files)
  std::vector<LibraryDecl> libraries;
  bool has_robot = false;
  ObjectDecl robot;
  std::vector<ObjectDecl> components;
  std::vector<LevelDecl> levels;
  SolverDecl solver;
  FailureDecl failure;
  LatencyDecl latency;
  std::vector<IncludedFile> included;     ///< every file an `<include>` read, in the order read
};

/// Reads a hierarchy file, its includes, and applies its overrides. Throws ConfigError with file:line and
/// element path for every structural problem (syntax, unknown element or attribute, missing attribute,
/// duplicate names, empty level, include errors, override of an unknown name).
ConfigDocument parseConfigFile(const std::string& path);
/// Same, from a string (`file` is used in messages and to resolve relative paths). An include of a file
/// in `texts` (IncludedFile::path, any spelling of it) is read from there instead: a document read again
/// as it was (a recorded session's hierarchy, ConfigDocument::included), whatever the files hold now.
ConfigDocument parseConfigString(const std::string& xml, const std::string& file,
                                 const std::vector<IncludedFile>& texts = {});

}  // namespace stride::core
