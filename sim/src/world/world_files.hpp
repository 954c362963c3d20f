// Reading one world file into triangles by mask (world.cpp's helpers).
#pragma once

#include "gdl/sim/world.hpp"

#include <array>
#include <string>
#include <vector>

namespace gdl::sim::detail {

using Triangle = std::array<Vec3d, 3>;

// The triangles of one file, split by mask.
struct FileTriangles {
    std::vector<Triangle> terrain, water;
};

// A material named `water` makes water. gdl2gltf names a textured
// material "<material>+<texture>" and its OBJ writer numbers them
// ("m3_water+water"), so the name is compared without those.
bool is_water_material(const std::string& name);

// NPSGDL2 through gdl::Session (the libraries first), in files.unit.
// Throws gdl::ParseError.
FileTriangles read_gdl_file(const std::string& path, const WorldFiles& files);
// .glb, .gltf, .obj, .stl, .ply, .off through assimp (a format without a
// unit in `world_unit`, without an up axis turned from Z-up when `up` is
// "z"). Throws gdl::Error with the file's name.
FileTriangles read_asset_file(const std::string& path, const std::string& world_unit,
                              const std::string& up = "y");
bool is_asset_path(const std::string& path);
// Throws gdl::Error naming the known axes for an up axis (WorldFiles::up)
// other than "y" or "z".
void check_up_axis(const std::string& up);
// Another mesh format assimp reads (.dae, .fbx, .3ds, ...): not a world
// file (its units are its reader's to convert, and untested here).
bool is_other_mesh_path(const std::string& path);

// One surface of `mask` from a triangle soup, in canonical form: vertices
// sorted and shared, each triangle starting at its smallest vertex index
// (winding kept), triangles sorted. Two readings of the same triangles, in
// whatever order and with whatever vertex sharing, give the same surface.
Surface make_surface(std::vector<Triangle> triangles, std::uint32_t mask, const std::string& file,
                     const std::string& name);

}  // namespace gdl::sim::detail
