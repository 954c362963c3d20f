// The world's terrain for collision queries: its triangles binned once into
// square tiles on the ground plane (x, z), each tile's FCL BVH built the
// first time a part comes near it (private to sim/src/collision).
#pragma once

#include "gdl/sim/world.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

namespace gdl::sim::collision {

using Mesh = fcl::BVHModel<fcl::OBBRSSd>;

// An axis-aligned box in world cm.
struct Bounds {
    Vec3d min = Vec3d::Constant(std::numeric_limits<double>::infinity());
    Vec3d max = Vec3d::Constant(-std::numeric_limits<double>::infinity());
    void extend(const Vec3d& p) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    // The distance between the boxes (0 where they overlap): a lower bound
    // of the distance between anything inside them.
    double distance(const Bounds& o) const {
        Vec3d gap = (o.min - max).cwiseMax(min - o.max).cwiseMax(Vec3d::Zero());
        return gap.norm();
    }
};

// The distance between two posed meshes (cm; 0 where they touch), or
// `within` when they are no nearer than that: to within kAbsolute +
// kRelative of itself away from contact, exact near it.
inline constexpr double kAbsolute = 0.05, kRelative = 0.02;
double mesh_distance(const fcl::CollisionGeometryd& a, const fcl::Transform3d& pa,
                     const fcl::CollisionGeometryd& b, const fcl::Transform3d& pb,
                     double within = std::numeric_limits<double>::infinity());

std::shared_ptr<Mesh> make_mesh(const std::vector<Vec3d>& vertices,
                                const std::vector<std::array<int, 3>>& triangles);

class TerrainTiles {
public:
    static constexpr double kTile = 175.0;  // cm, a tile's side (sim/README.md: why)

    explicit TerrainTiles(const World& world);

    // The least distance (cm) from `mesh` posed by `pose` (its world box
    // `box`) to the terrain, looking no farther than `within`; `within`
    // itself when nothing is nearer.
    double distance(const fcl::CollisionGeometryd& part, const fcl::Transform3d& pose,
                    const Bounds& box, double within);

private:
    struct Tile {
        std::vector<std::uint32_t> triangles;  // into triangles_
        Bounds box;                            // of its triangles
        std::shared_ptr<Mesh> mesh;            // built on first use
    };
    Tile* tile(std::int64_t i, std::int64_t k);
    const Mesh& mesh_of(Tile& t);

    std::vector<Vec3d> vertices_;
    std::vector<std::array<int, 3>> triangles_;
    std::unordered_map<std::uint64_t, Tile> tiles_;
    Tile big_;  // triangles too large to bin (covering more tiles than kMaxTiles)
    std::vector<std::pair<double, Tile*>> near_;  // per query, reused
};

}  // namespace gdl::sim::collision
