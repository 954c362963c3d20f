// The robot description of an assembly: links from frames, meshes from the
// flattened rest posture, masses from the closed parts.
#include "robot_model.hpp"

#include "gdl/scene_geometry.hpp"

#include <cmath>
#include <map>

namespace gdl {
namespace {

constexpr double kPi = 3.14159265358979323846;
double radians(double degrees) { return degrees * kPi / 180.0; }

Mat4d scaled_translation(Mat4d m, double unit) {
    m.topRightCorner<3, 1>() *= unit;
    return m;
}

// The triangles of node `n` and its descendants, in the coordinates of the
// node `top` they hang under (`to_top` places `n` there).
void collect_triangles(const ExportModel& model, std::uint32_t n, const Mat4d& to_top,
                       RobotMesh& mesh, std::map<std::uint32_t, std::size_t>& per_material) {
    const ExportNode& node = model.nodes[n];
    const Eigen::Matrix3d r = to_top.topLeftCorner<3, 3>();
    const Vec3d t = to_top.topRightCorner<3, 1>();
    for (const ExportPrimitive& p : node.primitives) {
        if (p.lines) continue;
        for (std::size_t i = 0; i + 2 < p.indices.size(); i += 3) {
            for (int k = 0; k < 3; ++k) {
                const Vec3d v =
                    model.position(node, p, p.indices[i + std::size_t(k)]).cast<double>();
                mesh.triangles.push_back((r * v + t).cast<float>());
            }
            ++per_material[p.material];
        }
    }
    for (std::uint32_t c : node.children)
        collect_triangles(model, c, to_top * model.nodes[c].transform, mesh, per_material);
}

// The limb a ball-joint frame hangs on: the frame, outside the pad's own
// subtree, whose rest origin lies at the pad's origin (the ball's centre),
// the deepest of them. A pad hangs from the world in the assembly (its
// orientation is the terrain's); a robot description needs it on its limb.
int limb_of(const Assembly& a, const std::vector<Mat4d>& world, int pad) {
    auto depth = [&](int f) {
        int d = 0;
        for (; f > 0; f = a.frames[std::size_t(f)].parent) ++d;
        return d;
    };
    auto below_pad = [&](int f) {
        for (; f >= 0; f = a.frames[std::size_t(f)].parent)
            if (f == pad) return true;
        return false;
    };
    const Vec3d centre = world[std::size_t(pad)].topRightCorner<3, 1>();
    int best = -1;
    for (int f = 0; f < int(a.frames.size()); ++f) {
        if (below_pad(f)) continue;
        const Vec3d o = world[std::size_t(f)].topRightCorner<3, 1>();
        if ((o - centre).norm() > 1e-3) continue;  // model units: 10 micrometres in cm
        if (best < 0 || depth(f) >= depth(best)) best = f;
    }
    if (best < 0)
        throw Error("the ball joint of '" + a.frames[std::size_t(pad)].name +
                    "' has no limb frame at its centre; it cannot be exported");
    return best;
}

void add_mass(RobotLink& link, const RobotMesh& mesh, const Mat4d& origin, double density) {
    if (!mesh.closed || !(mesh.volume > 0)) return;
    const double m = density * mesh.volume;
    const Eigen::Matrix3d r = origin.topLeftCorner<3, 3>();
    const Vec3d c = r * mesh.centroid + origin.topRightCorner<3, 1>();
    const Mat3d ic = r * (density * mesh.unit_inertia) * r.transpose();
    // Both about the new common centre (parallel axes).
    const double total = link.mass + m;
    const Vec3d com = (link.mass * link.com + m * c) / total;
    auto shift = [](double mass, const Vec3d& d) {
        return Mat3d(mass * (d.squaredNorm() * Mat3d::Identity() - d * d.transpose()));
    };
    link.inertia = link.inertia + shift(link.mass, link.com - com) + ic + shift(m, c - com);
    link.mass = total;
    link.com = com;
}

}  // namespace

Mat4d y_up_to_z_up() { return rotation(0, 90); }

int RobotModel::find(const std::string& n) const {
    for (std::size_t i = 0; i < links.size(); ++i)
        if (links[i].name == n) return int(i);
    return -1;
}

double RobotModel::total_mass() const {
    double m = 0;
    for (const RobotLink& l : links) m += l.mass;
    return m;
}

std::vector<Mat4d> RobotModel::rest_transforms() const {
    std::vector<Mat4d> w(links.size(), Mat4d::Identity());
    for (std::size_t i = 1; i < links.size(); ++i) {
        Mat4d local = links[i].origin;
        if (links[i].joint == RobotJoint::Revolute)
            local = local * rotation(2, links[i].rest * 180.0 / kPi);
        w[i] = w[std::size_t(links[i].parent)] * local;
    }
    return w;
}

RobotModel build_robot_model(const Assembly& a, const ExportModel& model, double unit,
                             double density) {
    RobotModel robot;
    robot.name = a.name;
    robot.source = a.file;
    robot.density = density;
    robot.unit = unit;
    const Posture rest = rest_posture(a);
    const std::vector<Mat4d> world = world_transforms(a, rest);
    Posture zero = rest;
    for (double& angle : zero.angles) angle = 0;

    // Parents in the description: a pad goes onto its limb.
    std::vector<int> parent(a.frames.size(), -1);
    for (std::size_t f = 1; f < a.frames.size(); ++f) {
        const AssemblyFrame& frame = a.frames[f];
        parent[f] = frame.kind == FrameKind::Free && frame.has_tilt_limit
                        ? limb_of(a, world, int(f))
                        : frame.parent;
    }
    // Parents first, in the assembly's order where it allows.
    std::vector<int> link_of(a.frames.size(), -1);
    std::vector<int> order{0};
    link_of[0] = 0;
    for (std::size_t k = 0; k < order.size(); ++k)
        for (std::size_t f = 1; f < a.frames.size(); ++f)
            if (parent[f] == order[k]) {
                link_of[f] = int(order.size());
                order.push_back(int(f));
            }

    std::map<std::string, int> mesh_of;
    std::map<std::string, std::vector<std::uint32_t>> attachments;  // frame -> export nodes
    for (std::uint32_t n = 0; n < model.nodes.size(); ++n) {
        const std::string& name = model.nodes[n].name;
        const auto colon = name.find(':');
        if (colon != std::string::npos && model.nodes[n].parent >= 0 &&
            model.nodes[std::size_t(model.nodes[n].parent)].name == name.substr(0, colon))
            attachments[name.substr(0, colon)].push_back(n);
    }

    const Mat4d z_up = y_up_to_z_up();
    for (int f : order) {
        const AssemblyFrame& frame = a.frames[std::size_t(f)];
        RobotLink link;
        link.name = frame.name;
        link.frame = f;
        link.parent = f == 0 ? -1 : link_of[std::size_t(parent[std::size_t(f)])];
        switch (frame.kind) {
        case FrameKind::Root: break;
        case FrameKind::Static: link.origin = frame.offset; break;
        case FrameKind::Joint:
            link.joint = RobotJoint::Revolute;
            link.origin = local_transform(a, zero, f);
            link.limited = frame.has_limits;
            link.lower = radians(frame.min);
            link.upper = radians(frame.max);
            link.rest = radians(frame.rest);
            link.actuated = true;
            break;
        case FrameKind::Free:
            if (frame.has_tilt_limit) {
                link.joint = RobotJoint::Ball;
                link.tilt_limit = radians(frame.tilt_limit);
                link.origin =
                    world[std::size_t(parent[std::size_t(f)])].inverse() * world[std::size_t(f)];
            } else {
                link.joint = RobotJoint::Free;
                link.origin = frame.offset;
                for (int p = frame.parent; p > 0; p = a.frames[std::size_t(p)].parent)
                    if (a.frames[std::size_t(p)].kind != FrameKind::Static)
                        throw Error("the free frame '" + frame.name + "' hangs below the " +
                                    to_string(a.frames[std::size_t(p)].kind) + " frame '" +
                                    a.frames[std::size_t(p)].name +
                                    "'; only a free frame under static ones can be exported");
            }
            break;
        }
        link.origin = scaled_translation(link.origin, unit);
        const Mat4d to_link = f == 0 ? z_up : Mat4d::Identity();  // the root's parts are Y up
        if (link.parent == 0) link.origin = z_up * link.origin;

        for (std::uint32_t n : attachments[frame.name]) {
            const std::string part = model.nodes[n].name.substr(frame.name.size() + 1);
            auto it = mesh_of.find(part);
            if (it == mesh_of.end()) {
                RobotMesh mesh;
                mesh.name = part;
                std::map<std::uint32_t, std::size_t> per_material;
                collect_triangles(model, n, Mat4d::Identity(), mesh, per_material);
                std::uint32_t most = 0;
                std::size_t most_count = 0;
                for (const auto& [material, count] : per_material)
                    if (count > most_count) most = material, most_count = count;
                if (most_count > 0) mesh.color = model.materials[most].base_color;
                measure_closed_mesh(mesh);
                it = mesh_of.emplace(part, int(robot.meshes.size())).first;
                robot.meshes.push_back(std::move(mesh));
            }
            RobotGeom geom;
            geom.mesh = it->second;
            geom.origin = to_link * model.nodes[n].transform;
            link.geoms.push_back(geom);
            add_mass(link, robot.meshes[std::size_t(geom.mesh)], geom.origin, density);
        }
        if (link.joint != RobotJoint::Fixed && !(link.mass > 0))
            throw Error("the frame '" + frame.name +
                        "' moves but carries no closed part to give it a mass; it cannot be "
                        "exported");
        robot.links.push_back(std::move(link));
    }

    // Limbs: the revolute links between the body and a pad. They and the
    // pads collide; the torso, plates and boom are visual only.
    for (RobotLink& link : robot.links) {
        if (link.joint != RobotJoint::Ball) continue;
        for (RobotGeom& g : link.geoms) g.collision = true;
        for (int p = link.parent; p > 0; p = robot.links[std::size_t(p)].parent)
            if (robot.links[std::size_t(p)].joint == RobotJoint::Revolute)
                for (RobotGeom& g : robot.links[std::size_t(p)].geoms) g.collision = true;
    }
    return robot;
}

}  // namespace gdl
