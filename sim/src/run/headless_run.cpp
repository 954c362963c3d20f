// aquasim --headless: the run loop, its progress and its outputs.
#include "gdl/sim/headless.hpp"

#include "gdl/convert.hpp"  // OutputError
#include "gdl/diagnostics.hpp"
#include "gdl/exit_code.hpp"
#include "gdl/length_unit.hpp"
#include "gdl/output_file.hpp"
#include "gdl/walk_recording.hpp"
#include "run/recorded_world.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

namespace gdl::sim {
namespace {

// The summary with a follower's object added last, in the same layout.
std::string with_key(const std::string& summary, const std::string& key, const std::string& json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(summary);
    j[key] = nlohmann::ordered_json::parse(json);
    return j.dump(2) + "\n";
}

bool known(const std::vector<std::string>& names, const std::string& n) {
    for (const auto& k : names)
        if (k == n) return true;
    return false;
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& k : names) s += (s.empty() ? "" : ", ") + k;
    return s;
}

PlotSample plot_sample(const FrameRecord& f) {
    PlotSample p;
    p.t = f.t;
    for (std::size_t l = 0; l < 6; ++l) {
        p.foot_y[l] = f.feet[l].sole.y();
        p.ground_y[l] = f.feet[l].ground_y;
        p.contact[l] = f.feet[l].contact;
    }
    p.margin_cm = f.stability_margin_cm;
    return p;
}

}  // namespace

std::string check_headless_settings(const HeadlessSettings& h) {
    const SimSettings& s = h.sim;
    if (!std::isfinite(h.duration_s) || h.duration_s <= 0)
        return "--duration must be a positive number of seconds";
    if (!std::isfinite(s.dt) || s.dt <= 0 || s.dt > 1)
        return "--dt must be a number of seconds in (0, 1]";
    if (!std::isfinite(s.speed) || s.speed < 0 || s.speed > 1)
        return "--speed must be a fraction of MAX_SPEED in 0..1";
    if (!std::isfinite(s.heading_deg)) return "--heading must be a finite number of degrees";
    if (!std::isfinite(s.turn_deg_per_s))
        return "--turn must be a finite number of degrees per second";
    if (!std::isfinite(s.start.x) || !std::isfinite(s.start.z) ||
        !std::isfinite(s.start.heading_deg))
        return "--start must be finite numbers: X,Z in cm and an optional heading in degrees";
    if (!known(gait_names(), s.gait))
        return "unknown gait '" + s.gait + "' (known: " + joined(gait_names()) + ")";
    if (!known(placement_names(), s.placement))
        return "unknown placement '" + s.placement + "' (known: " + joined(placement_names()) + ")";
    if (!metres_per_unit(s.world.unit))
        return "--world-unit " + s.world.unit + ": expected a length unit (" +
               known_length_units() + ")";
    if (!known({"y", "z"}, s.world.up)) return "--world-up " + s.world.up + ": expected y or z";
    if (!known({"off", "report", "avoid"}, s.collisions))
        return "unknown collision mode '" + s.collisions + "' (known: off, report, avoid)";
    if (h.duration_s / s.dt > 1e9) return "--duration / --dt makes more than a billion frames";
    if (h.record_path.empty() && h.record_world) return "--record-world needs --record FILE.glb";
    if (!(h.record_angle_tolerance >= 0) || !(h.record_position_tolerance >= 0))
        return "--record-angle-tolerance and --record-position-tolerance must not be negative";
    return "";
}

namespace {

// Written before the other outputs are committed: if it fails, none appears.
void write_recording(const WalkRecorder& recorder, const Simulation& sim,
                     const HeadlessSettings& h) {
    RecordingOptions options;
    options.reduction = {h.record_angle_tolerance, h.record_position_tolerance};
    std::optional<RecordedWorldFiles> world;
    if (h.record_world) {
        world.emplace(sim);
        options.world = &world->world();
    }
    options.load.include_dirs = h.sim.world.include_dirs;
    const RecordingReport r = recorder.write(h.record_path, options);
    if (!h.quiet)
        std::fprintf(stderr,
                     "aquasim: recorded %s: %zu frames over %.2f s, %zu channels, %zu keys "
                     "(max error %.3g deg, %.3g cm), %zu triangles\n",
                     h.record_path.c_str(), r.samples, r.duration, r.channels, r.keys,
                     r.max_angle_error_deg, r.max_position_error, r.triangles);
}

}  // namespace

