// Preview-only hierarchy (no whole body) for the closed-loop tests of the walking preview: the library's
// (stride/walking/preview_alone.hpp), under the names the tests use.
#pragma once

#include "stride/walking/preview_alone.hpp"

namespace stride::walking::testing {

using stride::walking::buildPreviewHierarchy;
using stride::walking::PreviewObjectives;
using stride::walking::reservePreviewHierarchy;

}  // namespace stride::walking::testing
