// Geometry shared by the foot-placement methods and the ground truth: the
// pad's frame from its heading, planes over the ground, the water test.
#pragma once

#include "gdl/sim/foot_placement.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace gdl::sim::detail {

inline constexpr double kPi = 3.14159265358979323846;

// A horizontal unit vector `angle_deg` counter-clockwise (seen from above,
// a right-handed turn about +Y) from the pad's heading; heading 0 is +X.
inline Vec3d pad_direction(double heading_deg, double angle_deg) {
    const double a = (heading_deg + angle_deg) * kPi / 180.0;
    return {std::cos(a), 0.0, -std::sin(a)};
}

// A non-vertical plane, by a point on it and its upward unit normal.
struct GroundPlane {
    Vec3d point = Vec3d::Zero();
    Vec3d normal = Vec3d::UnitY();
    double height_at(double x, double z) const {
        return point.y() -
               (normal.x() * (x - point.x()) + normal.z() * (z - point.z())) / normal.y();
    }
};

// The plane through three points, normal upward. Collinear points (or three
// above one another) define none: the level plane through the highest.
GroundPlane plane_through(const Vec3d& a, const Vec3d& b, const Vec3d& c);

// Whether a water surface lies above `sole` (an upward segment to the top
// of the world, water mask only).
bool water_above(const TerrainQuery& terrain, const Vec3d& sole);

}  // namespace gdl::sim::detail
