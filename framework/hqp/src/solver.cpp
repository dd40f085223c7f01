// Placeholder; the active-set implementation follows.
#include <stride/hqp/solver.hpp>

namespace stride::hqp {

struct SolverWorkspace {};

const char* toString(SolveStatus status) {
  switch (status) {
    case SolveStatus::Solved: return "Solved";
    case SolveStatus::IterationLimit: return "IterationLimit";
    case SolveStatus::TimeLimit: return "TimeLimit";
    case SolveStatus::InvalidInput: return "InvalidInput";
  }
  return "Unknown";
}

Solver::Solver(SolverSettings settings) : settings_(std::move(settings)), ws_(std::make_unique<SolverWorkspace>()) {}
Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;
void Solver::reserve(const Hierarchy&) {}
SolveInfo Solver::solve(Hierarchy&, Eigen::Ref<Eigen::VectorXd>, bool) {
  SolveInfo info;
  info.status = SolveStatus::InvalidInput;
  info.message = "solver not implemented yet";
  return info;
}
Eigen::Ref<const Eigen::VectorXd> Solver::violation(int) const {
  static const Eigen::VectorXd empty;
  return empty;
}
double Solver::violationNormSq(int) const { return 0.0; }
Eigen::Ref<const Eigen::VectorXd> Solver::multipliers(int) const {
  static const Eigen::VectorXd empty;
  return empty;
}
SolverSettings& Solver::settings() { return settings_; }
const SolverSettings& Solver::settings() const { return settings_; }

}  // namespace stride::hqp
