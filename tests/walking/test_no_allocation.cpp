// The per-cycle functions do not allocate once sized: malloc is interposed in this test program and
// counted while StepSchedule::horizon, PointMassPreview::update and swingFootRows run.
#include "stride/walking/preview.hpp"
#include "stride/walking/step_schedule.hpp"
#include "stride/walking/swing_foot.hpp"

#include <gtest/gtest.h>

#include <cstddef>

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);

namespace {
bool g_counting = false;
long g_allocations = 0;
}  // namespace

extern "C" void* malloc(std::size_t n) {
  if (g_counting) ++g_allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t a, std::size_t b) {
  if (g_counting) ++g_allocations;
  return __libc_calloc(a, b);
}
extern "C" void* realloc(void* p, std::size_t n) {
  if (g_counting) ++g_allocations;
  return __libc_realloc(p, n);
}

namespace sw = stride::walking;

TEST(WalkingNoAllocation, CycleFunctionsDoNotAllocate) {
  for (auto policy : {sw::SamplingPolicy::ShiftWholeHorizon, sw::SamplingPolicy::ShrinkFirstInterval}) {
    sw::StepSchedule schedule(sw::StepTiming{}, sw::PreviewSampling{16, 0.1, policy});
    sw::PreviewHorizon h;
    schedule.reserve(h);
    sw::PointMassPreview preview(16);
    sw::PreviewInput in;
    in.step_yaw.resize(3);
    in.step_yaw.setConstant(0.1);
    sw::SwingFootRows rows;
    sw::reserveSwingFootRows(rows, 2 + 32 + 8);
    sw::TouchdownFreeze freeze;
    sw::PointMassPreview previous(16);
    sw::PreviewHorizon previous_h;
    schedule.reserve(previous_h);
    schedule.horizon(0.0, previous_h);
    previous.update(previous_h, in);
    Eigen::VectorXd x_prev = Eigen::VectorXd::Zero(previous.variables());
    Eigen::VectorXd guess_storage = Eigen::VectorXd::Zero(2 + 32 + 8);
    const Eigen::Vector3d s0(0.1, 0.2, 0.03), v0(0.1, 0.0, 0.1);
    // Sanity: the counter sees allocations.
    g_counting = true;
    { Eigen::VectorXd probe(100); probe.setZero(); }
    g_counting = false;
    ASSERT_GT(g_allocations, 0);
    g_allocations = 0;
    g_counting = true;
    for (int i = 0; i < 800; ++i) {
      const double t = 0.005 * i;
      schedule.horizon(t, h);
      in.freeze_next_step = freeze.update(h.now, Eigen::Vector2d(0.0, 0.2));
      in.frozen_next_step = freeze.value();
      preview.update(h, in);
      sw::swingFootRows(h.now, preview, s0, v0, 0.0, sw::SwingFootParameters{}, in.freeze_next_step,
                        Eigen::Vector2d(0.1, 0.2), rows);
      if (x_prev.size() == previous.variables())
        sw::previewGuess(previous, previous_h, x_prev, 0.0, preview, h, guess_storage.head(preview.variables()));
    }
    g_counting = false;
    EXPECT_EQ(g_allocations, 0);
  }
}
