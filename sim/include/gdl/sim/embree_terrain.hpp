// The Embree 3 implementation of TerrainQuery: one RTCScene, one triangle
// geometry per surface carrying the surface's mask (rtcSetGeometryMask), one
// rtcIntersect1 per segment with the segment's mask and tfar = its length.
//
// Vertices are stored as float relative to `origin()` (the world's
// bounding-box centre, rounded to whole centimetres so that the same world
// gets the same floats however it was read): a float at distance d from the
// origin is rounded by at most d * 6e-8, e.g. 6e-5 cm at 10 m. Segments are shifted
// by the same origin in double before the conversion, and hit points are
// recomputed in double from the segment and the hit fraction.
//
// Deterministic: the device runs one build thread and the geometry is given
// in a canonical order (World sorts it), so the same world builds the same
// BVH and the same segment gets the same hit, bit for bit, on every run.
#pragma once

#include "gdl/sim/terrain.hpp"
#include "gdl/sim/world.hpp"

#include <vector>

typedef struct RTCDeviceTy* RTCDevice;
typedef struct RTCSceneTy* RTCScene;
struct RTCIntersectContext;

namespace gdl::sim {

class EmbreeTerrain final : public TerrainQuery {
public:
    // Throws gdl::Error when Embree cannot be started or lacks ray masks.
    explicit EmbreeTerrain(const std::vector<Surface>& surfaces);
    ~EmbreeTerrain() override;
    EmbreeTerrain(const EmbreeTerrain&) = delete;
    EmbreeTerrain& operator=(const EmbreeTerrain&) = delete;

    using TerrainQuery::intersect;
    SegmentHit intersect(const Segment& segment, std::uint32_t mask) const override;
    void intersect(const Segment* segments, std::size_t n, std::uint32_t mask,
                   SegmentHit* out) const override;
    gdl::Box bounds() const override { return bounds_; }

    // For benchmarks that query the same scene directly.
    RTCScene scene() const { return scene_; }
    const Vec3d& origin() const { return origin_; }

private:
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    Vec3d origin_ = Vec3d::Zero();
    gdl::Box bounds_;
    std::vector<std::uint32_t> masks_;  // per geometry id
};

}  // namespace gdl::sim
