#include "gdl/physics/mujoco_walk.hpp"

#include "gdl/diagnostics.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

namespace gdl::physics {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;
// gdl2gltf's assumed density of every part (converters/README.md): with one
// density, a body's volume is its mass over it and its centre of volume is
// its centre of mass.
constexpr double kRobotDensity = 1500;

// MuJoCo's Z-up metres to the kinematic world's Y-up centimetres.
Vec3d to_world_cm(const mjtNum* p) { return Vec3d(p[0], p[2], -p[1]) * 100.0; }

// MuJoCo's default handler appends each warning to MUJOCO_LOG.TXT in the
// working folder (and prints it): a file the user did not ask for, wherever
// aquasim or Python happened to run. The warning goes to stderr instead; the
// summary counts them (PhysicsWarnings).
void warn_on_stderr(const char* message) { std::fprintf(stderr, "MuJoCo warning: %s\n", message); }

}  // namespace

struct MujocoWalk::State {
    mjModel* m = nullptr;
    mjData* d = nullptr;
    Medium medium = Medium::Water;
    int body = -1;
    std::array<int, 6> pads{};
    std::vector<std::pair<int, int>> servos;  // actuator, Assembly::frames index
    ~State() {
        if (d) mj_deleteData(d);
        if (m) mj_deleteModel(m);
    }
};

MujocoWalk::MujocoWalk(const Assembly& assembly, const std::string& mjcf_path, Medium medium,
                       const TerrainField* terrain)
    : s_(std::make_unique<State>()) {
    std::string path = mjcf_path;
    if (terrain) {
        std::ifstream in(mjcf_path, std::ios::binary);
        if (!in) throw Error(mjcf_path + ": cannot read it");
        std::ostringstream text;
        text << in.rdbuf();
        path = mjcf_path + ".terrain.xml";
        std::ofstream out(path, std::ios::binary);
        out << mjcf_with_terrain(text.str(), *terrain);
        if (!out.flush()) throw Error(path + ": cannot write it");
    }
    // Once per process (walks may be made on several threads at a time).
    static const bool handler_set = [] {
        if (!mju_user_warning) mju_user_warning = warn_on_stderr;
        return true;
    }();
    (void)handler_set;
    char error[1000] = "";
    s_->m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (!s_->m) throw Error(path + ": MuJoCo cannot load it: " + error);
    if (terrain && !is_flat(*terrain)) {
        const int h = mj_name2id(s_->m, mjOBJ_HFIELD, "terrain");
        if (h < 0) throw Error(path + ": no hfield named 'terrain'");
        // MuJoCo's height is the geom's z plus the sample times the
        // elevation (size[2]): samples in 0..1 over the field's span.
        const double elevation = s_->m->hfield_size[4 * h + 2];
        float* data = s_->m->hfield_data + s_->m->hfield_adr[h];
        for (std::size_t i = 0; i < terrain->height_m.size(); ++i)
            data[i] = float((terrain->height_m[i] - terrain->min_m) / elevation);
    }
    // A pad on the height field touches many cells, each a contact (up to
    // 50 a pad): more than MuJoCo's default 100 contacts in all.
    s_->m->nconmax = std::max(s_->m->nconmax, 600);
    s_->m->njmax = std::max(s_->m->njmax, 4000);
    s_->d = mj_makeData(s_->m);
    s_->medium = medium;
    // Drag and lift from MuJoCo's fluid model; buoyancy is added each step.
    s_->m->opt.density = medium == Medium::Water ? kWaterDensity : kAirDensity;
    s_->m->opt.viscosity = medium == Medium::Water ? kWaterViscosity : kAirViscosity;
    s_->body = mj_name2id(s_->m, mjOBJ_BODY, "body");
    if (s_->body < 0) throw Error(mjcf_path + ": no body named 'body'");
    for (int leg = 0; leg < 6; ++leg) {
        const std::string pad = "leg" + std::to_string(leg + 1) + ".foot";
        s_->pads[std::size_t(leg)] = mj_name2id(s_->m, mjOBJ_BODY, pad.c_str());
        if (s_->pads[std::size_t(leg)] < 0) throw Error(mjcf_path + ": no body '" + pad + "'");
    }
    for (int a = 0; a < s_->m->nu; ++a) {
        const int f = assembly.find_frame(mj_id2name(s_->m, mjOBJ_ACTUATOR, a));
        if (f >= 0) s_->servos.emplace_back(a, f);
    }
    for (const auto& [a, f] : s_->servos)
        s_->d->ctrl[a] = s_->m->qpos0[s_->m->jnt_qposadr[s_->m->actuator_trnid[2 * a]]];
    mj_forward(s_->m, s_->d);
}

