// Ground-plane geometry of the simulation: the support polygon's margin,
// the plane of the standing feet, the body attitude it implies, the terrain
// under a pad.
#include "simulation/simulation_state.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace gdl::sim {
namespace {

using P2 = std::array<double, 2>;

double cross(const P2& o, const P2& a, const P2& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

double segment_distance(const P2& p, const P2& a, const P2& b) {
    double dx = b[0] - a[0], dz = b[1] - a[1];
    double len2 = dx * dx + dz * dz;
    double t =
        len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dz) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(p[0] - (a[0] + t * dx), p[1] - (a[1] + t * dz));
}

// Andrew's monotone chain, counter-clockwise, collinear points dropped.
std::vector<P2> convex_hull(std::vector<P2> pts) {
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3) return pts;
    std::vector<P2> h(2 * pts.size());
    std::size_t k = 0;
    for (const P2& p : pts) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0) --k;
        h[k++] = p;
    }
    for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
        while (k >= lower && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
        h[k++] = pts[i];
    }
    h.resize(k - 1);
    return h;
}

}  // namespace

double support_margin(const P2& p, std::vector<P2> points) {
    std::vector<P2> hull = convex_hull(std::move(points));
    if (hull.empty()) return -std::numeric_limits<double>::infinity();
    if (hull.size() == 1) return -std::hypot(p[0] - hull[0][0], p[1] - hull[0][1]);
    double nearest = std::numeric_limits<double>::infinity();
    bool inside = hull.size() >= 3;
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const P2& a = hull[i];
        const P2& b = hull[(i + 1) % hull.size()];
        nearest = std::min(nearest, segment_distance(p, a, b));
        if (cross(a, b, p) < 0) inside = false;
    }
    return inside ? nearest : -nearest;
}

bool fit_ground_plane(const std::vector<Vec3d>& pts, double& a, double& b, double& c) {
    if (pts.size() < 3) return false;
    // Centred normal equations: well conditioned far from the origin.
    Vec3d mean = Vec3d::Zero();
    for (const Vec3d& p : pts) mean += p;
    mean /= double(pts.size());
    Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
    Eigen::Vector2d r = Eigen::Vector2d::Zero();
    for (const Vec3d& p : pts) {
        double dx = p.x() - mean.x(), dz = p.z() - mean.z(), dy = p.y() - mean.y();
        m(0, 0) += dx * dx, m(0, 1) += dx * dz, m(1, 1) += dz * dz;
        r(0) += dx * dy, r(1) += dz * dy;
    }
    m(1, 0) = m(0, 1);
    if (std::abs(m.determinant()) < 1e-6 * std::max(1.0, m.trace() * m.trace())) return false;
    Eigen::Vector2d ab = m.ldlt().solve(r);
    a = ab(0), b = ab(1);
    c = mean.y() - a * mean.x() - b * mean.z();
    return true;
}

void attitude_from_normal(const Vec3d& up, double heading_deg, double& roll_deg,
                          double& pitch_deg) {
    constexpr double kDeg = 3.14159265358979323846 / 180.0;
    // The up vector in the robotics frame (X north = world X, Y east = world
    // Z, Z down = -world Y), then in the body's heading.
    double nx = up.x(), ny = up.z(), nz = -up.y();
    double c = std::cos(heading_deg * kDeg), s = std::sin(heading_deg * kDeg);
    double bx = c * nx + s * ny, by = -s * nx + c * ny, bz = nz;
    // The body's up axis, Rz(yaw) Ry(pitch) Rx(roll) (0, 0, -1), is
    // (-sin(pitch) cos(roll), sin(roll), -cos(pitch) cos(roll)) in the heading.
    roll_deg = std::asin(std::clamp(by, -1.0, 1.0)) / kDeg;
    pitch_deg = std::atan2(-bx, -bz) / kDeg;
}

double terrain_top(const World& world, double x, double z, double radius, double below) {
    double top = std::numeric_limits<double>::quiet_NaN();
    auto probe = [&](double px, double pz) {
        if (auto h = world.ground_below(px, pz, kTerrainMask, below))
            top = std::isnan(top) ? h->point.y() : std::max(top, h->point.y());
    };
    probe(x, z);
    for (int i = 0; i < 8; ++i) {
        double a = i * 3.14159265358979323846 / 4;
        probe(x + radius * std::cos(a), z + radius * std::sin(a));
    }
    return top;
}

}  // namespace gdl::sim
