// Headless simulation frames per second (bench/README.md, coord BENCH_JSON
// convention): the Aquarobot walking 60 simulated seconds at 60% speed with
// the tripod gait and the improved placement over a generated terrain of
// 2 million triangles (gdl_terrain_gen's writer, read as NPSGDL2 through
// gdl::sim::World), on one thread, with the dense ground-truth metrics of
// every touchdown on and off, in interleaved rounds. Only Simulation::step
// is timed: loading the world is reported apart.
#include "gdl/sim/simulation.hpp"
#include "bench_clock.hpp"
#include "terrain_writer.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

namespace fs = std::filesystem;
using namespace gdl::sim;

namespace {

using gdl::bench::cpu_now;
using gdl::bench::median;
using gdl::bench::peak_rss_mb;
using gdl::bench::wall_now;

struct Mode {
    std::string label;
    bool truth = true;
    std::string collisions = "off";  // SimSettings::collisions
    std::vector<double> wall, cpu;
    long frames = 0, touchdowns = 0, ik_failures = 0;
    double distance = 0;
};

void run_round(Mode& m, const std::shared_ptr<const World>& world, long frames) {
    SimSettings s;
    s.ground_truth = m.truth;
    s.collisions = m.collisions;
    Simulation sim(s, world);
    const double w0 = wall_now(), c0 = cpu_now();
    for (long i = 0; i < frames && !sim.stopped(); ++i) sim.step();
    m.cpu.push_back(cpu_now() - c0);
    m.wall.push_back(wall_now() - w0);
    m.frames = sim.counters().frames;
    m.touchdowns = sim.counters().touchdowns;
    m.ik_failures = sim.counters().ik_failures;
    m.distance = sim.frame().body_pos.head<1>().norm();
    if (sim.stopped())
        std::cerr << "sim_fps_bench: the robot stopped: " << sim.stop_reason() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    std::string json_path;
    int rounds = 5;
    CLI::App app{
        "sim_fps_bench: headless Aquarobot frames per second on a generated 2M-triangle terrain,\n"
        "one thread: dense-truth metrics on and off with collisions off, then collisions\n"
        "reported and avoided (--quick: 180k triangles, fewer rounds)."};
    app.add_flag("--quick", quick, "small terrain, seconds");
    app.add_option("--json", json_path, "write the results as JSON (BENCH_JSON.md)");
    app.add_option("--rounds", rounds, "interleaved rounds per mode (default 5; --quick 3)");
    CLI11_PARSE(app, argc, argv);
    if (quick) rounds = std::min(rounds, 3);

    try {
        const fs::path dir =
            fs::temp_directory_path() / ("sim_fps_bench." + std::to_string(getpid()));
        fs::create_directories(dir);
        gdl::TerrainSettings ts;
        ts.cells = quick ? 300 : 1000;  // 2 x cells^2 triangles: 180,000 or 2,000,000
        ts.gdl_path = (dir / "terrain.gdl").string();
        const double gen0 = wall_now();
        gdl::TerrainReport tr = gdl::write_terrain(ts);
        WorldFiles wf;
        wf.terrain = {ts.gdl_path};
        const double load0 = wall_now();
        auto world = std::make_shared<const World>(World::load(wf));
        const double load_s = wall_now() - load0;
        fs::remove_all(dir);
        const gdl::Box b = world->bounds();
        std::printf(
            "terrain: %llu triangles, x %.0f..%.0f, z %.0f..%.0f cm; written in %.1f s, loaded in "
            "%.1f s\n",
            (unsigned long long)tr.triangles, b.min.x(), b.max.x(), b.min.z(), b.max.z(),
            load0 - gen0, load_s);

        const long frames = 1800;  // 60 s at the thesis' 30 frames per second
        // The dense truth on and off with collisions off (the walk as it was
        // before collisions were checked), then collisions reported and
        // avoided (truth on: aquasim's defaults).
        std::vector<Mode> modes = {{"truth on", true, "off", {}, {}},
                                   {"truth off", false, "off", {}, {}},
                                   {"collisions report", true, "report", {}, {}},
                                   {"collisions avoid", true, "avoid", {}, {}}};
        for (int r = 0; r < rounds; ++r)
            for (Mode& m : modes) run_round(m, world, frames);

        const std::string tris = quick ? "180k" : "2M";
        nlohmann::ordered_json results = nlohmann::ordered_json::array(),
                               targets = nlohmann::ordered_json::array();
        std::printf("\n%-34s %12s %10s %10s %8s\n", "simulation, tripod, improved", "frames/s",
                    "frames", "touchdowns", "IK fail");
        for (const Mode& m : modes) {
            std::optional<double> fps =
                gdl::bench::ratio(double(m.frames), median(m.cpu), gdl::bench::cpu_resolution(), 0);
            if (fps) fps = std::round(*fps);
            const std::string label = "headless frames, " + tris + " tris, dense truth " +
                                      (m.truth ? "on" : "off") + ", collisions " + m.collisions;
            std::printf("%-34s %12s %10ld %10ld %8ld\n", label.c_str(),
                        fps ? std::to_string(long(*fps)).c_str() : gdl::bench::kNotMeasurable,
                        m.frames, m.touchdowns, m.ik_failures);
            results.push_back({{"label", label},
                               {"value", gdl::bench::measured<nlohmann::ordered_json>(fps)},
                               {"unit", "frames/s"},
                               {"wall_s", m.wall},
                               {"cpu_s", m.cpu},
                               {"peak_rss_mb", peak_rss_mb()},
                               {"frames", m.frames},
                               {"touchdowns", m.touchdowns},
                               {"ik_failures", m.ik_failures}});
            // Without collisions the old target; reported, issue 20's; avoided
            // (each step walked ahead, its planning on top: no target was asked
            // for), 80 times real time.
            const double want = m.collisions == "off"      ? 10000
                                : m.collisions == "report" ? 5000
                                                           : 2500;
            targets.push_back(gdl::bench::target<nlohmann::ordered_json>(
                "headless frames per second on one core, " + tris + " triangles, dense truth " +
                    (m.truth ? "on" : "off") + ", collisions " + m.collisions,
                fps, ">=", want));
        }
        // The collision check's own cost a frame: reported less off, truth on both.
        const double off_s = median(modes[0].cpu) / double(modes[0].frames);
        for (std::size_t k = 2; k < modes.size(); ++k) {
            const double per = median(modes[k].cpu) / double(modes[k].frames) - off_s;
            std::printf("collision check (%s): %.1f us a frame\n", modes[k].collisions.c_str(),
                        per * 1e6);
            results.push_back({{"label", "collision check a frame, " + modes[k].collisions + ", " +
                                             tris + " tris (" + modes[k].label + " less truth on)"},
                               {"value", per * 1e6},
                               {"unit", "us"},
                               {"wall_s", nlohmann::ordered_json::array()},
                               {"cpu_s", nlohmann::ordered_json::array()},
                               {"peak_rss_mb", peak_rss_mb()}});
        }
        results.push_back({{"label", "world load, " + tris + " tris (not in the frame rate)"},
                           {"value", load_s},
                           {"unit", "s"},
                           {"wall_s", {load_s}},
                           {"cpu_s", nlohmann::ordered_json::array()},
                           {"peak_rss_mb", peak_rss_mb()}});
        nlohmann::ordered_json doc = {
            {"benchmark", "sim_fps"},
            {"machine_note",
             "one thread; value = frames / median CPU seconds of Simulation::step over " +
                 std::to_string(rounds) +
                 " interleaved rounds of 1800 frames (the machine is shared)"},
            {"results", results},
            {"targets", targets}};
        if (!json_path.empty()) {
            std::ofstream f(json_path);
            f << doc.dump(2) << "\n";
            if (!f) {
                std::cerr << "sim_fps_bench: cannot write " << json_path << "\n";
                return 3;
            }
        }
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "sim_fps_bench: " << e.what() << "\n";
        return 2;
    }
}
