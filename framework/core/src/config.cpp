#include <stride/core/config.hpp>
#include <stride/core/suggest.hpp>

#include <tinyxml2.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace stride::core {
namespace {

using tinyxml2::XMLElement;

/// Parsing state of one file.
struct FileCtx {
  std::string file;  // as given / resolved
  fs::path dir;      // its directory
};

Location at(const FileCtx& f, const XMLElement* e, const std::string& path) {
  return Location{f.file, e ? e->GetLineNum() : 0, path};
}

[[noreturn]] void fail(ConfigErrorKind k, const FileCtx& f, const XMLElement* e, const std::string& path,
                       const std::string& msg) {
  throw ConfigError(k, at(f, e, path), msg);
}

std::string childPath(const std::string& parent, const XMLElement* e) {
  std::string p = parent + "/" + e->Name();
  if (const char* n = e->Attribute("name")) p += std::string("[") + n + "]";
  return p;
}

void checkAttributes(const FileCtx& f, const XMLElement* e, const std::string& path,
                     std::initializer_list<const char*> allowed) {
  for (const auto* a = e->FirstAttribute(); a; a = a->Next()) {
    bool ok = false;
    for (const char* x : allowed) ok = ok || std::string(a->Name()) == x;
    if (!ok) {
      std::string list;
      for (const char* x : allowed) list += (list.empty() ? "" : ", ") + std::string(x);
      fail(ConfigErrorKind::UnknownElement, f, e, path,
           "attribute '" + std::string(a->Name()) + "' is not allowed on <" + e->Name() + ">; expected: " +
               (list.empty() ? "(none)" : list));
    }
  }
}

std::string required(const FileCtx& f, const XMLElement* e, const std::string& path, const char* attr) {
  const char* v = e->Attribute(attr);
  if (!v || !*v)
    fail(ConfigErrorKind::MissingValue, f, e, path,
         "<" + std::string(e->Name()) + "> needs the attribute " + attr + "=\"...\"");
  return v;
}

double realAttr(const FileCtx& f, const XMLElement* e, const std::string& path, const char* attr, double def) {
  const char* v = e->Attribute(attr);
  if (!v) return def;
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(v, &end);
  if (!*v || *end != '\0' || errno == ERANGE)
    fail(ConfigErrorKind::WrongType, f, e, path, "attribute " + std::string(attr) + ": expected a real number, got '" + v + "'");
  return d;
}

int intAttr(const FileCtx& f, const XMLElement* e, const std::string& path, const char* attr, int def) {
  const char* v = e->Attribute(attr);
  if (!v) return def;
  char* end = nullptr;
  const long l = std::strtol(v, &end, 10);
  if (!*v || *end != '\0' || l < -2147483647L || l > 2147483647L)
    fail(ConfigErrorKind::WrongType, f, e, path, "attribute " + std::string(attr) + ": expected an integer, got '" + v + "'");
  return static_cast<int>(l);
}

bool boolAttr(const FileCtx& f, const XMLElement* e, const std::string& path, const char* attr, bool def) {
  const char* v = e->Attribute(attr);
  if (!v) return def;
  const std::string s = v;
  if (s == "true" || s == "1") return true;
  if (s == "false" || s == "0") return false;
  fail(ConfigErrorKind::WrongType, f, e, path, "attribute " + std::string(attr) + ": expected true or false, got '" + s + "'");
}

void positiveWeight(const FileCtx& f, const XMLElement* e, const std::string& path, double w) {
  if (!(w > 0.0))
    fail(ConfigErrorKind::InvalidValue, f, e, path, "weight must be > 0, got " + std::to_string(w));
}

/// Parameters of an object element: attributes other than `reserved`, and <param> children.
void readParams(const FileCtx& f, const XMLElement* e, const std::string& path,
                std::initializer_list<const char*> reserved, std::vector<ParamEntry>& out) {
  auto add = [&](ParamEntry p, const XMLElement* where) {
    for (const auto& q : out)
      if (q.name == p.name)
        fail(ConfigErrorKind::DuplicateName, f, where, p.where.path,
             "parameter '" + p.name + "' is given twice (also at line " + std::to_string(q.where.line) + ")");
    out.push_back(std::move(p));
  };
  for (const auto* a = e->FirstAttribute(); a; a = a->Next()) {
    bool is_reserved = false;
    for (const char* r : reserved) is_reserved = is_reserved || std::string(a->Name()) == r;
    if (is_reserved) continue;
    add(ParamEntry{a->Name(), a->Value(), at(f, e, path + "/@" + a->Name())}, e);
  }
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string cpath = childPath(path, c);
    if (std::string(c->Name()) != "param")
      fail(ConfigErrorKind::UnknownElement, f, c, cpath,
           "<" + std::string(c->Name()) + "> is not allowed inside <" + e->Name() + ">; expected <param name=\"...\">");
    checkAttributes(f, c, cpath, {"name", "value"});
    const std::string name = required(f, c, cpath, "name");
    const char* value = c->Attribute("value");
    const char* text = c->GetText();
    if (value && text)
      fail(ConfigErrorKind::DuplicateName, f, c, cpath, "give the value either as value=\"...\" or as text, not both");
    if (!value && !text)
      fail(ConfigErrorKind::MissingValue, f, c, cpath, "<param name=\"" + name + "\"> has no value");
    add(ParamEntry{name, value ? value : text, at(f, c, cpath)}, c);
  }
}

