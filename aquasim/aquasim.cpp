// aquasim: the Aquarobot walking simulation. `aquasim --headless ...` runs it
// without a window (gdl::sim::run_headless); `aquasim sweep|report ...` hand
// over to the experiments (gdl::experiments::sweep_main / report_main); with
// the viewer built, the rest opens the window (gdl::viewer::run_sim_window).
#include "gdl/physics/physics_run.hpp"
#include "gdl/sim/headless.hpp"

#include "gdl/experiments/sweep.hpp"

#ifdef AQUASIM_WINDOW
#include "gdl/viewer/render.hpp"
#include "gdl/viewer/sim_window.hpp"
#endif

#include "gdl/command_line.hpp"
#include "gdl/huge_pages.hpp"
#include "gdl/length_unit.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>

int main(int argc, char** argv) {
    gdl::use_huge_pages(argv);
    if (argc > 1 && std::strcmp(argv[1], "sweep") == 0)
        return gdl::experiments::sweep_main(argc, argv);
    if (argc > 1 && std::strcmp(argv[1], "report") == 0)
        return gdl::experiments::report_main(argc, argv);
    gdl::sim::HeadlessSettings h;
    gdl::sim::SimSettings& s = h.sim;
    bool headless = false;
    std::vector<std::string> terrain, water, libraries;
    std::string robot, physics, medium = "water";
    CLI::App app{
        "aquasim: the Aquarobot, a six-legged underwater walker (Goetz 1994), walking over a\n"
        "world of NPSGDL2 (or .glb/.gltf/.obj/.stl/.ply/.off) terrain and water.\n\n"
        "  aquasim --headless [--terrain FILE]... [--water FILE]... [--library FILE.gdl]...\n"
        "          [--robot ROBOT.assembly] [--world-unit cm|m|mm|km|in|ft] [--world-up y|z]\n"
        "          [--start X,Z[,HEADING]]\n"
        "          [--duration S] [--dt S] [--speed FRACTION] [--heading DEG] [--turn DEG_PER_S]\n"
        "          [--gait tripod|wave|ripple] [--placement 1994|improved]\n"
        "          [--collisions off|report|avoid]\n"
        "          [--csv FILE] [--summary FILE.json] [--plot FILE.svg] [--seed N] [-q]\n"
        "          [--record WALK.glb [--record-world] [--record-angle-tolerance DEG]\n"
        "                             [--record-position-tolerance CM]]\n"
        "          [--physics mujoco [--medium water|air]]\n"
        "  aquasim sweep SPEC -o DIR ...     aquasim report DIR ...\n\n"
        "Without --terrain/--water the bundled world (models/terrain: floor and pond) is used;\n"
        "without --robot the bundled robot (models/aquarobot/aquarobot.assembly).\n"
        "The robot starts at rest on the ground beneath the origin, heading +X (--start moves\n"
        "it: a world in its own coordinates, measured terrain, need not hold the origin).\n",
        "aquasim"};
    app.add_flag("--headless", headless,
                 "run without a window (the window needs the viewer build)");
    app.add_option("--terrain", terrain, "terrain file (terrain mask; material 'water' is water)")
        ->allow_extra_args(false);
    app.add_option("--water", water, "water file (every triangle water)")->allow_extra_args(false);
    app.add_option("--library", libraries, "NPSGDL2 definitions loaded before each .gdl world file")
        ->allow_extra_args(false);
    std::string world_unit = "cm";
    app.add_option("--world-unit", world_unit,
                   "the length unit of world files whose format states none (NPSGDL2, OBJ, STL, "
                   "PLY, OFF): cm (default), m, mm, km, in or ft; a glTF is in metres");
    std::string world_up = "y";
    app.add_option("--world-up", world_up,
                   "the up axis of mesh files whose format states none (OBJ, STL, PLY, OFF): y "
                   "(default) or z, as GIS, CAD and scanning tools often write them (x east, y "
                   "north, z up); NPSGDL2 and glTF are Y-up");
    app.add_option("--robot", robot,
                   "the robot: an .assembly (simulated and drawn), or in the window its "
                   "conversion by gdl2gltf (.glb/.gltf, drawn; the simulation runs --assembly)");
    app.add_option("--assembly", s.assembly_path,
                   "the assembly simulated (default: the bundled Aquarobot)");
    std::string start;
    app.add_option("--start", start,
                   "where the robot starts at rest (and r in the window puts it back): X,Z in cm, "
                   "the torso's ground position, and optionally its HEADING in degrees from +X "
                   "toward +Z (default 0,0,0)")
        ->type_name("X,Z[,HEADING]");
    app.add_option("--duration", h.duration_s, "simulated seconds (default 60)");
    app.add_option("--dt", s.dt, "fixed time step, s (default 1/30, the thesis' frame rate)");
    app.add_option("--speed", s.speed, "fraction of MAX_SPEED (33.33 cm/s), 0..1 (default 0.6)");
    app.add_option(
        "--heading", s.heading_deg,
        "direction of travel, degrees from +X toward +Z, relative to the body (default 0)");
    app.add_option("--turn", s.turn_deg_per_s,
                   "turn rate, degrees per second, positive from +X toward +Z");
    app.add_option("--gait", s.gait, "tripod (walk.C), wave or ripple (default tripod)");
    app.add_option("--placement", s.placement,
                   "foot placement: 1994 (the thesis') or improved (default)");
    app.add_option("--collisions", s.collisions,
                   "off, report (default: every part against the terrain and the others, "
                   "reported) or avoid (each step walked ahead: swings lifted over the terrain, a "
                   "step that would collide not taken)");
    app.add_option("--csv", h.csv_path, "per-frame log (CSV, header row)");
    app.add_option("--summary", h.summary_path, "run summary (JSON)");
    app.add_option("--plot", h.plot_path, "gait diagram, foot heights, stability margin (SVG)");
    app.add_option(
        "--record", h.record_path,
        "the walk as an animated glTF (.glb or .gltf), a key per frame (docs/recording.md)");
    app.add_flag("--record-world", h.record_world,
                 "with --record: the terrain and water in the same file");
    app.add_option("--record-angle-tolerance", h.record_angle_tolerance,
                   "with --record: drop rotation keys interpolation reproduces within DEG degrees");
    app.add_option("--record-position-tolerance", h.record_position_tolerance,
                   "with --record: drop translation keys interpolation reproduces within CM");
    app.add_option("--seed", s.seed,
                   "recorded in the summary (the simulation draws no random numbers)");
    app.add_flag("-q,--quiet", h.quiet, "no progress or result line on stderr");
    app.add_option("--physics", physics,
                   "follow the walk in a physics engine: mujoco (MuJoCo 2.2.2; "
                   "the world's terrain as a height field, physics/README.md)");
    app.add_option("--medium", medium, "with --physics: water (default) or air");
#ifdef AQUASIM_WINDOW
    std::string screenshot, size;
    bool fog = false, show_feet = false;
    app.add_option("--screenshot", screenshot,
                   "without a window: run --duration seconds, render one frame to this PNG, exit");
    app.add_option("--size", size, "window or screenshot size WxH (default 1280x720)");
    app.add_flag("--fog", fog, "start with fog on (the underwater look, F3)");
    app.add_flag("--show-feet", show_feet,
                 "start with the feet's segments and contact points shown");
    std::vector<double> camera;
    app.add_option(
           "--camera", camera,
           "the follow camera: AZIMUTH,ELEVATION,DISTANCE (degrees about the vertical "
           "from the start's heading, +X by default, toward +Z; degrees above the horizontal; "
           "cm; default 59.49,24.775,715.9)")
        ->delimiter(',')
        ->expected(3);
    std::string lod = "auto";
    app.add_option("--lod", lod,
                   "the robot's level of detail: auto (by distance, the assembly's ranges) or a "
                   "level, 0 the most detailed (key l)");
    int frames = 0;
    app.add_option("--frames", frames,
                   "window: draw N frames after the first, print the frame rate, exit")
        ->check(CLI::PositiveNumber);
#endif
    app.footer(
        "Exit codes:\n"
        "  0  success\n"
        "  1  usage error: bad options or option values (speed outside 0..1, a duration\n"
        "     of 0 or less, NaN or infinite numbers, an unknown gait or placement)\n"
        "  2  input error: a world or assembly file is missing or has an error\n"
        "     (file:line:col), or there is no ground under the robot's start\n"
        "  3  output error: a file could not be written\n"
        "  4  internal error (a bug; please report it)\n"
        "  6  the window or --screenshot: no OpenGL display could be opened\n"
        "On any error no output file is left behind: outputs are written to temporaries\n"
        "beside them and renamed when the run is complete.\n"
        "Environment: the window and --screenshot ask Mesa's llvmpipe for its brilinear\n"
        "filter (GALLIVM_PERF=brilinear) unless GALLIVM_PERF is set; GALLIVM_PERF= (set,\n"
        "empty) keeps exact trilinear (docs/viewer.md, Speed).");
    return gdl::run_tool("aquasim", app, argc, argv, [&]() -> gdl::ExitCode {
        if (!terrain.empty() || !water.empty()) {
            s.world = gdl::sim::WorldFiles{};
            s.world.terrain = terrain;
            s.world.water = water;
        }
        for (const auto& l : libraries) s.world.libraries.push_back(l);
        if (!gdl::metres_per_unit(world_unit))
            throw gdl::UsageError("--world-unit " + world_unit + ": expected a length unit (" +
                                  gdl::known_length_units() + ")");
        s.world.unit = world_unit;
        if (world_up != "y" && world_up != "z")
            throw gdl::UsageError("--world-up " + world_up + ": expected y or z");
        s.world.up = world_up;
        if (!start.empty()) {
            std::vector<double> v;
            bool ok = start.back() != ',';
            std::istringstream in(start);
            for (std::string word; ok && std::getline(in, word, ',');) {
                char* end = nullptr;
                v.push_back(std::strtod(word.c_str(), &end));
                ok = !word.empty() && *end == '\0';
            }
            if (!ok || (v.size() != 2 && v.size() != 3))
                throw gdl::UsageError("--start wants X,Z or X,Z,HEADING (cm, cm, degrees), got '" +
                                      start + "'");
            s.start = {v[0], v[1], v.size() > 2 ? v[2] : 0.0};
        }
        std::string robot_model;  // a conversion of the assembly, drawn in the window
        if (!robot.empty()) {
            if (robot.size() > 9 && robot.compare(robot.size() - 9, 9, ".assembly") == 0) {
                if (!s.assembly_path.empty() && s.assembly_path != robot)
                    throw gdl::UsageError("--robot " + robot + " and --assembly " +
                                          s.assembly_path + " name two assemblies");
                s.assembly_path = robot;
            } else if (headless) {
                throw gdl::UsageError(
                    "--robot " + robot +
                    ": a converted robot is only drawn, in the window; --headless simulates the "
                    "assembly (--robot ROBOT.assembly or --assembly)");
            } else {
                robot_model = robot;
            }
        }
#ifdef AQUASIM_WINDOW
        int lod_level = -1;
        if (lod != "auto") {
            std::size_t used = 0;
            try {
                lod_level = std::stoi(lod, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used != lod.size() || lod_level < 0)
                throw gdl::UsageError("--lod " + lod + ": expected auto or a level 0, 1, ...");
        }
        gdl::viewer::FollowCamera follow;
        if (!camera.empty()) {
            follow = {camera[0], camera[1], camera[2]};
            if (!std::isfinite(follow.azimuth_deg) || !(std::abs(follow.elevation_deg) < 90) ||
                !(follow.distance_cm > 0 && follow.distance_cm < 1e6))
                throw gdl::UsageError(
                    "--camera wants AZIMUTH,ELEVATION,DISTANCE with the elevation inside "
                    "-90..90 degrees and a distance above 0 cm");
        }
#endif
        std::unique_ptr<gdl::physics::PhysicsRun> follower;
        if (!physics.empty()) {
            if (physics != "mujoco")
                throw gdl::UsageError("--physics " + physics + ": the engine is mujoco");
            if (medium != "water" && medium != "air")
                throw gdl::UsageError("--medium " + medium + ": expected water or air");
            follower =
                std::make_unique<gdl::physics::PhysicsRun>(gdl::physics::medium_from_name(medium));
            h.follower = follower.get();
        }
        if (headless) return gdl::ExitCode(gdl::sim::run_headless(h));
#ifdef AQUASIM_WINDOW
        gdl::viewer::SimWindowSettings w;
        w.sim = s;
        w.robot_model = robot_model;
        w.lod_level = lod_level;
        w.camera = follow;
        w.screenshot = screenshot;
        w.duration_s = h.duration_s;
        w.fog = fog;
        w.show_feet = show_feet;
        w.frames = frames;
        w.quiet = h.quiet;
        w.follower = follower.get();
        if (!size.empty()) gdl::viewer::parse_size(size, w.width, w.height);
        return gdl::ExitCode(gdl::viewer::run_sim_window(w));
#else
        throw gdl::UsageError(
            "the interactive window needs the viewer build (not in this aquasim); run with "
            "--headless");
#endif
    });
}
