#include "key_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace gdl {
namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

// error(i, j, k): sample k's error when interpolated between keys i and j.
// must_split(i, j): the segment may not stay one piece whatever its errors.
using Error = std::function<double(std::size_t, std::size_t, std::size_t)>;
using MustSplit = std::function<bool(std::size_t, std::size_t)>;

ReducedKeys reduce(std::size_t n, double tolerance, const Error& error,
                   const MustSplit& must_split) {
    ReducedKeys r;
    if (n == 0) return r;
    if (tolerance <= 0 || n <= 2) {
        for (std::size_t i = 0; i < n; ++i) r.keys.push_back(i);
        return r;
    }
    std::vector<bool> key(n, false);
    key.front() = key.back() = true;
    // An explicit stack, not recursion: a long recording of a jittery track
    // may split thousands of times.
    std::vector<std::pair<std::size_t, std::size_t>> todo{{0, n - 1}};
    while (!todo.empty()) {
        const auto [i, j] = todo.back();
        todo.pop_back();
        if (j <= i + 1) continue;
        std::size_t worst = i + 1;
        double worst_error = -1;
        for (std::size_t k = i + 1; k < j; ++k) {
            const double e = error(i, j, k);
            if (e > worst_error) {
                worst_error = e;
                worst = k;
            }
        }
        if (worst_error <= tolerance && !must_split(i, j)) continue;
        if (worst_error <= tolerance) worst = (i + j) / 2;  // too long: halve it
        key[worst] = true;
        todo.push_back({worst, j});
        todo.push_back({i, worst});
    }
    for (std::size_t i = 0; i < n; ++i)
        if (key[i]) r.keys.push_back(i);
    for (std::size_t s = 0; s + 1 < r.keys.size(); ++s)
        for (std::size_t k = r.keys[s] + 1; k < r.keys[s + 1]; ++k)
            r.max_error = std::max(r.max_error, error(r.keys[s], r.keys[s + 1], k));
    return r;
}

double fraction(const std::vector<double>& t, std::size_t i, std::size_t j, std::size_t k) {
    return (t[k] - t[i]) / (t[j] - t[i]);
}

}  // namespace

double rotation_angle_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    return a.angularDistance(b) * kDegrees;
}

ReducedKeys reduce_translation_keys(const std::vector<double>& times,
                                    const std::vector<Vec3d>& values, double tolerance) {
    return reduce(
        values.size(), tolerance,
        [&](std::size_t i, std::size_t j, std::size_t k) {
            const double u = fraction(times, i, j, k);
            return (values[i] + u * (values[j] - values[i]) - values[k]).norm();
        },
        [](std::size_t, std::size_t) { return false; });
}

ReducedKeys reduce_rotation_keys(const std::vector<double>& times,
                                 const std::vector<Eigen::Quaterniond>& values,
                                 double tolerance_deg, double max_gap_deg) {
    return reduce(
        values.size(), tolerance_deg,
        [&](std::size_t i, std::size_t j, std::size_t k) {
            const double u = fraction(times, i, j, k);
            return rotation_angle_deg(values[i].slerp(u, values[j]), values[k]);
        },
        [&](std::size_t i, std::size_t j) {
            return rotation_angle_deg(values[i], values[j]) > max_gap_deg;
        });
}

}  // namespace gdl
