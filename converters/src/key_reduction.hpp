// Linear-interpolation key reduction of a sampled track: which samples must
// stay keys so that interpolating between the kept ones (lerp for
// translations, slerp for rotations, glTF's LINEAR) reproduces every sample
// within a tolerance. Douglas-Peucker over time: a segment between two keys
// is split at its worst sample until every sample is within tolerance.
#pragma once

#include "gdl/scene.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace gdl {

struct ReducedKeys {
    std::vector<std::size_t> keys;  // sample indices, ascending; first and last always
    double max_error = 0;           // over every sample, of the kept keys' interpolation
};

// tolerance 0: every sample is a key.
ReducedKeys reduce_translation_keys(const std::vector<double>& times,
                                    const std::vector<Vec3d>& values, double tolerance);
// Angles in degrees. Quaternions must be sign-continuous (q[i].dot(q[i-1]) >= 0).
// Keys are also never more than max_gap_deg of rotation apart.
ReducedKeys reduce_rotation_keys(const std::vector<double>& times,
                                 const std::vector<Eigen::Quaterniond>& values,
                                 double tolerance_deg, double max_gap_deg);

// The angle between two rotations, degrees.
double rotation_angle_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace gdl
