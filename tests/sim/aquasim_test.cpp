// The aquasim command as a user runs it: outputs, reproducibility, exit
// codes, nothing written on error.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

struct Result {
    int status = -1;
    std::string err;
};

// Runs aquasim with `args` (shell words), stderr captured.
Result aquasim(const std::string& args, const fs::path& dir) {
    fs::path err = dir / "stderr.txt";
    std::string cmd = std::string(AQUASIM_BIN) + " " + args + " 2> '" + err.string() + "'";
    int rc = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    std::ifstream in(err);
    std::stringstream ss;
    ss << in.rdbuf();
    r.err = ss.str();
    return r;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

fs::path scratch(const std::string& name) {
    fs::path d = fs::path(GDL_BINARY_DIR) / "tests" / "sim" / ("aquasim_" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

// The files in `dir` other than the captured stderr.
int outputs_in(const fs::path& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename() != "stderr.txt";
    return n;
}

}  // namespace

TEST_CASE(
    "aquasim --headless writes the CSV with the issue's columns first, the summary and the plot") {
    fs::path d = scratch("outputs");
    std::string out = " --csv '" + (d / "run.csv").string() + "' --summary '" +
                      (d / "run.json").string() + "' --plot '" + (d / "run.svg").string() + "'";
    Result r = aquasim("--headless --duration 6 -q" + out, d);
    REQUIRE(r.status == 0);
    std::string csv = slurp(d / "run.csv");
    std::string header = csv.substr(0, csv.find('\n'));
    CHECK_THAT(header,
               Catch::StartsWith("t,body_x,body_y,body_z,body_roll_deg,body_pitch_deg,body_yaw_deg,"
                                 "leg1_yaw_deg,leg1_pitch_deg,leg1_knee_deg,leg2_yaw_deg"));
    CHECK(header.find("leg6_knee_deg,foot1_x,foot1_y,foot1_z,foot1_nx,foot1_ny,foot1_nz,foot1_"
                      "contact,foot1_water,"
                      "foot2_x") != std::string::npos);
    CHECK(header.find("foot6_water,stability_margin_cm") != std::string::npos);
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 180);  // 6 s at 1/30 s
    auto j = nlohmann::json::parse(slurp(d / "run.json"));
    for (const char* k :
         {"distance_cm", "duration_s", "frames", "frames_per_second", "touchdowns",
          "water_touchdowns", "ik_failures", "min_stability_margin_cm", "stop_reason"})
        CHECK(j.contains(k));
    for (const char* k : {"penetration_cm", "gap_cm", "orientation_error_deg"})
        for (const char* p : {"p50", "p95", "max"}) CHECK(j[k][p].is_number());
    CHECK(j["frames"] == 180);
    CHECK(j["duration_s"].get<double>() == Approx(6.0));
    CHECK(j["stop_reason"] == "the duration was reached");
    std::string svg = slurp(d / "run.svg");
    CHECK_THAT(svg, Catch::StartsWith("<svg"));
    CHECK(svg.find("Gait diagram") != std::string::npos);
    CHECK(svg.find("Static stability margin") != std::string::npos);
}

TEST_CASE(
    "the same inputs and seed give byte-identical CSV and summary (but for frames_per_second)") {
    fs::path d = scratch("repro");
    for (int i : {1, 2}) {
        std::string n = std::to_string(i);
        REQUIRE(aquasim("--headless --duration 8 --gait ripple --turn 3 --seed 7 -q --csv '" +
                            (d / ("a" + n + ".csv")).string() + "' --summary '" +
                            (d / ("a" + n + ".json")).string() + "'",
                        d)
                    .status == 0);
    }
    CHECK(slurp(d / "a1.csv") == slurp(d / "a2.csv"));
    auto without_fps = [](std::string s) {
        auto j = nlohmann::json::parse(s);
        j.erase("frames_per_second");
        return j.dump();
    };
    CHECK(without_fps(slurp(d / "a1.json")) == without_fps(slurp(d / "a2.json")));
    CHECK(slurp(d / "a1.csv").size() > 10000);
}

TEST_CASE("bad input: a clear error, the README's exit code, and nothing written") {
    struct Case {
        const char* args;
        int status;
        const char* message;
    };
    const Case cases[] = {
        {"--speed 1.5", 1, "--speed must be a fraction of MAX_SPEED in 0..1"},
        {"--speed -0.1", 1, "--speed must be a fraction"},
        {"--speed nan", 1, "--speed must be a fraction"},
        {"--heading inf", 1, "--heading must be a finite number"},
        {"--duration 0", 1, "--duration must be a positive number"},
        {"--duration -3", 1, "--duration must be a positive number"},
        {"--dt 0", 1, "--dt must be"},
        {"--gait gallop", 1, "unknown gait 'gallop' (known: tripod, wave, ripple)"},
        {"--placement 2024", 1, "unknown placement '2024' (known: 1994, improved)"},
        {"--bogus", 1, "--bogus"},
        {"--terrain tests/sim/data/missing.gdl", 2, "tests/sim/data/missing.gdl"},
        {"--terrain tests/sim/data/broken.gdl", 2,
         "tests/sim/data/broken.gdl:6:1: error: expected a number"},
        {"--terrain tests/sim/data/offside.gdl", 2,
         "no ground under the robot's start (x = 0, z = 0): the world must hold terrain there "
         "(the world spans x 1000..1400, z -200..200 cm)"},
        {"--start 1200", 1, "--start"},
        {"--start 1,2,3,4", 1, "--start"},
        {"--start 1200,nan", 1, "--start must be finite numbers"},
        {"--world-unit furlong", 1,
         "--world-unit furlong: expected a length unit (m, cm, mm, km, in, ft)"},
        {"--world-up x", 1, "--world-up x: expected y or z"},
        {"--terrain tests/sim/data/offside.gdl --world-unit m", 2,
         "(the world spans x 100000..140000, z -20000..20000 cm)"},
        {"--terrain tests/sim/data/offside.gdl --world-unit mm", 2,
         "(the world spans x 100..140, z -20..20 cm); a world smaller than the robot may be in "
         "another unit than cm"},
    };
    for (const Case& c : cases) {
        INFO(c.args);
        fs::path d = scratch("bad");
        std::string out = " --csv '" + (d / "x.csv").string() + "' --summary '" +
                          (d / "x.json").string() + "' --plot '" + (d / "x.svg").string() + "'";
        std::string args = c.args;
        std::string base = args.find("--duration") == std::string::npos ? "--headless --duration 2 "
                                                                        : "--headless ";
        Result r = aquasim(base + args + out, d);
        CHECK(r.status == c.status);
        CHECK_THAT(r.err, Catch::Contains(c.message));
        CHECK(outputs_in(d) == 0);
    }
}

TEST_CASE("an output that cannot be written is exit 3, and the others are not left behind") {
    fs::path d = scratch("unwritable");
    Result r = aquasim("--headless --duration 1 -q --summary '" + (d / "s.json").string() +
                           "' --csv '" + (d / "no_such_dir" / "x.csv").string() + "'",
                       d);
    CHECK(r.status == 3);
    CHECK(outputs_in(d) == 0);
}

TEST_CASE(
    "without --headless and without a display aquasim says why there is no window; --help lists "
    "the exit codes") {
    fs::path d = scratch("window");
    ::unsetenv("DISPLAY");  // never open a window in a test
    Result r = aquasim("", d);
    // Built without the viewer: a usage error. With it: no OpenGL display (6).
    INFO(r.err);
    CHECK(((r.status == 1 && r.err.find("needs the viewer build") != std::string::npos) ||
           (r.status == 6 && r.err.find("cannot open an OpenGL context") != std::string::npos)));
    CHECK(aquasim("--help > '" + (d / "help.txt").string() + "'", d).status == 0);
    CHECK_THAT(slurp(d / "help.txt"), Catch::Contains("Exit codes:"));
}

TEST_CASE("--start puts the robot on a world away from the origin, and the summary says where") {
    fs::path d = scratch("start");
    REQUIRE(aquasim("--headless -q --duration 4 --terrain tests/sim/data/offside.gdl --start "
                    "1100,-50,30 --summary '" +
                        (d / "s.json").string() + "'",
                    d)
                .status == 0);
    auto j = nlohmann::json::parse(slurp(d / "s.json"));
    CHECK(j["settings"]["start"] ==
          nlohmann::json({{"x", 1100.0}, {"z", -50.0}, {"heading_deg", 30.0}}));
    CHECK(j["stopped"] == false);
    // Heading 30 degrees from +X toward +Z: it walked that way from the start.
    const double dx = j["final_body"]["x"].get<double>() - 1100,
                 dz = j["final_body"]["z"].get<double>() + 50;
    CHECK(std::hypot(dx, dz) > 20);
    CHECK(std::atan2(dz, dx) * 180 / 3.14159265358979 == Approx(30).margin(0.5));
    CHECK(j["final_body"]["yaw_deg"].get<double>() == Approx(30).margin(1e-6));
}

TEST_CASE("where the world ends the summary's stop_reason says why") {
    fs::path d = scratch("edge");
    REQUIRE(aquasim("--headless -q --terrain tests/sim/data/island.gdl --summary '" +
                        (d / "s.json").string() + "'",
                    d)
                .status == 0);
    auto j = nlohmann::json::parse(slurp(d / "s.json"));
    CHECK_THAT(j["stop_reason"].get<std::string>(),
               Catch::StartsWith("no terrain under leg 1's planned foothold"));
    CHECK(j["stopped"] == true);
    CHECK(j["duration_s"].get<double>() < 60);
}

#ifdef GDL2GLTF_BIN
TEST_CASE(
    "a world converted by gdl2gltf walks exactly as its source: the two summaries are equal") {
    fs::path d = scratch("converted");
    const std::string glb = (d / "world.glb").string();
    std::string convert = std::string(GDL2GLTF_BIN) +
                          " models/terrain/world.gdl --library models/aquarobot/materials.gdl"
                          " --library models/aquarobot/textures.gdl -q -o '" +
                          glb + "'";
    REQUIRE(std::system(convert.c_str()) == 0);
    REQUIRE(aquasim("--headless -q --duration 40 --heading 47 --summary '" +
                        (d / "gdl.json").string() + "'",
                    d)
                .status == 0);
    REQUIRE(aquasim("--headless -q --duration 40 --heading 47 --terrain '" + glb + "' --summary '" +
                        (d / "glb.json").string() + "'",
                    d)
                .status == 0);
    auto strip = [](std::string s) {
        auto j = nlohmann::json::parse(s);
        j.erase("frames_per_second");
        j["settings"].erase("terrain");  // the file names differ, nothing else may
        return j;
    };
    auto a = strip(slurp(d / "gdl.json")), b = strip(slurp(d / "glb.json"));
    CHECK(a == b);
    CHECK(a["water_touchdowns"].get<int>() > 0);  // the pond's water came through as water
}
#endif
