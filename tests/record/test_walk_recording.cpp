// gdl::write_walk_recording on synthetic Aquarobot walks: what a viewer
// plays back is the recorded posture (every frame's world placement at the
// sample times), within the key reduction's tolerance; the file is
// validator-clean, its node tree is gdl2gltf's, and its bytes are the same
// for the same input.
#include "gltf_animation_reader.hpp"
#include "synthetic_walk.hpp"

#include "gdl/session.hpp"
#include "gdl/walk_recording.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace gdl;
using namespace gdl::test;
namespace fs = std::filesystem;

namespace {

const char* const kAssembly = "models/aquarobot/aquarobot.assembly";

std::string bytes_of(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

double angle_deg(const Mat4d& a, const Mat4d& b) {
    const Eigen::Quaterniond qa(Eigen::Matrix3d(a.block<3, 3>(0, 0)));
    const Eigen::Quaterniond qb(Eigen::Matrix3d(b.block<3, 3>(0, 0)));
    return qa.angularDistance(qb) * 180 / 3.14159265358979323846;
}

// Every frame's world placement as played back from `path`, against forward
// kinematics of the samples: the largest angle (degrees) and distance (cm).
std::pair<double, double> playback_error(const Assembly& a, const std::vector<PostureSample>& walk,
                                         const std::string& path) {
    const AnimatedGltf file(path);
    double angle = 0, distance = 0;
    for (const PostureSample& s : walk) {
        const std::vector<Mat4d> expected = world_transforms(a, s.posture);
        for (std::size_t f = 0; f < a.frames.size(); ++f) {
            const int n = file.node(a.frames[f].name);
            if (n < 0) continue;
            // The file is metres (its root node scales the assembly's cm).
            Mat4d got = file.world(n, s.time - walk.front().time);
            got.topRows<3>() *= 100;
            angle = std::max(angle, angle_deg(got, expected[f]));
            distance =
                std::max(distance, (got.block<3, 1>(0, 3) - expected[f].block<3, 1>(0, 3)).norm());
        }
    }
    return {angle, distance};
}

void require_clean(const std::vector<std::string>& files) {
    for (const ValidatorReport& r : validate(files)) {
        INFO(r.file << ": " << r.errors << " errors, " << r.warnings << " warnings, " << r.infos
                    << " infos, " << r.hints << " hints\n"
                    << r.messages);
        CHECK(r.total() == 0);
    }
}

}  // namespace

TEST_CASE("a recorded walk plays back every sampled posture and is validator-clean",
          "[record][validator]") {
    const Assembly a = read_assembly(kAssembly);
    const auto walk = synthetic_walk(a, 4.0, 30);
    const std::string dir = scratch_dir("record-sampled");
    const RecordingReport r = write_walk_recording(a, walk, dir + "/walk.glb");
    write_walk_recording(a, walk, dir + "/walk.gltf");
    CHECK(r.samples == 121);
    CHECK(r.duration == Approx(4.0));
    // 21 joints and 7 free frames (body, six pads): 21 + 2 * 7 channels.
    CHECK(r.channels == 35);
    CHECK(r.keys == 35 * 121);
    CHECK(r.triangles == 13897);
    require_clean({dir + "/walk.glb", dir + "/walk.gltf"});

    const AnimatedGltf file(dir + "/walk.glb");
    CHECK(file.file().json()["animations"].size() == 1);
    CHECK(file.keys(file.node("leg3.knee"), true) == 121);
    CHECK(file.animated(file.node("body"), false));
    CHECK_FALSE(file.animated(file.node("leg3.knee"), false));  // a joint only turns
    // Samples kept as keys: float precision only (cm over a 120 cm walk).
    const auto [angle, distance] = playback_error(a, walk, dir + "/walk.glb");
    CHECK(angle < 1e-3);
    CHECK(distance < 1e-3);
    const auto [angle2, distance2] = playback_error(a, walk, dir + "/walk.gltf");
    CHECK(angle2 < 1e-3);
    CHECK(distance2 < 1e-3);
    // Between samples the joints interpolate: leg 1's knee midway between
    // samples 30 and 31 is midway between their angles.
    const int knee = file.node("leg1.knee");
    const double t = 30.5 / 30;
    const Mat4d mid = file.local(knee, t);
    const double a30 = walk[30].posture.angle(a, "leg1.knee") + 180,
                 a31 = walk[31].posture.angle(a, "leg1.knee") + 180;
    CHECK(std::atan2(mid(1, 0), mid(0, 0)) * 180 / 3.14159265358979323846 ==
          Approx((a30 + a31) / 2 - 360).margin(1e-3));
}

TEST_CASE("a recording keeps gdl2gltf's node tree: the same nodes, parents and meshes",
          "[record][assembly]") {
    const Assembly a = read_assembly(kAssembly);
    const std::string dir = scratch_dir("record-tree");
    write_walk_recording(a, synthetic_walk(a, 1.0, 10), dir + "/walk.glb");
    const RunResult conv =
        run(quote(GDL2GLTF_EXE) + " " + kAssembly + " -o " + quote(dir + "/rest.glb"));
    REQUIRE(conv.exit_code == 0);
    const auto rec = read_gltf_json(dir + "/walk.glb"), rest = read_gltf_json(dir + "/rest.glb");
    REQUIRE(rec["nodes"].size() == rest["nodes"].size());
    for (std::size_t n = 0; n < rest["nodes"].size(); ++n) {
        INFO("node " << n << " " << rest["nodes"][n]["name"]);
        CHECK(rec["nodes"][n]["name"] == rest["nodes"][n]["name"]);
        CHECK(rec["nodes"][n].value("children", nlohmann::json::array()) ==
              rest["nodes"][n].value("children", nlohmann::json::array()));
        CHECK(rec["nodes"][n].contains("mesh") == rest["nodes"][n].contains("mesh"));
        // Animated nodes carry translation and rotation: glTF forbids a matrix on them.
        CHECK_FALSE((rec["nodes"][n].contains("matrix") && rec["nodes"][n].contains("rotation")));
    }
    CHECK(rec["meshes"] == rest["meshes"]);
    CHECK(rec["materials"] == rest["materials"]);
}

TEST_CASE("the same walk is written to the same bytes", "[record]") {
    const Assembly a = read_assembly(kAssembly);
    const auto walk = synthetic_walk(a, 2.0, 30);
    const std::string dir = scratch_dir("record-bytes");
    RecordingOptions o;
    o.reduction = {0.1, 0.05};
    // The scene is named after the file: the same name in two directories.
    write_walk_recording(a, walk, dir + "/a/walk.glb", o);
    write_walk_recording(a, walk, dir + "/b/walk.glb", o);
    const std::string first = bytes_of(dir + "/a/walk.glb"), second = bytes_of(dir + "/b/walk.glb");
    CHECK(first.size() > 100000);
    CHECK((first == second));
}

TEST_CASE("key reduction keeps every sample within its tolerance with fewer keys",
          "[record][validator]") {
    const Assembly a = read_assembly(kAssembly);
    const auto walk = synthetic_walk(a, 10.0, 30);
    const std::string dir = scratch_dir("record-reduced");
    const RecordingReport full = write_walk_recording(a, walk, dir + "/full.glb");
    for (const KeyReduction k : {KeyReduction{0.1, 0.05}, KeyReduction{1.0, 0.5}}) {
        INFO("tolerances " << k.angle_tolerance_deg << " deg, " << k.position_tolerance << " cm");
        RecordingOptions o;
        o.reduction = k;
        const std::string out = dir + "/reduced.glb";
        const RecordingReport r = write_walk_recording(a, walk, out, o);
        CHECK(r.keys < full.keys / 2);
        CHECK(r.max_angle_error_deg <= k.angle_tolerance_deg);
        CHECK(r.max_position_error <= k.position_tolerance);
        require_clean({out});
        // Played back: world placements stay within the tolerances summed
        // down the chain (body, shoulder, hip, knee: 4 rotations; the far
        // end of a 102 cm shank turns with them).
        const auto [angle, distance] = playback_error(a, walk, out);
        CHECK(angle <= 4 * k.angle_tolerance_deg + 1e-3);
        CHECK(distance <=
              k.position_tolerance + 250 * 4 * k.angle_tolerance_deg * 3.1416 / 180 + 1e-3);
        // A joint that never moves keeps its first and last keys only.
        const AnimatedGltf file(out);
        CHECK(file.keys(file.node("boom_base"), true) == 2);
    }
}

TEST_CASE("a recording with a world holds the terrain and water beside the robot",
          "[record][validator]") {
    const Assembly a = read_assembly(kAssembly);
    const auto walk = synthetic_walk(a, 1.0, 30);
    const std::string dir = scratch_dir("record-world");
    LoadOptions load;
    const Scene floor =
        load_scene("models/terrain/test_floor.gdl",
                   {"models/aquarobot/materials.gdl", "models/aquarobot/textures.gdl"});
    RecordedWorld world;
    world.scenes.push_back(&floor);
    TriangleSurface pool;
    pool.name = "pool";
    pool.kind = SurfaceKind::Water;
    pool.vertices = {{-100, 5, -100}, {100, 5, -100}, {100, 5, 100}, {-100, 5, 100}};
    pool.indices = {0, 2, 1, 0, 3, 2};
    world.surfaces.push_back(pool);
    RecordingOptions o;
    o.world = &world;
    const RecordingReport r = write_walk_recording(a, walk, dir + "/walk_world.glb", o);
    write_walk_recording(a, walk, dir + "/walk.glb");
    CHECK(r.triangles == 13897 + 5904 + 2);
    require_clean({dir + "/walk_world.glb"});
    const AnimatedGltf with(dir + "/walk_world.glb"), without(dir + "/walk.glb");
    CHECK(with.node("test_floor") >= 0);
    CHECK(with.node("pool") >= 0);
    // A root of the scene beside the robot, under the one node that makes
    // both metres.
    CHECK(with.file().json()["nodes"][with.parent(with.node("pool"))]["name"] ==
          "gdl2gltf unit: cm");
    // The robot is as without the world: its decals (the number plates)
    // are lifted by the robot's size, not the world's.
    const int plate = without.node("leg2.plate:numplate2");
    REQUIRE(plate >= 0);
    REQUIRE(with.node("leg2.plate:numplate2") == plate);
    const auto& mesh_with =
        with.file().json()["meshes"][with.file().json()["nodes"][plate]["mesh"].get<std::size_t>()];
    const auto& mesh_without =
        without.file()
            .json()["meshes"][without.file().json()["nodes"][plate]["mesh"].get<std::size_t>()];
    CHECK(with.file().floats(mesh_with["primitives"][0]["attributes"]["POSITION"]) ==
          without.file().floats(mesh_without["primitives"][0]["attributes"]["POSITION"]));
}

TEST_CASE("bad recordings are refused with a clear error and leave no file", "[record]") {
    const Assembly a = read_assembly(kAssembly);
    const std::string dir = scratch_dir("record-bad");
    const std::string out = dir + "/walk.glb";
    auto walk = synthetic_walk(a, 1.0, 10);
    CHECK_THROWS_WITH(write_walk_recording(a, {}, out),
                      Catch::Contains("at least one posture sample"));
    auto backwards = walk;
    backwards[5].time = backwards[4].time;
    CHECK_THROWS_WITH(
        write_walk_recording(a, backwards, out),
        Catch::Contains("posture sample 5: time") && Catch::Contains("does not come after"));
    auto short_posture = walk;
    short_posture[2].posture.angles.pop_back();
    CHECK_THROWS_WITH(write_walk_recording(a, short_posture, out),
                      Catch::Contains("posture sample 2") && Catch::Contains("65 frames"));
    auto sheared = walk;
    sheared[3].posture.placements[std::size_t(a.frame("body"))](0, 1) = 0.5;
    CHECK_THROWS_WITH(write_walk_recording(a, sheared, out),
                      Catch::Contains("'body' is not a rotation and a translation"));
    CHECK_THROWS_WITH(write_walk_recording(a, walk, dir + "/walk.obj"),
                      Catch::Contains("a .glb or .gltf file"));
    CHECK(fs::is_empty(dir));
    CHECK_THROWS_AS(write_walk_recording(a, walk, "/proc/no/walk.glb"), OutputError);
}

TEST_CASE("a recording's scale applies to the animated translations as to the geometry",
          "[record]") {
    const Assembly a = read_assembly(kAssembly);
    const auto walk = synthetic_walk(a, 1.0, 10);
    const std::string dir = scratch_dir("record-scale");
    RecordingOptions o;
    o.scale = 0.01;  // centimetres to metres
    write_walk_recording(a, walk, dir + "/walk_m.glb", o);
    const AnimatedGltf file(dir + "/walk_m.glb");
    double distance = 0, angle = 0;
    for (const PostureSample& s : walk) {
        const std::vector<Mat4d> expected = world_transforms(a, s.posture);
        for (const char* name : {"body", "leg4.ankle", "leg2.foot"}) {
            const std::size_t f = std::size_t(a.frame(name));
            const Mat4d got = file.world(file.node(name), s.time);
            distance = std::max(
                distance, (got.block<3, 1>(0, 3) - 0.01 * expected[f].block<3, 1>(0, 3)).norm());
            angle = std::max(angle, angle_deg(got, expected[f]));
        }
    }
    CHECK(distance < 1e-5);  // metres
    CHECK(angle < 1e-3);
}
