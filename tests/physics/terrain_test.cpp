// The world's terrain in MuJoCo: a height field sampled from the world's
// triangles, and the walk under physics on a slope and on rough ground.
#include "gdl/convert.hpp"
#include "gdl/physics/mujoco_walk.hpp"
#include "gdl/physics/terrain_field.hpp"
#include "gdl/sim/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

using namespace gdl::physics;

namespace {

std::string scratch() {
    const std::string dir = std::string(GDL_BINARY_DIR) + "/tests/physics/terrain-scratch";
    std::filesystem::create_directories(dir);
    return dir;
}

std::string exported_mjcf() {
    gdl::Settings s;
    s.inputs = {"models/aquarobot/aquarobot.assembly"};
    s.output = scratch() + "/aquarobot.xml";
    s.quiet = true;
    REQUIRE(gdl::convert(s) == gdl::ExitCode::Ok);
    return s.output;
}

gdl::sim::World world(const std::string& terrain) {
    gdl::sim::WorldFiles files;
    files.terrain = {terrain};
    return gdl::sim::World::load(files);
}

// The largest difference between MuJoCo's ground and the world's over a
// grid inside the world's extent (cm), and how many points had no ground.
std::pair<double, int> largest_height_error(const gdl::sim::World& w, const MujocoWalk& physics,
                                            double x0, double x1, double z0, double z1) {
    double worst = 0;
    int missing = 0;
    for (double x = x0; x <= x1; x += 7.3)
        for (double z = z0; z <= z1; z += 7.3) {
            const auto hit = w.ground_below(x, z);
            const double y = physics.ground_y_cm(x, z);
            if (!hit || std::isnan(y)) {
                ++missing;
                continue;
            }
            worst = std::max(worst, std::abs(y - hit->point.y()));
        }
    return {worst, missing};
}

}  // namespace

TEST_CASE("MuJoCo's ground is the world's terrain: a slope exactly, rough ground within 1 cm",
          "[physics][terrain]") {
    const std::string mjcf = exported_mjcf();
    gdl::sim::SimSettings settings;
    settings.ground_truth = false;
    const gdl::Assembly assembly = gdl::read_assembly("models/aquarobot/aquarobot.assembly");

    SECTION("a 10-degree slope, in 10 cm cells: exact") {
        const gdl::sim::World w = world("tests/sim/data/slope_10.gdl");
        const TerrainField f = sample_terrain(w);
        CHECK_FALSE(is_flat(f));
        CHECK(f.cell_m == Approx(0.1));
        CHECK(f.holes == 0);
        const MujocoWalk physics(assembly, mjcf, Medium::Water, &f);
        // The slope rises 10 degrees toward +X: 17.6 cm a metre.
        CHECK(physics.ground_y_cm(100, 0) - physics.ground_y_cm(0, 0) ==
              Approx(100 * std::tan(10 * 3.14159265358979 / 180)).margin(0.05));
        const auto [worst, missing] = largest_height_error(w, physics, -480, 480, -480, 480);
        CHECK(missing == 0);
        CHECK(worst < 0.05);
    }
    SECTION("rough ground (20 cm cells, heights 0 to 9 cm): within 1 cm between samples") {
        const gdl::sim::World w = world("experiments/sweeps/worlds/rough.gdl");
        const TerrainField f = sample_terrain(w);
        const MujocoWalk physics(assembly, mjcf, Medium::Water, &f);
        // Not mirrored: +Z of the world is -Y in MuJoCo.
        const auto [worst, missing] = largest_height_error(w, physics, -240, 890, -290, 290);
        CHECK(missing == 0);
        CHECK(worst < 1.0);
    }
    SECTION("a 10 cm step's riser, on the terrain's bound, ramps half a cell either side of it") {
        const gdl::sim::World w = world("tests/sim/data/step.gdl");  // the riser at x = 0
        const TerrainField f = sample_terrain(w);
        const MujocoWalk physics(assembly, mjcf, Medium::Water, &f);
        CHECK(physics.ground_y_cm(-6, 20) == Approx(0).margin(0.01));
        CHECK(physics.ground_y_cm(-2.5, 20) == Approx(2.5).margin(0.01));
        CHECK(physics.ground_y_cm(0, 20) == Approx(5).margin(0.01));
        CHECK(physics.ground_y_cm(6, 20) == Approx(10).margin(0.01));
        // The field covers the terrain to its edges.
        CHECK(physics.ground_y_cm(-299.9, 299.9) == Approx(0).margin(0.01));
        CHECK(physics.ground_y_cm(299.9, -299.9) == Approx(10).margin(0.01));
    }
    SECTION("flat ground keeps MuJoCo's plane, at the ground's height") {
        const gdl::sim::World w = world("tests/sim/data/flat.gdl");
        const TerrainField f = sample_terrain(w);
        CHECK(is_flat(f));
        const MujocoWalk physics(assembly, mjcf, Medium::Air, &f);
        CHECK(physics.ground_y_cm(12, -34) == Approx(0).margin(1e-9));
    }
}

