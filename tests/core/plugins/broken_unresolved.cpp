// Fixture: a plugin that uses a function nobody defines (dlopen with RTLD_NOW must refuse it).
#include <stride/core/plugin.hpp>

void stride_fixture_function_that_does_not_exist();

STRIDE_PLUGIN(registry) {
  (void)registry;
  stride_fixture_function_that_does_not_exist();
}
