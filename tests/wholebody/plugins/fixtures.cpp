// Test fixtures of the whole-body plugin tests, in a library of their own ("stride_wholebody_fixtures"):
//  - `scripted_support`: a SupportState whose support set is a run-time parameter, so the tests exercise the
//    interface across two plugin libraries (as the walking family's step schedule will);
//  - `com_acc_block`: declares the CoM acceleration block `com_acc` (2), as the walking preview does;
//  - `fail_on_demand`: a term that throws while filling its rows when its parameter `fail` is true, to drive the
//    controller's failure policy (hot-start guess and safe values of the contact wrenches).
#include <stride/core/plugin.hpp>
#include <stride/plugins/support_state.hpp>

#include <stdexcept>

namespace fixtures {

using namespace stride::core;

class ScriptedSupport final : public Component, public stride::plugins::SupportState {
 public:
  struct Parameters {
    ParamKey<std::string> support;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.support = s.choice("support", {"both", "right", "left"}).value("both").live().doc("soles in support")};
  }
  ScriptedSupport(SetupContext& ctx, const Parameters& p) : support_(ctx.get(p.support)) {
    // HRP-2's sole rectangles (robots/hrp2/hrp2.robot.xml), right first.
    surfaces_[0] = {"right_sole", "r_sole", -0.100, 0.130, -0.075, 0.056};
    surfaces_[1] = {"left_sole", "l_sole", -0.100, 0.130, -0.056, 0.075};
  }
  void update(const CycleInput&) override {}
  int surfaceCount() const override { return 2; }
  const stride::plugins::ContactSurface& surface(int i) const override { return surfaces_[i]; }
  bool inSupport(int i) const override {
    return *support_ == "both" || (i == 0 && *support_ == "right") || (i == 1 && *support_ == "left");
  }
  int swingSurface() const override { return *support_ == "right" ? 1 : *support_ == "left" ? 0 : -1; }
  double swingTimeLeft() const override { return 0.0; }

 private:
  Param<std::string> support_;
  stride::plugins::ContactSurface surfaces_[2];
};

class ComAccBlock final : public Component {
 public:
  struct Parameters {
    ParamKey<int> size;
  };
  static Parameters declare(ParameterSchema& s) { return {.size = s.integer("size").value(2).min(0).doc("size of the block")}; }
  ComAccBlock(SetupContext& ctx, const Parameters& p) {
    const int n = *ctx.get(p.size);
    block_ = ctx.declareVariable("com_acc", n, n);
  }
  void update(const CycleInput&) override {}

 private:
  VariableHandle block_;
};

class FailOnDemand final : public Term {
 public:
  struct Parameters {
    ParamKey<bool> fail;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.fail = s.boolean("fail").value(false).live().doc("throw while filling the rows")};
  }
  FailOnDemand(SetupContext& ctx, const Parameters& p) : fail_(ctx.get(p.fail)), qdd_(ctx.variable("qdd")) {
    ctx.declareRows(1);
  }
  int rowCount(const CycleInput&) override { return 1; }
  void fillRows(const CycleInput&, Rows& rows) override {
    if (*fail_) throw std::runtime_error("failing on demand");
    rows.A(qdd_, 0, 1).setOnes();  // |p̈_x| ≤ 1e6: never active
    rows.lb()[0] = -1e6;
    rows.ub()[0] = 1e6;
  }

 private:
  Param<bool> fail_;
  VariableRef qdd_;
};

}  // namespace fixtures

STRIDE_PLUGIN(registry) {
  registry.addComponent<fixtures::ScriptedSupport>("scripted_support", "support state set by a parameter (tests)");
  registry.addComponent<fixtures::ComAccBlock>("com_acc_block", "declares the block com_acc (tests)");
  registry.addTerm<fixtures::FailOnDemand>("fail_on_demand", "throws while filling its rows when fail = true (tests)");
}
