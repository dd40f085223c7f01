#pragma once
// Text written into the XML documents stride-check generates (the XML Schema, the Schematron rules).
#include <string>

namespace stride::core {

/// `text` with the characters XML attribute values and text cannot hold as they are (& < > ") escaped.
inline std::string escapeXml(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace stride::core
