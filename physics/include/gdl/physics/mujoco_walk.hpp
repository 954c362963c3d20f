// The kinematic walk under physics: MuJoCo 2.2.2 runs the Aquarobot's MJCF
// (gdl2gltf ROBOT.assembly -o robot.xml) with the kinematic simulation's
// joint angles as its position servos' targets, the body free. In water it
// adds buoyancy (MuJoCo's fluid model gives drag and lift only). A first
// slice of issue 22's physics: flat ground (the MJCF's floor plane) only.
#pragma once

#include "gdl/assembly.hpp"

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

class MujocoWalk {
public:
    // Loads `mjcf_path`, which gdl2gltf wrote from `assembly`. Throws
    // gdl::Error with MuJoCo's message when it does not compile.
    MujocoWalk(const Assembly& assembly, const std::string& mjcf_path, Medium medium);
    ~MujocoWalk();
    MujocoWalk(const MujocoWalk&) = delete;
    MujocoWalk& operator=(const MujocoWalk&) = delete;

    // Sets every servo's target to `posture`'s joint angle and advances `dt`.
    void follow(const Posture& posture, double dt);
    PhysicsFrame frame() const;
    double mass_kg() const;     // as MuJoCo reads the model
    double buoyancy_n() const;  // the upward force buoyancy adds in water (0 in air)
    double timestep_s() const;

private:
    struct State;
    std::unique_ptr<State> s_;
};

}  // namespace gdl::physics
