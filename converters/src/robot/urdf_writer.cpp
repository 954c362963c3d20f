// A RobotModel as URDF (ROS): a link per frame, a joint per link but the
// root. URDF has no ball joint: a pad hangs on two revolute joints (about
// the pad's rest X, then its Y, each within the ball joint's limit) through
// a massless link "PAD.tilt_x".
#include "robot_writers.hpp"

#include <Eigen/Geometry>

#include <sstream>

namespace gdl {
namespace {

std::string origin(const Mat4d& m) {
    const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
    // URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
    const Vec3d ypr = r.eulerAngles(2, 1, 0);
    return "<origin xyz=\"" + numbers(m.topRightCorner<3, 1>()) + "\" rpy=\"" +
           numbers(Vec3d(ypr[2], ypr[1], ypr[0])) + "\"/>";
}

std::string material_name(const RobotMesh& mesh) { return "gdl_" + xml_escaped(mesh.name); }

void write_link(std::ostringstream& out, const RobotModel& robot, const RobotLink& link,
                const std::string& dir) {
    out << "  <link name=\"" << xml_escaped(link.name) << "\">\n";
    if (link.mass > 0) {
        const Mat3d& i = link.inertia;
        out << "    <inertial>\n      <origin xyz=\"" << numbers(link.com) << "\" rpy=\"0 0 0\"/>\n"
            << "      <mass value=\"" << number(link.mass) << "\"/>\n"
            << "      <inertia ixx=\"" << number(i(0, 0)) << "\" ixy=\"" << number(i(0, 1))
            << "\" ixz=\"" << number(i(0, 2)) << "\" iyy=\"" << number(i(1, 1)) << "\" iyz=\""
            << number(i(1, 2)) << "\" izz=\"" << number(i(2, 2)) << "\"/>\n    </inertial>\n";
    }
    for (const RobotGeom& g : link.geoms) {
        const RobotMesh& mesh = robot.meshes[std::size_t(g.mesh)];
        for (const char* kind : {"visual", "collision"}) {
            if (kind[0] == 'c' && !g.collision) continue;
            out << "    <" << kind << ">\n      " << origin(g.origin) << "\n"
                << "      <geometry><mesh filename=\"" << xml_escaped(dir) << "/"
                << xml_escaped(mesh.name) << ".stl\"/></geometry>\n";
            if (kind[0] == 'v') out << "      <material name=\"" << material_name(mesh) << "\"/>\n";
            out << "    </" << kind << ">\n";
        }
    }
    out << "  </link>\n";
}

void write_joint(std::ostringstream& out, const std::string& name, const char* type,
                 const std::string& parent, const std::string& child, const Mat4d& m,
                 const char* axis, double lower, double upper, bool limited) {
    out << "  <joint name=\"" << xml_escaped(name) << "\" type=\"" << type << "\">\n"
        << "    <parent link=\"" << xml_escaped(parent) << "\"/>\n"
        << "    <child link=\"" << xml_escaped(child) << "\"/>\n    " << origin(m) << "\n";
    if (axis) out << "    <axis xyz=\"" << axis << "\"/>\n";
    // URDF requires effort and velocity on a revolute joint's limit; the
    // assembly knows neither, so they are 0 ("unknown") as urdfdom allows.
    if (limited)
        out << "    <limit lower=\"" << number(lower) << "\" upper=\"" << number(upper)
            << "\" effort=\"0\" velocity=\"0\"/>\n";
    out << "  </joint>\n";
}

}  // namespace

void write_urdf(const RobotModel& robot, const std::string& path) {
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n"
        << "<!-- " << xml_escaped(robot.name) << ", written by gdl2gltf from "
        << xml_escaped(robot.source) << " in its rest posture (joint angles: the assembly's,\n"
        << "     in radians; the rest angles are in each joint's comment). SI units, Z up.\n"
        << "     Masses: every closed part at " << number(robot.density)
        << " kg/m^3, an assumed density (converters/README.md).\n"
        << "     URDF has no ball joint: each pad hangs on two revolute joints, PAD.tilt_x\n"
        << "     and PAD.tilt_y, each limited to the ball joint's tilt. -->\n"
        << "<robot name=\"" << xml_escaped(robot.name) << "\">\n";
    const std::string dir = mesh_folder_name(path);
    std::vector<bool> seen(robot.meshes.size(), false);
    for (const RobotLink& link : robot.links)
        for (const RobotGeom& g : link.geoms) {
            if (seen[std::size_t(g.mesh)]) continue;
            seen[std::size_t(g.mesh)] = true;
            const RobotMesh& mesh = robot.meshes[std::size_t(g.mesh)];
            const Vec4f& c = mesh.color;
            out << "  <material name=\"" << material_name(mesh) << "\"><color rgba=\""
                << number(c[0]) << " " << number(c[1]) << " " << number(c[2]) << " " << number(c[3])
                << "\"/></material>\n";
        }
    for (const RobotLink& link : robot.links) {
        if (link.parent < 0) {
            write_link(out, robot, link, dir);
            continue;
        }
        const std::string& parent = robot.links[std::size_t(link.parent)].name;
        switch (link.joint) {
        case RobotJoint::Fixed:
            write_joint(out, link.name, "fixed", parent, link.name, link.origin, nullptr, 0, 0,
                        false);
            break;
        case RobotJoint::Free:
            write_joint(out, link.name, "floating", parent, link.name, link.origin, nullptr, 0, 0,
                        false);
            break;
        case RobotJoint::Revolute:
            out << "  <!-- " << xml_escaped(link.name) << ": rest angle " << number(link.rest)
                << " rad -->\n";
            write_joint(out, link.name, link.limited ? "revolute" : "continuous", parent, link.name,
                        link.origin, "0 0 1", link.lower, link.upper, link.limited);
            break;
        case RobotJoint::Ball: {
            const std::string middle = link.name + ".tilt_x";
            out << "  <link name=\"" << xml_escaped(middle) << "\"/>\n";
            write_joint(out, middle, "revolute", parent, middle, link.origin, "1 0 0",
                        -link.tilt_limit, link.tilt_limit, true);
            write_joint(out, link.name + ".tilt_y", "revolute", middle, link.name,
                        Mat4d::Identity(), "0 1 0", -link.tilt_limit, link.tilt_limit, true);
            break;
        }
        }
        write_link(out, robot, link, dir);
    }
    out << "</robot>\n";

    commit_robot_files(robot, path, out.str());
}

}  // namespace gdl
