#pragma once
/// \file
/// Parameters of the ODE world: stepper, global constraint softness, ground contact model.

#include <Eigen/Core>

#include <limits>
#include <string>

namespace stride::sim {

/// Settings of an OdeWorld. The defaults are the project's simulation setup (docs/sim.md):
/// dWorldStep at 1 kHz in double precision, soft corner-sphere contacts kp = 1e6 N/m, kd = 2e3 N·s/m.
struct OdeSettings {
  /// Step size h [s] of dWorldStep (semi-implicit Euler with a Dantzig LCP).
  double time_step = 1e-3;
  /// Gravity [m/s²], world frame.
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  /// Global error-reduction parameter of the joints (ODE ERP, dimensionless, in [0, 1]).
  double erp = 0.2;
  /// Global constraint force mixing of the joints (ODE CFM, m/N-like units; tiny in double precision).
  double cfm = 1e-10;
  /// Normal stiffness of one ground contact point [N/m]; with kd gives soft_erp = h·kp/(h·kp + kd).
  double contact_stiffness = 1e6;
  /// Normal damping of one ground contact point [N·s/m]; with kp gives soft_cfm = 1/(h·kp + kd).
  double contact_damping = 2e3;
  /// Coulomb friction coefficient μ of the ground (ODE friction pyramid, dContactApprox1).
  double friction = 0.9;
  /// Allowed penetration before ODE corrects it [m] (dWorldSetContactSurfaceLayer).
  double contact_surface_layer = 1e-4;
  /// Largest velocity [m/s] at which ODE pushes penetrating bodies apart (dWorldSetContactMaxCorrectingVel).
  /// Unbounded (ODE's own default): with soft contacts the correcting velocity is soft_erp·depth/h and the
  /// contact force kp·depth; a bound v_max caps that force at v_max·(h·kp + kd) per point (300 N for
  /// 0.1 m/s), less than a sole corner carries in single support, and the corner then sinks without limit.
  double max_correcting_velocity = std::numeric_limits<double>::infinity();
  /// A collision geometry whose `<collision name>` or link name contains this text is a foot contact
  /// point (the sole corner spheres). Other geometries touching the ground raise a Fall event.
  std::string contact_geometry_tag = "sole_corner";
  /// Add the ground plane z = 0.
  bool ground = true;
  /// true: the URDF root link is welded to the world (q = joint positions only); false: it is the
  /// floating base (q = [p; quaternion x,y,z,w; joints]).
  bool fixed_base = false;
  /// ODE's implicit treatment of the gyroscopic term (dBodySetGyroscopicMode, on in ODE by default).
  bool gyroscopic_mode = true;
};

}  // namespace stride::sim
