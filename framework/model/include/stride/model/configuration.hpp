#pragma once
/// \file
/// Operations on configurations q = [p; quaternion xyzw; joints] (nq) with velocities v = [ṗ; ω; q̇] (nv).

#include <random>

#include <Eigen/Core>

#include "stride/model/model.hpp"

namespace stride {

/// q ⊕ v dt: p + ṗ dt, R ← exp([ω]× dt) R (world-frame ω, exponential map), joints + q̇ dt. out: nq.
void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt, Eigen::Ref<Eigen::VectorXd> out);
/// Allocating form of integrate (returns nq).
Eigen::VectorXd integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& v, double dt);

/// q₁ ⊖ q₀ (nv): the constant v with integrate(q₀, v, 1) = q₁, i.e. [p₁ − p₀; log(R₁ R₀ᵀ); joints₁ − joints₀].
/// out: nv. Allocation-free.
void difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> out);
/// Allocating form of difference (returns nv).
Eigen::VectorXd difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                           const Eigen::Ref<const Eigen::VectorXd>& q1);

/// Neutral configuration (nq): origin, identity orientation, joints 0 (clamped into their limits).
Eigen::VectorXd neutralConfiguration(const Model& model);

/// Random configuration (nq): root position uniform in [−1, 1]³, uniformly random orientation, each joint
/// uniform within its limits ([−π, π] for continuous joints and unbounded sides).
Eigen::VectorXd randomConfiguration(const Model& model, std::mt19937& rng);

/// Normalizes the quaternion of q in place.
void normalizeConfiguration(const Model& model, Eigen::Ref<Eigen::VectorXd> q);

}  // namespace stride
