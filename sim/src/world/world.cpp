// The world: surfaces from the terrain and water files, and the Embree
// queries over them.
#include "gdl/sim/world.hpp"

#include "gdl/diagnostics.hpp"
#include "gdl/install_paths.hpp"

#include <algorithm>
#include "gdl/sim/embree_terrain.hpp"
#include "world/world_files.hpp"

#include <filesystem>

namespace gdl::sim {

struct World::Impl {
    std::vector<Surface> surfaces;
    std::unique_ptr<EmbreeTerrain> terrain;
};

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
World::~World() = default;

World World::load(const WorldFiles& files) {
    auto impl = std::make_unique<Impl>();
    world_unit_cm(files.unit);  // an unknown unit or axis is an error before any file is read
    detail::check_up_axis(files.up);
    auto add = [&](const std::string& path, bool all_water) {
        if (detail::is_other_mesh_path(path))
            throw gdl::Error(path +
                             ": error: not a world file format: a world file is NPSGDL2 (.gdl), "
                             "glTF (.glb, .gltf), OBJ, STL, PLY or OFF");
        detail::FileTriangles t = detail::is_asset_path(path)
                                      ? detail::read_asset_file(path, files.unit, files.up)
                                      : detail::read_gdl_file(path, files);
        if (all_water) {
            t.water.insert(t.water.end(), t.terrain.begin(), t.terrain.end());
            t.terrain.clear();
        }
        const std::string stem = std::filesystem::path(path).stem().string();
        if (!t.terrain.empty())
            impl->surfaces.push_back(
                detail::make_surface(std::move(t.terrain), kTerrainMask, path, stem + " terrain"));
        if (!t.water.empty())
            impl->surfaces.push_back(
                detail::make_surface(std::move(t.water), kWaterMask, path, stem + " water"));
    };
    for (const std::string& path : files.terrain) add(path, false);
    for (const std::string& path : files.water) add(path, true);

    std::size_t triangles = 0;
    for (const Surface& s : impl->surfaces) triangles += s.triangles.size();
    if (triangles == 0) {
        std::string names;
        for (const auto* list : {&files.terrain, &files.water})
            for (const std::string& p : *list) names += (names.empty() ? "" : ", ") + p;
        throw gdl::Error(names.empty() ? std::string("world: no terrain or water files given")
                                       : names + ": error: the world has no triangles");
    }
    impl->terrain = std::make_unique<EmbreeTerrain>(impl->surfaces);
    return World(std::move(impl));
}

WorldFiles World::bundled() {
    const std::string root = gdl::bundled_data_root();
    WorldFiles f;
    f.terrain = {root + "/models/terrain/world.gdl"};
    f.libraries = {root + "/models/aquarobot/materials.gdl",
                   root + "/models/aquarobot/textures.gdl"};
    return f;
}

const TerrainQuery& World::query() const { return *impl_->terrain; }

std::optional<SegmentHit> World::ground_below(double x, double z, std::uint32_t mask,
                                              double below) const {
    const gdl::Box b = impl_->terrain->bounds();
    const double top = std::min(b.max.y() + 1.0, below);
    if (!(top > b.min.y() - 1.0)) return std::nullopt;
    const Segment down{Vec3d(x, top, z), Vec3d(x, b.min.y() - 1.0, z)};
    SegmentHit hit = impl_->terrain->intersect(down, mask);
    if (!hit.hit) return std::nullopt;
    return hit;
}

const std::vector<Surface>& World::surfaces() const { return impl_->surfaces; }

gdl::Box World::bounds() const { return impl_->terrain->bounds(); }

std::size_t World::triangle_count(std::uint32_t mask) const {
    std::size_t n = 0;
    for (const Surface& s : impl_->surfaces)
        if (s.mask & mask) n += s.triangles.size();
    return n;
}

}  // namespace gdl::sim
