// stride._sim: the simulation host for Python (docs/python.md): whole runs of a scenario (runScenario, with
// its summary.json and log.csv), and a scenario stepped one control cycle at a time (Session). The package's
// stride/sim.py wraps both; the GIL is released while the simulation runs.
#include <stride/python/arrays.hpp>
#include <stride/sim/host.hpp>
#include <stride/sim/overrides.hpp>
#include <stride/sim/session.hpp>
#include <stride/sim/timeline.hpp>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <spdlog/spdlog.h>

#include <mutex>
#include <optional>

namespace py = pybind11;
using stride::python::readOnlyView;

namespace stride::sim {
namespace {

/// A scenario file with the changes of a run: parameter values at t = 0 ("object.parameter" → text, as
/// `stride-sim --set`) and extra pushes.
Scenario prepare(const std::string& path, const std::vector<std::pair<std::string, std::string>>& sets,
                 const std::vector<Push>& pushes) {
  Scenario sc = loadScenario(path);
  for (const auto& [name, value] : sets) addOverride(sc, parseSetOption(name + "=" + value));
  for (const Push& p : pushes) addPush(sc, p);
  return sc;
}

/// A session with the lock its Python methods take (steps release the GIL).
struct PySession {
  PySession(const Scenario& sc, std::optional<EngineKind> engine) : session(sc, engine) {}
  Session session;
  std::mutex mutex;
};

py::dict resultDict(const core::CycleResult& r) {
  py::dict d;
  d["status"] = core::toString(r.status);
  d["solver_status"] = hqp::toString(r.solver_status);
  d["iterations"] = r.iterations;
  d["time"] = r.time;
  d["index"] = r.index;
  d["message"] = std::string(r.message);
  d["solve_time"] = r.timing.solve;
  d["cycle_time"] = r.timing.total;
  return d;
}

}  // namespace
}  // namespace stride::sim

