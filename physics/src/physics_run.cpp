#include "gdl/physics/physics_run.hpp"

#include "gdl/convert.hpp"
#include "gdl/diagnostics.hpp"
#include "gdl/sim/simulation.hpp"

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

namespace gdl::physics {
namespace {

// A body tilted this far has fallen over.
constexpr double kTippedDeg = 45;

// The kinematic body's up axis from the vertical, from its roll and pitch.
double kinematic_tilt_deg(const sim::FrameRecord& k) {
    constexpr double kDeg = 3.14159265358979323846 / 180;
    const double c = std::cos(k.body_rpy_deg.x() * kDeg) * std::cos(k.body_rpy_deg.y() * kDeg);
    return std::acos(std::clamp(c, -1.0, 1.0)) / kDeg;
}

nlohmann::ordered_json stats(std::vector<double> v) {
    return nlohmann::ordered_json::parse(sim::percentiles_json(std::move(v)));
}

std::string exported_mjcf(const sim::Simulation& sim, const std::string& dir) {
    Settings s;
    s.inputs = {sim.assembly().file};
    s.output = dir + "/robot.xml";
    s.quiet = true;
    if (convert(s) != ExitCode::Ok)
        throw Error("cannot export '" + sim.assembly().file + "' as MJCF for MuJoCo");
    return s.output;
}

}  // namespace

Medium medium_from_name(const std::string& name) {
    if (name == "water") return Medium::Water;
    if (name == "air") return Medium::Air;
    throw Error("unknown medium '" + name + "' (expected water or air)");
}

void PhysicsRun::start(const sim::Simulation& sim) {
    const TerrainField terrain = sample_terrain(sim.world());
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("aquasim-physics-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    try {
        walk_ = std::make_unique<MujocoWalk>(sim.assembly(), exported_mjcf(sim, dir.string()),
                                             medium_, &terrain);
    } catch (...) {
        fs::remove_all(dir);
        throw;
    }
    fs::remove_all(dir);  // MuJoCo has read the model and its meshes
    walk_->place(sim.assembly(), sim.posture());
    assembly_ = &sim.assembly();
    // A run started again (the window's reset) measures afresh.
    path_cm_.clear();
    tilt_deg_.clear();
    slip_cm_.clear();
    down_.fill(false);
    slip_now_.fill(0);
    wall_s_ = sim_s_ = force_sum_ = 0;
    frames_ = disagree_frames_ = disagree_tilt_frames_ = disagree_slip_frames_ = 0;
    positive_margin_frames_ = unstable_but_standing_frames_ = 0;
    disagrees_ = false;
    last_ = walk_->frame();
    const bool plane = is_flat(terrain);
    field_rows_ = plane ? 0 : terrain.rows;
    field_cols_ = plane ? 0 : terrain.cols;
    field_cell_cm_ = plane ? 0 : std::round(terrain.cell_m * 1e8) / 1e6;
    field_height_cm_ = std::round(terrain.min_m * 1e8) / 1e6;
    stance_start_.fill(Vec3d::Zero());
}

PhysicsRun::~PhysicsRun() = default;

void PhysicsRun::follow(const sim::Simulation& sim) {
    const auto a = std::chrono::steady_clock::now();
    walk_->follow(sim.posture(), sim.settings().dt);
    wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
    sim_s_ += sim.settings().dt;
    last_ = walk_->frame();
    const sim::FrameRecord& k = sim.frame();
    path_cm_.push_back((last_.body - k.body_pos).norm());
    tilt_deg_.push_back(last_.tilt_deg);
    force_sum_ += last_.total_normal_n;
    ++frames_;
    for (std::size_t leg = 0; leg < 6; ++leg) {
        const bool down = k.feet[leg].contact && !k.feet[leg].swinging;
        slip_now_[leg] = 0;
        if (down && !down_[leg]) stance_start_[leg] = last_.sole[leg];
        if (down && down_[leg]) {
            const Vec3d d = last_.sole[leg] - stance_start_[leg];
            slip_now_[leg] = std::hypot(d.x(), d.z());
            slip_cm_.push_back(slip_now_[leg]);
        }
        down_[leg] = down;
    }
    // Where the static-stability margin and the physics disagree: the
    // kinematic robot is statically stable, yet MuJoCo's body tips away from
    // the kinematic one or a standing pad slides off its foothold.
    const bool tips = last_.tilt_deg - kinematic_tilt_deg(k) > kDisagreeTiltDeg;
    const bool slides = *std::max_element(slip_now_.begin(), slip_now_.end()) > kDisagreeSlipCm;
    disagrees_ = k.stability_margin_cm > 0 && (tips || slides);
    if (k.stability_margin_cm > 0) ++positive_margin_frames_;
    if (disagrees_) {
        if (disagree_frames_ == 0) first_disagree_t_ = k.t;
        ++disagree_frames_;
        disagree_tilt_frames_ += tips;
        disagree_slip_frames_ += slides;
    }
    if (k.stability_margin_cm <= 0 && !tips && !slides) ++unstable_but_standing_frames_;
}

bool PhysicsRun::pose(gdl::Posture& posture) const {
    if (!walk_ || !assembly_) return false;
    walk_->posture(*assembly_, posture);
    return true;
}

std::string PhysicsRun::csv_columns() const {
    std::string h =
        ",physics_body_x,physics_body_y,physics_body_z,physics_tilt_deg,physics_disagrees";
    for (int n = 1; n <= 6; ++n)
        h += ",foot" + std::to_string(n) + "_normal_n,foot" + std::to_string(n) + "_slip_cm";
    return h;
}

std::string PhysicsRun::csv_values() const {
    std::string out;
    char b[96];
    std::snprintf(b, sizeof b, ",%.4f,%.4f,%.4f,%.4f,%d", last_.body.x(), last_.body.y(),
                  last_.body.z(), last_.tilt_deg, disagrees_ ? 1 : 0);
    out += b;
    for (std::size_t leg = 0; leg < 6; ++leg) {
        std::snprintf(b, sizeof b, ",%.2f,%.4f", last_.normal_n[leg], slip_now_[leg]);
        out += b;
    }
    return out;
}

std::string PhysicsRun::summary_json() const {
    nlohmann::ordered_json j;
    j["engine"] = "MuJoCo " + std::string(mj_versionString());
    j["medium"] = medium_ == Medium::Water ? "water" : "air";
    j["mass_kg"] = std::round(walk_->mass_kg() * 1000) / 1000;
    if (field_rows_ == 0)
        j["terrain"] = {{"kind", "plane"}, {"height_cm", field_height_cm_}};
    else
        j["terrain"] = {{"kind", "height_field"},
                        {"rows", field_rows_},
                        {"cols", field_cols_},
                        {"cell_cm", field_cell_cm_}};
    j["buoyancy_n"] = std::round(walk_->buoyancy_n() * 10) / 10;
    j["mean_normal_force_n"] =
        frames_ > 0 ? std::round(force_sum_ / double(frames_) * 10) / 10 : 0.0;
    j["body_path_error_cm"] = stats(path_cm_);
    j["body_tilt_deg"] = stats(tilt_deg_);
    j["foot_slip_cm"] = stats(slip_cm_);
    j["tipped"] =
        !tilt_deg_.empty() && *std::max_element(tilt_deg_.begin(), tilt_deg_.end()) > kTippedDeg;
    nlohmann::ordered_json m;
    m["frames"] = disagree_frames_;
    m["first_t"] = disagree_frames_ > 0
                       ? nlohmann::ordered_json(std::round(first_disagree_t_ * 1e6) / 1e6)
                       : nlohmann::ordered_json(nullptr);
    m["tipping_frames"] = disagree_tilt_frames_;
    m["sliding_frames"] = disagree_slip_frames_;
    m["positive_margin_frames"] = positive_margin_frames_;
    m["unstable_but_standing_frames"] = unstable_but_standing_frames_;
    m["tilt_threshold_deg"] = kDisagreeTiltDeg;
    m["slip_threshold_cm"] = kDisagreeSlipCm;
    j["margin_disagreement"] = m;
    const PhysicsWarnings w = walk_->warnings();
    j["warnings"] = {{"contact_full", w.contact_full},
                     {"constraint_full", w.constraint_full},
                     {"bad_numbers", w.bad_numbers}};
    // Wall time: the one number that differs between runs (as frames_per_second).
    j["real_time_factor"] = wall_s_ > 0 ? std::round(sim_s_ / wall_s_ * 10) / 10 : 0.0;
    return j.dump();
}

}  // namespace gdl::physics
