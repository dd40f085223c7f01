/// \file
/// Predetermined footstep headings: an extension of the paper's preview, whose footstep orientation is fixed
/// (docs/walking-preview.md, §11). The yaw θ_j of every future footstep j = 1..K is chosen before the QP of
/// each cycle from a reference yaw (e.g. the torso's, turned by a gaze task), at most `max_turn` from the
/// footstep before it:
///
///     θ₀ = yaw of the current support,   θ_j = θ_{j−1} + clamp(wrap(θ_ref − θ_{j−1}), −max_turn, max_turn),
///
/// wrap(·) into (−π, π]. A footstep already on the ground keeps the support's yaw; a landing point frozen
/// before touchdown keeps the heading it had when it was frozen. Since θ_j is data within a cycle, the
/// footstep chain p_j = p_{j−1} + R(θ_{j−1}) Δp̂_j and the CoP rectangles R(θ_j) ẑ stay linear in the
/// preview variables (PreviewInput::step_yaw).
#pragma once

#include "stride/walking/step_schedule.hpp"

#include <Eigen/Core>

namespace stride::walking {

/// Yaws of the future footsteps, PreviewInput::step_yaw's type (at most 8, no allocation).
using StepYaws = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1>;

/// Fills `yaws` (resized to K = horizon.steps) with θ_1..θ_K as in the file comment. `support_yaw` = θ₀ [rad],
/// `reference_yaw` = θ_ref [rad], `max_turn` ≥ 0 [rad per footstep]. When `first_frozen`, θ_1 = `frozen_yaw`
/// (footstep 1 frozen before touchdown). Throws std::invalid_argument for max_turn < 0 or K > 8.
void stepHeadings(const PreviewHorizon& horizon, double support_yaw, double reference_yaw, double max_turn,
                  bool first_frozen, double frozen_yaw, StepYaws& yaws);

/// x wrapped into (−π, π].
double wrapAngle(double x);

}  // namespace stride::walking
