// The Aquarobot's legs over its assembly (models/aquarobot/aquarobot.assembly):
// the thesis' joint angles in and out of a Posture, forward kinematics to the
// joints and ball joints, the inverse solution walk.C's
// calculate_joint_angles computed, the joint and ball-joint limits the
// assembly names, and foot-pad placement.
//
// Joint angles (degrees), as the thesis' pfDCSRot calls took them:
//  yaw   joint 1, about the shoulder's vertical axis (0: leg radial);
//  pitch joint 2, the upper leg's elevation (positive raises it);
//  knee  joint 3, the interior angle between upper and lower leg
//        (the lower leg's DCS turns by 180 + knee; 180 is a straight leg).
// Positions are world (GDL) coordinates: Y up, the floor at y = 0, cm.
// Body attitude is the robotics convention of the thesis' frame (X north,
// Y east, Z down): yaw (heading) about Z from north toward east, pitch nose
// up, roll right side down; in GDL's world north is +X and east is +Z.
#pragma once

#include "gdl/assembly.hpp"

#include <array>
#include <optional>

namespace gdl::sim {

using gdl::Vec3d;

struct LegAngles {
    double yaw = 0, pitch = 0, knee = 0;
};

// Why a leg cannot take a target.
enum class LegFault {
    None,
    OutOfReach,  // no angles put the ball joint there (or it lies on the yaw axis)
    YawLimit,    // the angles exist but pass a joint's limits
    PitchLimit,
    KneeLimit,
};
const char* to_string(LegFault);

struct LegSolution {
    LegAngles angles;  // valid when fault is None or a limit (the unlimited solution)
    LegFault fault = LegFault::None;
    bool ok() const { return fault == LegFault::None; }
};

class LegKinematics {
public:
    static constexpr int kLegs = 6;

    // Finds the frames by name: "body", "legN.shoulder", "legN.hip",
    // "legN.knee", "legN.ankle" (the ball-joint centre) and "legN.foot"
    // (N = 1..6), and checks they chain as the thesis' legs do. Throws
    // gdl::Error naming a missing or misplaced frame.
    explicit LegKinematics(const Assembly&);

    const Assembly& assembly() const { return *assembly_; }
    int body_frame() const { return body_; }
    int joint_frame(int leg, int joint) const { return joints_[leg][joint]; }  // joint 0..2
    int ankle_frame(int leg) const { return ankle_[leg]; }
    int foot_frame(int leg) const { return foot_[leg]; }

    // Link lengths read from the assembly's offsets (cm): torso centre to
    // joint 1, joint 1 to 2, 2 to 3, 3 to the ball joint.
    double link(int i) const { return links_[i]; }
    // The ball joint's tilt limit (degrees) from the assembly's `balljoint`
    // statement on legN.foot; 90 when the assembly names none.
    double ball_joint_limit(int leg) const { return ball_limit_[leg]; }

    LegAngles angles(const Posture&, int leg) const;
    void set_angles(Posture&, int leg, const LegAngles&) const;
    // The body's placement relative to the world (GDL): the robotics frame
    // (X north, Y east, Z down) carried to the body's position.
    void set_body_position(Posture&, const Vec3d& world) const;
    // Position and attitude (degrees, the robotics convention above).
    void set_body_pose(Posture&, const Vec3d& world, double yaw_deg, double pitch_deg,
                       double roll_deg) const;

    // World position of joint `joint` (0: yaw, 1: pitch, 2: knee) and of the
    // ball joint of `leg` (0..5) in `posture`.
    Vec3d joint_position(const Posture&, int leg, int joint) const;
    Vec3d ankle_position(const Posture&, int leg) const;
    // Unit vector from the ball joint up the lower leg to the knee.
    Vec3d lower_leg_axis(const Posture&, int leg) const;

    // The angles that put the leg's ball joint at `ankle` (world) with the
    // body where `posture` has it; knee bent downward as the robot stands.
    // Empty when the point is out of reach or on the yaw axis.
    std::optional<LegAngles> solve(const Posture&, int leg, const Vec3d& ankle) const;
    // solve() checked against the joints' limits (the assembly's `limits`).
    // Nothing is clamped: a fault names the first joint past its limit.
    LegSolution solve_limited(const Posture&, int leg, const Vec3d& ankle) const;
    // The same over the posture's world transforms (world_transforms()),
    // computed once for all six legs: only the body's and the mounts' count.
    LegSolution solve_limited(const std::vector<Mat4d>& world, int leg, const Vec3d& ankle) const;
    // The first joint of `angles` past its limit, or None.
    LegFault check_limits(int leg, const LegAngles& angles) const;

    // Sets the leg's foot-pad frame (hung from the world, as the thesis did)
    // so its origin is at `ankle` and its sole faces away from `up` (a unit
    // world normal; {0,1,0} lays it level), turned by `heading_deg` about the
    // vertical (the robotics yaw: 0 keeps the rest orientation).
    void place_foot(Posture&, int leg, const Vec3d& ankle, const Vec3d& up = Vec3d(0, 1, 0),
                    double heading_deg = 0) const;
    // The same over the posture's world transforms (only the pad's parent counts).
    void place_foot(const std::vector<Mat4d>& world, Posture&, int leg, const Vec3d& ankle,
                    const Vec3d& up, double heading_deg) const;

private:
    std::optional<LegAngles> solve_in(const std::vector<Mat4d>& world, int leg,
                                      const Vec3d& ankle) const;

    const Assembly* assembly_;
    int body_ = -1;
    std::array<std::array<int, 3>, kLegs> joints_{};
    std::array<int, kLegs> ankle_{}, foot_{};
    std::array<double, 4> links_{};
    std::array<double, kLegs> ball_limit_{};
};

// `up` turned toward `axis` (both unit) until the angle between them is at
// most `limit_deg`: the pad normal a ball joint of that limit allows.
// Returns `up` itself when already within the limit.
Vec3d limit_tilt(const Vec3d& up, const Vec3d& axis, double limit_deg);

}  // namespace gdl::sim