int run_headless(const HeadlessSettings& h) {
    if (std::string problem = check_headless_settings(h); !problem.empty()) {
        std::cerr << "aquasim: error: " << problem << "\n";
        return int(ExitCode::Usage);
    }
    std::unique_ptr<Simulation> sim;
    try {
        sim = std::make_unique<Simulation>(h.sim);
        if (h.follower) h.follower->start(*sim);
    } catch (const ParseError& e) {
        std::cerr << e.what()
                  << (std::string(e.what()).empty() || std::string(e.what()).back() == '\n' ? ""
                                                                                            : "\n");
        return int(ExitCode::BadInput);
    } catch (const Error& e) {
        std::cerr << "aquasim: error: " << e.what() << "\n";
        return int(ExitCode::BadInput);
    }

    try {
        OutputSet outputs;
        OutputFile* csv = h.csv_path.empty() ? nullptr : &outputs.add(h.csv_path);
        OutputFile* summary = h.summary_path.empty() ? nullptr : &outputs.add(h.summary_path);
        OutputFile* plot = h.plot_path.empty() ? nullptr : &outputs.add(h.plot_path);

        std::string rows;
        RunFollower* follower = h.follower;
        if (csv) rows = csv_header(sim->collisions() != nullptr);
        if (csv && follower) rows.insert(rows.size() - 1, follower->csv_columns());
        std::vector<PlotSample> samples;
        // The recording holds every frame's posture, the start's included.
        std::optional<WalkRecorder> recorder;
        if (!h.record_path.empty()) {
            recorder.emplace(sim->assembly());
            recorder->add(sim->time(), sim->posture());
        }
        const Vec3d start = sim->frame().body_pos;
        const long frames = long(std::llround(h.duration_s / h.sim.dt));
        using clock = std::chrono::steady_clock;
        const auto t0 = clock::now();
        auto last_report = t0;
        double busy = 0;  // seconds in Simulation::step alone
        for (long i = 0; i < frames && !sim->stopped(); ++i) {
            auto a = clock::now();
            sim->step();
            auto b = clock::now();
            busy += std::chrono::duration<double>(b - a).count();
            if (follower) follower->follow(*sim);
            if (csv) {
                append_csv_row(rows, sim->frame());
                if (follower) rows.insert(rows.size() - 1, follower->csv_values());
                if (rows.size() > (1u << 20)) {
                    csv->write(rows);
                    rows.clear();
                }
            }
            if (plot) samples.push_back(plot_sample(sim->frame()));
            if (recorder) recorder->add(sim->time(), sim->posture());
            if (!h.quiet && std::chrono::duration<double>(b - last_report).count() >= 2.0) {
                last_report = b;
                std::fprintf(stderr, "aquasim: t = %.1f of %.1f s (%.0f%%), %.0f frames/s\n",
                             sim->time(), h.duration_s, 100.0 * double(i + 1) / double(frames),
                             double(i + 1) / busy);
            }
        }
        if (csv && !rows.empty()) csv->write(rows);
        const double fps = busy > 0 ? double(sim->counters().frames) / busy : 0.0;
        const Vec3d end = sim->frame().body_pos;
        const double distance = std::hypot(end.x() - start.x(), end.z() - start.z());
        std::string reason = sim->stopped() ? sim->stop_reason() : "the duration was reached";
        if (summary && follower)
            summary->write(with_key(summary_json(*sim, h, distance, fps, reason),
                                    follower->summary_key(), follower->summary_json()));
        else if (summary)
            summary->write(summary_json(*sim, h, distance, fps, reason));
        if (plot) {
            char title[256];
            std::snprintf(
                title, sizeof title, "aquasim: %s gait, %s placement, %.0f%% of MAX_SPEED, %.1f s",
                h.sim.gait.c_str(), h.sim.placement.c_str(), h.sim.speed * 100, sim->time());
            plot->write(svg_plot(samples, title));
        }
        if (recorder) write_recording(*recorder, *sim, h);
        outputs.commit();
        if (!h.quiet) {
            std::fprintf(stderr, "aquasim: %.1f s, %ld frames (%.0f frames/s), %.1f cm; %s\n",
                         sim->time(), sim->counters().frames, fps, distance, reason.c_str());
            (void)t0;
        }
        return int(ExitCode::Ok);
    } catch (const OutputError& e) {
        std::cerr << "aquasim: error: " << e.what() << "\n";
        return int(ExitCode::OutputFailed);
    }
}

}  // namespace gdl::sim
