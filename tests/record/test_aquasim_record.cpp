// aquasim --headless --record: a simulated walk as an animated glTF, played
// back by hand against the run's own CSV log (the body's position and every
// knee's angle at every frame), validator-clean, with the world in the file.
#include "gltf_animation_reader.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

using namespace gdl;
using namespace gdl::test;

namespace {

// The CSV log as columns by header name.
std::map<std::string, std::vector<double>> read_csv(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    for (std::stringstream h(line); std::getline(h, line, ',');) names.push_back(line);
    std::map<std::string, std::vector<double>> cols;
    for (std::string row; std::getline(in, row);) {
        std::stringstream r(row);
        std::string cell;
        for (std::size_t i = 0; i < names.size() && std::getline(r, cell, ','); ++i)
            cols[names[i]].push_back(std::strtod(cell.c_str(), nullptr));
    }
    return cols;
}

// Runs aquasim --headless with `args`, which record to `glb`: it succeeds,
// and the validator finds nothing in the file.
void record(const std::string& args, const std::string& glb) {
    const RunResult r = run(quote(AQUASIM_EXE) + " --headless -q " + args);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    for (const ValidatorReport& v : validate({glb})) {
        INFO(v.messages);
        CHECK(v.total() == 0);
    }
}

// The box of a recorded surface's vertices where the file puts them (its
// node's world matrix over the POSITION accessor's bounds): the recording's metres.
std::pair<Vec3d, Vec3d> recorded_box(const AnimatedGltf& file, const std::string& name) {
    const int node = file.node(name);
    REQUIRE(node >= 0);
    const auto& j = file.file().json();
    const auto& prim =
        j["meshes"][j["nodes"][std::size_t(node)]["mesh"].get<std::size_t>()]["primitives"][0];
    const auto& pos = j["accessors"][prim["attributes"]["POSITION"].get<std::size_t>()];
    const Mat4d w = file.world(node, 0);
    return {(w * Vec4d(pos["min"][0], pos["min"][1], pos["min"][2], 1)).head<3>(),
            (w * Vec4d(pos["max"][0], pos["max"][1], pos["max"][2], 1)).head<3>()};
}

}  // namespace

TEST_CASE("aquasim --record writes the walk it simulated, frame for frame",
          "[record][sim][validator]") {
    const std::string dir = scratch_dir("aquasim-record");
    const std::string glb = dir + "/walk.glb", csv = dir + "/walk.csv";
    record("--duration 4 --csv " + quote(csv) + " --record " + quote(glb) + " --record-world", glb);
    const auto log = read_csv(csv);
    const std::vector<double>& t = log.at("t");
    REQUIRE(t.size() == 120);  // 4 s at 30 frames a second
    const AnimatedGltf file(glb);
    CHECK(file.node("test_floor") >= 0);  // the bundled world is in the file
    const int body = file.node("body");
    REQUIRE(body >= 0);
    // The recording starts at the start's posture (t = 0), then one key a
    // frame; the log has a row a frame.
    CHECK(file.keys(body, false) == t.size() + 1);
    double body_error = 0, knee_error = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const Mat4d w = file.world(body, t[i]);  // metres, the CSV centimetres
        const Vec3d want(log.at("body_x")[i], log.at("body_y")[i], log.at("body_z")[i]);
        body_error = std::max(body_error, (100 * w.block<3, 1>(0, 3) - want).norm());
        for (int leg = 1; leg <= 6; ++leg) {
            const std::string n = "leg" + std::to_string(leg);
            const Mat4d k = file.local(file.node(n + ".knee"), t[i]);
            const double angle = std::atan2(k(1, 0), k(0, 0)) * 180 / 3.14159265358979323846;
            // Rz(180 + knee): the knee angle is the turn less 180, in -180..180.
            double diff = std::remainder(angle - (180 + log.at(n + "_knee_deg")[i]), 360.0);
            knee_error = std::max(knee_error, std::abs(diff));
        }
    }
    CHECK(body_error < 0.01);  // cm; the CSV prints a few decimals
    CHECK(knee_error < 0.01);  // degrees
}

TEST_CASE("a world in metres (--world-unit m) is recorded at its simulated size",
          "[record][sim][validator]") {
    const std::string dir = scratch_dir("aquasim-record-metres");
    const std::string world = dir + "/ground_m.gdl", glb = dir + "/walk.glb";
    // A 9 m square written in metres as NPSGDL2.
    std::ofstream(world) << "polygon 4 normal 0 1 0\n -4 0.1 4\n 5 0.1 4\n 5 0.1 -5\n -4 0.1 -5\n";
    record("--duration 2 --terrain " + quote(world) + " --world-unit m --record " + quote(glb) +
               " --record-world",
           glb);
    const auto [lo, hi] = recorded_box(AnimatedGltf(glb), "ground_m terrain");
    CHECK(lo.x() == Approx(-4).margin(1e-4));
    CHECK(hi.x() == Approx(5).margin(1e-4));
    CHECK(lo.z() == Approx(-5).margin(1e-4));
    CHECK(hi.z() == Approx(4).margin(1e-4));
    CHECK(lo.y() == Approx(0.1).margin(1e-4));
}

TEST_CASE("a walk on terrain in UTM coordinates is recorded where it walked, to the millimetre",
          "[record][sim][validator]") {
    // glTF keys and vertices are floats, exact 4,100 km out only to tens of
    // centimetres: the body and feet are keyed from a 100 m grid point held
    // by a node above them, the terrain written from its own.
    const std::string dir = scratch_dir("aquasim-record-utm");
    const std::string dem = dir + "/dem.obj", glb = dir + "/walk.glb", csv = dir + "/walk.csv";
    const double east = 512000, north = 4100000;  // m
    write_file(dem, dem_obj(east, north));
    record("--duration 4 --terrain " + quote(dem) +
               " --world-unit m --start 51203000,410003000 --csv " + quote(csv) + " --record " +
               quote(glb) + " --record-world",
           glb);
    const auto log = read_csv(csv);
    const AnimatedGltf file(glb);
    const int body = file.node("body");
    REQUIRE(body >= 0);
    double body_error = 0;
    for (std::size_t i = 0; i < log.at("t").size(); ++i) {
        const Mat4d w = file.world(body, log.at("t")[i]);
        const Vec3d want(log.at("body_x")[i], log.at("body_y")[i], log.at("body_z")[i]);
        body_error = std::max(body_error, (100 * w.block<3, 1>(0, 3) - want).norm());
    }
    CHECK(body_error < 0.01);  // cm (keyed from the origin, 8 cm and more)
    const auto [lo, hi] = recorded_box(file, "dem terrain");
    CHECK(lo.x() == Approx(east).margin(1e-4));
    CHECK(hi.x() == Approx(east + 60).margin(1e-4));
    CHECK(lo.z() == Approx(north).margin(1e-4));
    CHECK(hi.z() == Approx(north + 60).margin(1e-4));
}