MujocoWalk::~MujocoWalk() = default;

void MujocoWalk::place(const Assembly& assembly, const Posture& posture) {
    mjModel* m = s_->m;
    mjData* d = s_->d;
    mj_resetData(m, d);
    const std::vector<Mat4d> world = world_transforms(assembly, posture);
    // The kinematic world (Y up, cm) in MuJoCo's (Z up, m): (x, y, z) -> (x, -z, y).
    Eigen::Matrix3d quarter;
    quarter << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    const auto rotation_of = [&](int frame) {
        return Eigen::Matrix3d(quarter * world[std::size_t(frame)].topLeftCorner<3, 3>());
    };
    const int body = assembly.find_frame("body");
    const int free = m->body_jntadr[s_->body];
    if (body >= 0 && free >= 0 && m->jnt_type[free] == mjJNT_FREE) {
        mjtNum* q = d->qpos + m->jnt_qposadr[free];
        const Vec3d p = quarter * world[std::size_t(body)].topRightCorner<3, 1>() / 100.0;
        Eigen::Quaterniond r(rotation_of(body));
        r.normalize();
        for (int i = 0; i < 3; ++i) q[i] = p[i];
        q[3] = r.w(), q[4] = r.x(), q[5] = r.y(), q[6] = r.z();
    }
    for (const auto& [a, f] : s_->servos) {
        const double angle = posture.angles[std::size_t(f)] * kPi / 180;
        d->qpos[m->jnt_qposadr[m->actuator_trnid[2 * a]]] = angle;
        d->ctrl[a] = angle;
    }
    // Each pad as the kinematic one: its ball joint turns it from where its
    // ankle holds it (the joint at identity) to the kinematic orientation.
    mj_kinematics(m, d);
    for (int leg = 0; leg < 6; ++leg) {
        const int pad = s_->pads[std::size_t(leg)];
        const int frame = assembly.find_frame(mj_id2name(m, mjOBJ_BODY, pad));
        const int ball = m->body_jntadr[pad];
        if (frame < 0 || ball < 0 || m->jnt_type[ball] != mjJNT_BALL) continue;
        const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> now(d->xmat + 9 * pad);
        Eigen::Quaterniond turn(Eigen::Matrix3d(now.transpose() * rotation_of(frame)));
        turn.normalize();
        mjtNum* q = d->qpos + m->jnt_qposadr[ball];
        q[0] = turn.w(), q[1] = turn.x(), q[2] = turn.y(), q[3] = turn.z();
    }
    mj_forward(m, d);
}

double MujocoWalk::mass_kg() const { return mj_getTotalmass(s_->m); }
double MujocoWalk::timestep_s() const { return s_->m->opt.timestep; }

PhysicsWarnings MujocoWalk::warnings() const {
    const mjWarningStat* w = s_->d->warning;
    PhysicsWarnings out;
    out.contact_full = w[mjWARN_CONTACTFULL].number;
    out.constraint_full = w[mjWARN_CNSTRFULL].number;
    for (const int bad : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_BADCTRL})
        out.bad_numbers += w[bad].number;
    return out;
}

double MujocoWalk::ground_y_cm(double x_cm, double z_cm) const {
    constexpr double kAbove = 1000;  // m: over any world
    const mjtNum from[3] = {x_cm / 100, -z_cm / 100, kAbove}, down[3] = {0, 0, -1};
    // Group 0 only: the floor or terrain; the robot's geoms are groups 1 and 3.
    const mjtByte ground_only[mjNGROUP] = {1, 0, 0, 0, 0, 0};
    int geom = -1;
    const mjtNum distance = mj_ray(s_->m, s_->d, from, down, ground_only, 1, -1, &geom);
    if (geom < 0) return std::nan("");
    return (kAbove - distance) * 100;
}

