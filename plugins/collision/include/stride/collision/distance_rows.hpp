#pragma once
/// \file
/// The kinematics of a distance between two bodies: its rate and its acceleration as rows on the robot's
/// accelerations q̈ (nv = 6 + nj, the project's convention; frame Jacobians [linear; angular], world-aligned
/// at the frame origin, J̇q̇ the classical acceleration bias).
///
/// For a point p fixed on a body whose frame has origin o, Jacobian J = [J_v; J_ω] and bias [β_v; β_ω],
/// r = p − o, ω = J_ω v:
///     ṗ = J_v v − [r]× J_ω v,      p̈ = (J_v − [r]× J_ω) q̈ + β_v + β_ω × r + ω × (ω × r).
/// With n the unit normal from A to B and p_a, p_b the witness points (fixed on their bodies at this
/// instant): ḋ = nᵀ (ṗ_b − ṗ_a) = g v and
///     d̈ ≈ nᵀ (p̈_b − p̈_a) = g q̈ + β,   g = nᵀ (J_{p_b} − J_{p_a}) (1×nv).
/// The omitted part of d̈ is the one from the motion of n and of the witness points on the surfaces (the
/// curvature term; e.g. ‖Δv_⊥‖² / ‖Δc‖ ≥ 0 between two spheres): the row is the exact second derivative of
/// nᵀ (p_b − p_a) with n and the points frozen, which is what is tested.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace stride::collision {

/// Where a witness point is attached: a body frame with its Jacobian and bias, or the world (static).
struct PointAttachment {
  const Eigen::Matrix<double, 6, Eigen::Dynamic>* jacobian = nullptr;  ///< 6×nv, nullptr = world-fixed
  Eigen::Matrix<double, 6, 1> bias = Eigen::Matrix<double, 6, 1>::Zero();  ///< J̇q̇ of the frame
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();                        ///< frame origin (world)
};

/// Adds sign · nᵀ J_p (J_p the 3×nv Jacobian of point p attached as `at`) to `row` (1×nv), and returns
/// sign · nᵀ (p̈ at q̈ = 0). v (nv) gives ω. Allocation-free.
double addPointRow(const PointAttachment& at, const Eigen::Vector3d& p, const Eigen::Vector3d& n, double sign,
                   const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::RowVectorXd> row);

/// g and β of the distance between a point p_a attached as `a` and p_b attached as `b` along n (A → B):
/// row = g (1×nv, overwritten), returns β. ḋ = g v.
double distanceRow(const PointAttachment& a, const Eigen::Vector3d& p_a, const PointAttachment& b,
                   const Eigen::Vector3d& p_b, const Eigen::Vector3d& n, const Eigen::Ref<const Eigen::VectorXd>& v,
                   Eigen::Ref<Eigen::RowVectorXd> row);

}  // namespace stride::collision
