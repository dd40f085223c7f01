// stride.Model: the rigid-body model of framework/model (the one the plugins use) for Python: forward
// kinematics, frame placements and Jacobians, centre of mass, mass matrix, inverse and forward dynamics.
#include "bindings.hpp"

#include <stride/core/robot_description.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/model/all.hpp>
#include <stride/python/arrays.hpp>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <mutex>

namespace stride::python {

namespace {

using Vec = Eigen::Ref<const Eigen::VectorXd>;

/// A model with its work space. Every method recomputes what it returns from the q (and v, a) it is given
/// and returns copies: the work space is reused by the next call.
struct PyModel {
  explicit PyModel(const std::string& path) : model(load(path, postures)), data(model) {}

  static Model load(const std::string& path, std::vector<core::Posture>& postures) {
    if (!std::filesystem::is_regular_file(path)) throw py::value_error("no file " + path);
    if (std::filesystem::path(path).extension() == ".urdf") return loadUrdf(path);
    // A robot description (robots/hrp2/README.md): its URDF and its named postures.
    const core::RobotDescription d = core::readRobotDescription(path);
    if (d.urdf.empty()) throw py::value_error(path + ": the robot description names no <urdf file>");
    Model m = loadUrdf(d.urdf);
    core::checkAgainst(d, m);
    for (const auto& p : d.postures) postures.push_back({p.name, core::postureConfiguration(p, m)});
    return m;
  }

  FrameIndex frame(const std::string& name) const { return model.frameId(name); }
  void q(const Vec& q) const { checkSize("q", q, model.nq, "nq"); }
  void qv(const Vec& q, const Vec& v) const {
    checkSize("q", q, model.nq, "nq");
    checkSize("v", v, model.nv, "nv");
  }

