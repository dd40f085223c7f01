#include <stride/core/abi.hpp>
#include <stride/core/registry.hpp>

#include <stdexcept>

namespace stride::core {

const char* toString(TypeKind kind) { return kind == TypeKind::Term ? "term" : "component"; }

void PluginRegistry::add(TypeInfo info) {
  if (info.name.empty()) throw std::logic_error("a plugin type needs a name");
  if (find(info.name)) throw std::logic_error("type '" + info.name + "' registered twice");
  if (!info.create) throw std::logic_error("type '" + info.name + "' has no factory");
  types_.push_back(std::move(info));
}

const TypeInfo* PluginRegistry::find(std::string_view name) const {
  for (const auto& t : types_)
    if (t.name == name) return &t;
  return nullptr;
}

std::string describe(const PluginAbi& abi) {
  const auto eigen = abi.eigen_version;
  return "abi " + std::to_string(abi.abi_version) + ", stride " + std::to_string(abi.version_major) + "." +
         std::to_string(abi.version_minor) + "." + std::to_string(abi.version_patch) + ", C++ ABI " +
         std::to_string(abi.cxx_abi) + (abi.cxx11_strings ? " (cxx11 strings)" : " (old strings)") + ", Eigen " +
         std::to_string(eigen / 10000) + "." + std::to_string(eigen / 100 % 100) + "." +
         std::to_string(eigen % 100) + ", compiler " + (abi.compiler ? abi.compiler : "?");
}

std::string incompatibility(const PluginAbi& p, const PluginAbi& f) {
  std::string why;
  auto add = [&](const std::string& s) { why += (why.empty() ? "" : "; ") + s; };
  if (p.abi_version != f.abi_version)
    add("plugin ABI version " + std::to_string(p.abi_version) + " != framework ABI version " +
        std::to_string(f.abi_version));
  if (p.version_major != f.version_major)
    add("major version " + std::to_string(p.version_major) + " != " + std::to_string(f.version_major));
  if (p.cxx_abi != f.cxx_abi || p.cxx11_strings != f.cxx11_strings) add("different C++ ABI");
  if (p.eigen_version / 100 != f.eigen_version / 100) add("different Eigen version");
  return why;
}

}  // namespace stride::core
