// Loading and validation of a hierarchy: libraries, types, parameters, component order, construction.
#include "controller_impl.hpp"

#include <stride/core/suggest.hpp>

#include <spdlog/spdlog.h>

#include <cxxabi.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>

namespace stride::core {
namespace {

std::string demangle(const std::type_info& t) {
  int status = 0;
  char* s = abi::__cxa_demangle(t.name(), nullptr, nullptr, &status);
  std::string out = status == 0 && s ? s : t.name();
  std::free(s);
  return out;
}

std::vector<std::string> specNames(const ParameterSchema& schema) {
  std::vector<std::string> names;
  for (const auto& s : schema.specs()) names.push_back(s.name);
  return names;
}

Location paramLocation(const Slot& slot, std::string_view name) {
  for (const auto& p : slot.decl.params)
    if (p.name == name) return p.where;
  Location l = slot.decl.where;
  return l;
}

/// A Path parameter's value: absolute, relative to the directory of the file that wrote it, and existing
/// (an empty value means "none" and stays empty).
std::string resolvePath(const ParameterSpec& spec, const std::string& text, const Location& where) {
  if (text.empty()) return text;
  std::filesystem::path p(text);
  if (p.is_relative() && !where.file.empty()) p = std::filesystem::path(where.file).parent_path() / p;
  std::error_code ec;
  std::filesystem::path abs = std::filesystem::weakly_canonical(std::filesystem::absolute(p, ec), ec);
  if (ec || !std::filesystem::exists(abs))
    throw ConfigError(ConfigErrorKind::InvalidValue, where,
                      "parameter " + spec.describe() + ": the file '" + text + "' does not exist (looked for " +
                          (abs.empty() ? p.string() : abs.string()) + ")");
  return abs.string();
}

/// The SetupContext given to one object's constructor.
class SetupContextImpl final : public SetupContext {
 public:
  SetupContextImpl(Controller::Impl& impl, Slot& slot, bool is_term) : impl_(impl), slot_(slot), is_term_(is_term) {}

  const std::string& name() const override { return slot_.decl.name; }
  const std::string& typeName() const override { return slot_.decl.type; }
  const Location& where() const override { return slot_.decl.where; }

  VariableHandle declareVariable(std::string name, int max_size, int initial_size) override {
    try {
      const int id = impl_.vars.declare(name, slot_.decl.name, max_size, initial_size);
      impl_.var_owner.push_back(&slot_);
      return VariableHandle(&impl_.vars, id);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(ConfigErrorKind::DuplicateName, slot_.decl.where, e.what());
    }
  }

  VariableRef variable(std::string_view name) override {
    const int id = impl_.vars.find(std::string(name));
    if (id < 0)
      throw ConfigError(ConfigErrorKind::UnknownVariable, slot_.decl.where,
                        std::string(toString(slot_.type->kind)) + " '" + slot_.decl.name + "' (type " + slot_.decl.type +
                            ") uses the variable block '" + std::string(name) +
                            "', which no component declares; declared blocks: " + impl_.vars.names());
    return VariableRef(&impl_.vars, id);
  }

  void declareRows(int max_rows) override { declareShape(max_rows, false); }
  void declareBounds(int max_bounds) override { declareShape(max_bounds, true); }

  SignalHandle declareSignal(std::string name, int size, std::string unit) override {
    return addSignal(std::move(name), size, std::move(unit), false);
  }
  SignalHandle declareOutput(std::string name, int size, std::string unit) override {
    return addSignal(std::move(name), size, std::move(unit), true);
  }

  [[noreturn]] void fail(const std::string& message) const override {
    throw ConfigError(ConfigErrorKind::InvalidValue, slot_.decl.where,
                      std::string(toString(slot_.type->kind)) + " '" + slot_.decl.name + "' (type " + slot_.decl.type +
                          "): " + message);
  }

 protected:
  const ParamValue* paramValueAt(int index) override {
    checkIndex(index);
    return &slot_.params.at(index);
  }

  std::logic_error paramTypeMismatch(int index, const std::type_info& requested) override {
    const ParameterSpec& spec = specAt(index);
    return std::logic_error("type '" + slot_.decl.type + "' reads parameter '" + spec.name + "' as " +
                            demangle(requested) + ", but declares it as " + toString(spec.type));
  }

