// Shared by the model tests: the model lists, loading with the libraries,
// and geometry in world coordinates.
#pragma once

#include "gdl/scene.hpp"
#include "gdl/scene_geometry.hpp"
#include "gdl/session.hpp"

#include <string>
#include <vector>

namespace models_test {

inline const char* kMaterials = "models/aquarobot/materials.gdl";
inline const char* kTextures = "models/aquarobot/textures.gdl";

// Every .gdl file under models/ (sorted), libraries included.
std::vector<std::string> all_model_files();
bool is_library(const std::string& path);

// A session that decodes images, with both libraries loaded.
gdl::LoadOptions load_options();

// World positions of the vertices a node shows (and, with `subtree`, of what
// is shown below it: an instance's content's children, a switch's level).
std::vector<gdl::Vec3d> world_positions(const gdl::Scene&, std::uint32_t node, bool subtree);
// Index of the node so named, or -1.
int find_node(const gdl::Scene&, const std::string& name);

// Sum of the triangle areas of primitive `p` of node `n`.
double primitive_area(const gdl::Node& n, const gdl::Primitive& p);
// Area of the convex hull of the primitive's vertices, in its plane.
double primitive_hull_area(const gdl::Node& n, const gdl::Primitive& p);

}  // namespace models_test
