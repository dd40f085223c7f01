// stride.Controller: a hierarchy file loaded and run one cycle at a time from Python; its levels, terms and
// parameters (with their declarations), run-time changes, the command as NumPy views, the cycle's problem.
#include "bindings.hpp"

#include <stride/core/controller.hpp>
#include <stride/python/arrays.hpp>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <mutex>
#include <optional>

namespace stride::python {

namespace {

using core::Controller;

/// The C++ controller with what the Python side adds: the name of the torque output, a lock (a Python
/// thread may step one controller while another reads it: the C++ Controller is single-threaded).
struct PyController {
  PyController(const std::string& path, const std::vector<std::string>& plugin_dirs,
               const std::optional<std::string>& torque_output)
      : c(path, core::ControllerOptions{plugin_dirs}) {
    if (torque_output) {
      (void)c.namedVector(*torque_output, true);  // ConfigError UnknownName listing the outputs
      tau = *torque_output;
      return;
    }
    int found = 0;
    for (const core::NamedVector* v : c.namedVectors())
      if (v->output && v->name == "tau") {
        tau = v->owner + "." + v->name;
        ++found;
      }
    if (found > 1) tau.clear();  // ambiguous: the caller names it
  }
  Controller c;
  std::string tau;  ///< "object.tau", "" = no torque output (or several: torque_output= names one)
  std::mutex mutex;
};

/// A parameter value as Python: float, int, bool, str, or a NumPy array.
py::object toPython(const core::ParamValue& v) {
  return std::visit(
      [](const auto& x) -> py::object {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Eigen::VectorXd> || std::is_same_v<T, Eigen::Vector3d>)
          return py::cast(Eigen::VectorXd(x));
        else
          return py::cast(x);
      },
      v);
}

/// A Python value as the declared parameter's C++ value: bool, int, float, a sequence of numbers (vector,
/// vec3), a str for the text types. The core converts (int → real, vector of 3 → vec3) and checks it.
core::ParamValue fromPython(const core::ParameterSpec& spec, const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<int>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  const py::module_ numpy = py::module_::import("numpy");  // NumPy scalars, e.g. from np.linspace
  if (py::isinstance(value, numpy.attr("integer"))) return value.cast<int>();
  if (py::isinstance(value, numpy.attr("floating"))) return value.cast<double>();
  try {
    return value.cast<Eigen::VectorXd>();
  } catch (const py::cast_error&) {
    throw py::type_error("parameter '" + spec.name + "' (" + core::toString(spec.type) + ") cannot be set from a " +
                         std::string(py::str(value.get_type().attr("__name__"))));
  }
}

const core::ParameterSpec& specOf(const Controller& c, const std::string& object, const std::string& parameter) {
  (void)c.parameter(object, parameter);  // ConfigError UnknownName / UnknownParameter with the names
  const core::ParameterSchema& s = c.schema(object);
  return s.specs()[static_cast<std::size_t>(s.find(parameter))];
}

bool isText(core::ParamType t) {
  return t == core::ParamType::String || t == core::ParamType::Path || t == core::ParamType::Choice ||
         t == core::ParamType::Frame || t == core::ParamType::Component;
}

/// What one cycle produced; the arrays are views of the controller's buffers (see the class doc).
struct Cycle {
  core::CycleResult result;
  std::string message;
  py::object qdd, tau, wrench;
  py::dict blocks;
  py::list levels;
};

Cycle makeCycle(PyController& self, py::handle owner) {
  Cycle cy;
  const Controller& c = self.c;
  cy.result = c.lastResult();
  cy.message = cy.result.message;
  cy.result.message = "";
  for (const core::VariableSummary& v : c.variables())
    cy.blocks[py::str(v.name)] = readOnlyView(c.value(v.name), owner);
  cy.qdd = cy.blocks.contains("qdd") ? py::object(cy.blocks["qdd"]) : py::none();
  cy.wrench = cy.blocks.contains("wrench") ? py::object(cy.blocks["wrench"]) : py::none();
  cy.tau = self.tau.empty() ? py::none() : py::object(readOnlyView(c.output(self.tau), owner));
  const hqp::Hierarchy& h = c.hierarchy();
  const std::vector<core::LevelSummary> names = c.levels();
  for (int k = 0; k < h.levelCount(); ++k) {
    py::dict level;
    level["name"] = static_cast<std::size_t>(k) < names.size() ? names[static_cast<std::size_t>(k)].name : std::to_string(k);
    level["violation"] = c.solver().violationNormSq(k);
    cy.levels.append(level);
  }
  return cy;
}

/// The problem of the last cycle: per level its rows (A, lb, ub, weight, active-set status) over n variables.
py::dict problemOf(const Controller& c) {
  const hqp::Hierarchy& h = c.hierarchy();
  py::dict out;
  out["n"] = h.n;
  out["x"] = Eigen::VectorXd(c.command());
  if (h.has_bounds) {
    const hqp::SimpleBounds& b = h.bounds;
    py::dict d;
    d["index"] = std::vector<int>(b.index.begin(), b.index.begin() + b.count);
    d["lb"] = Eigen::VectorXd(b.lb.head(b.count));
    d["ub"] = Eigen::VectorXd(b.ub.head(b.count));
    std::vector<int> status;
    for (int i = 0; i < b.count; ++i) status.push_back(static_cast<int>(b.status[static_cast<std::size_t>(i)]));
    d["status"] = status;
    out["bounds"] = d;
  } else {
    out["bounds"] = py::none();
  }
  py::list levels;
  for (const hqp::GeneralLevel& g : h.levels) {
    py::dict d;
    d["name"] = g.name;
    d["A"] = Eigen::MatrixXd(g.A.topLeftCorner(g.rows, h.n));
    d["lb"] = Eigen::VectorXd(g.lb.head(g.rows));
    d["ub"] = Eigen::VectorXd(g.ub.head(g.rows));
    d["weight"] = Eigen::VectorXd(g.weight.head(g.rows));
    std::vector<int> status;
    for (int i = 0; i < g.rows; ++i) status.push_back(static_cast<int>(g.status[static_cast<std::size_t>(i)]));
    d["status"] = status;
    levels.append(d);
  }
  out["levels"] = levels;
  return out;
}

py::dict timingOf(const core::CycleTiming& t) {
  py::dict d;
  d["model"] = t.model;
  d["assembly"] = t.assembly;
  d["solve"] = t.solve;
  d["post"] = t.post;
  d["total"] = t.total;
  return d;
}

}  // namespace

