// Dense-sampling metrics of a placed pad against the true terrain.
#include <Eigen/Geometry>
#include "gdl/sim/ground_truth.hpp"

#include "pad_geometry.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace gdl::sim {

PadTruth measure_pad(const TerrainQuery& terrain, const PadContact& pad,
                     const PadGeometry& geometry, const TruthOptions& options) {
    PadTruth out;
    const int n = std::max(options.samples, 1);
    out.samples = n;
    const Vec3d normal = pad.normal.normalized();
    // Two directions in the sole's plane.
    const Vec3d seed = std::abs(normal.x()) < 0.9 ? Vec3d::UnitX() : Vec3d::UnitZ();
    const Vec3d e1 = normal.cross(seed).normalized();
    const Vec3d e2 = normal.cross(e1);

    // A sunflower (Vogel) pattern: equal area per sample over the whole disc,
    // rim included, and no alignment with the placements' rings or sectors.
    const double golden = detail::kPi * (3.0 - std::sqrt(5.0));
    std::vector<Segment> segs(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double r = geometry.radius * std::sqrt((i + 0.5) / n);
        const double a = golden * i;
        const Vec3d p = pad.sole_center + r * (std::cos(a) * e1 + std::sin(a) * e2);
        segs[std::size_t(i)] = Segment{p + Vec3d(0, options.reach_above_cm, 0),
                                       p - Vec3d(0, options.reach_below_cm, 0)};
    }
    std::vector<SegmentHit> hits(segs.size());
    terrain.intersect(segs.data(), segs.size(), options.mask, hits.data());

    // Heights are vertical, as the 1994 correction measured them: terrain
    // height minus the sole's height at the same (x, z).
    double highest = -1e300;
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d aty = Eigen::Vector3d::Zero();
    const Vec3d& c = pad.sole_center;
    for (std::size_t i = 0; i < segs.size(); ++i) {
        if (!hits[i].hit) continue;
        ++out.hits;
        const Vec3d& h = hits[i].point;
        const double sole_y = segs[i].from.y() - options.reach_above_cm;
        highest = std::max(highest, h.y() - sole_y);
        // Least squares y = a + b dx + c dz about the pad's centre.
        const Eigen::Vector3d row(1.0, h.x() - c.x(), h.z() - c.z());
        ata += row * row.transpose();
        aty += row * (h.y() - c.y());
    }
    if (out.hits < std::max(3, n / 10)) return out;
    out.penetration_cm = std::max(0.0, highest);
    out.gap_cm = std::max(0.0, -highest);
    const Eigen::Vector3d abc = ata.ldlt().solve(aty);
    const Vec3d fitted = Vec3d(-abc[1], 1.0, -abc[2]).normalized();
    const double cosang = std::clamp(fitted.dot(normal), -1.0, 1.0);
    out.orientation_error_deg = std::acos(cosang) * 180.0 / detail::kPi;
    out.valid = std::isfinite(out.orientation_error_deg);
    return out;
}

}  // namespace gdl::sim