ObjectDecl readObject(const FileCtx& f, const XMLElement* e, const std::string& path, bool is_term) {
  ObjectDecl d;
  d.where = at(f, e, path);
  d.type = required(f, e, path, "type");
  const char* name = e->Attribute("name");
  d.name = name && *name ? name : (is_term ? d.type : "");
  if (d.name.empty()) fail(ConfigErrorKind::MissingValue, f, e, path, "<component> needs the attribute name=\"...\"");
  if (const char* lib = e->Attribute("library")) d.library = lib;
  if (is_term) {
    d.weight = realAttr(f, e, path, "weight", 1.0);
    positiveWeight(f, e, path, d.weight);
    d.active = boolAttr(f, e, path, "active", true);
    readParams(f, e, path, {"name", "type", "library", "weight", "active"}, d.params);
  } else {
    readParams(f, e, path, {"name", "type", "library"}, d.params);
  }
  return d;
}

/// How a file is named in the include stack and in ConfigDocument::included: absolute, links resolved.
std::string fileKey(const std::string& file) {
  std::error_code ec;
  const fs::path canon = fs::weakly_canonical(fs::path(file), ec);
  return ec ? file : canon.string();
}

class Parser {
 public:
  ConfigDocument doc;

  void parseFile(const std::string& file, const Location& included_from) {
    const std::string key = fileKey(file);
    if (std::find(stack_.begin(), stack_.end(), key) != stack_.end())
      throw ConfigError(ConfigErrorKind::Include, included_from, "'" + file + "' includes itself (include cycle)");
    std::string text;
    if (const IncludedFile* given = givenText(key, included_from)) {
      text = given->text;
    } else {
      std::ifstream in(file);
      if (!in) {
        if (included_from.empty())
          throw ConfigError(ConfigErrorKind::Include, Location{file, 0, ""}, "cannot read the file");
        throw ConfigError(ConfigErrorKind::Include, included_from, "cannot read include file '" + file + "'");
      }
      std::stringstream ss;
      ss << in.rdbuf();
      text = ss.str();
    }
    if (!included_from.empty()) doc.included.push_back({key, text});
    stack_.push_back(key);
    parseText(text, file);
    stack_.pop_back();
  }

  /// Where includes are read from instead of their files (parseConfigString), named by fileKey.
  std::vector<IncludedFile> texts;

