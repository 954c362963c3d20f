#include "gdl/physics/terrain_field.hpp"

#include "gdl/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <utility>

namespace gdl::physics {
namespace {

// The terrain's own extent in X and Z (world cm): water does not count.
gdl::Box terrain_bounds(const sim::World& world) {
    gdl::Box b;
    for (const sim::Surface& s : world.surfaces()) {
        if (!(s.mask & sim::kTerrainMask)) continue;
        for (const auto& t : s.triangles)
            for (std::uint32_t i : t) b.extend(s.vertices[i]);
    }
    if (b.empty()) throw Error("the world has no terrain for MuJoCo to stand on");
    return b;
}

// A ray straight down the grid's lines can pass between two triangles at
// their shared edge (a mesh's vertices lie on a grid like ours): retried a
// micrometre off to each side before the point counts as a hole.
std::optional<sim::SegmentHit> ground_at(const sim::World& world, double x, double z) {
    constexpr double kNudge = 1e-4;  // cm
    for (const auto& [dx, dz] : {std::pair{0.0, 0.0},
                                 {kNudge, kNudge / 3},
                                 {-kNudge, -kNudge / 3},
                                 {kNudge / 3, -kNudge},
                                 {-kNudge / 3, kNudge}})
        if (auto hit = world.ground_below(x + dx, z + dz, sim::kTerrainMask)) return hit;
    return std::nullopt;
}

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}

// The value of `name="..."` in `element`, or "".
std::string attribute(const std::string& element, const std::string& name) {
    const std::string key = " " + name + "=\"";
    const auto a = element.find(key);
    if (a == std::string::npos) return "";
    const auto b = element.find('"', a + key.size());
    return element.substr(a + key.size(), b - a - key.size());
}

}  // namespace

TerrainField sample_terrain(const sim::World& world, double cell_cm) {
    const gdl::Box b = terrain_bounds(world);
    const double span = std::max(b.max.x() - b.min.x(), b.max.z() - b.min.z());
    const double cell = std::max(cell_cm, span / (kMaxFieldSide - 1));
    TerrainField f;
    f.cell_m = cell / 100;
    // The samples lie half a cell off the terrain's own bounds, which are
    // where designed worlds put their edges (a step's riser at x = 0): MuJoCo
    // joins samples by straight lines, so a riser between two samples becomes
    // a ramp a cell wide centred on it, where a riser on a sample would ramp
    // a whole cell to one side of it. One sample more each way covers the
    // bounds; those past them take the height at the bound.
    f.cols = std::max(2, int(std::ceil((b.max.x() - b.min.x()) / cell)) + 2);
    f.rows = std::max(2, int(std::ceil((b.max.z() - b.min.z()) / cell)) + 2);
    f.x0_m = (b.min.x() - cell / 2) / 100;
    f.y0_m = -(b.max.z() + cell / 2) / 100;  // MuJoCo y = -world z: the first row is the largest z
    f.height_m.assign(std::size_t(f.rows) * std::size_t(f.cols),
                      std::numeric_limits<double>::quiet_NaN());
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int r = 0; r < f.rows; ++r)
        for (int c = 0; c < f.cols; ++c) {
            const double x = std::clamp(b.min.x() + (c - 0.5) * cell, b.min.x(), b.max.x());
            const double z = std::clamp(b.max.z() - (r - 0.5) * cell, b.min.z(), b.max.z());
            const auto hit = ground_at(world, x, z);
            if (!hit) {
                ++f.holes;
                continue;
            }
            const double h = hit->point.y() / 100;
            f.height_m[std::size_t(r) * std::size_t(f.cols) + std::size_t(c)] = h;
            lo = std::min(lo, h);
            hi = std::max(hi, h);
        }
    if (!std::isfinite(lo)) throw Error("the world has no terrain for MuJoCo to stand on");
    if (f.holes > 0) lo -= kFieldHoleDepthCm / 100;
    for (double& h : f.height_m)
        if (std::isnan(h)) h = lo;
    f.min_m = lo;
    f.max_m = hi;
    return f;
}

bool is_flat(const TerrainField& f) { return f.holes == 0 && f.max_m - f.min_m < 1e-9; }

std::string hfield_size(const TerrainField& f) {
    // MuJoCo needs a positive elevation; a flat field gets 1 mm, all at 0.
    const double elevation = std::max(f.max_m - f.min_m, 0.001);
    return num((f.cols - 1) * f.cell_m / 2) + " " + num((f.rows - 1) * f.cell_m / 2) + " " +
           num(elevation) + " 0.5";
}

std::string mjcf_with_terrain(const std::string& mjcf, const TerrainField& f) {
    const auto a = mjcf.find("<geom name=\"floor\"");
    const auto e = a == std::string::npos ? a : mjcf.find("/>", a);
    const auto asset = mjcf.find("<asset>");
    if (e == std::string::npos || asset == std::string::npos)
        throw Error("the MJCF has no floor plane to put the terrain in place of");
    const std::string floor = mjcf.substr(a, e + 2 - a);
    if (is_flat(f)) {
        // Flat ground stays MuJoCo's plane, at the ground's height: exact,
        // and several times faster than a field's many cell contacts.
        if (f.min_m == 0) return mjcf;
        return mjcf.substr(0, a) + "<geom name=\"floor\" pos=\"0 0 " + num(f.min_m) + "\"" +
               floor.substr(std::string("<geom name=\"floor\"").size()) + mjcf.substr(e + 2);
    }
    // The field's centre; its lowest point at the geom's z.
    const double cx = f.x0_m + (f.cols - 1) * f.cell_m / 2,
                 cy = f.y0_m + (f.rows - 1) * f.cell_m / 2;
    std::string geom = "<geom name=\"terrain\" type=\"hfield\" hfield=\"terrain\" pos=\"" +
                       num(cx) + " " + num(cy) + " " + num(f.min_m) + "\"";
    for (const char* key : {"contype", "conaffinity", "solref", "friction", "rgba"}) {
        const std::string v = attribute(floor, key);
        if (!v.empty()) geom += std::string(" ") + key + "=\"" + v + "\"";
    }
    geom += "/>";
    std::string out = mjcf.substr(0, a) + geom + mjcf.substr(e + 2);
    const std::string field = "\n    <hfield name=\"terrain\" nrow=\"" + std::to_string(f.rows) +
                              "\" ncol=\"" + std::to_string(f.cols) + "\" size=\"" +
                              hfield_size(f) + "\"/>";
    out.insert(asset + 7, field);
    return out;
}

}  // namespace gdl::physics
