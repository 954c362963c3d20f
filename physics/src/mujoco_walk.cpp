#include "gdl/physics/mujoco_walk.hpp"

#include "gdl/diagnostics.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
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

MujocoWalk::MujocoWalk(const Assembly& assembly, const std::string& mjcf_path, Medium medium)
    : s_(std::make_unique<State>()) {
    char error[1000] = "";
    s_->m = mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof error);
    if (!s_->m) throw Error(mjcf_path + ": MuJoCo cannot load it: " + error);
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

double MujocoWalk::mass_kg() const { return mj_getTotalmass(s_->m); }
double MujocoWalk::timestep_s() const { return s_->m->opt.timestep; }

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
