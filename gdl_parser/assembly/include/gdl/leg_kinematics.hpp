// The Aquarobot's legs over its assembly (models/aquarobot/aquarobot.assembly):
// the thesis' joint angles in and out of a Posture, forward kinematics to the
// joints and ball joints, the inverse solution walk.C's
// calculate_joint_angles computed, and foot-pad placement.
//
// Joint angles (degrees), as the thesis' pfDCSRot calls took them:
//  yaw   joint 1, about the shoulder's vertical axis (0: leg radial);
//  pitch joint 2, the upper leg's elevation (positive raises it);
//  knee  joint 3, the interior angle between upper and lower leg
//        (the lower leg's DCS turns by 180 + knee; 180 is a straight leg).
// Positions are world (GDL) coordinates: Y up, the floor at y = 0, cm.
#pragma once

#include "gdl/assembly.hpp"

#include <array>
#include <optional>

namespace gdl {

struct LegAngles {
    double yaw = 0, pitch = 0, knee = 0;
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

    LegAngles angles(const Posture&, int leg) const;
    void set_angles(Posture&, int leg, const LegAngles&) const;
    // The body's placement relative to the world (GDL): the robotics frame
    // (X north, Y east, Z down) carried to the body's position.
    void set_body_position(Posture&, const Vec3d& world) const;

    // World position of joint `joint` (0: yaw, 1: pitch, 2: knee) and of the
    // ball joint of `leg` (0..5) in `posture`.
    Vec3d joint_position(const Posture&, int leg, int joint) const;
    Vec3d ankle_position(const Posture&, int leg) const;

    // The angles that put the leg's ball joint at `ankle` (world) with the
    // body where `posture` has it; knee bent downward as the robot stands.
    // Empty when the point is out of reach or on the yaw axis.
    std::optional<LegAngles> solve(const Posture&, int leg, const Vec3d& ankle) const;

    // Sets the leg's foot-pad frame (hung from the world, as the thesis did)
    // so its origin is at `ankle` and its sole faces away from `up` (a unit
    // world normal; {0,1,0} lays it level), heading fixed.
    void place_foot(Posture&, int leg, const Vec3d& ankle,
                    const Vec3d& up = Vec3d(0, 1, 0)) const;

private:
    const Assembly* assembly_;
    int body_ = -1;
    std::array<std::array<int, 3>, kLegs> joints_{};
    std::array<int, kLegs> ankle_{}, foot_{};
    std::array<double, 4> links_{};
};

}  // namespace gdl
