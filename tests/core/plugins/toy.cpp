// Toy plugin library "stride_toy": small components and terms whose rows are easy to write by hand, so
// that tests can rebuild the same hierarchy independently and compare.
#include <stride/core/plugin.hpp>

#include <limits>
#include <span>
#include <sstream>

namespace toy {

using namespace stride::core;

/// A robot without a model: nv = dofs, named frames, block `qdd` (nv).
class ToyRobot final : public Component, public RobotInterface {
 public:
  struct Parameters {
    ParamKey<int> dofs;
    ParamKey<std::string> frames;
    ParamKey<double> damping;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.dofs = s.integer("dofs").value(3).min(1).doc("number of degrees of freedom"),
            .frames = s.string("frames").value("base hand foot").doc("frame names, separated by spaces"),
            .damping = s.real("damping").value(2.0).unit("1/s").live().doc("safe value of qdd: -damping * v")};
  }
  ToyRobot(SetupContext& ctx, const Parameters& p) : dofs_(*ctx.get(p.dofs)), damping_(ctx.get(p.damping)) {
    std::istringstream in(*ctx.get(p.frames));
    for (std::string f; in >> f;) frames_.push_back(f);
    qdd_ = ctx.declareVariable("qdd", dofs_, dofs_);
  }
  void update(const CycleInput& in) override { v_ = in.state->v.data(); }
  void safeValue(const VariableRef&, const CycleInput& in, Eigen::Ref<Eigen::VectorXd> out) const override {
    out = -*damping_ * in.state->v.head(out.size());
  }
  int nq() const override { return dofs_; }
  int nv() const override { return dofs_; }
  bool hasFrame(std::string_view name) const override {
    for (const auto& f : frames_)
      if (f == name) return true;
    return false;
  }
  std::vector<std::string> frameNames() const override { return frames_; }
  RobotState initialState() const override {
    RobotState s;
    s.q.setZero(dofs_);
    s.v = Eigen::VectorXd::LinSpaced(dofs_, 0.1, 0.1 * dofs_);
    return s;
  }

 private:
  int dofs_;
  Param<double> damping_;
  std::vector<std::string> frames_;
  VariableHandle qdd_;
  const double* v_ = nullptr;
};

/// A block of variables whose size is a run-time parameter (as contact wrenches or footsteps would be).
class ToyBlocks final : public Component {
 public:
  struct Parameters {
    ComponentKey<RobotInterface> robot;
    ParamKey<std::string> block;
    ParamKey<int> size, max_size;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.robot = s.component<RobotInterface>("robot").value("robot").doc("the robot this block belongs to"),
            .block = s.string("block").value("y").doc("name of the variable block"),
            .size = s.integer("size").value(2).min(0).live().doc("size of the block, may change at run time"),
            .max_size = s.integer("max_size").value(4).min(0).doc("maximum size of the block")};
  }
  ToyBlocks(SetupContext& ctx, const Parameters& p) : size_(ctx.get(p.size)), robot_(&ctx.get(p.robot)) {
    const int max = *ctx.get(p.max_size);
    if (*size_ > max) ctx.fail(p.size, "must be in [0, max_size]");
    block_ = ctx.declareVariable(*ctx.get(p.block), max, *size_);
  }
  void update(const CycleInput&) override { block_.resize(*size_); }
  const VariableRef& block() const { return block_; }

 private:
  Param<int> size_;
  const RobotInterface* robot_;
  VariableHandle block_;
};

