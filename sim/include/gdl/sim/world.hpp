// The world the robot walks in: terrain and water surfaces read from files,
// loaded once and immutable, with the segment queries over them.
//
// File kinds: NPSGDL2 (.gdl and anything not named below) through
// gdl::Session, the libraries loaded first; .glb, .gltf and .obj through
// assimp. In a terrain file, geometry whose material is named `water` is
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
};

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
    // Throws gdl::ParseError (file:line:col) for a bad NPSGDL2 file, gdl::Error
    // for an unreadable asset (assimp's message with the file name), a missing
    // file, or a world with no triangles.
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
