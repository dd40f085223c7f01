/// \file
/// The rules of the hierarchy format that depend on a plugin type, as ISO Schematron (`stride-check
/// --schematron`): what the XML Schema (xml_schema.hpp) cannot say because XSD 1.0 cannot make the
/// attributes of an element depend on its `type="..."`. For each term and component type: its required
/// parameters are given (as attributes or `<param>`), and no parameter of another type is.
#pragma once

#include <stride/core/loader.hpp>

#include <memory>
#include <string>
#include <vector>

namespace stride::core {

/// The Schematron rules for the types of `libraries` (checked with `xmllint --schematron`).
std::string hierarchySchematron(const std::vector<std::shared_ptr<Library>>& libraries);

}  // namespace stride::core