PYBIND11_MODULE(_sim, m) {
  using namespace stride::sim;
  m.doc() = "Stride's simulation host (C++ bindings; use the module stride.sim).";
  // The C++ errors of the hierarchy become stride.Error and its subclasses (stride._core translates them).
  py::module_ core = py::module_::import("stride._core");
  // Created once and kept for the process, like stride._core's classes.
  static PyObject* scenario_error = PyErr_NewExceptionWithDoc(
      "stride.sim.ScenarioError", "A scenario file that cannot be used; the message starts with file:line: element.",
      core.attr("Error").ptr(), nullptr);
  if (!scenario_error) throw py::error_already_set();
  m.add_object("ScenarioError", py::handle(scenario_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ScenarioError& e) {
      PyErr_SetString(scenario_error, e.what());
    }
  });

  py::class_<Push>(m, "Push", "A push: an impulse [N s] (world frame) on a frame of the robot from `time` over `duration`.")
      .def(py::init([](double time, std::string body, const Eigen::VectorXd& impulse, double duration) {
             stride::python::checkSize("impulse", impulse, 3, "size");
             return Push{time, std::move(body), Eigen::Vector3d(impulse), duration};
           }),
           py::arg("time"), py::arg("body"), py::arg("impulse"), py::arg("duration") = 0.1)
      .def_readonly("time", &Push::time)
      .def_readonly("body", &Push::body)
      .def_property_readonly("impulse", [](const Push& p) { return Eigen::VectorXd(p.impulse); })
      .def_readonly("duration", &Push::duration);

  m.def("set_log_level", [](const std::string& level) { spdlog::set_level(spdlog::level::from_str(level)); },
        py::arg("level"), "The host's console messages from this level on: trace, debug, info, warn, error, off.");

  m.def("run_scenario",
        [](const std::string& path, std::optional<std::string> engine, std::optional<double> duration,
           std::optional<double> control_period, const std::vector<std::pair<std::string, std::string>>& sets,
           const std::vector<Push>& pushes, const std::string& out_dir, bool plots, bool dump_problems) {
          Scenario sc = prepare(path, sets, pushes);
          RunOptions opt;
          if (engine) opt.engine = engineKindFromString(*engine);
          opt.duration = duration;
          opt.control_period = control_period;
          opt.out_dir = out_dir;
          opt.plots = plots;
          opt.dump_problems = dump_problems;
          py::gil_scoped_release release;
          return runScenario(sc, opt).out_dir;
        },
        py::arg("path"), py::arg("engine"), py::arg("duration"), py::arg("control_period"), py::arg("sets"),
        py::arg("pushes"), py::arg("out_dir"), py::arg("plots"), py::arg("dump_problems"),
        "Runs a scenario as stride-sim does (GIL released); returns the folder with summary.json and log.csv.");

  py::class_<PySession>(m, "Session", "A scenario stepped one control cycle at a time (stride::sim::Session).")
      .def(py::init([](const std::string& path, std::optional<std::string> engine,
                       const std::vector<std::pair<std::string, std::string>>& sets) {
             const Scenario sc = prepare(path, sets, {});
             std::optional<EngineKind> kind;
             if (engine) kind = engineKindFromString(*engine);
             py::gil_scoped_release release;
             return std::make_unique<PySession>(sc, kind);
           }),
           py::arg("path"), py::arg("engine"), py::arg("sets"))
      .def("reset", [](PySession& s) {
        py::gil_scoped_release release;
        std::lock_guard<std::mutex> lock(s.mutex);
        s.session.reset();
      })
      .def("step", [](PySession& s, int cycles) {
        if (cycles < 1) throw py::value_error("cycles must be at least 1");
        stride::core::CycleResult r;
        {
          py::gil_scoped_release release;
          std::lock_guard<std::mutex> lock(s.mutex);
          for (int i = 0; i < cycles; ++i) r = s.session.step();
        }
        return resultDict(r);
      }, py::arg("cycles") = 1)
      .def("add_push", [](PySession& s, const Push& p) {
        std::lock_guard<std::mutex> lock(s.mutex);
        s.session.addPush(p);
      })
      .def("set_parameter", [](PySession& s, const std::string& name, const std::string& value) {
        std::lock_guard<std::mutex> lock(s.mutex);
        const TimelineEntry e = parseSetOption(name + "=" + value);
        applyParameterChange(s.session.controller(), e.object, e.parameter, e.value);
      })
      .def_property_readonly("time", [](PySession& s) { return s.session.time(); })
      .def_property_readonly("cycles", [](PySession& s) { return s.session.cycles(); })
      .def_property_readonly("control_period", [](PySession& s) { return s.session.controlPeriod(); })
      .def_property_readonly("engine", [](PySession& s) { return std::string(toString(s.session.engineKind())); })
      .def_property_readonly("q", [](py::object self) { return readOnlyView(self.cast<PySession&>().session.state().q, self); })
      .def_property_readonly("v", [](py::object self) { return readOnlyView(self.cast<PySession&>().session.state().v, self); })
      .def_property_readonly("qdd", [](py::object self) { return readOnlyView(self.cast<PySession&>().session.qdd(), self); })
      .def_property_readonly("tau", [](py::object self) { return readOnlyView(self.cast<PySession&>().session.tau(), self); })
      .def_property_readonly("feet_in_contact", [](PySession& s) { return s.session.engine().feetInContact(); })
      .def_property_readonly("feet", [](PySession& s) { return s.session.scenario().outputs.feet; })
      .def_property_readonly("non_foot_contact", [](PySession& s) { return s.session.engine().nonFootContactLink(); })
      .def("signal", [](PySession& s, const std::string& name) {
        return Eigen::VectorXd(s.session.controller().signal(name));
      })
      .def("output", [](PySession& s, const std::string& name) {
        return Eigen::VectorXd(s.session.controller().output(name));
      })
      .def("push_reports", [](PySession& s) {
        py::list out;
        for (const PushReport& r : s.session.engine().pushReports()) {
          py::dict d;
          d["push"] = r.push;
          d["delivered"] = Eigen::Vector3d(r.delivered);
          d["done"] = r.done;
          out.append(d);
        }
        return out;
      });
}
