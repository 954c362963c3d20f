// The Aquarobot's legs: thesis joint angles, forward and inverse kinematics.
#include "gdl/sim/leg_kinematics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace gdl::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

double wrap180(double deg) {
    double r = std::fmod(deg + 180.0, 360.0);
    if (r <= 0) r += 360.0;
    return r - 180.0;
}

Vec3d apply(const Mat4d& m, const Vec3d& p) { return (m * p.homogeneous()).head<3>(); }

}  // namespace

LegKinematics::LegKinematics(const Assembly& a) : assembly_(&a) {
    body_ = a.frame("body");
    auto expect = [&](int frame, FrameKind kind, int parent, const std::string& what) {
        const AssemblyFrame& f = a.frames[std::size_t(frame)];
        if (f.kind != kind || (parent >= 0 && f.parent != parent))
            throw Error("assembly '" + a.name + "': frame '" + f.name + "' is not " + what);
    };
    for (int leg = 0; leg < kLegs; ++leg) {
        std::string p = "leg" + std::to_string(leg + 1) + ".";
        int sh = a.frame(p + "shoulder"), hip = a.frame(p + "hip"), knee = a.frame(p + "knee");
        int ankle = a.frame(p + "ankle"), foot = a.frame(p + "foot");
        expect(sh, FrameKind::Joint, -1, "a joint");
        int mount = a.frames[std::size_t(sh)].parent;
        expect(mount, FrameKind::Static, body_, "a static offset on the body");
        expect(hip, FrameKind::Joint, -1, "a joint");
        int hip_mount = a.frames[std::size_t(hip)].parent;
        expect(hip_mount, FrameKind::Static, sh, "a static offset on the shoulder");
        expect(knee, FrameKind::Joint, -1, "a joint");
        int knee_mount = a.frames[std::size_t(knee)].parent;
        expect(knee_mount, FrameKind::Static, hip, "a static offset on the hip");
        expect(ankle, FrameKind::Static, knee, "a static offset on the knee");
        expect(foot, FrameKind::Free, -1, "a free frame");
        joints_[leg] = {sh, hip, knee};
        ankle_[leg] = ankle;
        foot_[leg] = foot;
        const AssemblyFrame& pad = a.frames[std::size_t(foot)];
        ball_limit_[leg] = pad.has_tilt_limit ? pad.tilt_limit : 90.0;
        // The legs are alike; the last one read gives the lengths.
        links_ = {a.frames[std::size_t(mount)].offset.block<3, 1>(0, 3).norm(),
                  a.frames[std::size_t(hip_mount)].offset.block<3, 1>(0, 3).norm(),
                  a.frames[std::size_t(knee_mount)].offset.block<3, 1>(0, 3).norm(),
                  a.frames[std::size_t(ankle)].offset.block<3, 1>(0, 3).norm()};
    }
}

LegAngles LegKinematics::angles(const Posture& p, int leg) const {
    const auto& j = joints_.at(std::size_t(leg));
    return {p.angles.at(std::size_t(j[0])), p.angles.at(std::size_t(j[1])),
            p.angles.at(std::size_t(j[2]))};
}

void LegKinematics::set_angles(Posture& p, int leg, const LegAngles& q) const {
    const auto& j = joints_.at(std::size_t(leg));
    p.angles.at(std::size_t(j[0])) = q.yaw;
    p.angles.at(std::size_t(j[1])) = q.pitch;
    p.angles.at(std::size_t(j[2])) = q.knee;
}

void LegKinematics::set_body_position(Posture& p, const Vec3d& world) const {
    // The body keeps the orientation of its parent (the robotics frame), as
    // walk.C's body did: only pfDCSTrans was ever applied to it.
    int parent = assembly_->frames[std::size_t(body_)].parent;
    Mat4d w = world_transforms(*assembly_, p)[std::size_t(parent)];
    p.placements.at(std::size_t(body_)) = translation(apply(w.inverse(), world));
}

void LegKinematics::set_body_pose(Posture& p, const Vec3d& world, double yaw_deg, double pitch_deg,
                                  double roll_deg) const {
    // Heading, then pitch, then roll about the robotics axes of the body's
    // parent (Z down, Y east, X north): the aircraft order.
    int parent = assembly_->frames[std::size_t(body_)].parent;
    Mat4d w = world_transforms(*assembly_, p)[std::size_t(parent)];
    Mat4d attitude = rotation(2, yaw_deg) * rotation(1, pitch_deg) * rotation(0, roll_deg);
    Mat4d local = attitude;
    local.block<3, 1>(0, 3) = apply(w.inverse(), world);
    p.placements.at(std::size_t(body_)) = local;
}

Vec3d LegKinematics::lower_leg_axis(const Posture& p, int leg) const {
    std::vector<Mat4d> w = world_transforms(*assembly_, p);
    Vec3d knee = w[std::size_t(joints_.at(std::size_t(leg))[2])].block<3, 1>(0, 3);
    Vec3d ball = w[std::size_t(ankle_.at(std::size_t(leg)))].block<3, 1>(0, 3);
    return (knee - ball).normalized();
}

Vec3d LegKinematics::joint_position(const Posture& p, int leg, int joint) const {
    return world_transforms(*assembly_,
                            p)[std::size_t(joints_.at(std::size_t(leg)).at(std::size_t(joint)))]
        .block<3, 1>(0, 3);
}

Vec3d LegKinematics::ankle_position(const Posture& p, int leg) const {
    return world_transforms(*assembly_, p)[std::size_t(ankle_.at(std::size_t(leg)))].block<3, 1>(0,
                                                                                                 3);
}

