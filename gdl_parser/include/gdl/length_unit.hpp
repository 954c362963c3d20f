// Length units by name: what a model's numbers mean in metres. NPSGDL2 files
// declare no unit (the user states one: gdl2gltf --unit); an assembly names
// its own (`units cm`); glTF is always in metres.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace gdl {

// Metres per unit for "m", "cm", "mm", "km", "in", "ft" (exact: the inch is
// 0.0254 m by definition); nullopt for any other name.
std::optional<double> metres_per_unit(std::string_view name);
// The names metres_per_unit knows, for messages: "m, cm, mm, km, in, ft".
std::string known_length_units();

}  // namespace gdl
