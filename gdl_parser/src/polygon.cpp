#include "polygon.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace gdl::detail {

double planarity_error(const Eigen::Vector3d* v, std::size_t n,
                       const Eigen::Vector3d& unit_normal) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) c += v[i];
    c /= double(n);
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i)
        worst = std::max(worst, std::abs((v[i] - c).dot(unit_normal)));
    return worst;
}

namespace {

// 2D coordinates in the polygon's plane, oriented so that counter-clockwise
// about the normal is counter-clockwise in 2D, into p[0..n).
void project(const Eigen::Vector3d* v, std::size_t n, const Eigen::Vector3d& normal,
             Eigen::Vector2d* p) {
    Eigen::Vector3d u = normal.unitOrthogonal();
    Eigen::Vector3d w = normal.cross(u);
    for (std::size_t i = 0; i < n; ++i) p[i] = {(v[i] - v[0]).dot(u), (v[i] - v[0]).dot(w)};
}

std::vector<Eigen::Vector2d> project(const Eigen::Vector3d* v, std::size_t n,
                                     const Eigen::Vector3d& normal) {
    std::vector<Eigen::Vector2d> p(n);
    project(v, n, normal, p.data());
    return p;
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

}  // namespace

bool is_convex(const Eigen::Vector3d* v, std::size_t n, const Eigen::Vector3d& unit_normal) {
    // A terrain of a million quads asks for each: no allocation below 9.
    constexpr std::size_t kOnStack = 8;
    Eigen::Vector2d on_stack[kOnStack];
    std::vector<Eigen::Vector2d> on_heap;
    Eigen::Vector2d* p = on_stack;
    if (n > kOnStack) {
        on_heap.resize(n);
        p = on_heap.data();
    }
    project(v, n, unit_normal, p);
    double scale = 0;
    for (std::size_t i = 0; i < n; ++i) scale = std::max(scale, p[i].cwiseAbs().maxCoeff());
    const double eps = 1e-12 * scale * scale;
    for (std::size_t i = 0; i < n; ++i)
        if (cross2(p[(i + n - 1) % n], p[i], p[(i + 1) % n]) < -eps) return false;
    // Turning one way only, it must also go around once only: a pentagram
    // turns one way too, but twice around. The turns of a closed polygon
    // add up to 2 pi k. A quad without a zero-length edge, turning no more
    // than pi at each corner, goes around twice only if every turn is pi:
    // one corner whose edges do not point back (a dot product >= 0, a turn
    // of at most pi / 2) settles it without the four atan2 below, the same
    // answer they give.
    bool all_back = true, zero_edge = false;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d d1 = p[i] - p[(i + n - 1) % n], d2 = p[(i + 1) % n] - p[i];
        zero_edge = zero_edge || d1.squaredNorm() == 0 || d2.squaredNorm() == 0;
        all_back = all_back && d1.dot(d2) < 0;
    }
    if (n == 4 && !zero_edge && !all_back) return true;
    double turning = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const auto& a = p[(i + n - 1) % n];
        const auto& b = p[i];
        const auto& c = p[(i + 1) % n];
        Eigen::Vector2d d1 = b - a, d2 = c - b;
        if (d1.squaredNorm() == 0 || d2.squaredNorm() == 0) continue;
        turning += std::atan2(d1.x() * d2.y() - d1.y() * d2.x(), d1.dot(d2));
    }
    return turning < 2 * M_PI + 1e-6;
}

void strip_order(std::uint32_t n, std::vector<std::uint32_t>& out) {
    out.push_back(0);
    if (n > 1) out.push_back(1);
    std::uint32_t lo = 2, hi = n - 1;
    bool take_high = true;
    while (lo <= hi) {
        out.push_back(take_high ? hi-- : lo++);
        take_high = !take_high;
    }
}

bool ear_clip(const Eigen::Vector3d* v, std::size_t n, const Eigen::Vector3d& unit_normal,
              std::vector<std::uint32_t>& out) {
    // Ear clipping over a linked ring. An ear test looks only at reflex
    // vertices (only they can lie inside an ear), and clipping re-tests only
    // the two neighbours: O(n * reflex) in all.
    auto p = project(v, n, unit_normal);
    double scale = 0;
    for (auto& q : p) scale = std::max(scale, q.cwiseAbs().maxCoeff());
    const double eps = 1e-12 * scale * scale;
    std::vector<std::uint32_t> next(n), prev(n);
    for (std::size_t i = 0; i < n; ++i) {
        next[i] = std::uint32_t((i + 1) % n);
        prev[i] = std::uint32_t((i + n - 1) % n);
    }
    auto turn = [&](std::uint32_t i) { return cross2(p[prev[i]], p[i], p[next[i]]); };
    std::vector<std::uint32_t> reflex;
    std::vector<char> is_reflex(n, 0), removed(n, 0);
    for (std::uint32_t i = 0; i < n; ++i)
        if (turn(i) < -eps) {
            is_reflex[i] = 1;
            reflex.push_back(i);
        }
    auto inside = [&](const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      const Eigen::Vector2d& c) {
        return cross2(a, b, q) >= -eps && cross2(b, c, q) >= -eps && cross2(c, a, q) >= -eps;
    };
    auto is_ear = [&](std::uint32_t i) {
        if (is_reflex[i]) return false;
        std::uint32_t a = prev[i], c = next[i];
        if (turn(i) <= eps) return true;  // a collinear vertex clips away for free
        for (std::uint32_t j : reflex) {
            if (removed[j] || !is_reflex[j] || j == a || j == c) continue;
            if ((p[j] - p[a]).squaredNorm() <= eps || (p[j] - p[c]).squaredNorm() <= eps) continue;
            if (inside(p[j], p[a], p[i], p[c])) return false;
        }
        return true;
    };
    const std::size_t start = out.size();
    std::size_t left = n;
    std::uint32_t i = 0;
    std::size_t misses = 0;
    while (left > 3) {
        if (is_ear(i)) {
            std::uint32_t a = prev[i], c = next[i];
            if (turn(i) > eps) out.insert(out.end(), {a, i, c});
            removed[i] = 1;
            next[a] = c;
            prev[c] = a;
            --left;
            for (std::uint32_t k : {a, c})
                if (is_reflex[k] && turn(k) >= -eps) is_reflex[k] = 0;
            misses = 0;
            i = c;
        } else {
            i = next[i];
            if (++misses > left) {  // once around without an ear: not simple
                out.resize(start);
                return false;
            }
        }
    }
    if (turn(i) > eps) out.insert(out.end(), {prev[i], i, next[i]});
    return true;
}

}  // namespace gdl::detail
