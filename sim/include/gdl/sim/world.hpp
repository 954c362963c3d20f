// The world the robot walks in: terrain and water surfaces read from files,
// loaded once and immutable, with the segment queries over them.
//
// File kinds: NPSGDL2 (.gdl and anything not named below) through
// gdl::Session, the libraries loaded first; .glb, .gltf, .obj, .stl, .ply
// and .off through assimp. In a terrain file, geometry whose material is named `water` is
// water (docs/models.md); every triangle of a --water file is water.
#pragma once

#include "gdl/sim/terrain.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gdl::sim {

struct WorldFiles {
    std::vector<std::string> terrain;       // terrain mask (water by material)
    std::vector<std::string> water;         // water mask, every triangle
    std::vector<std::string> libraries;     // .gdl definitions loaded before each .gdl world file
    std::vector<std::string> include_dirs;  // searched for loadunit and texture names
    // The length unit of the files whose format states none (NPSGDL2, OBJ,
    // STL, PLY, OFF): "cm" (the Aquarobot's, the default), "m", "mm", "km",
    // "in" or "ft". A glTF is in metres whatever this says (its spec), but
    // for gdl2gltf's conversions of a model whose unit was unknown.
    std::string unit = "cm";
    // The up axis of the mesh files whose format states none (OBJ, STL, PLY,
    // OFF): "y" (the default: the world's, NPSGDL2's and glTF's) or "z", as
    // GIS, CAD and scanning tools often write them (x east, y north, z up),
    // turned onto the world's axes by -90 degrees about +X: (x, y, z) ->
    // (x, z, -y), a rotation, so faces keep their winding. NPSGDL2 and glTF
    // are Y-up by their specs whatever this says.
    std::string up = "y";
};

// Centimetres per `unit` (WorldFiles::unit): exactly 1 for "cm". Throws
// gdl::Error naming the known units for any other name.
double world_unit_cm(const std::string& unit);
// The factor the world unit adds to world file `path`: world_unit_cm(unit)
// for a file whose numbers state no unit, 1 for a glTF in metres, whose
// own unit applies (a drawing of the file already in cm scales by this).
double world_file_scale(const std::string& path, const std::string& unit);
// Whether world file `path` is turned from Z-up (WorldFiles::up "z" and a
// mesh format that states no up axis). Throws gdl::Error for an `up` other
// than "y" or "z".
bool world_file_z_up(const std::string& path, const std::string& up);

// One piece of the world with one mask: the triangles of one node (or mesh)
// of one file.
struct Surface {
    std::string file;  // the file it came from, as given
    std::string name;  // its node or mesh name
    std::uint32_t mask = kTerrainMask;
    std::vector<Vec3d> vertices;                          // world cm
    std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into vertices
};

class World {
public:
    // World files by extension: .glb, .gltf, .obj, .stl, .ply, .off (any
    // case) through assimp; another mesh format assimp knows (.dae, .fbx,
    // ...) is an error saying which formats are read; anything else is
    // NPSGDL2. Throws gdl::ParseError (file:line:col) for a bad NPSGDL2
    // file, gdl::Error for an unreadable asset (assimp's message with the
    // file name), a missing file, an unknown unit, or a world with no
    // triangles.
    static World load(const WorldFiles& files);
    // The bundled test world: models/terrain/world.gdl (test_floor, pond and
    // pond_water) with models/aquarobot/materials.gdl and textures.gdl.
    static WorldFiles bundled();

    World(World&&) noexcept;
    World& operator=(World&&) noexcept;
    ~World();

    const TerrainQuery& query() const;  // Embree 3 backed
    // The highest surface of `mask` at (x, z) below height `below` (cm; by
    // default any height), or nullopt where there is none (the world ends
    // there). The walker looks below its body: the floor under an overhang.
    std::optional<SegmentHit> ground_below(
        double x, double z, std::uint32_t mask = kTerrainMask,
        double below = std::numeric_limits<double>::infinity()) const;
    const std::vector<Surface>& surfaces() const;
    gdl::Box bounds() const;
    std::size_t triangle_count(std::uint32_t mask = kTerrainMask | kWaterMask) const;

    struct Impl;

private:
    explicit World(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace gdl::sim