  Component& componentAt(int index) override {
    checkIndex(index);
    const ParameterSpec& spec = specAt(index);
    if (spec.type != ParamType::Component)
      throw std::logic_error("type '" + slot_.decl.type + "' looks up a component through '" + spec.name +
                             "', which is not a component-type parameter of its schema");
    const std::string& target = std::get<std::string>(slot_.params.at(index));
    for (const auto& c : impl_.components)
      if (c->decl.name == target && c->built) return *c->component;
    // Only reachable for a term (components are built after their dependencies, checked before).
    throw ConfigError(ConfigErrorKind::UnknownComponent, paramLocation(slot_, spec.name),
                      "parameter '" + spec.name + "' names the component '" + target +
                          "', which is not declared; components: " + componentNames());
  }

  ConfigError wrongComponentType(int index, const Component& found, const std::type_info& requested) override {
    const ParameterSpec& spec = specAt(index);
    const std::string& target = std::get<std::string>(slot_.params.at(index));
    std::string type = "?";
    for (const auto& c : impl_.components)
      if (c->decl.name == target) type = c->decl.type;
    return ConfigError(ConfigErrorKind::WrongComponentType, paramLocation(slot_, spec.name),
                       "parameter '" + spec.name + "': component '" + target + "' is of type '" + type + "' (" +
                           demangle(typeid(found)) + "), which does not provide " + demangle(requested) +
                           ", needed by " + slot_.decl.type);
  }

  ConfigError errorAt(int index, const std::string& message) const override {
    checkIndex(index);
    const ParameterSpec& spec = specAt(index);
    return ConfigError(ConfigErrorKind::InvalidValue, paramLocation(slot_, spec.name),
                      std::string(toString(slot_.type->kind)) + " '" + slot_.decl.name + "' (type " +
                          slot_.decl.type + "), parameter '" + spec.name + "': " + message);
  }

 private:
  Controller::Impl& impl_;
  Slot& slot_;
  bool is_term_;

  void checkIndex(int index) const {
    if (index < 0 || index >= slot_.params.schema().size())
      throw std::logic_error("type '" + slot_.decl.type + "' reads parameter #" + std::to_string(index) +
                             " of a schema with " + std::to_string(slot_.params.schema().size()) +
                             " (a key from another type's declare()?)");
  }
  const ParameterSpec& specAt(int index) const {
    return slot_.params.schema().specs()[static_cast<std::size_t>(index)];
  }

  std::string componentNames() const {
    std::string s;
    for (const auto& c : impl_.components) s += (s.empty() ? "" : ", ") + c->decl.name;
    return s.empty() ? "(none)" : s;
  }

  void declareShape(int max, bool bounds) {
    if (!is_term_) throw std::logic_error("component type '" + slot_.decl.type + "' declares rows; only terms have rows");
    if (slot_.max_rows >= 0)
      throw std::logic_error("term type '" + slot_.decl.type + "' declares its rows twice (declareRows/declareBounds)");
    if (max < 0) throw std::logic_error("term type '" + slot_.decl.type + "' declares a negative number of rows");
    slot_.max_rows = max;
    slot_.bounds = bounds;
  }

