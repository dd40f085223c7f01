#pragma once
/// \file
/// Every whole-body term (paper eq. 2-9, 15-19). Variable blocks: q̈ (nv, [p̈; ω̇; q̈']), per contact
/// w_i = [λ_i (4); μ_i (3)], c̈₀^{xy} (2), plus whatever the swing-foot coupling's B multiplies.

#include "stride/wholebody/com_coupling.hpp"
#include "stride/wholebody/contact.hpp"
#include "stride/wholebody/contact_check.hpp"
#include "stride/wholebody/contact_maintenance.hpp"
#include "stride/wholebody/frame_tasks.hpp"
#include "stride/wholebody/joint_limits.hpp"
#include "stride/wholebody/joint_posture.hpp"
#include "stride/wholebody/newton_euler.hpp"
#include "stride/wholebody/so3.hpp"
#include "stride/wholebody/torque_guard.hpp"
#include "stride/wholebody/torques.hpp"
