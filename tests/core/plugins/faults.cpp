// Fault plugin library "stride_faults": terms that misbehave on purpose from a given cycle on, for the fault
// tests (docs/reliability.md, "Faults injected at run time"). Usable from any hierarchy that has a variable
// block to write rows on (the toy robot's or robot_model's `qdd`).
#include <stride/core/plugin.hpp>

#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

namespace faults {

using namespace stride::core;

/// What a fault term does while its fault is on.
enum class Fault { None, Throw, NanCoefficient, InfCoefficient, NanBound, InfBound, TooManyRows, Sleep };

/// Parses the `fault` parameter; throws std::invalid_argument listing the kinds.
Fault parseFault(const std::string& s) {
  if (s == "none") return Fault::None;
  if (s == "throw") return Fault::Throw;
  if (s == "nan_coefficient") return Fault::NanCoefficient;
  if (s == "inf_coefficient") return Fault::InfCoefficient;
  if (s == "nan_bound") return Fault::NanBound;
  if (s == "inf_bound") return Fault::InfBound;
  if (s == "too_many_rows") return Fault::TooManyRows;
  if (s == "sleep") return Fault::Sleep;
  throw std::invalid_argument("unknown fault '" + s +
                              "'; expected none, throw, nan_coefficient, inf_coefficient, nan_bound, inf_bound, "
                              "too_many_rows or sleep");
}

/// One harmless row −limit ≤ x_block[0] ≤ limit, faulty on cycles [from, from + cycles) (cycles < 0: to the
/// end). The faults: throw while filling; NaN or +∞ as the coefficient; NaN as the lower bound; ±∞ as the
/// bounds (legitimate: the row is then free); one row more than declared; sleep `sleep` s while filling.
class FaultTerm final : public Term {
 public:
  static void declare(ParameterSchema& s) {
    s.string("variable").value("qdd").doc("variable block the row is written on");
    s.string("fault").value("none").doc(
        "none, throw, nan_coefficient, inf_coefficient, nan_bound, inf_bound, too_many_rows or sleep");
    s.integer("from").value(0).doc("first faulty cycle (CycleInput::index)");
    s.integer("cycles").value(-1).doc("number of faulty cycles (< 0: every cycle from `from` on)");
    s.real("sleep").value(0.002).unit("s").doc("time spent filling while the fault is on (fault = sleep)");
    s.real("limit").value(1e6).doc("bound of the harmless row");
  }
  explicit FaultTerm(SetupContext& ctx)
      : fault_text_(ctx.param<std::string>("fault")), from_(ctx.param<int>("from")), cycles_(ctx.param<int>("cycles")), sleep_(ctx.param<double>("sleep")),
        limit_(ctx.param<double>("limit")) {
    try {
      fault_ = parseFault(*fault_text_);
    } catch (const std::invalid_argument& e) {
      ctx.fail(e.what());
    }
    if (*sleep_ < 0) ctx.fail("sleep must be >= 0 s");
    v_ = ctx.variable(*ctx.param<std::string>("variable"));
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
  Fault fault_ = Fault::None;
  bool on_ = false;
  VariableRef v_;
};

}  // namespace faults

STRIDE_PLUGIN(registry) {
  registry.addTerm<faults::FaultTerm>("fault_term",
                                      "a harmless row that throws, writes NaN/Inf, exceeds its rows or sleeps "
                                      "from cycle `from` on (fault tests)");
}
