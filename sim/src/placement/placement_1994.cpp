// The thesis' foot placement (Goetz 1994, chapter V and pfaqua.C's
// set_foot_intersection_segments / orient_foot / ground_contact), with the
// same segments, the same plane and the same one correction.
#include "placement/pad_geometry.hpp"
#include "placement/placement_methods.hpp"

#include <array>

namespace gdl::sim::detail {
namespace {

constexpr int kSectors = 3;
constexpr int kRaysPerSector = 10;  // RAYS_PER_SECTOR: one near the centre, nine on the rim
constexpr double kInnerRadius = 3.0;
constexpr double kAboveAnkle = 5.0;      // segments start 5 cm above the ball joint...
constexpr double kSegmentLength = 20.0;  // ...and look 20 cm down
constexpr double kCorrection = 2.5;      // terrain this far through the pad moves the plane
// ground_contact() orients a foot once the ball joint is less than 9 cm
// above the first segment's hit (the sole within 6 cm of the ground).
constexpr double kContactReach = 9.0;

class Placement1994 final : public FootPlacement {
public:
    explicit Placement1994(const PadGeometry& pad) : pad_(pad) {}
    std::string name() const override { return "1994"; }

    std::optional<PadContact> place(const TerrainQuery& terrain, const FootProbe& probe,
                                    std::vector<Segment>* cast) const override {
        // The thesis' two flags: only a foot being lowered and not yet on
        // the ground looks for it.
        if (!probe.moving_down || probe.in_contact) return std::nullopt;
        const Vec3d& sole = probe.sole_center;
        const double ankle = sole.y() + pad_.ankle_height;

        // Per sector: the inner segment at the sector's middle (60 degrees
        // into it), then nine rim segments at 120/9-degree steps starting
        // half a step into the sector.
        std::array<Segment, kSectors * kRaysPerSector> segs;
        const double step = 120.0 / (kRaysPerSector - 1);
        for (int s = 0; s < kSectors; ++s) {
            for (int k = 0; k < kRaysPerSector; ++k) {
                const double angle =
                    k == 0 ? 120.0 * s + 60.0 : step * (k - 1) + step / 2 + 120.0 * s;
                const double r = k == 0 ? kInnerRadius : pad_.radius;
                Vec3d from = sole + r * pad_direction(probe.heading_deg, angle);
                from.y() = ankle + kAboveAnkle;
                segs[std::size_t(s * kRaysPerSector + k)] =
                    Segment{from, from - Vec3d(0, kSegmentLength, 0)};
            }
        }
        std::array<SegmentHit, segs.size()> hits;
        terrain.intersect(segs.data(), segs.size(), kTerrainMask, hits.data());
        if (cast) cast->insert(cast->end(), segs.begin(), segs.end());

        // The highest hit of each sector. The thesis starts each from the
        // origin and would fit a plane through it for a sector that hit
        // nothing; here such a sector means no ground in reach yet.
        std::array<Vec3d, kSectors> contact;
        for (int s = 0; s < kSectors; ++s) {
            bool found = false;
            for (int k = 0; k < kRaysPerSector; ++k) {
                const SegmentHit& h = hits[std::size_t(s * kRaysPerSector + k)];
                if (h.hit && (!found || h.point.y() > contact[std::size_t(s)].y())) {
                    contact[std::size_t(s)] = h.point;
                    found = true;
                }
            }
            if (!found) return std::nullopt;
        }
        GroundPlane plane = plane_through(contact[0], contact[1], contact[2]);

        // One correction: per sector, the hit that rises most above the pad
        // in that orientation, if by 2.5 cm or more, replaces the sector's
        // point; the plane is fitted once more.
        bool corrected = false;
        for (int s = 0; s < kSectors; ++s) {
            double deepest = 0;
            int worst = -1;
            for (int k = 0; k < kRaysPerSector; ++k) {
                const SegmentHit& h = hits[std::size_t(s * kRaysPerSector + k)];
                if (!h.hit) continue;
                const double below = plane.height_at(h.point.x(), h.point.z()) - h.point.y();
                if (below < deepest) {  // strict, as orient_foot: the first of equals
                    deepest = below;
                    worst = s * kRaysPerSector + k;
                }
            }
            if (worst >= 0 && deepest <= -kCorrection) {
                contact[std::size_t(s)] = hits[std::size_t(worst)].point;
                corrected = true;
            }
        }
        if (corrected) plane = plane_through(contact[0], contact[1], contact[2]);

        PadContact out;
        out.sole_center = Vec3d(sole.x(), plane.height_at(sole.x(), sole.z()), sole.z());
        out.normal = plane.normal;
        out.contact_points.assign(contact.begin(), contact.end());
        out.corrected = corrected;
        out.contact = hits[0].hit && ankle - hits[0].point.y() < kContactReach;
        out.in_water = water_above(terrain, out.sole_center);
        return out;
    }

private:
    PadGeometry pad_;
};

}  // namespace

std::unique_ptr<FootPlacement> make_placement_1994(const PadGeometry& pad) {
    return std::make_unique<Placement1994>(pad);
}

}  // namespace gdl::sim::detail
