// Fault plugin library "stride_faults": terms that misbehave on purpose from a given cycle on, for the fault
// tests (docs/reliability.md, "Faults injected at run time"). Usable from any hierarchy that has a variable
// block to write rows on (the toy robot's or robot_model's `qdd`).
#include <stride/core/plugin.hpp>

#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace faults {

using namespace stride::core;

/// What a fault term does while its fault is on, in the order of kFaultNames.
enum class Fault { None, Throw, NanCoefficient, InfCoefficient, NanBound, InfBound, TooManyRows, WrongSizeBlock,
                   WrongSizeBound, Sleep };
const std::vector<std::string> kFaultNames{"none",          "throw",         "nan_coefficient", "inf_coefficient",
                                           "nan_bound",     "inf_bound",     "too_many_rows",   "wrong_size_block",
                                           "wrong_size_bound", "sleep"};

Fault parseFault(const std::string& s) {
  for (std::size_t i = 0; i < kFaultNames.size(); ++i)
    if (kFaultNames[i] == s) return static_cast<Fault>(i);
  throw std::logic_error("unknown fault '" + s + "'");  // the choice parameter lets only the names through
}

/// One harmless row −limit ≤ x_block[0] ≤ limit, faulty on cycles [from, from + cycles) (cycles < 0: to the
/// end). The faults: throw while filling; NaN or +∞ as the coefficient; NaN as the lower bound; ±∞ as the
/// bounds (legitimate: the row is then free); one row more than declared; a 2-row block or bound vector
/// written into the 1 row; sleep `sleep` s while filling.
class FaultTerm final : public Term {
 public:
  struct Parameters {
    ParamKey<std::string> variable, fault;
    ParamKey<int> from, cycles;
    ParamKey<double> sleep, limit;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.variable = s.string("variable").value("qdd").doc("variable block the row is written on"),
            .fault = s.choice("fault", kFaultNames).value("none").live().doc("what goes wrong while the fault is on"),
            .from = s.integer("from").value(0).live().doc("first faulty cycle (CycleInput::index)"),
            .cycles = s.integer("cycles").value(-1).live().doc("number of faulty cycles (< 0: every cycle from `from` on)"),
            .sleep = s.real("sleep").value(0.002).min(0.0).unit("s").live()
                         .doc("time spent filling while the fault is on (fault = sleep)"),
            .limit = s.real("limit").value(1e6).live().doc("bound of the harmless row")};
  }
  FaultTerm(SetupContext& ctx, const Parameters& p)
      : fault_text_(ctx.get(p.fault)), from_(ctx.get(p.from)), cycles_(ctx.get(p.cycles)), sleep_(ctx.get(p.sleep)),
        limit_(ctx.get(p.limit)), fault_(parseFault(*fault_text_)), v_(ctx.variable(*ctx.get(p.variable))) {
    ctx.declareRows(1);
  }
  void onParameterChanged(std::string_view name) override {
    if (name == "fault") fault_ = parseFault(*fault_text_);
  }
  int rowCount(const CycleInput& in) override {
    on_ = faulty(in.index);
    return on_ && fault_ == Fault::TooManyRows ? 2 : 1;
  }
  void fillRows(const CycleInput&, Rows& rows) override {
    rows.A(v_, 0, 1).setOnes();
    rows.lb()[0] = -*limit_;
    rows.ub()[0] = *limit_;
    if (!on_) return;
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    constexpr double inf = std::numeric_limits<double>::infinity();
    switch (fault_) {
      case Fault::Throw: throw std::runtime_error("injected fault");
      case Fault::NanCoefficient: rows.A(v_, 0, 1)(0, 0) = nan; break;
      case Fault::InfCoefficient: rows.A(v_, 0, 1)(0, 0) = inf; break;
      case Fault::NanBound: rows.lb()[0] = nan; break;
      case Fault::InfBound:
        rows.lb()[0] = -inf;
        rows.ub()[0] = inf;
        break;
      case Fault::WrongSizeBlock: rows.A(v_) = Eigen::MatrixXd::Ones(2, v_.size()); break;
      case Fault::WrongSizeBound: rows.lb() = Eigen::Vector2d::Zero(); break;
      case Fault::Sleep: std::this_thread::sleep_for(std::chrono::duration<double>(*sleep_)); break;
      case Fault::None:
      case Fault::TooManyRows: break;  // refused before filling
    }
  }

 private:
  bool faulty(long index) const {
    if (fault_ == Fault::None || index < *from_) return false;
    return *cycles_ < 0 || index < static_cast<long>(*from_) + *cycles_;
  }
  Param<std::string> fault_text_;
  Param<int> from_, cycles_;
  Param<double> sleep_, limit_;
  Fault fault_;
  VariableRef v_;
  bool on_ = false;
};

}  // namespace faults

STRIDE_PLUGIN(registry) {
  registry.addTerm<faults::FaultTerm>("fault_term",
                                      "a harmless row that throws, writes NaN/Inf, exceeds its rows, writes a block of the wrong size or sleeps "
                                      "from cycle `from` on (fault tests)");
}
