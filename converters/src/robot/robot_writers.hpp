// The URDF and MJCF writers over a RobotModel, and what they share: the
// meshes as binary STL in a folder named after the output, and numbers
// printed the same way every time (reproducible bytes).
#pragma once

#include "robot_model.hpp"

#include "gdl/output_file.hpp"
#include "gdl/xml_text.hpp"

#include <string>

namespace gdl {

// The MJCF's servo gain and joint damping, the same for every revolute
// joint: the Aquarobot's weight shared by a tripod, on a 1 m lever, bends a
// servo by about a degree (converters/README.md).
constexpr double kMjcfServoGain = 100000;   // N m / rad
constexpr double kMjcfJointDamping = 1000;  // N m s / rad
// A pad's ball joint turns freely, as the assembly's pad, which the terrain
// alone orients: at the revolute joints' 1000 a 5 kg pad turned with its
// shank and landed on its rim each step, throwing the body up (the walk lost
// a centimetre a step, issue 22); this much only stops it ringing.
constexpr double kMjcfBallJointDamping = 1;  // N m s / rad
// The collision geoms' contact time constant: MuJoCo's default, 0.02 s, let
// a 5 kg pad under a third of 655 kg sink 1 cm into the ground; 0.01 s is
// five of the model's 2 ms steps, as stiff as MuJoCo advises for them.
constexpr double kMjcfContactTimeConstant = 0.01;  // s

// Both write `path` and its meshes through one OutputSet: everything
// appears, or nothing. Throw OutputError.
void write_urdf(const RobotModel& robot, const std::string& path);
void write_mjcf(const RobotModel& robot, const std::string& path);

// The folder of the meshes beside `path`: its stem ("out/robot.urdf" gives
// "out/robot"), and the name the model refers to it by ("robot").
std::string mesh_folder(const std::string& path);
std::string mesh_folder_name(const std::string& path);
// Writes `text` to `path` and each mesh as `<folder>/<name>.stl` (binary
// STL, metres), creating the folder, through one OutputSet.
void commit_robot_files(const RobotModel& robot, const std::string& path, const std::string& text);

// A number as the files write it: %.9g, with -0 and values within 1e-12 of
// zero written as 0.
std::string number(double v);
std::string numbers(const Vec3d& v);  // "x y z"

}  // namespace gdl