void bindController(py::module_& m) {
  py::class_<core::ParameterSpec>(m, "ParameterSpec",
                                  "The declaration of one parameter of a term or component type (read-only).")
      .def_readonly("name", &core::ParameterSpec::name)
      .def_property_readonly("type", [](const core::ParameterSpec& s) { return core::toString(s.type); },
                             "real, int, bool, string, path, choice, vector, vec3, frame or component")
      .def_property_readonly("default",
                             [](const core::ParameterSpec& s) { return s.default_value ? toPython(*s.default_value) : py::none(); },
                             "the default value, None when the parameter is required")
      .def_property_readonly("required", &core::ParameterSpec::required)
      .def_readonly("unit", &core::ParameterSpec::unit, "SI unit ('' for none)")
      .def_readonly("doc", &core::ParameterSpec::doc)
      .def_readonly("size", &core::ParameterSpec::size, "vector only: the required size, -1 = any")
      .def_readonly("min", &core::ParameterSpec::min, "numbers (each element of a vector): the lower bound")
      .def_readonly("max", &core::ParameterSpec::max, "numbers (each element of a vector): the upper bound")
      .def_readonly("infinite", &core::ParameterSpec::infinite, "±inf is a value")
      .def_readonly("choices", &core::ParameterSpec::choices, "choice only: the allowed words")
      .def_readonly("live", &core::ParameterSpec::live,
                    "True: Controller.set_parameter may change it between cycles; False: set when loading only")
      .def_readonly("interface", &core::ParameterSpec::interface, "component only: the C++ interface it must provide")
      .def("describe", &core::ParameterSpec::describe, "One line, as `stride-check --describe` prints it.")
      .def("__repr__", [](const core::ParameterSpec& s) { return "<ParameterSpec " + s.describe() + ">"; });

  py::class_<core::LevelSummary::TermRows>(m, "TermSummary", "A term of a level as assembled in the last cycle.")
      .def_readonly("name", &core::LevelSummary::TermRows::name)
      .def_readonly("type", &core::LevelSummary::TermRows::type)
      .def_readonly("active", &core::LevelSummary::TermRows::active)
      .def_readonly("bounds", &core::LevelSummary::TermRows::bounds, "the term produces simple bounds")
      .def_readonly("rows", &core::LevelSummary::TermRows::rows, "rows in the last cycle")
      .def_readonly("max_rows", &core::LevelSummary::TermRows::max_rows)
      .def_readonly("weight", &core::LevelSummary::TermRows::weight)
      .def("__repr__", [](const core::LevelSummary::TermRows& t) { return "<TermSummary " + t.name + " (" + t.type + ")>"; });

  py::class_<core::LevelSummary>(m, "LevelSummary", "A level of the hierarchy: its terms and its row counts.")
      .def_readonly("name", &core::LevelSummary::name)
      .def_readonly("equalities", &core::LevelSummary::equalities)
      .def_readonly("inequalities", &core::LevelSummary::inequalities)
      .def_readonly("bounds", &core::LevelSummary::bounds)
      .def_readonly("terms", &core::LevelSummary::terms)
      .def_readonly("weight", &core::LevelSummary::weight)
      .def("__repr__", [](const core::LevelSummary& l) { return "<LevelSummary " + l.name + ">"; });

  py::class_<core::VariableSummary>(m, "VariableSummary", "A variable block of the problem.")
      .def_readonly("name", &core::VariableSummary::name)
      .def_readonly("owner", &core::VariableSummary::owner)
      .def_readonly("size", &core::VariableSummary::size)
      .def_readonly("max_size", &core::VariableSummary::max_size)
      .def_readonly("offset", &core::VariableSummary::offset)
      .def("__repr__", [](const core::VariableSummary& v) {
        return "<VariableSummary " + v.name + " of " + v.owner + ", " + std::to_string(v.size) + ">";
      });

  py::class_<Cycle>(m, "Cycle", R"doc(What one Controller.step produced.

The command arrays (qdd, tau, wrench, blocks) are read-only views of the controller's buffers, not copies:
they stay valid as long as the controller (they keep it alive), and the next step overwrites them. Call
copy() to keep a cycle's command.)doc")
      .def_property_readonly("status", [](const Cycle& c) { return core::toString(c.result.status); },
                             "'Solved', 'Degraded' or 'Fallback' (docs/hierarchy-xml.md, <failure>)")
      .def_property_readonly("solver_status", [](const Cycle& c) { return hqp::toString(c.result.solver_status); })
      .def_property_readonly("iterations", [](const Cycle& c) { return c.result.iterations; }, "active-set changes")
      .def_property_readonly("held_wrong_sign", [](const Cycle& c) { return c.result.held_wrong_sign; })
      .def_property_readonly("variables", [](const Cycle& c) { return c.result.variables; }, "n this cycle")
      .def_property_readonly("over_budget", [](const Cycle& c) { return c.result.over_budget; })
      .def_property_readonly("index", [](const Cycle& c) { return c.result.index; })
      .def_property_readonly("time", [](const Cycle& c) { return c.result.time; })
      .def_readonly("message", &Cycle::message, "why the status is not Solved ('' when it is)")
      .def_property_readonly("timing", [](const Cycle& c) { return timingOf(c.result.timing); },
                             "wall-clock seconds per phase: model, assembly, solve, post, total")
      .def_readonly("levels", &Cycle::levels,
                    "per level of the solved problem, highest priority first: {'name', 'violation'}: the weighted\n"
                    "squared norm of the level's violation after the solve (0 when the level is met)")
      .def_readonly("qdd", &Cycle::qdd, "q̈ (nv): the robot's acceleration block")
      .def_readonly("tau", &Cycle::tau, "τ (nj) from the torque output, None without one")
      .def_readonly("wrench", &Cycle::wrench, "the contact wrench block, None when the hierarchy has none")
      .def_readonly("blocks", &Cycle::blocks, "every variable block of the command by name")
      .def("copy", [](const Cycle& c) {
        Cycle out = c;
        auto own = [](const py::object& a) { return a.is_none() ? a : py::object(py::array_t<double>(a).attr("copy")()); };
        out.qdd = own(c.qdd);
        out.tau = own(c.tau);
        out.wrench = own(c.wrench);
        out.blocks = py::dict();
        for (auto item : c.blocks) out.blocks[item.first] = own(py::reinterpret_borrow<py::object>(item.second));
        return out;
      }, "The same cycle with arrays of its own (not overwritten by the next step).")
      .def("__repr__", [](const Cycle& c) {
        return "<Cycle " + std::to_string(c.result.index) + " t=" + std::to_string(c.result.time) + " " +
               core::toString(c.result.status) + ", " + std::to_string(c.result.iterations) + " iterations>";
      });

  py::class_<PyController>(m, "Controller", R"doc(A hierarchy file loaded into Stride's whole-body controller.

Controller(hierarchy_path, plugin_dirs=[], torque_output=None) loads and checks the file (every library,
type, parameter, frame and component); a mistake raises stride.ConfigError (or another stride.Error) with
the file:line message stride-check prints. torque_output names the output holding τ ("contacts.tau");
by default the only output called 'tau', if there is exactly one.

One controller is meant for one thread at a time; step() releases the GIL while the controller runs.)doc")
      .def(py::init<const std::string&, const std::vector<std::string>&, const std::optional<std::string>&>(),
           py::arg("hierarchy_path"), py::arg("plugin_dirs") = std::vector<std::string>{},
           py::arg("torque_output") = py::none())
      .def_property_readonly("nq", [](PyController& s) { return s.c.robot() ? s.c.robot()->nq() : 0; })
      .def_property_readonly("nv", [](PyController& s) { return s.c.robot() ? s.c.robot()->nv() : 0; })
      .def_property_readonly("torque_output", [](PyController& s) { return s.tau.empty() ? py::none() : py::cast(s.tau); })
      .def("initial_state", [](PyController& s) {
        const core::RobotState st = s.c.initialState();
        return py::make_tuple(st.q, st.v);
      }, "(q, v) the robot starts in: the description's posture at rest.")
      .def("step", [](py::object self_obj, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double t) {
        PyController& s = self_obj.cast<PyController&>();
        if (s.c.robot()) {
          checkSize("q", q, s.c.robot()->nq(), "nq");
          checkSize("v", v, s.c.robot()->nv(), "nv");
        }
        {
          py::gil_scoped_release release;
          std::lock_guard<std::mutex> lock(s.mutex);
          s.c.update(core::RobotState{q, v}, t);
        }
        return makeCycle(s, self_obj);
      }, py::arg("q"), py::arg("v"), py::arg("t"),
         "Runs one control cycle on the measured state q (nq), v (nv) at time t [s]; returns the Cycle.\n"
         "Never raises for a failed solve: the failure policy gives the command and Cycle.status says so.")
      .def("problem", [](PyController& s) {
        std::lock_guard<std::mutex> lock(s.mutex);
        return problemOf(s.c);
      }, R"doc(The problem of the last cycle as NumPy arrays, for offline study (copies):
{'n': variables, 'x': the command, 'bounds': None or {'index', 'lb', 'ub', 'status'} (simple bounds
lb <= x[index] <= ub), 'levels': [{'name', 'A' (rows x n), 'lb', 'ub', 'weight', 'status'}, ...]},
highest priority first, lb <= A x <= ub per level with the violation weighted by 'weight'. The statuses
are the active set the solver ended with: 0 inactive, 1 lower, 2 upper, 3 equality (LexLS's numbers).)doc")
      .def("levels", [](PyController& s) { return s.c.levels(); }, "The levels, highest priority first, with their terms.")
      .def("variables", [](PyController& s) { return s.c.variables(); }, "The variable blocks (layout of the last cycle).")
      .def("components", [](PyController& s) { return s.c.componentOrder(); }, "Component names in update order.")
      .def("type_of", [](PyController& s, const std::string& object) { return s.c.typeName(object); }, py::arg("object"),
           "The type of a term or component as written in the XML.")
      .def("parameters", [](PyController& s, const std::string& object) { return s.c.schema(object).specs(); },
           py::arg("object"), "The declared parameters of a term or component (ParameterSpec list).")
      .def("parameter", [](PyController& s, const std::string& object, const std::string& parameter) {
        return toPython(s.c.parameter(object, parameter));
      }, py::arg("object"), py::arg("parameter"), "The current value of a parameter.")
      .def("set_parameter", [](PyController& s, const std::string& object, const std::string& parameter, py::object value) {
        const core::ParameterSpec& spec = specOf(s.c, object, parameter);
        std::lock_guard<std::mutex> lock(s.mutex);
        if (py::isinstance<py::str>(value) && !isText(spec.type))
          s.c.setParameterText(object, parameter, value.cast<std::string>());
        else
          s.c.setParameter(object, parameter, fromPython(spec, value));
      }, py::arg("object"), py::arg("parameter"), py::arg("value"),
         "Changes a live parameter between cycles (a number, a bool, a sequence of numbers, or the text as in\n"
         "the XML). Raises stride.ConfigError for an unknown name, a wrong type, a value out of its range or a\n"
         "parameter that is not live.")
      .def("set_active", [](PyController& s, const std::string& term, bool on) {
        std::lock_guard<std::mutex> lock(s.mutex);
        s.c.setActive(term, on);
      }, py::arg("term"), py::arg("active"), "Switches a term on or off (an inactive term produces no rows).")
      .def("active", [](PyController& s, const std::string& term) { return s.c.active(term); }, py::arg("term"))
      .def("set_weight", [](PyController& s, const std::string& term, double w) {
        std::lock_guard<std::mutex> lock(s.mutex);
        s.c.setWeight(term, w);
      }, py::arg("term"), py::arg("weight"), "The weight of a term's rows (> 0).")
      .def("set_level_weight", [](PyController& s, const std::string& level, double w) {
        std::lock_guard<std::mutex> lock(s.mutex);
        s.c.setLevelWeight(level, w);
      }, py::arg("level"), py::arg("weight"), "The weight of every row of a level (> 0).")
      .def("value", [](py::object self_obj, const std::string& block) {
        return readOnlyView(self_obj.cast<PyController&>().c.value(block), self_obj);
      }, py::arg("block"), "The last command's values of a variable block (a read-only view, see Cycle).")
      .def("output", [](py::object self_obj, const std::string& name) {
        return readOnlyView(self_obj.cast<PyController&>().c.output(name), self_obj);
      }, py::arg("name"), "An output 'object.name' of the last cycle (e.g. 'contacts.tau'; a read-only view).")
      .def("signal", [](py::object self_obj, const std::string& name) {
        return readOnlyView(self_obj.cast<PyController&>().c.signal(name), self_obj);
      }, py::arg("name"), "A signal 'object.name' of the last cycle (e.g. 'posture.residual'; a read-only view).")
      .def("signals", [](PyController& s) {
        std::vector<std::string> out;
        for (const core::NamedVector* v : s.c.namedVectors())
          if (!v->output) out.push_back(v->owner + "." + v->name);
        return out;
      }, "The names of every signal.")
      .def("outputs", [](PyController& s) {
        std::vector<std::string> out;
        for (const core::NamedVector* v : s.c.namedVectors())
          if (v->output) out.push_back(v->owner + "." + v->name);
        return out;
      }, "The names of every output.");
}

}  // namespace stride::python