  SignalHandle addSignal(std::string name, int size, std::string unit, bool output) {
    if (size < 0) throw std::logic_error("signal '" + name + "' with a negative size");
    for (const auto& s : impl_.signals)
      if (s.owner == slot_.decl.name && s.name == name)
        throw std::logic_error("'" + slot_.decl.name + "' declares the signal '" + name + "' twice");
    NamedVector v;
    v.owner = slot_.decl.name;
    v.name = std::move(name);
    v.unit = std::move(unit);
    v.output = output;
    v.data.setZero(size);
    v.size = size;
    if (!output) slot_.own_signals.push_back(static_cast<int>(impl_.signals.size()));
    impl_.signals.push_back(std::move(v));
    return SignalHandle(&impl_.signals.back());
  }
};

}  // namespace

Controller::Impl::~Impl() {
  // Terms hold references to components; components to the components they depend on.
  terms.clear();
  while (!components.empty()) components.pop_back();
  libraries.clear();
}

Slot* Controller::Impl::findObject(std::string_view name) const {
  for (const auto& c : components)
    if (c->decl.name == name) return c.get();
  return findTerm(name);
}

Slot* Controller::Impl::findTerm(std::string_view name) const {
  for (const auto& t : terms)
    if (t->decl.name == name) return t.get();
  return nullptr;
}

std::string Controller::Impl::objectNames() const {
  std::string s;
  for (const auto& c : components) s += (s.empty() ? "" : ", ") + c->decl.name;
  for (const auto& t : terms) s += (s.empty() ? "" : ", ") + t->decl.name;
  return s.empty() ? "(none)" : s;
}

void Controller::Impl::build() {
  // 1. Libraries.
  libraries.push_back(builtinLibrary());
  std::vector<std::string> dirs = doc.plugin_dirs;
  dirs.insert(dirs.end(), options.plugin_dirs.begin(), options.plugin_dirs.end());
  const std::vector<std::string> search = pluginSearchPath(dirs);
  for (const auto& l : doc.libraries) libraries.push_back(loadLibrary(l.name, search, doc.base_dir, l.where));

  // 2. Types and parameter values of every object.
  auto resolveType = [&](Slot& slot, TypeKind kind) {
    const ObjectDecl& d = slot.decl;
    std::vector<std::string> available, type_names;
    std::vector<std::pair<std::shared_ptr<Library>, const TypeInfo*>> found;
    bool library_known = d.library.empty();
    for (const auto& lib : libraries) {
      if (!d.library.empty() && lib->name() != d.library) continue;
      library_known = true;
      for (const auto& t : lib->registry().types()) {
        if (t.kind == kind) {
          available.push_back(t.name + " (" + lib->name() + ")");
          type_names.push_back(t.name);
        }
        if (t.name == d.type) found.emplace_back(lib, &t);
      }
    }
    if (!library_known) {
      std::string names;
      for (const auto& lib : libraries) names += (names.empty() ? "" : ", ") + lib->name();
      throw ConfigError(ConfigErrorKind::UnknownName, d.where,
                        "library=\"" + d.library + "\" is not loaded; list it in <plugins><library name=\"" + d.library +
                            "\"/></plugins> (loaded: " + names + ")");
    }
    if (found.empty())
      throw UnknownTypeError(d.where,
                             std::string("unknown ") + toString(kind) + " type '" + d.type + "'" +
                                 (d.library.empty() ? " in the loaded libraries" : " in library '" + d.library + "'") +
                                 didYouMean(d.type, type_names),
                             available);
    if (found.size() > 1)
      throw ConfigError(ConfigErrorKind::DuplicateName, d.where,
                        "type '" + d.type + "' is provided by both '" + found[0].first->name() + "' and '" +
                            found[1].first->name() + "'; choose one with library=\"...\"");
    if (found[0].second->kind != kind)
      throw UnknownTypeError(d.where,
                             "'" + d.type + "' is a " + toString(found[0].second->kind) + " type, but a " +
                                 toString(kind) + " type is expected here",
                             available);
    slot.library = found[0].first;
    slot.type = found[0].second;
  };

  auto readValues = [&](Slot& slot) {
    const ParameterSchema& schema = slot.type->schema;
    std::vector<std::optional<ParamValue>> values(schema.specs().size());
    for (const auto& p : slot.decl.params) {
      const int i = schema.find(p.name);
      if (i < 0)
        throw ConfigError(ConfigErrorKind::UnknownParameter, p.where,
                          "type '" + slot.decl.type + "' has no parameter '" + p.name +
                              "'; expected one of: " + schema.names() + " (stride-check --describe " + slot.decl.type + ")" +
                              didYouMean(p.name, specNames(schema)));
      const ParameterSpec& spec = schema.specs()[static_cast<std::size_t>(i)];
      try {
        values[static_cast<std::size_t>(i)] = parseParamValue(spec, p.text);
      } catch (const std::invalid_argument& e) {
        throw ConfigError(ConfigErrorKind::WrongType, p.where, "parameter " + spec.describe() + ": " + e.what());
      } catch (const std::domain_error& e) {
        throw ConfigError(ConfigErrorKind::InvalidValue, p.where, "parameter " + spec.describe() + ": " + e.what());
      }
      if (spec.type == ParamType::Path)
        values[static_cast<std::size_t>(i)] = resolvePath(spec, std::get<std::string>(*values[static_cast<std::size_t>(i)]), p.where);
    }
    std::vector<ParamValue> final_values;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const ParameterSpec& spec = schema.specs()[i];
      if (values[i]) final_values.push_back(std::move(*values[i]));
      else if (spec.default_value && spec.type == ParamType::Path)
        final_values.push_back(resolvePath(spec, std::get<std::string>(*spec.default_value), slot.decl.where));
      else if (spec.default_value) final_values.push_back(*spec.default_value);
      else
        throw ConfigError(ConfigErrorKind::MissingValue, slot.decl.where,
                          "type '" + slot.decl.type + "' requires the parameter " + spec.describe() +
                              "; write it as an attribute " + spec.name + "=\"...\" or as <param name=\"" + spec.name +
                              "\">...</param>");
    }
    slot.params = ParameterValues(&schema, std::move(final_values));
  };

