// Fuzz target: URDF to Model (stride::loadUrdfString; urdfdom parses, framework/model builds the tree).
// Contract (stride/model/urdf.hpp, stride/model/model.hpp): a floating-base model whose sizes, tree order
// and inertias are consistent and finite, or std::runtime_error naming the source.
#include "fuzz_support.hpp"

#include <stride/model/urdf.hpp>

#include <cmath>

namespace {

using stride::fuzz::require;

constexpr const char* kSource = "fuzz.urdf";

void checkModel(const stride::Model& m) {
  const int nj = static_cast<int>(m.joints.size());
  require(m.nq == 7 + nj && m.nv == 6 + nj, "nq or nv does not match the joints", m.name);
  require(static_cast<int>(m.bodies.size()) == nj + 1, "bodies are not joints + 1", m.name);
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    const auto& body = m.bodies[b];
    require(b == 0 ? body.parent == -1 : body.parent >= 0 && body.parent < static_cast<int>(b),
            "a body's parent does not come before it", body.name);
    require(std::isfinite(body.mass) && body.mass >= 0 && body.com.allFinite() && body.inertia.allFinite(),
            "a body with a negative or non-finite mass, centre of mass or inertia", body.name);
  }
  for (int j = 0; j < nj; ++j) {
    const auto& joint = m.joints[static_cast<std::size_t>(j)];
    require(joint.child == j + 1 && joint.parent == m.bodies[static_cast<std::size_t>(j + 1)].parent,
            "a joint does not move the body after it", joint.name);
    require(std::abs(joint.axis.norm() - 1.0) < 1e-9, "a joint axis is not a unit vector", joint.name);
    require(joint.origin_rotation.allFinite() && joint.origin_translation.allFinite(),
            "a joint with a non-finite origin", joint.name);
  }
  for (const auto& f : m.frames)
    require(f.body >= 0 && f.body <= nj && f.rotation.allFinite() && f.translation.allFinite(),
            "a frame on no body or with a non-finite placement", f.name);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    checkModel(stride::loadUrdfString(stride::fuzz::text(data, size), kSource));
  } catch (const std::runtime_error& e) {
    require(std::string(e.what()).find(kSource) != std::string::npos, "the error does not name the source", e.what());
  } catch (const std::exception& e) {
    require(false, "an exception that is not std::runtime_error", e.what());
  }
  return 0;
}