/// x_block = target (one equality per element of the block this cycle).
class Target final : public Term {
 public:
  struct Parameters {
    ParamKey<std::string> variable;
    ParamKey<Eigen::VectorXd> target;
    ParamKey<std::string> frame;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.variable = s.string("variable").doc("variable block to drive"),
            .target = s.vector("target").live().doc("target values (at least the block's maximum size)"),
            .frame = s.frame("frame").value("base").live().doc("a frame name (only checked)")};
  }
  Target(SetupContext& ctx, const Parameters& p) : target_(ctx.get(p.target)), v_(ctx.variable(*ctx.get(p.variable))) {
    if (target_->size() < v_.maxSize()) ctx.fail("target needs at least " + std::to_string(v_.maxSize()) + " values");
    ctx.declareRows(v_.maxSize());
    error_ = ctx.declareSignal("error", v_.maxSize());
    doubled_ = ctx.declareOutput("doubled", v_.maxSize());
  }
  void onParameterChanged(std::string_view name) override {
    if (name == "target" && target_->size() < v_.maxSize()) throw std::invalid_argument("target too short");
  }
  int rowCount(const CycleInput&) override { return v_.size(); }
  void fillRows(const CycleInput&, Rows& rows) override {
    rows.A(v_).setIdentity();
    rows.setEqual(target_->head(rows.size()));
  }
  void afterSolve(const CycleInput&, const Solution& sol) override {
    const int n = v_.size();
    error_.resize(n);
    doubled_.resize(n);
    error_.value() = sol.value(v_) - target_->head(n);
    doubled_.value() = 2.0 * sol.value(v_);
  }

 private:
  Param<Eigen::VectorXd> target_;
  VariableRef v_;
  SignalHandle error_, doubled_;
};

/// lower ≤ x_i ≤ upper for every element of a block (simple bounds).
class Box final : public Term {
 public:
  struct Parameters {
    ParamKey<std::string> variable;
    ParamKey<double> lower, upper;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.variable = s.string("variable").doc("variable block"),
            .lower = s.real("lower").infinite().live().doc("lower bound"),
            .upper = s.real("upper").infinite().live().doc("upper bound")};
  }
  Box(SetupContext& ctx, const Parameters& p)
      : lo_(ctx.get(p.lower)), hi_(ctx.get(p.upper)), v_(ctx.variable(*ctx.get(p.variable))) {
    if (*lo_ > *hi_) ctx.fail("lower > upper");
    ctx.declareBounds(v_.maxSize());
    shift_ = ctx.declareSignal("shift", 3);
  }
  /// Records what the hot-start hook was given: (previous rows, rows, status of row 0 from last cycle).
  void shiftActiveSet(std::span<stride::hqp::RowStatus> status, int previous_rows, int rows) override {
    shift_.value() << previous_rows, rows, static_cast<double>(status[0]);
  }
  int rowCount(const CycleInput&) override { return v_.size(); }
  void fillBounds(const CycleInput&, Bounds& b) override {
    for (int i = 0; i < b.size(); ++i) b.set(i, v_, i, *lo_, *hi_);
  }

 private:
  Param<double> lo_, hi_;
  VariableRef v_;
  SignalHandle shift_;
};

/// lower ≤ Σ_i x_i ≤ upper over the block of a ToyBlocks component (one two-sided row).
class Sum final : public Term {
 public:
  struct Parameters {
    ComponentKey<ToyBlocks> source;
    ParamKey<double> lower, upper;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.source = s.component<ToyBlocks>("source").value("blocks").doc("a toy_blocks component"),
            .lower = s.real("lower").value(-std::numeric_limits<double>::infinity()).infinite().live()
                         .doc("lower bound of the sum"),
            .upper = s.real("upper").infinite().live().doc("upper bound of the sum")};
  }
  Sum(SetupContext& ctx, const Parameters& p)
      : blocks_(ctx.get(p.source)), lo_(ctx.get(p.lower)), hi_(ctx.get(p.upper)) {
    ctx.declareRows(1);
  }
  int rowCount(const CycleInput&) override { return 1; }
  void fillRows(const CycleInput&, Rows& rows) override {
    rows.A(blocks_.block()).setOnes();
    rows.lb()[0] = *lo_;
    rows.ub()[0] = *hi_;
  }

 private:
  const ToyBlocks& blocks_;
  Param<double> lo_, hi_;
};

