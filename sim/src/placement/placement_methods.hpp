// The two bundled foot-placement methods (placement_1994.cpp,
// placement_improved.cpp).
#pragma once

#include "gdl/sim/foot_placement.hpp"

#include <memory>

namespace gdl::sim::detail {

std::unique_ptr<FootPlacement> make_placement_1994(const PadGeometry& pad);
std::unique_ptr<FootPlacement> make_placement_improved(const PadGeometry& pad);

}  // namespace gdl::sim::detail
