// Terrain tiles for collision queries (terrain_tiles.hpp).
#include "collision/terrain_tiles.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>

namespace gdl::sim::collision {
namespace {

// A triangle covering more tiles than this (a ground plane of two triangles
// under a whole world) is kept once, in its own BVH, instead of in each.
constexpr std::int64_t kMaxTiles = 4096;

std::uint64_t key(std::int64_t i, std::int64_t k) {
    return (std::uint64_t(std::uint32_t(i)) << 32) | std::uint32_t(k);
}

std::int64_t cell(double v) { return std::int64_t(std::floor(v / TerrainTiles::kTile)); }

}  // namespace

double mesh_distance(const Mesh& a, const fcl::Transform3d& pa, const Mesh& b,
                     const fcl::Transform3d& pb, double within) {
    // FCL's traversal prunes every pair of bounding volumes farther apart
    // than the result's distance so far: seeded with `within`, it looks no
    // farther. It may also stop refining once the distance is known within
    // kAbsolute or kRelative of itself; near contact the answer is made
    // exact, so that no touch is missed.
    fcl::DistanceRequestd request;
    request.abs_err = kAbsolute;
    request.rel_err = kRelative;
    fcl::DistanceResultd result;
    result.min_distance = within;
    fcl::distance(&a, pa, &b, pb, request, result);
    const double d = std::clamp(result.min_distance, 0.0, within);
    if (d > 2 * kAbsolute) return d;
    fcl::CollisionRequestd touch;
    fcl::CollisionResultd touched;
    if (fcl::collide(&a, pa, &b, pb, touch, touched) > 0) return 0;
    fcl::DistanceRequestd exact;
    fcl::DistanceResultd precise;
    precise.min_distance = within;
    fcl::distance(&a, pa, &b, pb, exact, precise);
    return std::clamp(precise.min_distance, 0.0, within);
}

std::shared_ptr<Mesh> make_mesh(const std::vector<Vec3d>& vertices,
                                const std::vector<std::array<int, 3>>& triangles) {
    std::vector<fcl::Vector3d> points(vertices.begin(), vertices.end());
    std::vector<fcl::Triangle> tris;
    tris.reserve(triangles.size());
    for (const auto& t : triangles) tris.emplace_back(t[0], t[1], t[2]);
    auto m = std::make_shared<Mesh>();
    m->beginModel(int(tris.size()), int(points.size()));
    m->addSubModel(points, tris);
    m->endModel();
    return m;
}

TerrainTiles::TerrainTiles(const World& world) {
    for (const Surface& s : world.surfaces()) {
        if (!(s.mask & kTerrainMask)) continue;
        const int base = int(vertices_.size());
        vertices_.insert(vertices_.end(), s.vertices.begin(), s.vertices.end());
        for (const auto& t : s.triangles) {
            const std::uint32_t id = std::uint32_t(triangles_.size());
            triangles_.push_back({base + int(t[0]), base + int(t[1]), base + int(t[2])});
            Bounds b;
            for (auto v : t) b.extend(s.vertices[v]);
            const std::int64_t i0 = cell(b.min.x()), i1 = cell(b.max.x());
            const std::int64_t k0 = cell(b.min.z()), k1 = cell(b.max.z());
            Tile* into = nullptr;
            if ((i1 - i0 + 1) * (k1 - k0 + 1) > kMaxTiles) into = &big_;
            for (std::int64_t i = i0; !into && i <= i1; ++i)
                for (std::int64_t k = k0; k <= k1; ++k) {
                    Tile& tl = tiles_[key(i, k)];
                    tl.triangles.push_back(id);
                    tl.top = std::max(tl.top, b.max.y());
                }
            if (into) {
                into->triangles.push_back(id);
                into->top = std::max(into->top, b.max.y());
            }
        }
    }
}

TerrainTiles::Tile* TerrainTiles::tile(std::int64_t i, std::int64_t k) {
    auto it = tiles_.find(key(i, k));
    return it == tiles_.end() ? nullptr : &it->second;
}

const Mesh& TerrainTiles::mesh_of(Tile& t) {
    if (!t.mesh) {
        // The tile's own vertices, in world cm (the terrain never moves).
        std::vector<Vec3d> v;
        std::vector<std::array<int, 3>> tris;
        std::unordered_map<int, int> local;
        for (std::uint32_t id : t.triangles) {
            std::array<int, 3> tri;
            for (int c = 0; c < 3; ++c) {
                auto [it, fresh] = local.try_emplace(triangles_[id][std::size_t(c)], int(v.size()));
                if (fresh) v.push_back(vertices_[std::size_t(triangles_[id][std::size_t(c)])]);
                tri[std::size_t(c)] = it->second;
            }
            tris.push_back(tri);
        }
        t.mesh = make_mesh(v, tris);
    }
    return *t.mesh;
}

double TerrainTiles::distance(const Mesh& mesh, const fcl::Transform3d& pose, const Bounds& box,
                              double within) {
    double best = within;
    auto consider = [&](Tile& t) {
        if (t.triangles.empty() || box.min.y() - t.top >= best) return;
        best = mesh_distance(mesh, pose, mesh_of(t), fcl::Transform3d::Identity(), best);
    };
    consider(big_);
    const std::int64_t i0 = cell(box.min.x() - best), i1 = cell(box.max.x() + best);
    const std::int64_t k0 = cell(box.min.z() - best), k1 = cell(box.max.z() + best);
    for (std::int64_t i = i0; i <= i1; ++i)
        for (std::int64_t k = k0; k <= k1; ++k) {
            // A tile farther from the box on the ground plane than the best
            // distance so far cannot hold a nearer triangle.
            const double gx = std::max({0.0, double(i) * kTile - box.max.x(),
                                        box.min.x() - double(i + 1) * kTile});
            const double gz = std::max({0.0, double(k) * kTile - box.max.z(),
                                        box.min.z() - double(k + 1) * kTile});
            if (std::hypot(gx, gz) >= best) continue;
            if (Tile* t = tile(i, k)) consider(*t);
        }
    return best;
}

}  // namespace gdl::sim::collision