  void parseText(const std::string& text, const std::string& file) {
    FileCtx f{file, fs::path(file).parent_path()};
    if (f.dir.empty()) f.dir = ".";
    tinyxml2::XMLDocument xml;
    if (xml.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
      throw ConfigError(ConfigErrorKind::Syntax, Location{file, xml.ErrorLineNum(), ""},
                        std::string(xml.ErrorName()) + ": " + (xml.ErrorStr() ? xml.ErrorStr() : ""));
    const XMLElement* root = xml.RootElement();
    if (!root || std::string(root->Name()) != "stride")
      fail(ConfigErrorKind::UnknownElement, f, root, root ? std::string("/") + root->Name() : "/",
           "the root element must be <stride>");
    checkAttributes(f, root, "/stride", {"version"});
    if (const char* v = root->Attribute("version"); v && std::string(v) != "1")
      fail(ConfigErrorKind::InvalidValue, f, root, "/stride", std::string("version \"") + v + "\" is not supported; expected \"1\"");

    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string name = e->Name();
      const std::string path = childPath("/stride", e);
      if (name == "include") {
        checkAttributes(f, e, path, {"file"});
        fs::path inc = required(f, e, path, "file");
        if (inc.is_relative()) inc = f.dir / inc;
        parseFile(inc.lexically_normal().string(), at(f, e, path));
      } else if (name == "plugins") {
        readPlugins(f, e, path);
      } else if (name == "robot") {
        if (doc.has_robot)
          fail(ConfigErrorKind::DuplicateName, f, e, path, "a second <robot>; the first is at " + doc.robot.where.str());
        ObjectDecl r;
        r.where = at(f, e, path);
        r.name = e->Attribute("name") ? e->Attribute("name") : "robot";
        r.type = e->Attribute("type") ? e->Attribute("type") : "robot_model";
        if (const char* lib = e->Attribute("library")) r.library = lib;
        readParams(f, e, path, {"name", "type", "library"}, r.params);
        doc.robot = std::move(r);
        doc.has_robot = true;
      } else if (name == "components") {
        checkAttributes(f, e, path, {});
        for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
          const std::string cpath = childPath(path, c);
          if (std::string(c->Name()) != "component")
            fail(ConfigErrorKind::UnknownElement, f, c, cpath, "expected <component name=\"...\" type=\"...\">");
          doc.components.push_back(readObject(f, c, cpath, false));
        }
      } else if (name == "hierarchy") {
        readHierarchy(f, e, path);
      } else if (name == "solver") {
        checkAttributes(f, e, path, {"max_iterations", "time_budget", "budget_clock", "warm_start", "regularization",
                                           "rank_tolerance"});
        doc.solver.where = at(f, e, path);
        doc.solver.max_iterations = intAttr(f, e, path, "max_iterations", doc.solver.max_iterations);
        if (doc.solver.max_iterations < 1)
          fail(ConfigErrorKind::InvalidValue, f, e, path, "max_iterations must be >= 1");
        doc.solver.time_budget = realAttr(f, e, path, "time_budget", doc.solver.time_budget);
        if (doc.solver.time_budget < 0) fail(ConfigErrorKind::InvalidValue, f, e, path, "time_budget must be >= 0 (s)");
        if (e->Attribute("rank_tolerance")) {
          const double t = realAttr(f, e, path, "rank_tolerance", 0.0);
          if (!(t > 0.0 && t < 1.0)) fail(ConfigErrorKind::InvalidValue, f, e, path, "rank_tolerance must be in (0, 1)");
          doc.solver.rank_tolerance = t;
        }
        if (const char* c = e->Attribute("budget_clock")) {
          doc.solver.budget_clock = c;
          if (doc.solver.budget_clock != "wall" && doc.solver.budget_clock != "thread")
            fail(ConfigErrorKind::InvalidValue, f, e, path,
                 "budget_clock must be \"wall\" or \"thread\", got \"" + doc.solver.budget_clock + "\"");
        }
        if (const char* c = e->Attribute("warm_start")) {
          doc.solver.warm_start = c;
          if (doc.solver.warm_start != "path" && doc.solver.warm_start != "plain")
            fail(ConfigErrorKind::InvalidValue, f, e, path,
                 "warm_start must be \"path\" or \"plain\", got \"" + doc.solver.warm_start + "\"");
        }
        if (const char* r = e->Attribute("regularization")) {
          doc.solver.regularization.clear();
          std::stringstream s(r);
          std::string item;
          while (s >> item) {
            char* end = nullptr;
            const double d = std::strtod(item.c_str(), &end);
            if (*end != '\0' || d < 0)
              fail(ConfigErrorKind::WrongType, f, e, path, "regularization: expected non-negative numbers, one per level, got '" + item + "'");
            doc.solver.regularization.push_back(d);
          }
        }
      } else if (name == "failure") {
        checkAttributes(f, e, path, {"policy", "critical_levels", "tolerance", "cycle_budget"});
        doc.failure.where = at(f, e, path);
        if (const char* p = e->Attribute("policy")) {
          const std::string s = p;
          if (s != "last" && s != "safe")
            fail(ConfigErrorKind::InvalidValue, f, e, path, "policy must be \"last\" or \"safe\", got \"" + s + "\"");
          doc.failure.policy = s;
        }
        doc.failure.critical_levels = intAttr(f, e, path, "critical_levels", doc.failure.critical_levels);
        doc.failure.tolerance = realAttr(f, e, path, "tolerance", doc.failure.tolerance);
        if (doc.failure.critical_levels < 0 || doc.failure.tolerance < 0)
          fail(ConfigErrorKind::InvalidValue, f, e, path, "critical_levels and tolerance must be >= 0");
        doc.failure.cycle_budget = realAttr(f, e, path, "cycle_budget", doc.failure.cycle_budget);
        if (!(doc.failure.cycle_budget >= 0) || !std::isfinite(doc.failure.cycle_budget))
          fail(ConfigErrorKind::InvalidValue, f, e, path, "cycle_budget must be a finite time >= 0 (s; 0 = none)");
      } else if (name == "latency") {
        checkAttributes(f, e, path, {"periods"});
        doc.latency.where = at(f, e, path);
        doc.latency.periods = intAttr(f, e, path, "periods", doc.latency.periods);
        if (doc.latency.periods < 0 || doc.latency.periods > LatencyDecl::max_periods)
          fail(ConfigErrorKind::InvalidValue, f, e, path,
               "periods must be between 0 and " + std::to_string(LatencyDecl::max_periods) + " (control periods)");
      } else if (name == "override") {
        applyOverride(f, e, path);
      } else if (name == "level") {
        insertLevel(f, e, path);
      } else if (name == "extend") {
        extendLevel(f, e);
      } else {
        fail(ConfigErrorKind::UnknownElement, f, e, path,
             "<" + name + "> is not a Stride element; expected one of <include>, <plugins>, <robot>, <components>, "
             "<hierarchy>, <solver>, <failure>, <latency>, <override>, <level>, <extend>");
      }
    }
  }

 private:
  std::vector<std::string> stack_;

  const IncludedFile* givenText(const std::string& key, const Location& included_from) const {
    if (included_from.empty()) return nullptr;
    for (const IncludedFile& f : texts)
      if (f.path == key) return &f;
    return nullptr;
  }
  bool has_hierarchy_ = false;
  Location hierarchy_where_;

  void readPlugins(const FileCtx& f, const XMLElement* e, const std::string& path) {
    checkAttributes(f, e, path, {"path"});
    if (const char* p = e->Attribute("path")) {
      std::string cur;
      const std::string s = p;
      for (std::size_t i = 0; i <= s.size(); ++i) {
        if (i == s.size() || s[i] == ':') {
          if (!cur.empty()) {
            fs::path d = cur;
            if (d.is_relative()) d = f.dir / d;
            doc.plugin_dirs.push_back(d.lexically_normal().string());
          }
          cur.clear();
        } else {
          cur += s[i];
        }
      }
    }
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string cpath = childPath(path, c);
      if (std::string(c->Name()) != "library")
        fail(ConfigErrorKind::UnknownElement, f, c, cpath, "expected <library name=\"...\"/> or <library file=\"...\"/>");
      checkAttributes(f, c, cpath, {"name", "file"});
      const char* n = c->Attribute("name");
      const char* file = c->Attribute("file");
      if ((n != nullptr) == (file != nullptr))
        fail(ConfigErrorKind::MissingValue, f, c, cpath, "<library> needs exactly one of name=\"...\" or file=\"...\"");
      LibraryDecl l;
      l.where = at(f, c, cpath);
      if (file) {
        fs::path p = file;
        if (p.is_relative()) p = f.dir / p;
        l.name = p.lexically_normal().string();
      } else {
        l.name = n;
      }
      for (const auto& other : doc.libraries)
        if (other.name == l.name)
          fail(ConfigErrorKind::DuplicateName, f, c, cpath, "library '" + l.name + "' is listed twice (also at " + other.where.str() + ")");
      doc.libraries.push_back(std::move(l));
    }
  }

  void readHierarchy(const FileCtx& f, const XMLElement* e, const std::string& path) {
    if (has_hierarchy_)
      fail(ConfigErrorKind::DuplicateName, f, e, path,
           "a second <hierarchy>; the first is at " + hierarchy_where_.str() +
               " (change an included hierarchy with <override>, add to it with <level before|after=\"...\"> and "
               "<extend level=\"...\">)");
    has_hierarchy_ = true;
    hierarchy_where_ = at(f, e, path);
    checkAttributes(f, e, path, {});
    for (const XMLElement* l = e->FirstChildElement(); l; l = l->NextSiblingElement()) {
      const std::string lpath = childPath(path, l);
      if (std::string(l->Name()) != "level")
        fail(ConfigErrorKind::UnknownElement, f, l, lpath, "expected <level name=\"...\">");
      checkAttributes(f, l, lpath, {"name", "weight"});
      doc.levels.push_back(readLevel(f, l, lpath));
    }
    if (doc.levels.empty()) fail(ConfigErrorKind::EmptyLevel, f, e, path, "<hierarchy> has no <level>");
  }

  /// A `<level>` with its terms (its attributes are checked by the caller); its name must be new.
  LevelDecl readLevel(const FileCtx& f, const XMLElement* l, const std::string& lpath) {
    LevelDecl level;
    level.where = at(f, l, lpath);
    level.name = required(f, l, lpath, "name");
    level.weight = realAttr(f, l, lpath, "weight", 1.0);
    positiveWeight(f, l, lpath, level.weight);
    for (const auto& other : doc.levels)
      if (other.name == level.name)
        fail(ConfigErrorKind::DuplicateName, f, l, lpath, "level '" + level.name + "' is defined twice (also at " + other.where.str() + ")");
    readTerms(f, l, lpath, level.terms);
    if (level.terms.empty())
      fail(ConfigErrorKind::EmptyLevel, f, l, lpath, "level '" + level.name + "' has no <term>; a level needs at least one");
    return level;
  }

  /// The `<term>` children of `e`, appended to `terms`; any other child is an error.
  void readTerms(const FileCtx& f, const XMLElement* e, const std::string& path, std::vector<ObjectDecl>& terms) {
    for (const XMLElement* t = e->FirstChildElement(); t; t = t->NextSiblingElement()) {
      const std::string tpath = childPath(path, t);
      if (std::string(t->Name()) != "term")
        fail(ConfigErrorKind::UnknownElement, f, t, tpath,
             "<" + std::string(t->Name()) + "> is not allowed inside <" + e->Name() + ">; expected <term name=\"...\" type=\"...\">");
      terms.push_back(readObject(f, t, tpath, true));
    }
  }

  /// The index of the level called `name` defined above `e` (an error listing the levels if none).
  std::size_t levelIndex(const FileCtx& f, const XMLElement* e, const std::string& path, const std::string& name,
                         const std::string& purpose) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < doc.levels.size(); ++i) {
      if (doc.levels[i].name == name) return i;
      names.push_back(doc.levels[i].name);
    }
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    fail(ConfigErrorKind::UnknownName, f, e, path,
         "no level named '" + name + "' " + purpose + " (levels are those defined above, including included files); levels: " +
             (list.empty() ? "(none)" : list) + didYouMean(name, names));
  }

  /// `<level name before|after>` outside `<hierarchy>`: a new level placed next to a level defined above.
  void insertLevel(const FileCtx& f, const XMLElement* e, const std::string& path) {
    checkAttributes(f, e, path, {"name", "weight", "before", "after"});
    const char* before = e->Attribute("before");
    const char* after = e->Attribute("after");
    if ((before != nullptr) == (after != nullptr))
      fail(ConfigErrorKind::MissingValue, f, e, path,
           "a <level> outside <hierarchy> adds a level to the hierarchy defined above (an include): it needs exactly one "
           "of before=\"LEVEL\" or after=\"LEVEL\"");
    const std::string anchor = before ? before : after;
    const std::size_t i = levelIndex(f, e, path, anchor, std::string("to put this level ") + (before ? "before" : "after"));
    LevelDecl level = readLevel(f, e, path);
    doc.levels.insert(doc.levels.begin() + static_cast<std::ptrdiff_t>(before ? i : i + 1), std::move(level));
  }

  /// `<extend level="...">`: terms added at the end of a level defined above.
  void extendLevel(const FileCtx& f, const XMLElement* e) {
    const char* level_name = e->Attribute("level");
    const std::string path = std::string("/stride/extend") + (level_name ? std::string("[") + level_name + "]" : "");
    checkAttributes(f, e, path, {"level"});
    const std::string name = required(f, e, path, "level");
    LevelDecl& level = doc.levels[levelIndex(f, e, path, name, "to extend")];
    const std::size_t before = level.terms.size();
    readTerms(f, e, path, level.terms);
    if (level.terms.size() == before)
      fail(ConfigErrorKind::EmptyLevel, f, e, path, "<extend level=\"" + name + "\"> has no <term>; it adds the terms it holds");
  }

  void applyOverride(const FileCtx& f, const XMLElement* e, const std::string& path) {
    const char* level_name = e->Attribute("level");
    if (level_name) {
      checkAttributes(f, e, path, {"level", "weight"});
      if (const XMLElement* c = e->FirstChildElement())
        fail(ConfigErrorKind::UnknownElement, f, c, childPath(path, c),
             std::string("<override level> takes only a weight attribute, found the element <") + c->Name() +
                 ">; add terms with <extend level=\"...\">, levels with <level name=\"...\" before|after=\"...\">");
      LevelDecl& l = doc.levels[levelIndex(f, e, path, level_name, "to override")];
      l.weight = realAttr(f, e, path, "weight", l.weight);
      positiveWeight(f, e, path, l.weight);
      return;
    }
    const std::string name = required(f, e, path, "name");
    ObjectDecl* target = nullptr;
    bool is_term = false;
    std::vector<std::string> defined;
    if (doc.has_robot) {
      defined.push_back(doc.robot.name);
      if (doc.robot.name == name) target = &doc.robot;
    }
    for (auto& c : doc.components) {
      defined.push_back(c.name);
      if (c.name == name) target = &c;
    }
    for (auto& l : doc.levels)
      for (auto& t : l.terms) {
        defined.push_back(t.name);
        if (t.name == name) target = &t, is_term = true;
      }
    if (!target) {
      std::string names;
      for (const auto& n : defined) names += (names.empty() ? "" : ", ") + n;
      fail(ConfigErrorKind::UnknownName, f, e, path,
           "no term or component named '" + name + "' to override (overrides apply to what is defined above them, "
           "including included files); defined: " + (names.empty() ? "(none)" : names) + didYouMean(name, defined));
    }
    if (is_term) {
      target->weight = realAttr(f, e, path, "weight", target->weight);
      positiveWeight(f, e, path, target->weight);
      target->active = boolAttr(f, e, path, "active", target->active);
    } else if (e->Attribute("weight") || e->Attribute("active")) {
      fail(ConfigErrorKind::UnknownElement, f, e, path, "weight and active apply to terms; '" + name + "' is a component");
    }
    std::vector<ParamEntry> params;
    readParams(f, e, path, {"name", "weight", "active"}, params);
    ObjectDecl tmp;
    tmp.params = std::move(params);
    for (auto& p : tmp.params) {
      bool replaced = false;
      for (auto& q : target->params)
        if (q.name == p.name) q = p, replaced = true;
      if (!replaced) target->params.push_back(p);
    }
  }
};

