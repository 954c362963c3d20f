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
Eigen::Vector3d newell_normal(const Eigen::Vector3d* v, std::size_t n);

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
