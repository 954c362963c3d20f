// A synthetic Aquarobot walk for the recording tests, until the simulation
// records real ones: from the rest posture, every leg's joints swing
// sinusoidally (each leg in its own phase), the body moves north at 30 cm/s
// while it yaws and bobs, and the foot pads follow the body.
#pragma once

#include "gdl/walk_recording.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <vector>

namespace gdl::test {

inline Posture synthetic_posture(const Assembly& a, double t) {
    constexpr double kPi = 3.14159265358979323846;
    Posture p = rest_posture(a);
    const double w = 2 * kPi * 0.8;  // one stride in 1.25 s
    for (int leg = 1; leg <= 6; ++leg) {
        const double phase = leg % 2 ? 0 : kPi;  // tripods
        const std::string n = "leg" + std::to_string(leg);
        p.set_angle(a, n + ".shoulder", 12 * std::sin(w * t + phase));
        p.set_angle(a, n + ".hip", p.angle(a, n + ".hip") + 8 * std::sin(w * t + phase + 0.5));
        p.set_angle(a, n + ".knee", p.angle(a, n + ".knee") + 6 * std::cos(w * t + phase));
    }
    // The body: robotics axes (X north, Z down); 30 cm/s north, a 4 cm bob,
    // a 5-degree yaw sway and a little roll.
    const std::size_t body = std::size_t(a.frame("body"));
    Eigen::Affine3d m(a.frames[body].offset);
    m.pretranslate(Eigen::Vector3d(30 * t, 0, -4 * std::sin(2 * w * t)));
    m.rotate(Eigen::AngleAxisd(5 * kPi / 180 * std::sin(w * t), Eigen::Vector3d::UnitZ()));
    m.rotate(Eigen::AngleAxisd(2 * kPi / 180 * std::cos(w * t), Eigen::Vector3d::UnitX()));
    p.placements[body] = m.matrix();
    for (int leg = 1; leg <= 6; ++leg) {
        const std::size_t foot = std::size_t(a.frame("leg" + std::to_string(leg) + ".foot"));
        Eigen::Affine3d f(a.frames[foot].offset);
        f.pretranslate(Eigen::Vector3d(30 * t, 0, 0));
        p.placements[foot] = f.matrix();
    }
    return p;
}

// `seconds` of walk at `rate` samples a second, from t = 0.
inline std::vector<PostureSample> synthetic_walk(const Assembly& a, double seconds, double rate) {
    std::vector<PostureSample> s;
    const int n = int(std::lround(seconds * rate));
    for (int i = 0; i <= n; ++i) s.push_back({i / rate, synthetic_posture(a, i / rate)});
    return s;
}

}  // namespace gdl::test
