// A RobotModel as MJCF (MuJoCo 2.2): a body per frame, in the rest posture
// (each hinge's `ref` is its rest angle, so qpos0 is the rest posture and a
// joint's value is the assembly's angle); the body on a free joint at the
// top level, as MuJoCo requires; a position actuator per revolute joint;
// the pads and limbs collide (as convex hulls of their meshes), the rest is
// visual only. A floor plane at z = 0, where the assembly puts it.
#include "robot_writers.hpp"

#include "gdl/scene_geometry.hpp"

#include <Eigen/Geometry>

#include <sstream>

namespace gdl {
namespace {

constexpr double kRadToDeg = 57.295779513082320876;

std::string pose(const Mat4d& m) {
    Eigen::Quaterniond q(Eigen::Matrix3d(m.topLeftCorner<3, 3>()));
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // one sign, for the same bytes every time
    return "pos=\"" + numbers(m.topRightCorner<3, 1>()) + "\" quat=\"" + number(q.w()) + " " +
           number(q.x()) + " " + number(q.y()) + " " + number(q.z()) + "\"";
}

class MjcfBodies {
public:
    MjcfBodies(const RobotModel& robot, std::ostringstream& out)
        : robot_(robot), out_(out), world_(robot.rest_transforms()) {}

    // The worldbody's content: the root's children, and every free link at
    // the top level with its whole rest placement.
    void write_world() {
        for (const RobotGeom& g : robot_.links[0].geoms) write_geoms(g, "    ");
        for (std::size_t i = 1; i < robot_.links.size(); ++i) {
            const RobotLink& l = robot_.links[i];
            if (l.parent == 0 && l.joint != RobotJoint::Free) write_body(i, l.origin, "    ");
            if (l.joint == RobotJoint::Free) write_body(i, world_[i], "    ");
        }
    }

private:
    void write_geoms(const RobotGeom& g, const std::string& indent) {
        const std::string mesh = xml_escaped(robot_.meshes[std::size_t(g.mesh)].name);
        out_ << indent << "<geom class=\"visual\" type=\"mesh\" mesh=\"" << mesh << "\" material=\""
             << mesh << "\" " << pose(g.origin) << "/>\n";
        if (g.collision)
            out_ << indent << "<geom class=\"collision\" type=\"mesh\" mesh=\"" << mesh << "\" "
                 << pose(g.origin) << "/>\n";
    }

    void write_body(std::size_t i, const Mat4d& placement, const std::string& indent) {
        const RobotLink& l = robot_.links[i];
        Mat4d m = placement;
        if (l.joint == RobotJoint::Revolute) m = m * rotation(2, l.rest * kRadToDeg);
        out_ << indent << "<body name=\"" << xml_escaped(l.name) << "\" " << pose(m) << ">\n";
        const std::string in = indent + "  ";
        switch (l.joint) {
        case RobotJoint::Fixed: break;
        case RobotJoint::Free:
            out_ << in << "<freejoint name=\"" << xml_escaped(l.name) << "\"/>\n";
            break;
        case RobotJoint::Revolute:
            out_ << in << "<joint name=\"" << xml_escaped(l.name)
                 << "\" type=\"hinge\" axis=\"0 0 1\" ref=\"" << number(l.rest) << "\"";
            if (l.limited)
                out_ << " limited=\"true\" range=\"" << number(l.lower) << " " << number(l.upper)
                     << "\"";
            out_ << "/>\n";
            break;
        case RobotJoint::Ball:
            out_ << in << "<joint name=\"" << xml_escaped(l.name)
                 << "\" type=\"ball\" limited=\"true\" range=\"0 " << number(l.tilt_limit)
                 << "\" damping=\"" << number(kMjcfBallJointDamping) << "\"/>\n";
            break;
        }
        if (l.mass > 0) {
            const Mat3d& t = l.inertia;
            out_ << in << "<inertial pos=\"" << numbers(l.com) << "\" mass=\"" << number(l.mass)
                 << "\" fullinertia=\"" << number(t(0, 0)) << " " << number(t(1, 1)) << " "
                 << number(t(2, 2)) << " " << number(t(0, 1)) << " " << number(t(0, 2)) << " "
                 << number(t(1, 2)) << "\"/>\n";
        }
        for (const RobotGeom& g : l.geoms) write_geoms(g, in);
        for (std::size_t c = i + 1; c < robot_.links.size(); ++c)
            if (robot_.links[c].parent == int(i) && robot_.links[c].joint != RobotJoint::Free)
                write_body(c, robot_.links[c].origin, in);
        out_ << indent << "</body>\n";
    }

