#pragma once
/// \file
/// Contact model of the controller (paper eq. 3-7): one wrench per foot at the sole reference point, written in
/// the sole frame (z normal, pointing into the robot) as w = [λ (4); μ (3)]:
///  - force f_c = G λ, λ ≥ 0, with G the 4 unit edges of the linearised Coulomb cone (eq. 4-5);
///  - moment μ about the sole origin, sole axes;
///  - world wrench at the sole origin [f; n] = T [f_c; μ] with T = diag(R, R), R the sole rotation (eq. 3).
/// Centre of pressure of a moment about the sole origin: p_x = −μ_y / f_z, p_y = μ_x / f_z (sole frame).

#include <limits>

#include <Eigen/Core>

#include "stride/model/data.hpp"
#include "stride/model/model.hpp"
#include "stride/model/spatial.hpp"

namespace stride::wholebody {

/// Edges of the linearised friction cone (columns of G).
inline constexpr int kConeEdges = 4;
/// Variables of one contact wrench w = [λ (4); μ (3)].
inline constexpr int kWrenchVariables = 7;
/// Value used for a missing side of a bound (lower −∞ or upper +∞).
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

using Matrix34 = Eigen::Matrix<double, 3, kConeEdges>;  ///< G, cone edges as columns
using Matrix67 = Eigen::Matrix<double, 6, kWrenchVariables>;  ///< maps w to a 6-D wrench
using Vector7 = Eigen::Matrix<double, kWrenchVariables, 1>;  ///< one contact's wrench variables
using Vector2 = Eigen::Vector2d;  ///< planar point (CoP, CoM xy)

/// Physical parameters of one flat contact. Defaults: μ = 0.3 and γ = 0.1 as in the HRP-2 robot description
/// (`<contact_friction force="0.3" torsional="0.1"/>`); the rectangle defaults to the conservative sole rectangle
/// of the published LexLS snapshot (±0.0686 m × ±0.029 m) and is normally taken from the robot description.
struct ContactParameters {
  double friction = 0.3;    ///< Coulomb coefficient μ: ‖f_t‖ ≤ μ f_z (eq. 4)
  double torsional = 0.1;   ///< torsional coefficient γ: |μ_z| ≤ γ f_z (eq. 6)
  double x_min = -0.0686;   ///< sole rectangle in the sole frame (m): x_min ≤ p_x ≤ x_max (eq. 7)
  double x_max = 0.0686;    ///< see x_min
  double y_min = -0.029;    ///< y_min ≤ p_y ≤ y_max (eq. 7)
  double y_max = 0.029;     ///< see y_min
};

/// A support contact: the sole frame (z normal into the robot, origin = wrench reference point) and its parameters.
struct Contact {
  FrameIndex frame = 0;           ///< sole frame of the model
  ContactParameters parameters;   ///< friction and sole rectangle
};

/// Throws std::invalid_argument naming the offending parameter unless μ > 0, γ ≥ 0, x_min < x_max, y_min < y_max
/// (all finite).
void validate(const ContactParameters& parameters);

/// G (3×4): unit vectors on the edges of the circular cone ‖f_t‖ ≤ μ f_z (the inscribed pyramid, conservative),
/// edge k = (μ cos θ_k, μ sin θ_k, 1)/√(1 + μ²) with θ_k = 225°, 315°, 45°, 135°, i.e. tangential signs (−,−),
/// (+,−), (+,+), (−,+) — the order of the LexLS snapshot test_01.dat. Every f = G λ with λ ≥ 0 satisfies
/// ‖f_t‖ ≤ μ f_z (a combination of edges on the surface of a convex cone). Throws std::invalid_argument unless
/// μ > 0 and finite.
Matrix34 frictionConeEdges(double friction);

/// Local wrench map E (6×7): [f_c; μ_c] = E w = [G 0; 0 I₃] w (sole frame, moment about the sole origin).
Matrix67 localWrenchMap(double friction);

/// World wrench map T E (6×7): [f; n] = [R G 0; 0 R] w, world axes, moment about the sole origin (eq. 3).
/// R: world orientation of the sole frame.
Matrix67 worldWrenchMap(const Matrix3& sole_rotation, double friction);

/// [f_c; μ_c] (6) of a contact from its variables w (7), sole frame.
Vector6 localContactWrench(const ContactParameters& parameters, const Eigen::Ref<const Vector7>& w);

/// [f; n] (6) of a contact from its variables w (7), world axes, moment about the sole origin.
Vector6 worldContactWrench(const Matrix3& sole_rotation, const ContactParameters& parameters,
                           const Eigen::Ref<const Vector7>& w);

/// Centre of pressure of a local wrench [f_c; μ_c] in the sole frame: (−μ_y/f_z, μ_x/f_z). Returns false (and
/// leaves `cop` unchanged) when f_z ≤ min_normal_force (no unilateral contact force to define it).
bool centerOfPressure(const Vector6& local_wrench, Vector2& cop, double min_normal_force = 1e-9);

/// A contact's wrench and centre of pressure, for logging and checks.
struct ContactReport {
  Vector6 local_wrench = Vector6::Zero();  ///< [f_c; μ_c], sole frame, moment about the sole origin
  Vector6 world_wrench = Vector6::Zero();  ///< [f; n], world axes, moment about the sole origin
  bool has_cop = false;                    ///< false when f_z ≤ min_normal_force (CoP undefined)
  Vector2 cop_local = Vector2::Zero();     ///< CoP in the sole frame (valid when has_cop)
  Vector3 cop_world = Vector3::Zero();     ///< CoP in the world, x_sole + R (p_x, p_y, 0) (valid when has_cop)
};

/// Wrench and CoP of `contact` for its variables w (7). Needs data.frame_rotation/translation[contact.frame]
/// (computeCycleTerms or forwardKinematics + updateFramePlacement).
ContactReport evaluateContact(const Data& data, const Contact& contact, const Eigen::Ref<const Vector7>& w,
                              double min_normal_force = 1e-9);

/// Simple bounds λ ≥ 0 (eq. 5): lb (4) = 0, ub (4) = +∞ (kInfinity). The moment variables are unbounded.
void coneCoefficientBounds(Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub);

/// The same contact with its CoP rectangle shrunk by `margin` (m) on every side:
/// [x_min + d, x_max − d] × [y_min + d, y_max − d]. Eq. 7 with these bounds keeps the CoP at least d from
/// every edge of the sole: a real sole (or a simulated one standing on corner points) cannot carry its
/// CoP on the edge itself, where the opposite edge has just unloaded and any error tips the foot.
/// Throws std::invalid_argument unless 0 ≤ d (finite) and d is less than half of the smaller side.
ContactParameters withCopMargin(const ContactParameters& parameters, double margin);

/// Rows of the torsional friction limit (eq. 6) and of the CoP-in-rectangle constraint (eq. 7), linear in w:
/// 0 ≤ A w ≤ +∞ with A (6×7), f_z = [0 0 1] G λ:
///   row 0:  γ f_z − μ_z      (μ_z ≤ γ f_z)
///   row 1:  γ f_z + μ_z      (−γ f_z ≤ μ_z)
///   row 2:  x_max f_z + μ_y  (p_x ≤ x_max)
///   row 3: −x_min f_z − μ_y  (x_min ≤ p_x)
///   row 4:  y_max f_z − μ_x  (p_y ≤ y_max)
///   row 5: −y_min f_z + μ_x  (y_min ≤ p_y)
/// Rows 2-5 are f_z times the distance of the CoP to the corresponding edge; rows 2 + 3 give (x_max − x_min) f_z,
/// so they also keep f_z ≥ 0. lb (6) = 0, ub (6) = +∞. Throws std::invalid_argument for bad parameters (validate).
void contactWrenchRows(const ContactParameters& parameters, Eigen::Ref<Eigen::MatrixXd> A,
                       Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub);

/// Number of rows written by contactWrenchRows.
inline constexpr int kContactWrenchRows = 6;

}  // namespace stride::wholebody
