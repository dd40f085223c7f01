/// \file
/// The XML Schema (XSD 1.0) of the hierarchy format (docs/hierarchy-xml.md) with the parameters of the
/// loaded plugin types, written by `stride-check --schema` so that an XML editor validates and completes
/// hierarchy files.
///
/// XSD 1.0 cannot make the attributes of an element depend on the value of another attribute: a `<term>`
/// takes the parameters of every term type (each optional, typed by the simple type of that parameter, a
/// union when two types declare the same name with different types), and `type="..."` is an enumeration of
/// the term types. The rules of one type (its required parameters, no parameter of another type) are
/// written as Schematron (xml_schematron.hpp). Only the loader checks exactly one of before/after on an
/// added level and of name/file on a library, and everything that needs the plugins (frames, components,
/// ranges).
#pragma once

#include <stride/core/loader.hpp>
#include <stride/core/parameters.hpp>

#include <memory>
#include <string>
#include <vector>

namespace stride::core {

/// A named simple type of the schema. Two types with the same name are the same type.
struct SimpleType {
  std::string name;        ///< the type's name in the schema (`real`, `vec3`, `vector_4`...)
  std::string definition;  ///< the `<xs:simpleType name="...">` element that defines it
};

/// The simple type of the values of one parameter: real → a double (xs:double or inf/-inf/nan as the
/// loader reads them), int → xs:int, bool → xs:boolean, string → xs:string, frame and component → a
/// non-empty token, vector → a list of reals (also separated by commas), of fixed length when the
/// parameter fixes it, vec3 → a list of three reals. A spec that constrains its values further (choices, a
/// range) maps to a restriction of its base type (xs:enumeration, xs:minInclusive...) named after the
/// constraint, so that equal specs share one type.
SimpleType simpleType(const ParameterSpec& spec);

/// The whole schema: the elements of the format, with the term and component types of `libraries`.
std::string hierarchySchema(const std::vector<std::shared_ptr<Library>>& libraries);

}  // namespace stride::core
