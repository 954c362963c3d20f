// Foot placement registry (skeleton: the methods follow).
#include "gdl/sim/foot_placement.hpp"

#include "gdl/diagnostics.hpp"

namespace gdl::sim {

FootPlacement::~FootPlacement() = default;

std::vector<std::string> placement_names() { return {"1994", "improved"}; }

std::unique_ptr<FootPlacement> make_placement(std::string_view name, const PadGeometry&) {
    throw gdl::Error("foot placement '" + std::string(name) + "': not implemented yet");
}

}  // namespace gdl::sim
