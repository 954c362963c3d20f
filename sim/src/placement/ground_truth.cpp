// Dense-sampling metrics of a placed pad against the true terrain.
#include <Eigen/Geometry>
#include "gdl/sim/ground_truth.hpp"

#include "placement/pad_geometry.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <functional>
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
    auto rise = [&](const Segment& seg, const SegmentHit& h) {
        return h.point.y() - (seg.from.y() - options.reach_above_cm);
    };
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d aty = Eigen::Vector3d::Zero();
    const Vec3d& c = pad.sole_center;
    std::vector<std::pair<double, std::size_t>> ranked;
    for (std::size_t i = 0; i < segs.size(); ++i) {
        if (!hits[i].hit) continue;
        ++out.hits;
        ranked.emplace_back(rise(segs[i], hits[i]), i);
        // Least squares y = a + b dx + c dz about the pad's centre.
        const Vec3d& h = hits[i].point;
        const Eigen::Vector3d row(1.0, h.x() - c.x(), h.z() - c.z());
        ata += row * row.transpose();
        aty += row * (h.y() - c.y());
    }
    if (ranked.empty()) return out;

    // The highest terrain lies between samples as often as on one: around
    // the three highest, a 7 x 7 grid at a quarter of the sample spacing
    // finds it to a sixteenth of the error (a pad that touches the terrain
    // at a point would otherwise show a gap of the sampling's making).
    std::partial_sort(ranked.begin(),
                      ranked.begin() + std::ptrdiff_t(std::min<std::size_t>(3, ranked.size())),
                      ranked.end(), std::greater<>());
    double highest = ranked.front().first;
    const double step = geometry.radius * std::sqrt(detail::kPi / n) / 4;
    std::vector<Segment> fine;
    for (std::size_t k = 0; k < std::min<std::size_t>(3, ranked.size()); ++k) {
        const Vec3d at = segs[ranked[k].second].from - Vec3d(0, options.reach_above_cm, 0);
        for (int u = -3; u <= 3; ++u) {
            for (int v = -3; v <= 3; ++v) {
                Vec3d p = at + step * (u * e1 + v * e2);
                // The sole is a closed disc: a grid point past the rim is
                // taken onto the rim, so a pad resting on its edge is
                // measured at that edge (the spiral stops just inside it).
                const double d = (p - c).norm();
                if (d > geometry.radius) p = c + (p - c) * (geometry.radius / d);
                fine.push_back(Segment{p + Vec3d(0, options.reach_above_cm, 0),
                                       p - Vec3d(0, options.reach_below_cm, 0)});
            }
        }
    }
    std::vector<SegmentHit> fine_hits(fine.size());
    terrain.intersect(fine.data(), fine.size(), options.mask, fine_hits.data());
    for (std::size_t i = 0; i < fine.size(); ++i)
        if (fine_hits[i].hit) highest = std::max(highest, rise(fine[i], fine_hits[i]));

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