  auto checkFrames = [&](const Slot& slot) {
    if (!robot) return;
    const auto& specs = slot.params.schema().specs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
      if (specs[i].type != ParamType::Frame) continue;
      const std::string& f = std::get<std::string>(slot.params.at(static_cast<int>(i)));
      if (robot->hasFrame(f)) continue;
      std::string names;
      for (const auto& n : robot->frameNames()) names += (names.empty() ? "" : ", ") + n;
      throw ConfigError(ConfigErrorKind::UnknownFrame, paramLocation(slot, specs[i].name),
                        "parameter '" + specs[i].name + "' names the frame '" + f + "', which the robot '" +
                            robot_slot->decl.name + "' does not have; frames: " + names + didYouMean(f, robot->frameNames()));
    }
  };

  auto checkComponentRefs = [&](const Slot& slot) {
    const auto& specs = slot.params.schema().specs();
    for (std::size_t k = 0; k < specs.size(); ++k) {
      if (specs[k].type != ParamType::Component) continue;
      const std::string& target = std::get<std::string>(slot.params.at(static_cast<int>(k)));
      if (target.empty() && specs[k].optional) continue;  // names none
      bool ok = false;
      std::string names;
      std::vector<std::string> list;
      for (const auto& c : components) {
        ok = ok || c->decl.name == target;
        names += (names.empty() ? "" : ", ") + c->decl.name;
        list.push_back(c->decl.name);
      }
      if (!ok)
        throw ConfigError(ConfigErrorKind::UnknownComponent, paramLocation(slot, specs[k].name),
                          "parameter '" + specs[k].name + "' of '" + slot.decl.name + "' names the component '" +
                              target + "', which is not declared; components: " + (names.empty() ? "(none)" : names) +
                              didYouMean(target, list));
    }
  };

  auto construct = [&](Slot& slot, bool is_term) {
    SetupContextImpl ctx(*this, slot, is_term);
    // Errors are copied into objects made here: the thrown object may live in the plugin's library, which
    // is unloaded while the error propagates.
    try {
      slot.object = slot.type->create(ctx);
    } catch (const ConfigError& e) {
      throw ConfigError(e);
    } catch (const Error& e) {
      throw ConstructionError(e.where(), e.detail());
    } catch (const std::exception& e) {
      throw ConstructionError(slot.decl.where, std::string("constructor of ") + toString(slot.type->kind) + " '" +
                                                   slot.decl.name + "' (type " + slot.decl.type + " from library " +
                                                   slot.library->name() + ") threw: " + e.what());
    } catch (...) {
      throw ConstructionError(slot.decl.where, "constructor of '" + slot.decl.name + "' (type " + slot.decl.type +
                                                   ") threw a non-standard exception");
    }
    if (!slot.object)
      throw ConstructionError(slot.decl.where, "factory of type '" + slot.decl.type + "' returned no object");
    slot.component = dynamic_cast<Component*>(slot.object.get());
    slot.term = dynamic_cast<Term*>(slot.object.get());
    if ((is_term && !slot.term) || (!is_term && !slot.component))
      throw ConstructionError(slot.decl.where, "type '" + slot.decl.type + "' does not derive from stride::core::" +
                                                   (is_term ? "Term" : "Component"));
    slot.built = true;
  };

  // 3. Components: robot first when it can be, then dependency order.
  std::vector<std::unique_ptr<Slot>> pending;
  if (doc.has_robot) {
    auto s = std::make_unique<Slot>();
    s->decl = doc.robot;
    pending.push_back(std::move(s));
  }
  for (const auto& c : doc.components) {
    auto s = std::make_unique<Slot>();
    s->decl = c;
    pending.push_back(std::move(s));
  }
  for (auto& s : pending) {
    resolveType(*s, TypeKind::Component);
    readValues(*s);
  }
  std::map<std::string, std::size_t> by_name;
  for (std::size_t i = 0; i < pending.size(); ++i) by_name[pending[i]->decl.name] = i;
  std::vector<std::vector<std::size_t>> deps(pending.size());
  for (std::size_t i = 0; i < pending.size(); ++i) {
    const auto& specs = pending[i]->params.schema().specs();
    for (std::size_t k = 0; k < specs.size(); ++k) {
      if (specs[k].type != ParamType::Component) continue;
      const std::string& target = std::get<std::string>(pending[i]->params.at(static_cast<int>(k)));
      if (target.empty() && specs[k].optional) continue;  // names none: no dependency
      auto it = by_name.find(target);
      if (it == by_name.end()) {
        std::string names;
        std::vector<std::string> list;
        for (const auto& p : pending) {
          names += (names.empty() ? "" : ", ") + p->decl.name;
          list.push_back(p->decl.name);
        }
        throw ConfigError(ConfigErrorKind::UnknownComponent, paramLocation(*pending[i], specs[k].name),
                          "parameter '" + specs[k].name + "' of '" + pending[i]->decl.name + "' names the component '" +
                              target + "', which is not declared; components: " + (names.empty() ? "(none)" : names) +
                              didYouMean(target, list));
      }
      deps[i].push_back(it->second);
    }
  }
  std::vector<int> color(pending.size(), 0);  // 0 new, 1 on stack, 2 done
  std::vector<std::size_t> order, stack;
  std::function<void(std::size_t)> visit = [&](std::size_t i) {
    if (color[i] == 2) return;
    if (color[i] == 1) {
      std::string cycle;
      auto from = std::find(stack.begin(), stack.end(), i);
      for (auto it = from; it != stack.end(); ++it) cycle += pending[*it]->decl.name + " -> ";
      cycle += pending[i]->decl.name;
      throw ConfigError(ConfigErrorKind::DependencyCycle, pending[i]->decl.where,
                        "components depend on each other in a cycle: " + cycle);
    }
    color[i] = 1;
    stack.push_back(i);
    for (auto d : deps[i]) visit(d);
    stack.pop_back();
    color[i] = 2;
    order.push_back(i);
  };
  for (std::size_t i = 0; i < pending.size(); ++i) visit(i);
  for (auto i : order) components.push_back(std::move(pending[i]));
  for (auto& c : components) {
    checkFrames(*c);
    construct(*c, false);
    if (doc.has_robot && c->decl.name == doc.robot.name) {
      robot_slot = c.get();
      robot = dynamic_cast<RobotInterface*>(c->object.get());
      if (!robot)
        throw ConfigError(ConfigErrorKind::WrongComponentType, c->decl.where,
                          "the <robot> component type '" + c->decl.type +
                              "' does not implement stride::core::RobotInterface (frames, initial state)");
      for (auto& built : components)
        if (built->built) checkFrames(*built);
    }
  }

  if (doc.latency.periods > 0) {
    if (!robot || !robot->predicts())
      throw ConfigError(ConfigErrorKind::InvalidValue, doc.latency.where,
                        std::string("<latency periods> needs a <robot> whose component predicts its state") +
                            (robot ? " (type '" + robot_slot->decl.type + "' does not)" : " (the hierarchy has none)"));
    predicted.q.setZero(robot->nq());
    predicted.v.setZero(robot->nv());
  }

  // 4. Terms, level by level.
  for (const auto& ld : doc.levels) {
    LevelInfo level;
    level.name = ld.name;
    level.weight = ld.weight;
    level.where = ld.where;
    for (const auto& td : ld.terms) {
      auto s = std::make_unique<Slot>();
      s->decl = td;
      s->level = static_cast<int>(levels.size());
      s->weight = td.weight;
      s->active = td.active;
      resolveType(*s, TypeKind::Term);
      readValues(*s);
      checkFrames(*s);
      checkComponentRefs(*s);
      construct(*s, true);
      if (s->max_rows < 0)
        throw ConstructionError(s->decl.where, "term type '" + s->decl.type +
                                                   "' declared neither rows nor bounds in its constructor "
                                                   "(call ctx.declareRows(max) or ctx.declareBounds(max))");
      s->status.assign(static_cast<std::size_t>(s->max_rows), hqp::RowStatus::Inactive);
      s->row_scale.setOnes(s->max_rows);
      if (s->bounds) {
        s->bound_col.assign(static_cast<std::size_t>(s->max_rows), 0);
        s->bound_lb.setZero(s->max_rows);
        s->bound_ub.setZero(s->max_rows);
      }
      level.max_rows += s->max_rows;
      level.terms.push_back(s.get());
      terms.push_back(std::move(s));
    }
    if (level.max_rows == 0)
      throw ConfigError(ConfigErrorKind::EmptyLevel, ld.where,
                        "level '" + ld.name + "': its terms declare no rows at all (maximum 0), so the level is always empty");
    levels.push_back(std::move(level));
  }

  // 5. Hierarchy shape: the first level is the simple-bound level when it holds only bound terms.
  const int nmax = vars.maxTotal();
  if (nmax == 0)
    throw ConfigError(ConfigErrorKind::UnknownVariable, Location{doc.file, 0, "/stride"},
                      "no decision variables: no component or term declares a variable block");
  levels[0].simple_bounds = std::all_of(levels[0].terms.begin(), levels[0].terms.end(),
                                        [](const Slot* t) { return t->bounds; });
  h.has_bounds = levels[0].simple_bounds;
  int general = 0;
  for (auto& l : levels)
    if (!l.simple_bounds) l.h_index = general++;
  h.levels.resize(static_cast<std::size_t>(general));
  for (auto& l : levels) {
    if (l.simple_bounds) {
      h.bounds.reserve(l.max_rows);
    } else {
      auto& g = h.levels[static_cast<std::size_t>(l.h_index)];
      g.reserve(l.max_rows, nmax);
      g.name = l.name;
    }
  }
  h.n = nmax;

  // 6. Solver and vectors.
  hqp::SolverSettings settings;
  settings.max_iterations = doc.solver.max_iterations;
  settings.time_budget_s = doc.solver.time_budget;
  settings.budget_clock = doc.solver.budget_clock == "thread" ? hqp::SolverSettings::BudgetClock::ThreadCpu
                                                              : hqp::SolverSettings::BudgetClock::Wall;
  settings.parametric_start = doc.solver.warm_start == "path";
  if (doc.solver.rank_tolerance) settings.rank_tolerance = *doc.solver.rank_tolerance;
  if (static_cast<int>(doc.solver.regularization.size()) > general)
    throw ConfigError(ConfigErrorKind::InvalidValue, doc.solver.where,
                      "regularization has " + std::to_string(doc.solver.regularization.size()) +
                          " values but the hierarchy has " + std::to_string(general) + " general levels");
  settings.regularization = doc.solver.regularization;
  solver = hqp::Solver(settings);
  solver.reserve(h);
  x.setZero(nmax);
  guess.setZero(nmax);
  command.setZero(nmax);
  prev_block.resize(static_cast<std::size_t>(vars.count()));
  prev_size.assign(static_cast<std::size_t>(vars.count()), 0);
  for (int b = 0; b < vars.count(); ++b) prev_block[static_cast<std::size_t>(b)].setZero(vars[b].max_size);
  safe_policy = doc.failure.policy == "safe";
  critical_levels = doc.failure.critical_levels;
  tolerance = doc.failure.tolerance;
  cycle_budget = doc.failure.cycle_budget;
  if (robot) state_copy = robot->initialState();  // sized once; a refused first state plans from it
  message.reserve(512);

  // 7. One residual signal per term.
  for (auto& t : terms) {
    NamedVector v;
    v.owner = t->decl.name;
    v.name = "residual";
    v.unit = "";
    v.data.setZero(t->max_rows);
    v.size = 0;
    signals.push_back(std::move(v));
    t->residual_signal = static_cast<int>(signals.size()) - 1;
  }
  spdlog::debug("hierarchy '{}': {} components, {} terms, {} levels, up to {} variables", doc.file, components.size(),
                terms.size(), levels.size(), nmax);
}

}  // namespace stride::core
