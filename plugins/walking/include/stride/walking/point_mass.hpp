/// \file
/// Third-order point-mass model of the paper (eq. 10), its exact discretisation with a CoP velocity
/// constant over each interval, and the condensed preview X_k = S_k x₀ + U_k Z.
///
/// Per horizontal axis, state x = (c, ċ, c̈), input ż, output z = c − c̈/ω², ω² = g/c_z:
///
///   d/dt (c, ċ, c̈) = (ċ, c̈, ω² ċ − ω² ż).
///
/// Over an interval of length h with ż constant, with ch = cosh(ωh), sh = sinh(ωh):
///
///   x⁺ = A(h) x + B(h) ż,  A = [1  sh/ω  (ch−1)/ω²; 0  ch  sh/ω; 0  ω sh  ch],
///                          B = [h − sh/ω; 1 − ch; −ω sh].
///
/// With the CoP velocity of the interval ż_k = (z_{k+1} − z_k)/T_k and z_k = D x_k, D = [1 0 −1/ω²]:
///
///   x_{k+1} = Ā_k x_k + B̄_k z_{k+1},   Ā_k = A(T_k) − B(T_k) D / T_k,   B̄_k = B(T_k)/T_k,
///
/// and D x_{k+1} = z_{k+1} holds exactly, so the CoP positions z_1..z_N can replace the inputs.
/// Condensing gives x_k = S_k x₀ + Σ_{i≤k} U_{k,i} z_i with S_k = Ā_{k−1}⋯Ā_0 and
/// U_{k,i} = Ā_{k−1}⋯Ā_i B̄_{i−1}.
#pragma once

#include <Eigen/Core>

namespace stride::walking {

/// ω = √(g / c_z) [1/s]. Throws std::invalid_argument unless g > 0 and c_z > 0.
double pendulumFrequency(double gravity, double com_height);

/// A(h) of the file comment (3×3): transition over h [s] with ż held constant.
Eigen::Matrix3d intervalStateMatrix(double h, double omega);

/// B(h) of the file comment (3): effect of a constant CoP velocity ż over h [s].
Eigen::Vector3d intervalInputVector(double h, double omega);

/// Ā = A − B D / h (3×3): transition when the input is the CoP position at the end of the interval.
Eigen::Matrix3d intervalCopStateMatrix(double h, double omega);

/// B̄ = B / h (3): effect of the CoP position at the end of the interval.
Eigen::Vector3d intervalCopInputVector(double h, double omega);

/// Condensed preview for one axis over N intervals T (size N, all > 0):
/// S (3N×3): rows 3(k−1)..3k−1 = S_k; U (3N×N), block-lower-triangular, rows of sample k, column i−1
/// = U_{k,i}. S and U must be sized 3N×3 and 3N×N by the caller (no allocation).
void condensePreview(const Eigen::Ref<const Eigen::VectorXd>& T, double omega,
                     Eigen::Ref<Eigen::MatrixXd> S, Eigen::Ref<Eigen::MatrixXd> U);

}  // namespace stride::walking
