// assembly_posture_bench: posing the live assembly scene against rebuilding
// it. A walking robot changes posture 30 times a second or more; the viewer
// and the walk recorder pose AssemblyScene in place (set_posture, then every
// frame's world transform), where build_scene reloads every part each time.
// Both run in the same rounds, interleaved; the ratio of the medians is the
// figure (bench/README.md, BENCH_JSON.md).
#include "gdl/assembly_scene.hpp"

#include "gdl/command_line.hpp"
#include "bench_clock.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

namespace {

struct Settings {
    std::string assembly = std::string(GDL_SOURCE_DIR) + "/models/aquarobot/aquarobot.assembly";
    bool quick = false;
    std::string json;
};

struct Samples {
    std::vector<double> wall_s, cpu_s;  // per operation, one entry a round
};

using gdl::bench::median;
using gdl::bench::peak_rss_mb;

// Times `count` calls of `op`; appends the mean wall and CPU seconds a call.
template <typename Op>
void time_calls(Samples& s, int count, Op&& op) {
    const double c0 = gdl::bench::cpu_now(), t0 = gdl::bench::wall_now();
    for (int i = 0; i < count; ++i) op(i);
    const double t1 = gdl::bench::wall_now(), c1 = gdl::bench::cpu_now();
    s.wall_s.push_back((t1 - t0) / count);
    s.cpu_s.push_back((c1 - c0) / count);
}

// A gait-like posture for step i: every joint swings within its limits.
void swing(const gdl::Assembly& a, gdl::Posture& p, int i) {
    for (std::size_t f = 0; f < a.frames.size(); ++f) {
        const gdl::AssemblyFrame& frame = a.frames[f];
        if (frame.kind != gdl::FrameKind::Joint) continue;
        const double lo = frame.has_limits ? frame.min : frame.rest - 30;
        const double hi = frame.has_limits ? frame.max : frame.rest + 30;
        const double t = 0.5 + 0.5 * std::sin(0.1 * i + double(f));
        p.angles[f] = lo + t * (hi - lo);
    }
}

nlohmann::json result(const std::string& label, double value, const std::string& unit,
                      const Samples& s, double rss) {
    return {{"label", label},     {"value", value},   {"unit", unit},
            {"wall_s", s.wall_s}, {"cpu_s", s.cpu_s}, {"peak_rss_mb", rss}};
}

int run(const Settings& settings) {
    const gdl::Assembly a = gdl::read_assembly(settings.assembly);
    gdl::AssemblyScene live = gdl::AssemblyScene::load(a);
    gdl::Posture posture = gdl::rest_posture(a);
    const int rounds = settings.quick ? 3 : 7;
    const int poses = settings.quick ? 2000 : 20000;  // a round's set_posture calls
    Samples pose, rebuild;
    double checksum = 0;                 // keeps the reads from being optimized away
    (void)gdl::build_scene(a, posture);  // warm the file cache for both
    for (int r = 0; r < rounds; ++r) {
        time_calls(pose, poses, [&](int i) {
            swing(a, posture, r * poses + i);
            live.set_posture(posture);
            for (std::size_t f = 0; f < a.frames.size(); ++f)
                checksum += live.world_transform(int(f))(0, 3);
        });
        time_calls(rebuild, 1, [&](int) {
            const gdl::Scene s = gdl::build_scene(a, posture);
            checksum += double(s.nodes.size());
        });
    }
    const double rss = peak_rss_mb();
    const double pose_us = median(pose.wall_s) * 1e6;
    const double rebuild_ms = median(rebuild.wall_s) * 1e3;
    // A pose's time is a round's over `poses` calls: its clock's step is the
    // round's, divided as much.
    const std::optional<double> ratio =
        gdl::bench::ratio(median(rebuild.wall_s), median(pose.wall_s),
                          gdl::bench::wall_resolution() / poses, gdl::bench::wall_resolution());
    const std::string frames = std::to_string(a.frames.size()) + " frames";

    std::printf("assembly_posture_bench: %s (%s, %zu parts), %d rounds, medians\n", a.name.c_str(),
                frames.c_str(), a.parts.size(), rounds);
    std::printf("  %-52s %10.2f us  (cpu %.2f us)\n", "set_posture + every frame's world transform",
                pose_us, median(pose.cpu_s) * 1e6);
    std::printf("  %-52s %10.2f ms  (cpu %.2f ms)\n", "build_scene rebuild (parts reloaded)",
                rebuild_ms, median(rebuild.cpu_s) * 1e3);
    std::printf("  %-52s %10.0f x   (target >= 100)\n", "rebuild / set_posture",
                ratio.value_or(NAN));
    std::printf("  peak RSS %.1f MB, checksum %g\n", rss, checksum);

    if (!settings.json.empty()) {
        nlohmann::json j;
        j["benchmark"] = "assembly_posture";
        j["machine_note"] = "per-call wall and cpu seconds, one entry a round";
        j["results"] = {
            result("set_posture + every frame's world transform (" + frames + ")", pose_us, "us",
                   pose, rss),
            result("build_scene rebuild of the same assembly", rebuild_ms, "ms", rebuild, rss)};
        j["targets"] = {gdl::bench::target<nlohmann::json>(
            "build_scene rebuild vs set_posture + world transforms", ratio, ">=", 100)};
        std::ofstream out(settings.json);
        out << j.dump(2) << "\n";
        if (!out) {
            std::cerr << "assembly_posture_bench: error: cannot write " << settings.json << "\n";
            return 3;
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Settings s;
    CLI::App app{
        "assembly_posture_bench: the cost of posing a live AssemblyScene (set_posture,\n"
        "then every frame's world transform) against a build_scene rebuild, measured\n"
        "in interleaved rounds and reported as a ratio of medians.\n\n"
        "Exit status: 0 measured (whether or not the target is met), 1 usage error,\n"
        "2 the assembly could not be loaded, 3 the JSON could not be written,\n4 internal error."};
    app.add_option("assembly", s.assembly, "the assembly to pose")->capture_default_str();
    app.add_flag("--quick", s.quick, "fewer rounds and poses (seconds)");
    app.add_option("--json", s.json, "also write the results to FILE as JSON");
    return gdl::run_tool("assembly_posture_bench", app, argc, argv,
                         [&] { return gdl::ExitCode(run(s)); });
}