TEST_CASE("a world without terrain gives MuJoCo nothing to stand on: an error that says so",
          "[physics][terrain]") {
    gdl::sim::WorldFiles files;
    files.terrain = {"tests/sim/data/flat.gdl"};
    files.water = {"tests/sim/data/water_sheet.gdl"};
    const gdl::sim::World with_water = gdl::sim::World::load(files);
    // The water is not ground: the field spans the terrain only.
    const TerrainField f = sample_terrain(with_water);
    CHECK(is_flat(f));
    CHECK(f.max_m == 0);
    files.terrain.clear();
    const gdl::sim::World only_water = gdl::sim::World::load(files);
    CHECK_THROWS_WITH(sample_terrain(only_water), Catch::Contains("no terrain"));
}

namespace {

nlohmann::json physics_summary(const std::string& terrain, const std::string& name,
                               double seconds = 3) {
    const std::string summary = scratch() + "/" + name + ".json";
    const std::string command = std::string(AQUASIM_EXE) + " --headless -q --duration " +
                                std::to_string(seconds) + " --physics mujoco --terrain " + terrain +
                                " --summary '" + summary + "'";
    REQUIRE(std::system(command.c_str()) == 0);
    std::ifstream in(summary);
    return nlohmann::json::parse(in)["physics"];
}

}  // namespace

TEST_CASE("in water the walk under MuJoCo does not tip on a 10-degree slope or on rough ground",
          "[physics][terrain][cli]") {
    for (const char* terrain :
         {"tests/sim/data/slope_10.gdl", "experiments/sweeps/worlds/rough.gdl"}) {
        const nlohmann::json p = physics_summary(terrain, std::filesystem::path(terrain).stem());
        INFO(terrain << ": " << p.dump());
        CHECK(p["medium"] == "water");
        CHECK(p["terrain"]["kind"] == "height_field");
        CHECK(p["terrain"]["rows"].get<int>() > 2);
        CHECK(p["tipped"] == false);
        // On the slope the body pitches with the ground, 10 degrees.
        CHECK(p["body_tilt_deg"]["max"].get<double>() < 15);
        CHECK(p["foot_slip_cm"]["p95"].get<double>() < 5);
        CHECK(p["mean_normal_force_n"].get<double>() > 0.5 * (6425 - 4391));
    }
}

TEST_CASE(
    "on a 20-degree slope in water the pads slide while the static-stability margin says the "
    "robot stands: the summary counts those frames",
    "[physics][terrain][cli]") {
    const nlohmann::json m =
        physics_summary("tests/sim/data/slope_20.gdl", "slope_20", 2)["margin_disagreement"];
    INFO(m.dump());
    CHECK(m["positive_margin_frames"].get<int>() == 60);
    CHECK(m["sliding_frames"].get<int>() > 10);
    CHECK(m["frames"].get<int>() >= m["sliding_frames"].get<int>());
    CHECK(m["first_t"].get<double>() > 0);
    CHECK(m["first_t"].get<double>() < 2);
    CHECK(m["tipping_frames"] == 0);
}
