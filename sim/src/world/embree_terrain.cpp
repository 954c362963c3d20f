// TerrainQuery on Embree 3 (see embree_terrain.hpp for precision and
// determinism).
#include "gdl/sim/embree_terrain.hpp"

#include "gdl/diagnostics.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace gdl::sim {
namespace {

[[noreturn]] void fail_embree(RTCDevice device, const std::string& what) {
    const RTCError code = device ? rtcGetDeviceError(device) : RTC_ERROR_UNKNOWN;
    throw gdl::Error("terrain: Embree could not " + what + " (error " + std::to_string(int(code)) +
                     ")");
}

}  // namespace

EmbreeTerrain::EmbreeTerrain(const std::vector<Surface>& surfaces) {
    for (const Surface& s : surfaces)
        for (const Vec3d& v : s.vertices) bounds_.extend(v);
    if (!bounds_.empty()) origin_ = ((bounds_.min + bounds_.max) * 0.5).array().round().matrix();

    // One build thread: the BVH (and so the order in which ties on shared
    // edges are met) is the same on every run, and the build does not take
    // cores the simulation's callers may be using.
    device_ = rtcNewDevice("threads=1");
    if (!device_) fail_embree(nullptr, "start a device");
    if (!rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_RAY_MASK_SUPPORTED)) {
        rtcReleaseDevice(device_);
        throw gdl::Error("terrain: this Embree was built without ray masks (EMBREE_RAY_MASK)");
    }
    scene_ = rtcNewScene(device_);
    // Robust: conservative traversal and a watertight triangle test, so a
    // segment through a shared edge or vertex of a mesh finds the ground.
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    for (const Surface& s : surfaces) {
        if (s.triangles.empty()) {
            masks_.push_back(s.mask);
            continue;  // keep geometry ids equal to surface indices
        }
        RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), s.vertices.size()));
        auto* t = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(unsigned), s.triangles.size()));
        if (!v || !t)
            fail_embree(device_, "allocate " + std::to_string(s.triangles.size()) +
                                     " triangles of " + s.file);
        for (std::size_t i = 0; i < s.vertices.size(); ++i)
            for (int k = 0; k < 3; ++k) v[3 * i + k] = float(s.vertices[i][k] - origin_[k]);
        for (std::size_t i = 0; i < s.triangles.size(); ++i)
            for (int k = 0; k < 3; ++k) t[3 * i + k] = s.triangles[i][k];
        rtcSetGeometryMask(g, s.mask);
        rtcCommitGeometry(g);
        const unsigned id = rtcAttachGeometry(scene_, g);
        rtcReleaseGeometry(g);
        if (id != masks_.size()) fail_embree(device_, "number its geometry in order");
        masks_.push_back(s.mask);
    }
    rtcCommitScene(scene_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) fail_embree(device_, "build the scene");
}

EmbreeTerrain::~EmbreeTerrain() {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
}

namespace {

// A segment as Embree's ray: from its start (shifted by the scene's origin)
// along its unit direction for its length. False (nothing to ask) for a
// segment of no length, or of none that is finite.
bool make_ray(const Segment& segment, const Vec3d& origin, std::uint32_t mask, RTCRayHit& rh,
              double& length, Vec3d& dir) {
    const Vec3d d = segment.to - segment.from;
    length = d.norm();
    if (!(length > 0) || !std::isfinite(length)) return false;
    dir = d * (1.0 / length);
    const Vec3d org = segment.from - origin;
    rh.ray.org_x = float(org.x());
    rh.ray.org_y = float(org.y());
    rh.ray.org_z = float(org.z());
    rh.ray.dir_x = float(dir.x());
    rh.ray.dir_y = float(dir.y());
    rh.ray.dir_z = float(dir.z());
    rh.ray.tnear = 0.f;
    rh.ray.tfar = float(length);
    rh.ray.time = 0.f;
    rh.ray.mask = mask;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return true;
}

// The answer to a ray make_ray made: the hit fraction, the point recomputed in
// double from the segment, the unit normal facing the segment's start.
void finish_hit(const Segment& segment, const RTCRayHit& rh, double length, const Vec3d& dir,
                const std::vector<std::uint32_t>& masks, SegmentHit& hit) {
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        hit = SegmentHit{};
        return;
    }
    const Vec3d d = segment.to - segment.from;
    hit.hit = true;
    hit.t = std::min(1.0, double(rh.ray.tfar) / length);
    hit.point = segment.from + hit.t * d;
    Vec3d n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    const double nn = n.norm();
    if (n.dot(dir) > 0) n = -n;  // face `from`
    hit.normal = nn > 0 ? Vec3d(n * (1.0 / nn)) : Vec3d(-dir);
    hit.surface = rh.hit.geomID;
    hit.mask = masks[rh.hit.geomID];
}

}  // namespace

SegmentHit EmbreeTerrain::intersect(const Segment& segment, std::uint32_t mask) const {
    SegmentHit hit;
    intersect(&segment, 1, mask, &hit);
    return hit;
}

void EmbreeTerrain::intersect(const Segment* segments, std::size_t n, std::uint32_t mask,
                              SegmentHit* out) const {
    // One rtcIntersect1 per segment, as the 1994 pfSegsIsectNode answered a
    // foot's 30, with one context for the batch. Up to 32 at a time in three
    // passes: the rays, the queries back to back, then the answers. Each
    // segment's arithmetic is its own, so the answers are those of one query
    // after another, to the bit; the square roots and divisions of one pass do
    // not wait on one another, nor the queries on them. A single segment is a
    // batch of one.
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    constexpr std::size_t kBatch = 32;
    RTCRayHit rh[kBatch];
    double length[kBatch];
    Vec3d dir[kBatch];
    bool asked[kBatch];
    for (std::size_t base = 0; base < n; base += kBatch) {
        const std::size_t m = std::min(kBatch, n - base);
        for (std::size_t i = 0; i < m; ++i)
            asked[i] = make_ray(segments[base + i], origin_, mask, rh[i], length[i], dir[i]);
        for (std::size_t i = 0; i < m; ++i)
            if (asked[i]) rtcIntersect1(scene_, &context, &rh[i]);
        for (std::size_t i = 0; i < m; ++i) {
            if (asked[i])
                finish_hit(segments[base + i], rh[i], length[i], dir[i], masks_, out[base + i]);
            else
                out[base + i] = SegmentHit{};
        }
    }
}

}  // namespace gdl::sim
