// Polygon geometry for the lowering: Newell normals, planarity, convexity,
// and triangulation (the 1994 loader's strip order for convex polygons, ear
// clipping for concave ones).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace gdl::detail {

// Newell's method: a vector normal to the polygon whose length is twice its
// area (projected on its best plane). Works for concave and non-planar loops.
// `n` a count, or a std::integral_constant for a terrain's triangles and
// quads (the loop unrolled, the same operations in the same order).
template <typename Count>
Eigen::Vector3d newell_normal(const Eigen::Vector3d* v, Count n) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    // Relative to the first vertex: far from the origin, products of large
    // coordinates would cancel catastrophically.
    const Eigen::Vector3d o = v[0];
    for (std::size_t i = 0; i < std::size_t(n); ++i) {
        // i + 1 wrapped without a division: a terrain asks this per triangle.
        Eigen::Vector3d a = v[i] - o, b = v[i + 1 == std::size_t(n) ? 0 : i + 1] - o;
        sum.x() += (a.y() - b.y()) * (a.z() + b.z());
        sum.y() += (a.z() - b.z()) * (a.x() + b.x());
        sum.z() += (a.x() - b.x()) * (a.y() + b.y());
    }
    return sum;
}

// The largest distance of a vertex from the plane through the centroid with
// normal `unit_normal`.
double planarity_error(const Eigen::Vector3d* v, std::size_t n, const Eigen::Vector3d& unit_normal);

// True when the polygon, seen along `unit_normal`, is convex and simple
// (turns one way only, once around).
bool is_convex(const Eigen::Vector3d* v, std::size_t n, const Eigen::Vector3d& unit_normal);

// The thesis loader's strip order 1, 2, N, 3, N-1, 4, ... (0-based indices).
void strip_order(std::uint32_t n, std::vector<std::uint32_t>& out);

// Ear clipping in the plane of `unit_normal`; appends 3 indices per triangle,
// each counter-clockwise about the normal. Returns false when the polygon is
// not simple (no ear can be found); `out` is then left as it was.
bool ear_clip(const Eigen::Vector3d* v, std::size_t n, const Eigen::Vector3d& unit_normal,
              std::vector<std::uint32_t>& out);

}  // namespace gdl::detail