double MujocoWalk::buoyancy_n() const {
    if (s_->medium != Medium::Water) return 0;
    return kWaterDensity * mass_kg() / kRobotDensity * kG;
}

void MujocoWalk::follow(const Posture& posture, double dt) {
    mjModel* m = s_->m;
    mjData* d = s_->d;
    for (const auto& [a, f] : s_->servos) d->ctrl[a] = posture.angles[std::size_t(f)] * kPi / 180;
    const int steps = std::max(1, int(std::lround(dt / m->opt.timestep)));
    for (int i = 0; i < steps; ++i) {
        mju_zero(d->xfrc_applied, 6 * m->nbody);
        if (s_->medium == Medium::Water)
            for (int b = 1; b < m->nbody; ++b) {
                // rho V g up, at the centre of volume (the centre of mass):
                // xfrc_applied acts at the body's centre of mass.
                d->xfrc_applied[6 * b + 2] = kWaterDensity * m->body_mass[b] / kRobotDensity * kG;
            }
        mj_step(m, d);
    }
}

void MujocoWalk::posture(const Assembly& assembly, Posture& posture) const {
    const mjModel* m = s_->m;
    const mjData* d = s_->d;
    for (int j = 0; j < m->njnt; ++j) {
        if (m->jnt_type[j] != mjJNT_HINGE) continue;
        const int f = assembly.find_frame(mj_id2name(m, mjOBJ_JOINT, j));
        if (f >= 0) posture.angles[std::size_t(f)] = d->qpos[m->jnt_qposadr[j]] * 180 / kPi;
    }
    // A free frame's placement is relative to its parent, whose world
    // transform the angles above (and the static frames) give.
    Eigen::Matrix3d quarter;
    quarter << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    const auto set_free = [&](int body) {
        const int f = assembly.find_frame(mj_id2name(m, mjOBJ_BODY, body));
        if (f < 0 || assembly.frames[std::size_t(f)].kind != FrameKind::Free) return;
        const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> r(d->xmat + 9 * body);
        Mat4d world = Mat4d::Identity();
        world.topLeftCorner<3, 3>() = quarter.transpose() * Eigen::Matrix3d(r);
        world.topRightCorner<3, 1>() = to_world_cm(d->xpos + 3 * body);
        const int parent = assembly.frames[std::size_t(f)].parent;
        const Mat4d above = parent < 0 ? Mat4d::Identity()
                                       : world_transforms(assembly, posture)[std::size_t(parent)];
        posture.placements[std::size_t(f)] = above.inverse() * world;
    };
    set_free(s_->body);
    for (int pad : s_->pads) set_free(pad);
}

PhysicsFrame MujocoWalk::frame() const {
    const mjModel* m = s_->m;
    const mjData* d = s_->d;
    PhysicsFrame f;
    f.t = d->time;
    f.body = to_world_cm(d->xpos + 3 * s_->body);
    const mjtNum* r = d->xmat + 9 * s_->body;
    // The body frame's Z is down (robotics): its tilt is its Z from -Z.
    f.tilt_deg = std::acos(std::clamp(-r[8], -1.0, 1.0)) * 180 / kPi;
    for (int leg = 0; leg < 6; ++leg)
        f.sole[std::size_t(leg)] = to_world_cm(d->xpos + 3 * s_->pads[std::size_t(leg)]);
    for (int c = 0; c < d->ncon; ++c) {
        mjtNum force[6];
        mj_contactForce(m, d, c, force);
        f.total_normal_n += force[0];
        const int b1 = m->geom_bodyid[d->contact[c].geom1],
                  b2 = m->geom_bodyid[d->contact[c].geom2];
        for (int leg = 0; leg < 6; ++leg)
            if (b1 == s_->pads[std::size_t(leg)] || b2 == s_->pads[std::size_t(leg)])
                f.normal_n[std::size_t(leg)] += force[0];
    }
    return f;
}

}  // namespace gdl::physics
