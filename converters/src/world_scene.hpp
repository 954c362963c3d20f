// The world of a recording put into the robot's scene: each world scene's
// nodes become further roots, each triangle surface a node of its own.
#pragma once

#include "gdl/walk_recording.hpp"

namespace gdl {

// Appends `from` to `into`: its files, materials, textures, texenvs, lights,
// light models and states after `into`'s, its nodes re-indexed, its roots
// added to `into`'s roots.
void append_scene(Scene& into, const Scene& from);

// A scene of one node holding `surface` as independent triangles (no
// normals: readers compute the facets'). Throws gdl::Error if an index is
// out of range or the index count is not a multiple of 3.
Scene surface_scene(const TriangleSurface& surface);

}  // namespace gdl