/// x_a[i] − x_b[i] = 0 for i < min(size_a, size_b): a term over two blocks.
class Coupling final : public Term {
 public:
  struct Parameters {
    ParamKey<std::string> a, b;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.a = s.string("a").doc("first block"), .b = s.string("b").doc("second block")};
  }
  Coupling(SetupContext& ctx, const Parameters& p) : a_(ctx.variable(*ctx.get(p.a))), b_(ctx.variable(*ctx.get(p.b))) {
    ctx.declareRows(std::min(a_.maxSize(), b_.maxSize()));
  }
  int rowCount(const CycleInput&) override { return std::min(a_.size(), b_.size()); }
  void fillRows(const CycleInput&, Rows& rows) override {
    const int m = rows.size();
    rows.A(a_, 0, m).setIdentity();
    rows.A(b_, 0, m) = -Eigen::MatrixXd::Identity(m, m);
    rows.setEqual(Eigen::VectorXd::Zero(m));
  }

 private:
  VariableRef a_, b_;
};

/// A term that fails at run time on request (tests the failure policy).
class Faulty final : public Term {
 public:
  struct Parameters {
    ParamKey<std::string> variable;
    ParamKey<bool> fail;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.variable = s.string("variable").doc("variable block"),
            .fail = s.boolean("fail").value(false).live().doc("throw while filling rows")};
  }
  Faulty(SetupContext& ctx, const Parameters& p) : fail_(ctx.get(p.fail)), v_(ctx.variable(*ctx.get(p.variable))) {
    ctx.declareRows(1);
  }
  int rowCount(const CycleInput&) override { return 1; }
  void fillRows(const CycleInput&, Rows& rows) override {
    if (*fail_) throw std::runtime_error("sensor value out of range");
    rows.A(v_, 0, 1).setOnes();
    rows.lb()[0] = -1e3;
    rows.ub()[0] = 1e3;
  }

 private:
  Param<bool> fail_;
  VariableRef v_;
};

/// A term with parameters of every type (schema / parsing tests).
class AllTypes final : public Term {
 public:
  struct Parameters {
    ParamKey<double> r;
    ParamKey<int> i;
    ParamKey<bool> b;
    ParamKey<std::string> s;
    ParamKey<Eigen::VectorXd> v;
    ParamKey<Eigen::Vector3d> p;
    ParamKey<std::string> f;
    ParamKey<double> needed;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.r = s.real("r").value(1.5).unit("m").live().doc("a real"),
            .i = s.integer("i").value(3).live().doc("an integer"),
            .b = s.boolean("b").value(true).live().doc("a bool"),
            .s = s.string("s").value("text").live().doc("a string"),
            .v = s.vector("v").value(Eigen::VectorXd::Zero(2)).fixedSize(2).live().doc("a vector of 2"),
            .p = s.vec3("p").value(Eigen::Vector3d(1, 2, 3)).unit("m").live().doc("a point"),
            .f = s.frame("f").value("hand").live().doc("a frame"),
            .needed = s.real("needed").unit("s").live().doc("a required real")};
  }
  AllTypes(SetupContext& ctx, const Parameters&) : v_(ctx.variable("qdd")) {
    ctx.declareRows(0);
  }
  int rowCount(const CycleInput&) override { return 0; }

 private:
  VariableRef v_;
};

}  // namespace toy

STRIDE_PLUGIN(registry) {
  registry.addComponent<toy::ToyRobot>("toy_robot", "a robot without a model (block qdd of size dofs)");
  registry.addComponent<toy::ToyBlocks>("toy_blocks", "a variable block whose size is a parameter");
  registry.addTerm<toy::Target>("toy_target", "x_block = target");
  registry.addTerm<toy::Box>("toy_box", "lower <= x_block <= upper (simple bounds)");
  registry.addTerm<toy::Sum>("toy_sum", "lower <= sum of a toy_blocks block <= upper");
  registry.addTerm<toy::Coupling>("toy_coupling", "x_a = x_b element-wise");
  registry.addTerm<toy::Faulty>("toy_faulty", "throws while filling when fail = true");
  registry.addTerm<toy::AllTypes>("toy_all_types", "parameters of every type, no rows");
}
