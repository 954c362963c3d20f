// aquasim.Simulation: the keyword arguments made SimSettings with the
// command line's checks, the frame's state as numpy arrays, the commands of
// the window's keys, and the run outputs (summary, frames) through the
// command line's own writers.
#include "bindings.hpp"
#include "frame_columns.hpp"
#include "python_simulation.hpp"

#include "gdl/sim/headless.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

namespace aquasim {

using namespace gdl::sim;

namespace {

// None, a path (str or os.PathLike) or an iterable of paths.
std::vector<std::string> paths(py::handle value, const char* what) {
    std::vector<std::string> out;
    if (value.is_none()) return out;
    py::object fspath = py::module_::import("os").attr("fspath");
    if (py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__")) {
        out.push_back(py::str(fspath(value)));
        return out;
    }
    if (!py::isinstance<py::iterable>(value))
        throw py::type_error(std::string(what) + " must be None, a path or a list of paths");
    for (py::handle p : value) out.push_back(py::str(fspath(p)));
    return out;
}

// The command line's checks of its option values (check_headless_settings),
// with Python's keyword names in the message. A Gait object passes as the
// first built-in name: the check is of names only.
void check_values(SimSettings s, bool gait_is_object) {
    HeadlessSettings h;
    h.sim = std::move(s);
    h.duration_s = 1;
    if (gait_is_object) h.sim.gait = gait_names().front();
    if (std::string problem = check_headless_settings(h); !problem.empty())
        throw py::value_error(as_keywords(problem));
}

std::unique_ptr<PythonSimulation> make_simulation(
    py::handle terrain, py::handle water, py::handle libraries, py::handle assembly,
    const std::string& world_unit, const std::string& world_up, py::handle gait,
    const std::string& placement, double speed, double heading, double turn,
    const std::vector<double>& start, double dt, std::uint64_t seed, bool ground_truth,
    const std::string& collisions, bool record_frames, py::handle physics,
    const std::string& medium) {
    SimSettings s;
    // As aquasim's options: a terrain or water replaces the bundled world;
    // libraries add to whichever world it is.
    std::vector<std::string> t = paths(terrain, "terrain"), w = paths(water, "water");
    if (!t.empty() || !w.empty()) {
        s.world = WorldFiles{};
        s.world.terrain = t;
        s.world.water = w;
    }
    for (auto& l : paths(libraries, "libraries")) s.world.libraries.push_back(l);
    s.world.unit = world_unit;
    s.world.up = world_up;
    if (!assembly.is_none())
        s.assembly_path = py::str(py::module_::import("os").attr("fspath")(assembly));
    const bool gait_is_name = py::isinstance<py::str>(gait);
    if (gait_is_name) s.gait = gait.cast<std::string>();
    s.placement = placement;
    s.speed = speed;
    s.heading_deg = heading;
    s.turn_deg_per_s = turn;
    if (start.size() != 2 && start.size() != 3)
        throw py::value_error("start must be (x, z) or (x, z, heading): cm, cm, degrees; got " +
                              std::to_string(start.size()) + " numbers");
    s.start = {start[0], start[1], start.size() > 2 ? start[2] : 0.0};
    s.dt = dt;
    s.seed = seed;
    s.ground_truth = ground_truth;
    s.collisions = collisions;
    check_values(s, !gait_is_name);
    const std::string engine = physics.is_none() ? "" : py::str(physics).cast<std::string>();
    return std::make_unique<PythonSimulation>(s, gait_is_name ? py::none() : gait, record_frames,
                                              engine, medium);
}

// The window's keys' calls (viewer/src/sim_keys.cpp through SimScene):
// set_speed, set_heading, set_turn, set_gait, set_placement; all checked
// before any is made, so that a bad value changes nothing.
void set_command(PythonSimulation& p, std::optional<double> speed, std::optional<double> heading,
                 std::optional<double> turn, py::handle gait,
                 std::optional<std::string> placement) {
    PythonSimulation::Lease held = p.lease(PythonSimulation::Use::Change);
    Simulation& sim = p.sim();
    SimSettings s = sim.settings();
    if (speed) s.speed = *speed;
    if (heading) s.heading_deg = *heading;
    if (turn) s.turn_deg_per_s = *turn;
    const bool gait_is_name = py::isinstance<py::str>(gait);
    if (gait_is_name) s.gait = gait.cast<std::string>();
    if (placement) s.placement = *placement;
    check_values(s, !gait_is_name);
    std::unique_ptr<Gait> lent = gait.is_none() || gait_is_name ? nullptr : lend_gait(gait);
    if (speed) sim.set_speed(*speed);
    if (heading) sim.set_heading(*heading);
    if (turn) sim.set_turn(*turn);
    if (gait_is_name) sim.set_gait(s.gait);
    if (lent) sim.set_gait(std::move(lent));
    if (placement) sim.set_placement(*placement);
}

py::array_t<double> body_of(const FrameRecord& f) {
    py::array_t<double> a(6);
    auto w = a.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < 3; ++i) w(i) = f.body_pos[i], w(i + 3) = f.body_rpy_deg[i];
    return a;
}

template <class T, class Get>
py::array_t<T> per_foot(const FrameRecord& f, py::ssize_t width, Get get) {
    py::array_t<T> a(width == 1 ? std::vector<py::ssize_t>{6} : std::vector<py::ssize_t>{6, width});
    T* out = a.mutable_data();
    for (const FootState& foot : f.feet) out = get(foot, out);
    return a;
}

// A property read under the object's lease, from its Simulation.
template <class Read>
auto locked(Read read) {
    return [read](PythonSimulation& p) {
        auto held = p.lease(PythonSimulation::Use::Read);
        return read(p.sim());
    };
}

const char* kSimulationDoc =
    "The Aquarobot walking over a world, one fixed time step after another (the simulation "
    "of `aquasim --headless`). None for terrain, water, assembly: the bundled world and robot. "
    "terrain/water/libraries: a path or a list of paths. world_unit: the length unit of world "
    "files whose format states none (NPSGDL2, OBJ, STL, PLY, OFF): 'cm' (default), 'm', 'mm', "
    "'km', 'in', 'ft'; a glTF is in metres. world_up: the up axis of mesh files whose format "
    "states none (OBJ, STL, PLY, OFF): 'y' (default) or 'z' (x east, y north, z up, as GIS and "
    "CAD tools write them); NPSGDL2 and glTF are Y-up. gait: a name (gait_names()) or an "
    "aquasim.Gait. speed: fraction of MAX_SPEED, 0..1; heading: degrees of travel relative to "
    "the body; turn: degrees per second; start: (x, z) cm or (x, z, heading) where the robot "
    "starts at rest and reset() puts it back (default the origin, heading +X); dt: seconds a "
    "frame, (0, 1]; seed: recorded in the "
    "summary. ground_truth: measure every touchdown against the dense terrain (the summary's "
    "penetration and gap). collisions: 'off', 'report' (every part against the terrain and "
    "the others, reported) or 'avoid' (each step walked ahead: no collision; a step that would "
    "collide is not taken). record_frames: keep every frame for frames(). physics: None or "
    "'mujoco' (the walk followed by MuJoCo 2.2.2, as "
    "aquasim --physics, on the world's terrain: a height field, flat ground a plane), medium: "
    "'water' or 'air'; the summary then "
    "has its 'physics' object and frames() its columns. Raises aquasim.Error "
    "for a bad world or assembly, ValueError for a bad number or name.";

}  // namespace

