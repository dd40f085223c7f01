#pragma once
/// \file
/// Rotation-vector maps used by the orientation tasks.

#include "stride/model/spatial.hpp"

namespace stride::wholebody {

/// log: SO(3) → R³, the rotation vector φ = θ a with R = exp([φ]×), θ ∈ [0, π]. Robust near θ = 0 and θ = π
/// (goes through the unit quaternion). R must be a rotation matrix.
Vector3 logSO3(const Matrix3& R);

/// exp: R³ → SO(3), R = exp([φ]×) (Rodrigues).
Matrix3 expSO3(const Vector3& phi);

}  // namespace stride::wholebody
