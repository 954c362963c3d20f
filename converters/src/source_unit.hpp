// The unit an input's numbers are in, when the user did not state one
// (converters/README.md, "Axes and units"): an assembly names its own; an
// NPSGDL2 file declares none, so a `gdl-unit` file in its directory or the
// nearest one above it may say it for every model below (models/gdl-unit:
// the bundled Aquarobot and worlds are centimetres).
#pragma once

#include <string>

namespace gdl {

// The input's unit ("cm"), or empty when nothing says it. Throws
// gdl::ParseError for an assembly's own errors, gdl::Error for a `gdl-unit`
// file that names no known unit.
std::string declared_unit(const std::string& input);

}  // namespace gdl
