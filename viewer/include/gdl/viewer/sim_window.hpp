// aquasim's window: the robot walking on the world, driven by gdl::sim
// exactly as headless (the same Simulation, the same fixed step), drawn by
// the one builder. Keys as in the thesis, chapter VI (sim_window_keys()).
#pragma once

#include "gdl/sim/headless.hpp"
#include "gdl/sim/simulation.hpp"

#include <string>

namespace gdl::viewer {

// Where the follow camera stands, around the point 50 cm below the robot's
// body: degrees about the vertical from the start's heading (+X by
// default) toward +Z, degrees above the horizontal, and centimetres away.
struct FollowCamera {
    double azimuth_deg = 59.49, elevation_deg = 24.775, distance_cm = 715.9;
};

struct SimWindowSettings {
    gdl::sim::SimSettings sim;
    // Non-empty: draw the robot from this conversion of the assembly
    // (gdl2gltf ROBOT.assembly -o ROBOT.glb; ConvertedAssembly), not from
    // the assembly's parts. The simulation runs the assembly either way.
    std::string robot_model;
    int lod_level = -1;  // the robot's level of detail: -1 by distance, k level k
    FollowCamera camera;
    int width = 1280, height = 720;
    // Non-empty: run `duration_s` simulated seconds with no window, render
    // one frame off-screen (the follow camera), write it, exit.
    std::string screenshot;
    double duration_s = 0;
    bool fog = false;        // start with the underwater look
    bool show_feet = false;  // start with the feet's segments and contact points shown
    bool quiet = false;
    // Not owned; null: none. Told of the start and of every step as in a
    // headless run; its pose() (aquasim --physics mujoco: MuJoCo's robot)
    // is drawn beside the simulation's, translucent.
    sim::RunFollower* follower = nullptr;
    int frames =
        0;  // > 0: draw this many frames after the first in the window, print the rate, exit
};

const char* sim_window_keys();

// Returns 0, or the window's own status. Throws what gdl::run_tool maps to
// aquasim's exit codes: ParseError or gdl::Error for a bad world, assembly or
// converted robot (2), OutputError when the screenshot cannot be written (3),
// DisplayError when no OpenGL display opens (6), UsageError for bad
// settings (1); anything else is an internal error.
int run_sim_window(const SimWindowSettings&);

}  // namespace gdl::viewer