std::optional<LegAngles> LegKinematics::solve(const Posture& p, int leg, const Vec3d& ankle) const {
    return solve_in(world_transforms(*assembly_, p), leg, ankle);
}

std::optional<LegAngles> LegKinematics::solve_in(const std::vector<Mat4d>& w, int leg,
                                                 const Vec3d& ankle) const {
    const Assembly& a = *assembly_;
    const auto& j = joints_.at(std::size_t(leg));
    const AssemblyFrame& sh = a.frames[std::size_t(j[0])];
    const AssemblyFrame& hip = a.frames[std::size_t(j[1])];
    const AssemblyFrame& knee = a.frames[std::size_t(j[2])];

    // Joint 1: the yaw that turns the leg's vertical plane through the target
    // (the slopes walk.C compared, as one atan2).
    Mat4d mount = w[std::size_t(sh.parent)];
    Vec3d q = apply(mount.inverse(), ankle);
    if (std::hypot(q.x(), q.y()) < 1e-9) return std::nullopt;
    LegAngles r;
    r.yaw = wrap180(std::atan2(q.y(), q.x()) / kDeg - sh.angle_offset);

    // Joints 2 and 3: the triangle joint 2, joint 3, ankle by the law of
    // cosines, in the plane of the hip's mount frame.
    Mat4d hip_mount =
        mount * rotation(2, sh.angle_offset + r.yaw) * a.frames[std::size_t(hip.parent)].offset;
    Vec3d t = apply(hip_mount.inverse(), ankle);
    double l2 = links_[2], l3 = links_[3];
    double c = (t.x() * t.x() + t.y() * t.y() - l2 * l2 - l3 * l3) / (2 * l2 * l3);
    if (c < -1 - 1e-12 || c > 1 + 1e-12) return std::nullopt;
    double psi = -std::acos(std::clamp(c, -1.0, 1.0));  // the lower leg turned down from the upper
    double alpha =
        std::atan2(t.y(), t.x()) - std::atan2(l3 * std::sin(psi), l2 + l3 * std::cos(psi));
    r.pitch = wrap180(alpha / kDeg - hip.angle_offset);
    r.knee = wrap180(psi / kDeg - knee.angle_offset);
    return r;
}

const char* to_string(LegFault f) {
    switch (f) {
    case LegFault::None: return "none";
    case LegFault::OutOfReach: return "out of reach";
    case LegFault::YawLimit: return "past the yaw joint's limit";
    case LegFault::PitchLimit: return "past the pitch joint's limit";
    case LegFault::KneeLimit: return "past the knee joint's limit";
    }
    return "?";
}

LegFault LegKinematics::check_limits(int leg, const LegAngles& q) const {
    const auto& j = joints_.at(std::size_t(leg));
    const double v[3] = {q.yaw, q.pitch, q.knee};
    const LegFault faults[3] = {LegFault::YawLimit, LegFault::PitchLimit, LegFault::KneeLimit};
    for (int i = 0; i < 3; ++i) {
        const AssemblyFrame& f = assembly_->frames[std::size_t(j[std::size_t(i)])];
        if (f.has_limits && (v[i] < f.min || v[i] > f.max)) return faults[i];
    }
    return LegFault::None;
}

LegSolution LegKinematics::solve_limited(const Posture& p, int leg, const Vec3d& ankle) const {
    return solve_limited(world_transforms(*assembly_, p), leg, ankle);
}

LegSolution LegKinematics::solve_limited(const std::vector<Mat4d>& w, int leg,
                                         const Vec3d& ankle) const {
    LegSolution s;
    std::optional<LegAngles> q = solve_in(w, leg, ankle);
    if (!q) {
        s.fault = LegFault::OutOfReach;
        return s;
    }
    s.angles = *q;
    s.fault = check_limits(leg, *q);
    return s;
}

Vec3d limit_tilt(const Vec3d& up, const Vec3d& axis, double limit_deg) {
    double c = std::clamp(up.dot(axis), -1.0, 1.0);
    double angle = std::acos(c);
    double limit = limit_deg * kDeg;
    if (angle <= limit) return up;
    // Rotate `axis` toward `up` by the limit, in their common plane.
    Vec3d side = up - c * axis;
    if (side.norm() < 1e-12) return axis;  // opposite: any direction; keep the leg's
    side.normalize();
    return (std::cos(limit) * axis + std::sin(limit) * side).normalized();
}

void LegKinematics::place_foot(Posture& p, int leg, const Vec3d& ankle, const Vec3d& up,
                               double heading_deg) const {
    place_foot(world_transforms(*assembly_, p), p, leg, ankle, up, heading_deg);
}

void LegKinematics::place_foot(const std::vector<Mat4d>& w, Posture& p, int leg, const Vec3d& ankle,
                               const Vec3d& up, double heading_deg) const {
    const Assembly& a = *assembly_;
    int foot = foot_.at(std::size_t(leg));
    const Mat4d& parent = w[std::size_t(a.frames[std::size_t(foot)].parent)];
    // Level, the pad's axes are the parent's (heading 000, as the thesis kept
    // it); tilted, the same frame turned by the least rotation taking world
    // up onto the ground normal.
    Mat4d world = Mat4d::Identity();
    Eigen::Quaterniond tilt = Eigen::Quaterniond::FromTwoVectors(Vec3d(0, 1, 0), up.normalized());
    world.block<3, 3>(0, 0) = tilt.toRotationMatrix() * parent.block<3, 3>(0, 0) *
                              rotation(2, heading_deg).block<3, 3>(0, 0);
    world.block<3, 1>(0, 3) = ankle;
    p.placements.at(std::size_t(foot)) = parent.inverse() * world;
}

}  // namespace gdl::sim