void bind_simulation(py::module_& m) {
    py::class_<PythonSimulation>(m, "Simulation", kSimulationDoc)
        .def(py::init(&make_simulation), py::kw_only(), py::arg("terrain") = py::none(),
             py::arg("water") = py::none(), py::arg("libraries") = py::none(),
             py::arg("assembly") = py::none(), py::arg("world_unit") = "cm",
             py::arg("world_up") = "y", py::arg("gait") = "tripod",
             py::arg("placement") = "improved", py::arg("speed") = 0.6, py::arg("heading") = 0.0,
             py::arg("turn") = 0.0, py::arg("start") = std::vector<double>{0.0, 0.0, 0.0},
             py::arg("dt") = 1.0 / 30, py::arg("seed") = 0, py::arg("ground_truth") = true,
             py::arg("collisions") = SimSettings{}.collisions, py::arg("record_frames") = true,
             py::arg("physics") = py::none(), py::arg("medium") = "water")
        .def("step", &PythonSimulation::step, "One frame (nothing once stopped).")
        .def("run", &PythonSimulation::run, py::arg("seconds"),
             "Steps round(seconds / dt) frames in C++ with the GIL released, fewer if the robot "
             "stops; returns the number of frames stepped. An exception raised by a Python gait "
             "comes out of run() as itself.")
        .def("reset", &PythonSimulation::reset,
             "Back to rest at the start, time 0, no frames, counters cleared; the commands "
             "given since stay.")
        .def_property_readonly("t", &PythonSimulation::time, "Simulated seconds.")
        .def_property_readonly(
            "body", locked([](Simulation& s) { return body_of(s.frame()); }),
            "numpy (6,): x, y, z cm (the torso origin), roll, pitch, yaw degrees.")
        .def_property_readonly("feet", locked([](Simulation& s) {
                                   return per_foot<double>(s.frame(), 3,
                                                           [](const FootState& f, double* o) {
                                                               for (int i = 0; i < 3; ++i)
                                                                   *o++ = f.sole[i];
                                                               return o;
                                                           });
                               }),
                               "numpy (6, 3): the soles' centres, world cm.")
        .def_property_readonly("contact", locked([](Simulation& s) {
                                   return per_foot<bool>(s.frame(), 1,
                                                         [](const FootState& f, bool* o) {
                                                             *o = f.contact;
                                                             return o + 1;
                                                         });
                               }),
                               "numpy (6,) bool: each foot on the ground.")
        .def_property_readonly("joint_angles", locked([](Simulation& s) {
                                   py::array_t<double> a({6, 3});
                                   double* o = a.mutable_data();
                                   for (const LegAngles& q : s.frame().legs)
                                       *o++ = q.yaw, *o++ = q.pitch, *o++ = q.knee;
                                   return a;
                               }),
                               "numpy (6, 3): each leg's yaw, pitch, knee, degrees.")
        .def_property_readonly("stopped", locked([](Simulation& s) { return s.stopped(); }),
                               "The robot stopped for good (stop_reason says why).")
        .def_property_readonly("stop_reason", locked([](Simulation& s) { return s.stop_reason(); }),
                               "Why the robot stopped, in a sentence; empty while it can walk.")
        .def_property_readonly("gait", locked([](Simulation& s) { return s.gait().name(); }),
                               "The name of the gait walking (or taking over at the next step).")
        .def("set_command", &set_command, py::kw_only(), py::arg("speed") = py::none(),
             py::arg("heading") = py::none(), py::arg("turn") = py::none(),
             py::arg("gait") = py::none(), py::arg("placement") = py::none(),
             "Changes the command as the window's keys do; None leaves a value as it is. The "
             "gait reads speed, heading and turn between steps, and a new gait takes over "
             "between steps.")
        .def(
            "summary",
            [](PythonSimulation& p) {
                std::string text;
                {
                    auto held = p.lease(PythonSimulation::Use::Read);
                    text = p.summary_json();
                }
                return py::module_::import("json").attr("loads")(text);
            },
            "dict: the keys and values of `aquasim --headless --summary`'s JSON for the walk "
            "so far (duration_s the simulated time; frames_per_second over step() and run()).")
        .def(
            "frames",
            [](PythonSimulation& p) {
                auto held = p.lease(PythonSimulation::Use::Read);
                if (!p.records_frames())
                    throw py::value_error(
                        "frames(): this Simulation was made with "
                        "record_frames=False");
                return frame_columns(p.frames(), p.sim().frame(), p.sim().collisions() != nullptr,
                                     p.follower_columns(), p.follower_rows(), p.follower_sample());
            },
            "dict: column name -> numpy array, the columns and values of `aquasim --headless "
            "--csv`, a row for each frame stepped since the start or reset().")
        .def("__repr__", [](PythonSimulation& p) {
            auto held = p.lease(PythonSimulation::Use::Read);
            const Simulation& s = p.sim();
            char b[160];
            std::snprintf(b, sizeof b, "<aquasim.Simulation t=%.3f s, %s gait, %s placement%s>",
                          s.time(), s.gait().name().c_str(), s.placement().name().c_str(),
                          s.stopped() ? ", stopped" : "");
            return std::string(b);
        });
}

}  // namespace aquasim
