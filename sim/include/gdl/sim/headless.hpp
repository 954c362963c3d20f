// `aquasim --headless`: a run of the simulation for a fixed time, with its
// per-frame CSV log, its JSON summary and its SVG plot. docs in sim/README.md.
#pragma once

#include "gdl/sim/simulation.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace gdl::sim {

// Something that follows a headless run frame by frame and adds to its
// outputs (aquasim --physics: gdl_physics). It must write the same text for
// the same run.
class RunFollower {
public:
    virtual ~RunFollower() = default;
    // Once the simulation is loaded, at rest; throws gdl::Error when it
    // cannot follow this one (the run then exits BadInput).
    virtual void start(const Simulation& sim) = 0;
    virtual void follow(const Simulation& sim) = 0;  // after each step
    virtual std::string csv_columns() const = 0;     // ",name,...", after the CSV's own
    virtual std::string csv_values() const = 0;      // ",value,..." of the last frame
    virtual std::string summary_key() const = 0;     // its key in the summary
    virtual std::string summary_json() const = 0;    // a JSON object
    // The followed robot's own pose now, for the window to draw beside the
    // simulation's: `posture` comes in as the simulation's and is changed
    // where the follower's robot differs. False: nothing to draw.
    virtual bool pose(gdl::Posture& posture) const {
        (void)posture;
        return false;
    }
};

struct HeadlessSettings {
    SimSettings sim;
    double duration_s = 60;
    std::string csv_path, summary_path, plot_path;  // empty: not written
    // The walk as an animated glTF (docs/recording.md); empty: not written.
    std::string record_path;
    bool record_world = false;             // the terrain and water in the same file
    double record_angle_tolerance = 0;     // key reduction, degrees; 0: a key per frame
    double record_position_tolerance = 0;  // key reduction, cm; 0: a key per frame
    bool quiet = false;                    // no progress on stderr
    RunFollower* follower = nullptr;       // not owned; null: none
};

// Runs the simulation and writes the outputs, each whole or not at all (a
// temporary beside it, renamed when the run is complete). Prints its
// diagnostics on stderr and returns the exit status (gdl::ExitCode: Usage for a
// bad option value, BadInput for a bad world, OutputFailed for an unwritable
// output).
int run_headless(const HeadlessSettings& settings);

// Checks the option values (speed 0..1, finite numbers, duration and dt
// positive, a known gait and placement). Returns the first problem, or "".
std::string check_headless_settings(const HeadlessSettings& settings);

// The CSV log: the header row and one frame's row, each ending in '\n'.
// Columns: t; body_x, body_y, body_z; body_roll_deg, body_pitch_deg,
// body_yaw_deg; legN_yaw_deg, legN_pitch_deg, legN_knee_deg (N = 1..6);
// footN_x, footN_y, footN_z, footN_nx, footN_ny, footN_nz, footN_contact,
// footN_water (N = 1..6); stability_margin_cm; then feet_in_contact and
// footN_ik_failed, footN_ball_limit (N = 1..6); with collisions checked,
// collisions (the pairs in contact this frame), clearance_terrain_cm and
// clearance_self_cm (see CollisionFrame; "inf" where nothing is in reach).
std::string csv_header(bool collisions = false);
void append_csv_row(std::string& out, const FrameRecord& frame);

// What the plot shows of each frame.
struct PlotSample {
    double t = 0;
    std::array<double, 6> foot_y{}, ground_y{};  // sole and terrain under it (NaN: none)
    std::array<bool, 6> contact{};
    double margin_cm = 0;
};
// One SVG: the gait diagram (feet down over time), foot heights against the
// terrain under them, the static stability margin. `title` heads it.
std::string svg_plot(const std::vector<PlotSample>& samples, const std::string& title);

// {"p50", "p95", "max"} of `values` as the summary writes them (nearest
// rank, rounded to 1e-6; nulls when there are none), as JSON text.
std::string percentiles_json(std::vector<double> values);

// The summary of a finished run as JSON text (keys in a fixed order; the
// same run gives the same text apart from frames_per_second).
std::string summary_json(const Simulation& sim, const HeadlessSettings& settings,
                         double distance_cm, double frames_per_second,
                         const std::string& stop_reason);

}  // namespace gdl::sim
