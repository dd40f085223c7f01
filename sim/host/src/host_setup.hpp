#pragma once
// What the host resolves once before the loop: the frames and controller vectors the outputs name, the
// initial state, the engine, and the figures drawn at the end.
#include <stride/sim/engine.hpp>
#include <stride/sim/host.hpp>
#include <stride/sim/scenario.hpp>

#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace stride::sim::detail {

/// The text of a hierarchy file; throws std::runtime_error naming it when it cannot be read.
std::string readHierarchyText(const std::string& file);
/// A hierarchy's text parsed as the file `as` (its includes and relative paths resolve from there); the
/// includes listed in `copies` are read from their copies (a saved session's), the others from their files.
/// Throws what the controller throws for the file (stride::core::Error, located in `as`), std::runtime_error
/// naming a copy it cannot read.
core::ConfigDocument hierarchyDocument(const std::string& text, const std::string& as,
                                       const std::vector<IncludeCopy>& copies = {});

/// The file the scenario's hierarchy stands for: `<controller as>`, else the hierarchy file itself.
const std::string& hierarchyFile(const Scenario& sc);
/// The scenario's hierarchy from `text` (its file's text), read as hierarchyFile(sc) with the includes'
/// copies of `<controller><include>`. Throws as hierarchyDocument.
core::ConfigDocument scenarioDocument(const Scenario& sc, const std::string& text);

/// The control period (the scenario's or the option's), checked to be a whole multiple of the simulation
/// step; throws std::invalid_argument.
double controlPeriod(const Scenario& sc, const RunOptions& opt);

/// The frames of `<outputs>` (feet in the scenario's order, hand, torso), checked to exist.
struct HostFrames {
  std::vector<FrameIndex> feet;
  FrameIndex hand = 0, torso = 0;
};

/// Resolves `<outputs>` frames and the push bodies; throws ScenarioError naming the scenario file.
HostFrames resolveFrames(const Scenario& sc, const Model& model);

/// The hand target `<outputs target="object.parameter">`: a 3-vector parameter of the controller.
struct TargetParameter {
  std::string object, parameter;  ///< both empty: no target
  bool any() const { return !object.empty(); }
  /// The target now [m, world] (throws std::runtime_error if the parameter is not a 3-vector).
  Eigen::Vector3d read(const core::Controller& c) const;
};
/// Splits and checks `<outputs target>`; throws ScenarioError.
TargetParameter resolveTarget(const Scenario& sc, const core::Controller& c);

/// A controller vector named in `<outputs>` (planned_cop, footsteps, footstep_plan): a signal or else an
/// output of that name; nullptr (with a warning) when it is neither, or when `name` is empty.
const core::NamedVector* optionalVector(const core::Controller& c, const std::string& name);

/// The torque output the ode engine is driven by; nullptr when absent (an error on the ode engine:
/// ScenarioError).
const core::NamedVector* torqueOutput(const Scenario& sc, const core::Controller& c, EngineKind engine);

/// The description's default state or the scenario's named posture (at rest); throws ScenarioError.
core::RobotState initialState(const Scenario& sc, const core::Controller& c, const core::RobotModel& robot);

/// The engine of the run, with the scenario's pushes and obstacles, reset to `state`.
std::unique_ptr<Engine> makeEngine(const Scenario& sc, const RunOptions& opt, EngineKind kind, const Model& model,
                                   const core::RobotState& state);

/// Runs the plot script on `out` when the figures are wanted (a warning when it cannot).
void drawFigures(const Scenario& sc, const RunOptions& opt, const std::filesystem::path& out);

}  // namespace stride::sim::detail