void checkUniqueObjectNames(const ConfigDocument& doc) {
  std::vector<const ObjectDecl*> all;
  if (doc.has_robot) all.push_back(&doc.robot);
  for (const auto& c : doc.components) all.push_back(&c);
  for (const auto& l : doc.levels)
    for (const auto& t : l.terms) all.push_back(&t);
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (all[i]->name == all[j]->name)
        throw ConfigError(ConfigErrorKind::DuplicateName, all[i]->where,
                          "the name '" + all[i]->name + "' is already used at " + all[j]->where.str() +
                              " (terms and components share one namespace; give this one a name=\"...\")");
}

}  // namespace

ConfigDocument parseConfigFile(const std::string& path) {
  Parser p;
  p.doc.file = path;
  p.doc.base_dir = fs::path(path).parent_path().string();
  p.parseFile(path, {});
  if (p.doc.levels.empty())
    throw ConfigError(ConfigErrorKind::MissingValue, Location{path, 0, "/stride"}, "no <hierarchy> (in the file or its includes)");
  checkUniqueObjectNames(p.doc);
  return std::move(p.doc);
}

ConfigDocument parseConfigString(const std::string& xml, const std::string& file, const std::vector<IncludedFile>& texts) {
  Parser p;
  for (const IncludedFile& t : texts) p.texts.push_back({fileKey(t.path), t.text});
  p.doc.file = file;
  p.doc.base_dir = fs::path(file).parent_path().string();
  p.parseText(xml, file);
  if (p.doc.levels.empty())
    throw ConfigError(ConfigErrorKind::MissingValue, Location{file, 0, "/stride"}, "no <hierarchy> (in the file or its includes)");
  checkUniqueObjectNames(p.doc);
  return std::move(p.doc);
}

}  // namespace stride::core
