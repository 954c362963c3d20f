// Text for XML and HTML outputs (URDF, MJCF, the reports' SVG and HTML).
#pragma once

#include <string>

namespace gdl {

// `s` as XML character data or an attribute value: & < > " escaped.
std::string xml_escaped(const std::string& s);

}  // namespace gdl