    const RobotModel& robot_;
    std::ostringstream& out_;
    std::vector<Mat4d> world_;
};

}  // namespace

void write_mjcf(const RobotModel& robot, const std::string& path) {
    std::ostringstream out;
    out << "<!-- " << xml_escaped(robot.name) << ", written by gdl2gltf from "
        << xml_escaped(robot.source) << " in its rest posture.\n"
        << "     SI units (m, kg, s, rad), Z up. Masses: every closed part at "
        << number(robot.density) << " kg/m^3, an assumed density.\n"
        << "     Actuators: a position servo per revolute joint, kp " << number(kMjcfServoGain)
        << " N m/rad, the joints damped by " << number(kMjcfJointDamping)
        << " N m s/rad, the pads' ball joints by " << number(kMjcfBallJointDamping)
        << " (converters/README.md). -->\n"
        << "<mujoco model=\"" << xml_escaped(robot.name) << "\">\n"
        << "  <compiler angle=\"radian\" meshdir=\"" << xml_escaped(mesh_folder_name(path))
        << "\" inertiafromgeom=\"false\"/>\n"
        << "  <option timestep=\"0.002\" gravity=\"0 0 -9.81\"/>\n"
        << "  <default>\n"
        << "    <joint damping=\"" << number(kMjcfJointDamping) << "\"/>\n"
        << "    <position kp=\"" << number(kMjcfServoGain) << "\"/>\n"
        << "    <default class=\"visual\"><geom contype=\"0\" conaffinity=\"0\" "
           "group=\"1\"/></default>\n"
        << "    <default class=\"collision\"><geom contype=\"1\" conaffinity=\"1\" group=\"3\" "
           "friction=\"1.5 0.005 0.0001\" solref=\""
        << number(kMjcfContactTimeConstant) << " 1\" rgba=\"0.5 0.5 0.9 0.4\"/></default>\n"
        << "  </default>\n  <asset>\n";
    for (const RobotMesh& mesh : robot.meshes) {
        const std::string name = xml_escaped(mesh.name);
        const Vec4f& c = mesh.color;
        out << "    <mesh name=\"" << name << "\" file=\"" << name << ".stl\"/>\n"
            << "    <material name=\"" << name << "\" rgba=\"" << number(c[0]) << " "
            << number(c[1]) << " " << number(c[2]) << " " << number(c[3]) << "\"/>\n";
    }
    out << "  </asset>\n  <worldbody>\n"
        << "    <geom name=\"floor\" type=\"plane\" size=\"50 50 0.1\" contype=\"1\" "
           "conaffinity=\"1\" solref=\""
        << number(kMjcfContactTimeConstant) << " 1\" rgba=\"0.55 0.5 0.4 1\"/>\n";
    MjcfBodies(robot, out).write_world();
    out << "  </worldbody>\n  <actuator>\n";
    for (const RobotLink& l : robot.links) {
        if (!l.actuated) continue;
        out << "    <position name=\"" << xml_escaped(l.name) << "\" joint=\""
            << xml_escaped(l.name) << "\"";
        if (l.limited)
            out << " ctrllimited=\"true\" ctrlrange=\"" << number(l.lower) << " " << number(l.upper)
                << "\"";
        out << "/>\n";
    }
    out << "  </actuator>\n</mujoco>\n";

    commit_robot_files(robot, path, out.str());
}

}  // namespace gdl
