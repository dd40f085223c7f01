/// \file
/// What a plugin library registers: named term types and component types, each with its parameter
/// schema and a one-line doc. A type T registered with `addTerm<T>` / `addComponent<T>` provides
///
///   static Parameters declare(stride::core::ParameterSchema& schema);   // its parameters, as typed keys
///   T(stride::core::SetupContext& ctx, const Parameters& p);             // its constructor
///
/// where `Parameters` is the type's own struct of keys (parameters.hpp). `declare` runs once, when the
/// library is loaded; the keys it returns are handed to every object of the type.
#pragma once

#include <stride/core/object.hpp>
#include <stride/core/parameters.hpp>

#include <concepts>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace stride::core {

enum class TypeKind { Term, Component };
const char* toString(TypeKind kind);

/// One type a library provides.
struct TypeInfo {
  std::string name;  ///< what the XML writes in `type="..."`
  TypeKind kind = TypeKind::Term;
  std::string doc;   ///< one line
  ParameterSchema schema;
  std::function<std::unique_ptr<PluginObject>(SetupContext&)> create;
};

/// The struct of keys `T::declare` returns.
template <class T>
using DeclaredKeys = decltype(T::declare(std::declval<ParameterSchema&>()));

template <class T>
concept PluginType = requires(ParameterSchema& s) {
  { T::declare(s) } -> std::copy_constructible;
} && std::constructible_from<T, SetupContext&, const DeclaredKeys<T>&>;
template <class T>
concept TermType = std::derived_from<T, Term> && PluginType<T>;
template <class T>
concept ComponentType = std::derived_from<T, Component> && PluginType<T>;

/// Filled by a library's registration function (see STRIDE_PLUGIN in plugin.hpp).
class PluginRegistry {
 public:
  template <TermType T>
  void addTerm(std::string name, std::string doc) {
    add(make<T>(std::move(name), TypeKind::Term, std::move(doc)));
  }
  template <ComponentType T>
  void addComponent(std::string name, std::string doc) {
    add(make<T>(std::move(name), TypeKind::Component, std::move(doc)));
  }
  /// Adds a type (std::logic_error on a duplicate name within the library).
  void add(TypeInfo info);

  const std::vector<TypeInfo>& types() const { return types_; }
  const TypeInfo* find(std::string_view name) const;

 private:
  template <class T>
  static TypeInfo make(std::string name, TypeKind kind, std::string doc) {
    TypeInfo t;
    t.name = std::move(name);
    t.kind = kind;
    t.doc = std::move(doc);
    auto keys = std::make_shared<const DeclaredKeys<T>>(T::declare(t.schema));
    t.create = [keys](SetupContext& ctx) -> std::unique_ptr<PluginObject> { return std::make_unique<T>(ctx, *keys); };
    t.schema.checkDefaults();
    return t;
  }
  std::vector<TypeInfo> types_;
};

}  // namespace stride::core
