// The kinematic walk under physics: MuJoCo 2.2.2 runs the Aquarobot's MJCF
// (gdl2gltf ROBOT.assembly -o robot.xml) with the kinematic simulation's
// joint angles as its position servos' targets, the body free. In water it
// adds buoyancy (MuJoCo's fluid model gives drag and lift only). A first
// slice of issue 22's physics: flat ground (the MJCF's floor plane) or the
// world's terrain as a height field (gdl/physics/terrain_field.hpp).
#pragma once

#include "gdl/assembly.hpp"
#include "gdl/physics/terrain_field.hpp"

#include <array>
#include <memory>
#include <string>

namespace gdl::physics {

using Vec3d = Eigen::Vector3d;

enum class Medium { Air, Water };

// Sea water, as MuJoCo's fluid model takes it (kg/m^3, Pa s).
constexpr double kWaterDensity = 1025, kWaterViscosity = 0.0011;
constexpr double kAirDensity = 1.2, kAirViscosity = 1.8e-5;

struct PhysicsFrame {
    double t = 0;
    Vec3d body = Vec3d::Zero();  // the body frame's origin, in the kinematic world's cm (Y up)
    double tilt_deg = 0;         // of the body's up axis from the vertical
    std::array<double, 6> normal_n{};  // each pad's contact normal force, N
    std::array<Vec3d, 6> sole{};       // each pad frame's origin, world cm (Y up)
    double total_normal_n = 0;         // over every contact
};

// How often MuJoCo warned since the robot was placed (mjData's warning
// counters): each means the physics went wrong, never silently.
struct PhysicsWarnings {
    long contact_full = 0;     // more contacts than the buffer holds: some were dropped
    long constraint_full = 0;  // more constraint rows than the buffer holds
    long bad_numbers = 0;      // a NaN or huge value in a position, velocity,
                               // acceleration or control: MuJoCo reset the state
    long total() const { return contact_full + constraint_full + bad_numbers; }
};

class MujocoWalk {
public:
    // Loads `mjcf_path`, which gdl2gltf wrote from `assembly`. Throws
    // gdl::Error with MuJoCo's message when it does not compile. MuJoCo's
    // warnings go to stderr, prefixed "MuJoCo warning: ", unless the process
    // has a handler of its own (mju_user_warning): never into a
    // MUJOCO_LOG.TXT in the working folder, MuJoCo's default.
    // With `terrain`, the MJCF's floor plane gives way to it (the text with
    // the field is written beside `mjcf_path`, as MJCF_PATH.terrain.xml, so
    // that its mesh folder resolves).
    MujocoWalk(const Assembly& assembly, const std::string& mjcf_path, Medium medium,
               const TerrainField* terrain = nullptr);
    ~MujocoWalk();
    MujocoWalk(const MujocoWalk&) = delete;
    MujocoWalk& operator=(const MujocoWalk&) = delete;

    // Puts the robot in `posture` (the kinematic simulation's at the start):
    // the body where its frame is, each joint at its angle (servo targets
    // too), each pad as the terrain orients it; velocities zero.
    void place(const Assembly& assembly, const Posture& posture);
    // Sets every servo's target to `posture`'s joint angle and advances `dt`.
    void follow(const Posture& posture, double dt);
    PhysicsFrame frame() const;
    // MuJoCo's robot as an assembly posture: `posture` (the kinematic one)
    // with the body's and the pads' placements and every hinge's angle
    // replaced by MuJoCo's.
    void posture(const Assembly& assembly, Posture& posture) const;
    double mass_kg() const;     // as MuJoCo reads the model
    double buoyancy_n() const;  // the upward force buoyancy adds in water (0 in air)
    double timestep_s() const;
    PhysicsWarnings warnings() const;
    // The height (world cm, Y up) of the ground MuJoCo stands the robot on
    // at world (x, z): its floor plane or terrain field, by a ray from above;
    // NaN where the ray meets neither.
    double ground_y_cm(double x_cm, double z_cm) const;

private:
    struct State;
    std::unique_ptr<State> s_;
};

}  // namespace gdl::physics
