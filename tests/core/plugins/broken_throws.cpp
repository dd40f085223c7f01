// Fixture: a valid plugin whose term constructor throws.
#include <stride/core/plugin.hpp>

#include <stdexcept>

namespace {
class Throws final : public stride::core::Term {
 public:
  static stride::core::NoParameters declare(stride::core::ParameterSchema&) { return {}; }
  Throws(stride::core::SetupContext&, const stride::core::NoParameters&) { throw std::runtime_error("calibration table 'arm.csv' is missing"); }
  int rowCount(const stride::core::CycleInput&) override { return 0; }
};
}  // namespace

STRIDE_PLUGIN(registry) { registry.addTerm<Throws>("throws_in_constructor", "always throws"); }
