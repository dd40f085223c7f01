// Fixture: a term whose constructor crashes (null pointer write). Only stride-check, which works in a child
// process, can survive it; the test runs it through stride-check.
#include <stride/core/plugin.hpp>

namespace {
int* volatile nowhere = nullptr;
class Segfaults final : public stride::core::Term {
 public:
  static stride::core::NoParameters declare(stride::core::ParameterSchema&) { return {}; }
  Segfaults(stride::core::SetupContext&, const stride::core::NoParameters&) { *nowhere = 1; }
  int rowCount(const stride::core::CycleInput&) override { return 0; }
};
}  // namespace

STRIDE_PLUGIN(registry) { registry.addTerm<Segfaults>("segfaults_in_constructor", "crashes"); }
