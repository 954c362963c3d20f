#include "run/recorded_world.hpp"

#include "gdl/scene_geometry.hpp"
#include "gdl/session.hpp"

#include <algorithm>
#include <cctype>
#include <limits>

namespace gdl::sim {
namespace {

bool is_gdl(const std::string& path) {
    std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == ".gdl";
}

// The simulation's own triangles of `file`, as the recording's surfaces.
void add_surfaces(const World& world, const std::string& file, gdl::RecordedWorld& out) {
    for (const Surface& s : world.surfaces()) {
        if (s.file != file) continue;
        gdl::TriangleSurface t;
        t.name = s.name.empty() ? file : s.name;
        t.kind = (s.mask & kWaterMask) ? gdl::SurfaceKind::Water : gdl::SurfaceKind::Terrain;
        // Terrain kilometres out is written from its 100 m grid point, as
        // the window draws it: a float holds a UTM northing in centimetres
        // only to 32 cm (docs/recording.md).
        Vec3d lo = Vec3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (const Vec3d& v : s.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
        t.origin = grid_point((lo + hi) / 2, kLocalGridCm);  // 0 for a surface without vertices
        t.vertices.reserve(s.vertices.size());
        for (const Vec3d& v : s.vertices) t.vertices.push_back((v - t.origin).cast<float>());
        t.indices.reserve(3 * s.triangles.size());
        for (const auto& tri : s.triangles)
            t.indices.insert(t.indices.end(), tri.begin(), tri.end());
        out.surfaces.push_back(std::move(t));
    }
}

}  // namespace

RecordedWorldFiles::RecordedWorldFiles(const Simulation& sim) {
    const WorldFiles& files = sim.settings().world;
    gdl::LoadOptions load;
    load.include_dirs = files.include_dirs;
    // No image reader: the recording decodes the textures when it writes them.
    // An NPSGDL2 world in another unit than cm is recorded as the
    // simulation's own triangles (in cm, without its materials): its scene
    // holds the file's numbers.
    const bool as_written = world_unit_cm(files.unit) == 1;
    for (const std::string& f : files.terrain) {
        if (is_gdl(f) && as_written) {
            scenes_.push_back(
                std::make_unique<gdl::Scene>(gdl::load_scene(f, files.libraries, load)));
            world_.scenes.push_back(scenes_.back().get());
        } else {
            add_surfaces(sim.world(), f, world_);
        }
    }
    for (const std::string& f : files.water) add_surfaces(sim.world(), f, world_);
}

}  // namespace gdl::sim
