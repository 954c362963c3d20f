// Segment queries against the world's surfaces, by mask.
//
// Masks are the 1994 simulation's Performer intersection masks: a segment
// tests only the surfaces whose mask shares a bit with its own, so a foot's
// segments (terrain only) pass through a water surface to the bottom.
//
// Precision: coordinates are double world centimetres at this interface.
// The Embree implementation holds vertices as float relative to a local
// origin (the world's bounding-box centre), so the rounding is that of the
// distance d from the centre, not from the world origin: at most d x 6e-8
// (6e-5 cm at 10 m, 6e-4 cm at 100 m). Hit points are recomputed in double
// from the segment and the hit fraction.
#pragma once

#include "gdl/scene.hpp"

#include <cstddef>
#include <cstdint>

namespace gdl::sim {

using gdl::Vec3d;

inline constexpr std::uint32_t kTerrainMask = 0x0008;
inline constexpr std::uint32_t kWaterMask = 0x0004;

// A line segment in world centimetres, tested from `from` toward `to`.
struct Segment {
    Vec3d from = Vec3d::Zero();
    Vec3d to = Vec3d::Zero();
};

// The first surface a segment meets (the one nearest `from`).
struct SegmentHit {
    bool hit = false;
    double t = 0;  // fraction along from->to, 0..1
    Vec3d point = Vec3d::Zero();
    Vec3d normal = Vec3d::Zero();  // unit geometric normal, facing `from`
    std::uint32_t mask = 0;        // the mask of the surface hit
    std::uint32_t surface = 0;     // index of the surface hit (World::surfaces())
};

class TerrainQuery {
public:
    virtual ~TerrainQuery();
    // The first surface along the segment whose mask shares a bit with `mask`.
    virtual SegmentHit intersect(const Segment& segment, std::uint32_t mask) const = 0;
    // Many segments at once (out[i] for segments[i]); the default loops.
    virtual void intersect(const Segment* segments, std::size_t n, std::uint32_t mask,
                           SegmentHit* out) const;
    // Of every surface, whatever its mask.
    virtual gdl::Box bounds() const = 0;
};

}  // namespace gdl::sim
