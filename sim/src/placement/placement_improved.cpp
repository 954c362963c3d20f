// The improved foot placement: a dense pattern and the support plane, the
// plane a rigid pad loaded at its centre comes to rest on (sim/README.md).
//
// The support plane is the lowest plane, at the pad's centre, with no
// sampled terrain point above it. Written as a linear programme in the
// plane's height a and slopes (b, c) at the centre c0,
//     minimise a  subject to  a + b dx_i + c dz_i >= y_i  for every sample i,
// its dual picks three samples whose horizontal triangle contains c0 (the
// pad's load lies within its support, so it does not tip) and maximises
// their plane's height there. That dual is solved by pivoting: start from
// three rim samples around the centre; while some sample rises above the
// plane, bring in the one that rises most (the largest penetration) and drop
// the corner whose removal keeps the centre inside the triangle (the
// simplex ratio test). Each pivot raises the plane at the centre, so it ends
// on the facet of the samples' upper convex hull above the centre: exactly
// the plane, on a step or a ridge, not the 1994 plane through three highest
// points that may all lie on one half of the pad (thesis Figure 20).
#include "placement/pad_geometry.hpp"
#include "placement/placement_methods.hpp"

#include <Eigen/Dense>

#include <array>

namespace gdl::sim::detail {
namespace {

// Rings of a pattern: radius as a fraction of the pad's, samples on it, and
// the first one's angle (degrees from the heading).
struct Ring {
    double fraction;
    int count;
    double first_deg;
};
// A landing's: 133 samples, at most 6 cm apart and 3 cm on the outer
// rings, against the 1994 pattern's 20 cm blind spots. Until 2026-12-21
// every probe cast the coarse pattern below: on rolling ground the terrain
// between its samples rose up to 0.47 cm into the pad, 0.20 cm now
// (sim/README.md, "improved").
constexpr std::array<Ring, 7> kDense{{{0.0, 1, 0.0},
                                      {1.0 / 6, 4, 22.5},
                                      {1.0 / 3, 16, 0.0},
                                      {0.5, 12, 7.5},
                                      {2.0 / 3, 32, 0.0},
                                      {5.0 / 6, 20, 4.5},
                                      {1.0, 48, 0.0}}};
// A descent's early contact (FootProbe::contact_only): 49 samples, 6 cm
// apart, each ring turned half a step against the one inside it.
constexpr std::array<Ring, 4> kCoarse{
    {{0.0, 1, 0.0}, {1.0 / 3, 8, 22.5}, {2.0 / 3, 16, 0.0}, {1.0, 24, 7.5}}};
constexpr std::size_t kMaxSamples = 1 + 4 + 16 + 12 + 32 + 20 + 48;
constexpr double kAbove = 30.0;  // segments start this far above the sole (a 45-degree slope's rim)
constexpr double kLength = 60.0;     // and reach as far below it
constexpr double kTouch = 1.0;       // the sole this close above the plane touches down
constexpr double kTolerance = 1e-7;  // cm: a sample this little above the plane is on it
constexpr int kMaxPivots = 200;

struct Sample {
    Vec3d point;  // the hit, or the segment's end where nothing was hit (ground lower still)
    bool hit = false;
};

// Barycentric coordinates of q in triangle (a, b, c), horizontally (x, z).
Eigen::Vector3d barycentric(const Vec3d& a, const Vec3d& b, const Vec3d& c, double qx, double qz) {
    const double d = (b.x() - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (b.z() - a.z());
    const double l1 = ((qx - a.x()) * (c.z() - a.z()) - (c.x() - a.x()) * (qz - a.z())) / d;
    const double l2 = ((b.x() - a.x()) * (qz - a.z()) - (qx - a.x()) * (b.z() - a.z())) / d;
    return {1.0 - l1 - l2, l1, l2};
}

class PlacementImproved final : public FootPlacement {
public:
    explicit PlacementImproved(const PadGeometry& pad) : pad_(pad) {}
    std::string name() const override { return "improved"; }

    std::optional<PadContact> place(const TerrainQuery& terrain, const FootProbe& probe,
                                    std::vector<Segment>* cast) const override {
        if (!probe.moving_down || probe.in_contact) return std::nullopt;
        const Vec3d& sole = probe.sole_center;
        const Ring* rings = probe.contact_only ? kCoarse.data() : kDense.data();
        const std::size_t ring_count = probe.contact_only ? kCoarse.size() : kDense.size();

        std::array<Segment, kMaxSamples> segs;
        std::size_t n = 0;
        for (std::size_t r = 0; r < ring_count; ++r) {
            const Ring& ring = rings[r];
            for (int k = 0; k < ring.count; ++k) {
                Vec3d from = sole + ring.fraction * pad_.radius *
                                        pad_direction(probe.heading_deg,
                                                      ring.first_deg + 360.0 * k / ring.count);
                from.y() = sole.y() + kAbove;
                segs[n++] = Segment{from, from - Vec3d(0, kLength, 0)};
            }
        }
        std::array<SegmentHit, kMaxSamples> hits;
        terrain.intersect(segs.data(), n, kTerrainMask, hits.data());
        if (cast) cast->insert(cast->end(), segs.begin(), segs.begin() + std::ptrdiff_t(n));

        std::array<Sample, kMaxSamples> samples;
        bool any = false;
        for (std::size_t i = 0; i < n; ++i) {
            samples[i] = {hits[i].hit ? hits[i].point : segs[i].to, hits[i].hit};
            any = any || hits[i].hit;
        }
        if (!any) return std::nullopt;

        // Three rim samples a third of the rim apart contain the centre.
        const std::size_t rim_count = std::size_t(rings[ring_count - 1].count);
        const std::size_t rim = n - rim_count;
        const std::array<std::size_t, 3> first{rim, rim + rim_count / 3, rim + 2 * rim_count / 3};
        std::array<std::size_t, 3> corner = first;
        const GroundPlane plane = support_plane(samples.data(), n, corner, sole);

        PadContact out;
        out.sole_center = Vec3d(sole.x(), plane.height_at(sole.x(), sole.z()), sole.z());
        out.normal = plane.normal;
        for (std::size_t c : corner) out.contact_points.push_back(samples[c].point);
        out.corrected = corner != first;
        out.contact = sole.y() <= out.sole_center.y() + kTouch;
        out.in_water = water_above(terrain, out.sole_center);
        return out;
    }

private:
    static GroundPlane support_plane(const Sample* s, std::size_t count,
                                     std::array<std::size_t, 3>& corner, const Vec3d& centre) {
        GroundPlane plane;
        for (int pivot = 0; pivot < kMaxPivots; ++pivot) {
            plane = plane_through(s[corner[0]].point, s[corner[1]].point, s[corner[2]].point);
            // Dantzig's rule (the largest penetration) enters; after many
            // pivots Bland's rule (the first one above) cannot cycle.
            std::size_t enter = count;
            double most = kTolerance;
            for (std::size_t i = 0; i < count; ++i) {
                const double above =
                    s[i].point.y() - plane.height_at(s[i].point.x(), s[i].point.z());
                if (above > most) {
                    most = above;
                    enter = i;
                    if (pivot > kMaxPivots / 2) break;
                }
            }
            if (enter == count) break;
            const Vec3d& a = s[corner[0]].point;
            const Vec3d& b = s[corner[1]].point;
            const Vec3d& c = s[corner[2]].point;
            const Eigen::Vector3d lambda = barycentric(a, b, c, centre.x(), centre.z());
            const Eigen::Vector3d mu = barycentric(a, b, c, s[enter].point.x(), s[enter].point.z());
            int leave = -1;
            double ratio = 0;
            for (int k = 0; k < 3; ++k) {
                if (mu[k] <= 1e-9) continue;
                const double r = std::max(0.0, lambda[k]) / mu[k];
                if (leave < 0 || r < ratio) {
                    leave = k;
                    ratio = r;
                }
            }
            if (leave < 0) break;  // cannot happen: the coordinates sum to 1
            corner[std::size_t(leave)] = enter;
        }
        return plane;
    }

    PadGeometry pad_;
};

}  // namespace

std::unique_ptr<FootPlacement> make_placement_improved(const PadGeometry& pad) {
    return std::make_unique<PlacementImproved>(pad);
}

}  // namespace gdl::sim::detail
