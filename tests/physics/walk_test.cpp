// The Aquarobot's kinematic walk followed by MuJoCo: the exported MJCF, its
// servos given the kinematic joint angles each frame, the body free.
#include "gdl/convert.hpp"
#include "gdl/physics/mujoco_walk.hpp"
#include "gdl/sim/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

using namespace gdl::physics;

namespace {

std::string exported_mjcf() {
    const std::string dir = std::string(GDL_BINARY_DIR) + "/tests/physics/scratch";
    std::filesystem::create_directories(dir);
    gdl::Settings s;
    s.inputs = {"models/aquarobot/aquarobot.assembly"};
    s.output = dir + "/aquarobot.xml";
    s.quiet = true;
    REQUIRE(gdl::convert(s) == gdl::ExitCode::Ok);
    return s.output;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::size_t(std::min<double>(double(v.size() - 1), p * double(v.size() - 1) + 0.5))];
}

struct WalkNumbers {
    double mean_normal_n = 0, mass_kg = 0, buoyancy_n = 0;
    double path_p95_cm = 0, slip_p95_cm = 0, tilt_max_deg = 0, real_time_factor = 0;
};

// The kinematic walk at 60% on flat ground, without the dense ground truth.
gdl::sim::SimSettings flat_walk() {
    gdl::sim::SimSettings settings;
    settings.world.terrain = {"tests/sim/data/flat.gdl"};
    settings.world.libraries.clear();
    settings.speed = 0.6;
    settings.ground_truth = false;
    return settings;
}

// `seconds` of flat_walk(), followed.
WalkNumbers walk(Medium medium, double seconds) {
    const gdl::sim::SimSettings settings = flat_walk();
    gdl::sim::Simulation sim(settings);
    MujocoWalk physics(sim.assembly(), exported_mjcf(), medium);
    WalkNumbers n;
    n.mass_kg = physics.mass_kg();
    n.buoyancy_n = physics.buoyancy_n();
    std::vector<double> path, slip, force;
    std::array<Vec3d, 6> stance_start;
    stance_start.fill(Vec3d::Zero());
    std::array<bool, 6> was_down{};
    const auto start = std::chrono::steady_clock::now();
    while (sim.time() < seconds) {
        sim.step();
        physics.follow(sim.posture(), settings.dt);
        const PhysicsFrame f = physics.frame();
        const gdl::sim::FrameRecord& k = sim.frame();
        path.push_back((f.body - k.body_pos).norm());
        n.tilt_max_deg = std::max(n.tilt_max_deg, f.tilt_deg);
        if (sim.time() > 1.0) force.push_back(f.total_normal_n);
        for (std::size_t leg = 0; leg < 6; ++leg) {
            const bool down = k.feet[leg].contact && !k.feet[leg].swinging;
            if (down && !was_down[leg]) stance_start[leg] = f.sole[leg];
            if (down && was_down[leg]) {
                const Vec3d d = f.sole[leg] - stance_start[leg];
                slip.push_back(std::hypot(d.x(), d.z()));
            }
            was_down[leg] = down;
        }
    }
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    n.real_time_factor = seconds / took.count();
    double sum = 0;
    for (double v : force) sum += v;
    n.mean_normal_n = sum / double(force.size());
    n.path_p95_cm = percentile(path, 0.95);
    n.slip_p95_cm = percentile(slip, 0.95);
    return n;
}

}  // namespace

// Issue 22's targets for 20 s at 60% in air: the load within 5% of m g, the
// body within 5 cm of the kinematic one and the pads within 2 cm of where
// they were set down (p95), no tipping. Measured: 1.3 cm and 0.9 cm, and
// 13-17x real time on an idle core (physics/README.md).
TEST_CASE(
    "on flat ground in air the walk under MuJoCo bears the robot's weight, its pads hold, "
    "it keeps to the kinematic path within 5 cm and does not tip",
    "[physics]") {
    const WalkNumbers n = walk(Medium::Air, 20);
    INFO("mass " << n.mass_kg << " kg, mean normal force " << n.mean_normal_n << " N, path p95 "
                 << n.path_p95_cm << " cm, slip p95 " << n.slip_p95_cm << " cm, tilt max "
                 << n.tilt_max_deg << " deg, real time x" << n.real_time_factor);
    CHECK(n.mean_normal_n == Approx(n.mass_kg * 9.81).epsilon(0.05));
    CHECK(n.path_p95_cm <= 5);
    CHECK(n.slip_p95_cm <= 2);
    CHECK(n.tilt_max_deg < 30);
    // The 5x real time is measured, not asserted: a timing check fails on a
    // loaded machine (13-17x alone, under 5x beside two builds).
}

