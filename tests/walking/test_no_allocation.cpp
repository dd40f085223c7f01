// The per-cycle functions do not allocate once sized: every malloc-family call is counted (shared
// interposer) while StepSchedule::horizon, PointMassPreview::update and swingFootRows run.
#include "stride/walking/preview.hpp"
#include "stride/walking/step_schedule.hpp"
#include "stride/walking/swing_foot.hpp"

#include <stride/testing/allocation_counter.hpp>

#include <gtest/gtest.h>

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
    {
      stride::testing::AllocationCounter counter;
      { Eigen::VectorXd probe(100); probe.setZero(); }
      ASSERT_GT(counter.count(), 0);
    }
    stride::testing::AllocationCounter counter;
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
    EXPECT_EQ(counter.count(), 0);
  }
}