  std::vector<core::Posture> postures;
  Model model;
  Data data;
  std::mutex mutex;  ///< one call at a time on the work space (calls release the GIL)
};

/// Runs `f` on the model's work space without the GIL and under its lock.
template <class F>
auto compute(PyModel& m, F&& f) {
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(m.mutex);
  return f(m.model, m.data);
}

/// A method (q, v, frame) → 6-vector: forwardKinematics(q, v), the frame's placement, then `f`.
auto frameMotion(Vector6 (*f)(const Model&, const Data&, FrameIndex)) {
  return [f](PyModel& s, const Vec& q, const Vec& v, const std::string& frame) {
    s.qv(q, v);
    const FrameIndex i = s.frame(frame);
    return compute(s, [&](const Model& model, Data& data) {
      forwardKinematics(model, data, q, v);
      updateFramePlacement(model, data, i);
      return Eigen::VectorXd(f(model, data, i));
    });
  };
}

}  // namespace

void bindModel(py::module_& m) {
  py::class_<PyModel>(m, "Model", R"doc(A floating-base robot model (framework/model), loaded from a URDF file or a robot description.

Model(path): a .urdf file, or a robot description (robots/<robot>/<robot>.robot.xml) whose URDF and named
postures are read. Conventions (docs/model.md): q = [base position (3); base quaternion x, y, z, w;
joints] (nq = 7 + nj), v = [base linear velocity (3, world); angular velocity (3, world); joints]
(nv = 6 + nj); Jacobians are 6 x nv, rows [linear; angular], world-aligned at the frame origin.
Every method computes from the arguments it is given and returns new arrays.)doc")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def_property_readonly("name", [](const PyModel& s) { return s.model.name; })
      .def_property_readonly("nq", [](const PyModel& s) { return s.model.nq; })
      .def_property_readonly("nv", [](const PyModel& s) { return s.model.nv; })
      .def_property_readonly("nj", [](const PyModel& s) { return s.model.nj; })
      .def_property_readonly("mass", [](const PyModel& s) { return totalMass(s.model); }, "total mass [kg]")
      .def_property_readonly("gravity", [](const PyModel& s) { return Eigen::Vector3d(s.model.gravity); })
      .def_property_readonly("joint_names", [](const PyModel& s) {
        std::vector<std::string> out;
        for (const Joint& j : s.model.joints) out.push_back(j.name);
        return out;
      }, "joints in model order (joint j: q[7 + j], v[6 + j])")
      .def_property_readonly("frame_names", [](const PyModel& s) {
        std::vector<std::string> out;
        for (const Frame& f : s.model.frames) out.push_back(f.name);
        return out;
      }, "every link of the URDF")
      .def_property_readonly("bodies", [](const PyModel& s) {
        py::list out;
        for (const Body& b : s.model.bodies) {
          py::dict d;
          d["name"] = b.name;
          d["parent"] = b.parent;
          d["mass"] = b.mass;
          d["com"] = Eigen::Vector3d(b.com);
          d["inertia"] = Eigen::Matrix3d(b.inertia);
          out.append(d);
        }
        return out;
      }, "the moving bodies (fixed links merged): {'name', 'parent', 'mass', 'com' (body frame), 'inertia' (about the CoM)}")
      .def_property_readonly("lower_limits", [](const PyModel& s) {
        Eigen::VectorXd out(s.model.nj);
        for (int j = 0; j < s.model.nj; ++j) out[j] = s.model.joints[static_cast<std::size_t>(j)].lower;
        return out;
      }, "joint position lower limits (nj; -inf when unbounded)")
      .def_property_readonly("upper_limits", [](const PyModel& s) {
        Eigen::VectorXd out(s.model.nj);
        for (int j = 0; j < s.model.nj; ++j) out[j] = s.model.joints[static_cast<std::size_t>(j)].upper;
        return out;
      }, "joint position upper limits (nj; +inf when unbounded)")
      .def_property_readonly("postures", [](const PyModel& s) {
        py::dict out;
        for (const core::Posture& p : s.postures) out[py::str(p.name)] = p.q;
        return out;
      }, "the robot description's named postures (name -> q); empty for a bare URDF")
      .def("joint_index", [](const PyModel& s, const std::string& name) { return s.model.jointIndex(name); }, py::arg("name"))
      .def("frame_index", [](const PyModel& s, const std::string& name) { return s.frame(name); }, py::arg("name"))
      .def("neutral", [](const PyModel& s) { return neutralConfiguration(s.model); },
           "q at the origin, identity orientation, joints 0 (clamped into their limits)")
      .def("random_configuration", [](const PyModel& s, unsigned seed) {
        std::mt19937 rng(seed);
        return randomConfiguration(s.model, rng);
      }, py::arg("seed") = 1, "a random q within the joint limits (seeded)")
      .def("integrate", [](const PyModel& s, const Vec& q, const Vec& v, double dt) {
        s.qv(q, v);
        return integrate(s.model, q, v, dt);
      }, py::arg("q"), py::arg("v"), py::arg("dt"), "q ⊕ v dt (the base rotation by the exponential map)")
      .def("difference", [](const PyModel& s, const Vec& q0, const Vec& q1) {
        s.q(q0);
        s.q(q1);
        return difference(s.model, q0, q1);
      }, py::arg("q0"), py::arg("q1"), "q1 ⊖ q0 (nv): the v with integrate(q0, v, 1) = q1")
      .def("frame_placement", [](PyModel& s, const Vec& q, const std::string& frame) {
        s.q(q);
        const FrameIndex f = s.frame(frame);
        return compute(s, [&](const Model& model, Data& data) {
          forwardKinematics(model, data, q);
          updateFramePlacement(model, data, f);
          return std::make_pair(Eigen::Matrix3d(data.frame_rotation[static_cast<std::size_t>(f)]),
                                Eigen::Vector3d(data.frame_translation[static_cast<std::size_t>(f)]));
        });
      }, py::arg("q"), py::arg("frame"), "(R, p): the frame's world orientation (3 x 3) and origin (3)")
      .def("body_placements", [](PyModel& s, const Vec& q) {
        s.q(q);
        return compute(s, [&](const Model& model, Data& data) {
          forwardKinematics(model, data, q);
          std::vector<std::pair<Eigen::Matrix3d, Eigen::Vector3d>> out;
          for (int b = 0; b < model.bodyCount(); ++b)
            out.emplace_back(data.body_rotation[static_cast<std::size_t>(b)], data.body_translation[static_cast<std::size_t>(b)]);
          return out;
        });
      }, py::arg("q"), "[(R, p)] of every body frame (in the order of `bodies`)")
      .def("frame_jacobian", [](PyModel& s, const Vec& q, const std::string& frame) {
        s.q(q);
        const FrameIndex f = s.frame(frame);
        return compute(s, [&](const Model& model, Data& data) {
          computeFrameJacobian(model, data, q, f);
          return Eigen::MatrixXd(data.frame_jacobian[static_cast<std::size_t>(f)]);
        });
      }, py::arg("q"), py::arg("frame"), "6 x nv Jacobian of the frame, rows [linear; angular], world-aligned at its origin")
      .def("frame_velocity", frameMotion(&frameVelocity), py::arg("q"), py::arg("v"), py::arg("frame"),
           "[linear velocity of the origin; angular velocity] (6) = J v")
      .def("frame_acceleration_bias", frameMotion(&frameAccelerationBias), py::arg("q"), py::arg("v"), py::arg("frame"),
           "J̇ q̇ of the frame (6): its classical acceleration at q̈ = 0")
      .def("com", [](PyModel& s, const Vec& q) {
        s.q(q);
        return compute(s, [&](const Model& model, Data& data) { return Eigen::Vector3d(centerOfMass(model, data, q)); });
      }, py::arg("q"), "world position of the centre of mass (3)")
      .def("com_jacobian", [](PyModel& s, const Vec& q) {
        s.q(q);
        return compute(s, [&](const Model& model, Data& data) {
          return Eigen::MatrixXd(jacobianCenterOfMass(model, data, q));
        });
      }, py::arg("q"), "3 x nv Jacobian of the centre of mass")
      .def("mass_matrix", [](PyModel& s, const Vec& q) {
        s.q(q);
        return compute(s, [&](const Model& model, Data& data) { return Eigen::MatrixXd(crba(model, data, q)); });
      }, py::arg("q"), "H(q), nv x nv (composite rigid body algorithm)")
      .def("nonlinear_effects", [](PyModel& s, const Vec& q, const Vec& v) {
        s.qv(q, v);
        return compute(s, [&](const Model& model, Data& data) { return Eigen::VectorXd(nonLinearEffects(model, data, q, v)); });
      }, py::arg("q"), py::arg("v"), "h(q, v) = C(q, v) v + g(q) (nv)")
      .def("inverse_dynamics", [](PyModel& s, const Vec& q, const Vec& v, const Vec& a) {
        s.qv(q, v);
        checkSize("a", a, s.model.nv, "nv");
        return compute(s, [&](const Model& model, Data& data) { return Eigen::VectorXd(rnea(model, data, q, v, a)); });
      }, py::arg("q"), py::arg("v"), py::arg("a"), "τ = H(q) a + h(q, v) (nv; recursive Newton-Euler)")
      .def("forward_dynamics", [](PyModel& s, const Vec& q, const Vec& v, const Vec& tau) {
        s.qv(q, v);
        checkSize("tau", tau, s.model.nv, "nv");
        return compute(s, [&](const Model& model, Data& data) {
          return Eigen::VectorXd(forwardDynamics(model, data, q, v, tau));
        });
      }, py::arg("q"), py::arg("v"), py::arg("tau"), "v̇ = H⁻¹ (τ − h) (nv; τ's first 6 entries: external generalized forces)")
      .def("__repr__", [](const PyModel& s) {
        return "<Model " + s.model.name + ": " + std::to_string(s.model.nj) + " joints, " + std::to_string(s.model.frameCount()) + " frames>";
      });
}

}  // namespace stride::python
