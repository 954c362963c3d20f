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
// What a model file's numbers are worth in a consumer's unit (metres per
// unit `target_metres`, the simulation's and viewer's centimetres: 0.01):
// a glTF file (.glb, .gltf) is in metres, as the glTF spec says, unless
// gdl2gltf kept an input's numbers because their unit was unknown
// (asset.extras.gdl.unit "unknown"): then, like every other format (OBJ has
// no unit), its numbers are taken as written and the factor is 1. A file
// that cannot be read as glTF gets 1 too; its reader reports it.
double model_file_scale(const std::string& path, double target_metres);

// gdl2gltf's one root node over a glTF model of a known unit, which scales
// its numbers (the input's own) to metres: "gdl2gltf unit: cm". A reader
// that works in that unit skips the node and takes the numbers exactly.
std::string unit_node_name(const std::string& unit);
// The unit such a node names ("cm"), or empty for any other name.
std::string unit_of_unit_node(std::string_view node_name);

// The names metres_per_unit knows, for messages: "m, cm, mm, km, in, ft".
std::string known_length_units();

}  // namespace gdl
