#pragma once
/// \file
/// The text form of shapes used by the collision plugin's parameters and by hosts that pass obstacles.
///
/// Entries are separated by `;` or new lines; numbers by spaces or commas; units m and rad:
///     sphere  cx cy cz  r
///     capsule ax ay az  bx by bz  r                 (segment a–b swept by radius r; r ≥ 0)
///     box     cx cy cz  roll pitch yaw  sx sy sz    (centre, orientation R = Rz(yaw) Ry(pitch) Rx(roll)
///                                                    as in URDF, full edge lengths > 0)
/// Robot shapes are prefixed by the name of the link (a URDF link, fixed links included) whose frame
/// the numbers are expressed in: `RARM_LINK3 capsule 0 0 -0.04  0 0 -0.21  0.04`.

#include <stride/geometry/shapes.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace stride::geometry {

/// A shape attached to a link (link empty: a world-fixed shape), and the entry's text for messages.
struct NamedShape {
  std::string link;
  Shape shape;
  std::string text;
};

/// Parses the entries of `text`. with_link: each entry starts with a link name. Throws
/// std::invalid_argument "entry k ('...'): what was expected" (k from 1) on an unknown kind, a wrong
/// number of values, a value that is not a number, or a radius/size out of range.
std::vector<NamedShape> parseShapes(std::string_view text, bool with_link);

/// The non-empty words of `text` between any of the characters of `separators`.
std::vector<std::string> splitList(std::string_view text, std::string_view separators);

/// The text of one shape (the form parseShapes reads back, without a link; full precision).
std::string formatShape(const Shape& shape);

}  // namespace stride::geometry
