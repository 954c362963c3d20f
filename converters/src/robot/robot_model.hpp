// An assembly as a robot description: the one input of the URDF and MJCF
// writers (as ExportModel is the glTF and OBJ writers'). SI units (metres,
// kilograms, radians), Z up (ROS REP 103, MuJoCo). Built from the assembly's
// frames and from the flattened model of its rest posture (its meshes, in
// metres); converters/README.md, "URDF and MJCF", says what maps to what.
#pragma once

#include "gdl/assembly.hpp"
#include "gdl/export_model.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <string>
#include <vector>

namespace gdl {

using Mat3d = Eigen::Matrix3d;

// One part (or the fixed level of a lod), as a triangle soup in the part's
// own coordinates, metres. Hung on several frames, it is written once.
struct RobotMesh {
    std::string name;                    // the part's (or lod's) name in the assembly
    std::vector<Vec3f> triangles;        // three positions a triangle
    Vec4f color{0.8f, 0.8f, 0.8f, 1.f};  // the base colour covering most triangles
    // Whether the part bounds a solid (volume above 1 cm^3) once its holes
    // are capped: a flat cap over each boundary loop, a fan from the loop's
    // centre (a cylinder whose end sits on another solid's face leaves one).
    // A part that bounds none (a decal plate) gives no mass.
    bool closed = false;
    std::size_t capped_loops = 0;
    double volume = 0;                   // m^3
    Vec3d centroid = Vec3d::Zero();      // centre of volume
    Mat3d unit_inertia = Mat3d::Zero();  // about the centroid, per kg/m^3 of density
};

enum class RobotJoint {
    Fixed,     // an scs (or the root's children): welded to the parent
    Revolute,  // a `joint`: about the link's own Z axis
    Ball,      // a `balljoint` frame: a pad on its limb
    Free,      // a `free` frame without a ball joint: the body
};

struct RobotGeom {
    int mesh = -1;                     // RobotModel::meshes index
    Mat4d origin = Mat4d::Identity();  // in the link's frame, metres
    bool collision = false;            // pads and limbs collide
};

struct RobotLink {
    std::string name;  // the frame's name, as its glTF node's
    int parent = -1;   // RobotModel::links index; -1 for the root
    RobotJoint joint = RobotJoint::Fixed;
    // The link's frame in its parent's at joint angle 0 (the rest placement
    // for Free and Ball), metres. A revolute link's frame at angle q is
    // origin * Rz(q).
    Mat4d origin = Mat4d::Identity();
    double lower = 0, upper = 0;  // Revolute: limits, radians, as the assembly's (without offset)
    bool limited = false;
    double rest = 0;        // Revolute: the rest angle, radians
    double tilt_limit = 0;  // Ball: radians
    bool actuated = false;  // a leg joint (or a boom joint): gets a position actuator
    std::vector<RobotGeom> geoms;
    double mass = 0;                // kg, of its closed parts
    Vec3d com = Vec3d::Zero();      // in the link's frame
    Mat3d inertia = Mat3d::Zero();  // about com, in the link's axes
    int frame = -1;                 // Assembly::frames index
};

struct RobotModel {
    std::string name;
    std::string source;            // the assembly file
    double density = 0;            // kg/m^3, of every closed part
    double unit = 0.01;            // metres per assembly unit
    std::vector<RobotLink> links;  // parents first; links[0] is the root (Z up)
    std::vector<RobotMesh> meshes;

    int find(const std::string& name) const;
    double total_mass() const;
    // Every link's frame in the root's (Z up, metres) with revolute joints at
    // their rest angles: the rest posture.
    std::vector<Mat4d> rest_transforms() const;
};

// The density every closed part is given: an assumption (see the README).
constexpr double kRobotDensity = 1500.0;

// Builds the description of `assembly` from `model`, the flattened scene of
// its rest posture at scale `unit` (metres per assembly unit). Throws
// gdl::Error for what cannot be described: a ball joint without a limb frame
// at its centre, a free frame below a moving one, a moving link without mass.
RobotModel build_robot_model(const Assembly& assembly, const ExportModel& model, double unit,
                             double density = kRobotDensity);

// Volume, centroid and inertia of a triangle soup that closes a solid.
void measure_closed_mesh(RobotMesh& mesh);

// The 4x4 that turns the assembly's root frame (NPSGDL2: Y up) into the
// description's root (Z up): a quarter turn about X.
Mat4d y_up_to_z_up();

}  // namespace gdl
