// The foot-placement registry and the geometry the methods share.
#include "gdl/sim/foot_placement.hpp"

#include "gdl/diagnostics.hpp"
#include "placement/pad_geometry.hpp"
#include "placement/placement_methods.hpp"

#include <algorithm>

namespace gdl::sim {

FootPlacement::~FootPlacement() = default;

std::vector<std::string> placement_names() { return {"1994", "improved"}; }

std::unique_ptr<FootPlacement> make_placement(std::string_view name, const PadGeometry& pad) {
    if (name == "1994") return detail::make_placement_1994(pad);
    if (name == "improved") return detail::make_placement_improved(pad);
    throw gdl::Error("unknown foot placement '" + std::string(name) + "' (known: 1994, improved)");
}

namespace detail {

GroundPlane plane_through(const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    GroundPlane p;
    Vec3d n = (b - a).cross(c - a);
    const double len = n.norm();
    if (!(len > 0) || std::abs(n.y()) < 1e-9 * len) {
        p.point = a.y() >= b.y() && a.y() >= c.y() ? a : b.y() >= c.y() ? b : c;
        return p;
    }
    if (n.y() < 0) n = -n;
    p.point = a;
    p.normal = n / len;
    return p;
}

bool water_above(const TerrainQuery& terrain, const Vec3d& sole) {
    const double top = terrain.bounds().max.y() + 1.0;
    if (!(top > sole.y())) return false;
    return terrain.intersect(Segment{sole, Vec3d(sole.x(), top, sole.z())}, kWaterMask).hit;
}

}  // namespace detail
}  // namespace gdl::sim