// A servo target that is no number: MuJoCo warns, zeroes the controls and
// goes on. The warning is counted, and it reaches stderr, not a
// MUJOCO_LOG.TXT in the working folder (the tests run in the source tree).
TEST_CASE("MuJoCo's warnings are counted and leave no log file behind", "[physics]") {
    namespace fs = std::filesystem;
    const fs::path log = fs::current_path() / "MUJOCO_LOG.TXT";
    const auto log_size = [&] { return fs::exists(log) ? long(fs::file_size(log)) : -1L; };
    const long before = log_size();
    const gdl::sim::SimSettings settings = flat_walk();
    gdl::sim::Simulation sim(settings);
    MujocoWalk physics(sim.assembly(), exported_mjcf(), Medium::Air);
    physics.place(sim.assembly(), sim.posture());
    CHECK(physics.warnings().total() == 0);
    gdl::Posture broken = sim.posture();
    for (double& angle : broken.angles) angle = std::nan("");
    physics.follow(broken, settings.dt);
    const PhysicsWarnings w = physics.warnings();
    CHECK(w.bad_numbers > 0);
    CHECK(w.contact_full == 0);
    CHECK(w.total() == w.bad_numbers);
    CHECK(log_size() == before);
}

TEST_CASE("in water buoyancy lightens the load on the feet", "[physics]") {
    const WalkNumbers air = walk(Medium::Air, 5), water = walk(Medium::Water, 5);
    INFO("air " << air.mean_normal_n << " N, water " << water.mean_normal_n << " N, buoyancy "
                << water.buoyancy_n << " N");
    CHECK(water.buoyancy_n > 0);
    CHECK(water.mean_normal_n < air.mean_normal_n - 0.8 * water.buoyancy_n);
    CHECK(water.tilt_max_deg < 30);
}

namespace {

nlohmann::json physics_summary(const std::string& medium, const std::string& name) {
    const std::string dir = std::string(GDL_BINARY_DIR) + "/tests/physics/scratch";
    std::filesystem::create_directories(dir);
    const std::string summary = dir + "/" + name + ".json", csv = dir + "/" + name + ".csv";
    const std::string command = std::string(AQUASIM_EXE) +
                                " --headless -q --duration 6 --physics mujoco --medium " + medium +
                                " --terrain tests/sim/data/flat.gdl --summary '" + summary +
                                "' --csv '" + csv + "'";
    REQUIRE(std::system(command.c_str()) == 0);
    std::ifstream in(summary);
    nlohmann::json j = nlohmann::json::parse(in);
    std::ifstream rows(csv);
    std::string header;
    std::getline(rows, header);
    j["csv_header"] = header;
    return j;
}

}  // namespace

TEST_CASE(
    "aquasim --physics mujoco adds the physics to the summary and the CSV, the same every "
    "run but for the wall time",
    "[physics][cli]") {
    nlohmann::json a = physics_summary("air", "air_a"), b = physics_summary("air", "air_b");
    const nlohmann::json water = physics_summary("water", "water");
    const nlohmann::json& p = a["physics"];
    CHECK(p["engine"] == "MuJoCo 2.2.2");
    CHECK(p["medium"] == "air");
    CHECK(p["mass_kg"].get<double>() == Approx(654.971).margin(0.01));
    CHECK(p["terrain"]["kind"] == "plane");
    CHECK(p["mean_normal_force_n"].get<double>() ==
          Approx(p["mass_kg"].get<double>() * 9.81).epsilon(0.05));
    CHECK(p["tipped"] == false);
    // Statically stable every frame, and the physics agrees.
    CHECK(p["margin_disagreement"]["frames"] == 0);
    CHECK(p["margin_disagreement"]["first_t"].is_null());
    CHECK(p["margin_disagreement"]["positive_margin_frames"] == 180);
    for (const char* key : {"body_path_error_cm", "body_tilt_deg", "foot_slip_cm"})
        for (const char* stat : {"p50", "p95", "max"}) CHECK(p[key][stat].is_number());
    CHECK(p["real_time_factor"].get<double>() > 0);
    CHECK(p["warnings"] ==
          nlohmann::json({{"contact_full", 0}, {"constraint_full", 0}, {"bad_numbers", 0}}));
    CHECK(a["csv_header"].get<std::string>().find(
              ",physics_body_x,physics_body_y,physics_body_z,physics_tilt_deg,physics_disagrees,"
              "foot1_normal_n,"
              "foot1_slip_cm,") != std::string::npos);
    // In water buoyancy takes most of the load off the feet.
    CHECK(water["physics"]["medium"] == "water");
    CHECK(water["physics"]["mean_normal_force_n"].get<double>() <
          0.5 * p["mean_normal_force_n"].get<double>());
    for (nlohmann::json* j : {&a, &b}) {
        j->erase("frames_per_second");
        (*j)["physics"].erase("real_time_factor");
    }
    CHECK(a == b);
}
