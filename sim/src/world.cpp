// World loading (skeleton: filled in by the terrain side next).
#include "gdl/sim/world.hpp"

#include "gdl/diagnostics.hpp"

namespace gdl::sim {

struct World::Impl {};

World::World(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
World::~World() = default;

World World::load(const WorldFiles&) { throw gdl::Error("World::load: not implemented yet"); }

WorldFiles World::bundled() {
    WorldFiles f;
    f.terrain = {std::string(GDL_SOURCE_DIR) + "/models/terrain/world.gdl"};
    f.libraries = {std::string(GDL_SOURCE_DIR) + "/models/aquarobot/materials.gdl",
                   std::string(GDL_SOURCE_DIR) + "/models/aquarobot/textures.gdl"};
    return f;
}

const TerrainQuery& World::query() const { throw gdl::Error("World::query: not implemented yet"); }
std::optional<SegmentHit> World::ground_below(double, double, std::uint32_t) const {
    return std::nullopt;
}
const std::vector<Surface>& World::surfaces() const {
    static const std::vector<Surface> none;
    return none;
}
gdl::Box World::bounds() const { return {}; }
std::size_t World::triangle_count(std::uint32_t) const { return 0; }

}  // namespace gdl::sim
