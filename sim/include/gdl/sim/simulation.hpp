// The Aquarobot walking over a world: one fixed time step after another,
// the gait planning steps, the body following the ground under its standing
// feet, the swinging feet lifted over the terrain ahead and set down by the
// foot placement, every leg solved within its joint limits. The headless
// runner (aquasim), the interactive window and the recorder all drive this
// one class.
//
// Frames: the world's (GDL: X right, Y up, Z toward the viewer, cm). The
// robot starts at rest on the ground beneath SimSettings::start (the origin,
// heading +X, unless set).
#pragma once

#include "gdl/assembly.hpp"
#include "gdl/sim/collision.hpp"
#include "gdl/sim/foot_placement.hpp"
#include "gdl/sim/gait.hpp"
#include "gdl/sim/ground_truth.hpp"
#include "gdl/sim/leg_kinematics.hpp"
#include "gdl/sim/world.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace gdl::sim {

struct SimSettings {
    WorldFiles world = World::bundled();
    std::string assembly_path;  // empty: models/aquarobot/aquarobot.assembly of the source tree
    double dt = 1.0 / 30;       // s, fixed step (the thesis' frame rate)
    double speed = 0.6;         // fraction of MAX_SPEED, 0..1
    double heading_deg = 0;     // direction of travel relative to the body (0 = +X at the start)
    double turn_deg_per_s = 0;  // heading rate, positive from +X toward +Z
    // Where the robot starts at rest, and where reset() puts it back: the
    // torso origin's ground position (world x, z cm) and the body's heading
    // (degrees from +X toward +Z). The default, the origin heading +X, is the
    // thesis' start; a world elsewhere (measured terrain in its own
    // coordinates) needs its own.
    PlanarPose start{};
    std::string gait = "tripod";
    std::string placement = "improved";
    std::uint64_t seed = 0;    // recorded; the simulation itself draws no random numbers
    bool ground_truth = true;  // measure every touchdown against the dense truth
    // Collisions of the whole robot (gdl/sim/collision.hpp): "off", "report"
    // (checked and reported, the walk unchanged) or "avoid" (the robot stops
    // before a collision would happen).
    std::string collisions = "report";
};

struct FootState {
    Vec3d sole = Vec3d::Zero();       // centre of the pad's sole, world cm
    Vec3d normal = Vec3d::UnitY();    // of the sole's plane, upward
    bool contact = true;              // on the ground
    bool in_water = false;            // a water surface above the sole
    bool swinging = false;            // in the air in this step
    bool moving_down = false;         // the thesis' foot direction flag
    bool ball_joint_limited = false;  // the pad tilts with the leg (thesis Figure 10)
    bool ik_failed = false;           // the leg could not take its target this frame and held
    double ground_y = 0;              // terrain height under the sole's centre (NaN where none)
};

// One frame, one CSV row.
struct FrameRecord {
    double t = 0;
    Vec3d body_pos = Vec3d::Zero();      // the torso origin (joint 1's height), world cm
    Vec3d body_rpy_deg = Vec3d::Zero();  // roll, pitch, yaw (robotics convention)
    std::array<LegAngles, 6> legs{};
    std::array<FootState, 6> feet{};
    double stability_margin_cm = 0;
    int feet_in_contact = 6;
    // With collisions checked: the pairs in contact this frame and the
    // clearances (CollisionFrame).
    bool collisions_checked = false;
    CollisionFrame collisions;
};

// One foot set down, measured against the true terrain.
struct Touchdown {
    double t = 0;
    int leg = 0;
    PadContact pad;
    PadTruth truth;  // valid only with SimSettings::ground_truth
    // How high the sole still was above where it landed when the placement
    // first reported contact on the way down (cm; 0: not before the swing's
    // end). The thesis' feet were set down there; here the swing goes on to
    // walk.C's end of the step (sim/README.md, "Touchdown").
    double early_contact_cm = 0;
};

struct SimCounters {
    long frames = 0;
    long steps = 0;
    long touchdowns = 0;
    long water_touchdowns = 0;
    long ik_failures = 0;        // leg-frames whose target was out of reach or past a limit
    long ball_joint_limits = 0;  // times a pad came to its ball joint's limit
    long footholds_moved = 0;    // planned footholds moved off a step's edge
    long early_contacts = 0;     // touchdowns whose placement found contact before the swing's end
    // Collision onsets (a pair entering contact), robot against terrain and
    // part against part, the earliest one, and the least clearances.
    long terrain_collisions = 0;
    long self_collisions = 0;
    bool first_collision = false;
    double first_collision_t = 0;
    std::string first_collision_a, first_collision_b;  // part names; b may be "terrain"
    double min_terrain_clearance_cm = std::numeric_limits<double>::infinity();
    double min_self_clearance_cm = std::numeric_limits<double>::infinity();
    double min_stability_margin_cm = 0;
};

class Simulation {
public:
    // Loads the world and the assembly, places the robot at rest. Throws
    // gdl::ParseError / gdl::Error for a bad world or assembly or setting
    // (an unknown gait or placement, a speed outside 0..1, a bad dt), and
    // gdl::Error when there is no ground under the start.
    explicit Simulation(const SimSettings& settings);
    Simulation(const SimSettings& settings, std::shared_ptr<const World> world);
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    void step();  // advance one dt (nothing moves once stopped())
    double time() const;
    const SimSettings& settings() const;

    const gdl::Assembly& assembly() const;
    const LegKinematics& kinematics() const;
    const gdl::Posture& posture() const;  // the assembly posture now
    const FrameRecord& frame() const;
    const World& world() const;

    // The robot stopped for good (the world ends under a planned foothold, a
    // foot found no ground): why, in a sentence; empty while it can walk.
    bool stopped() const;
    std::string stop_reason() const;

    // Commands, read by the gait between steps as the thesis' joystick was.
    void set_speed(double fraction);  // 0..1 of MAX_SPEED; throws gdl::Error outside
    void set_heading(double deg);     // of travel relative to the body
    void set_turn(double deg_per_s);
    void set_gait(std::string_view name);       // throws gdl::Error for an unknown one
    void set_gait(std::unique_ptr<Gait> gait);  // a researcher's own
    void set_placement(std::string_view name);
    void set_placement(std::unique_ptr<FootPlacement> placement);
    const Gait& gait() const;
    const FootPlacement& placement() const;
    void reset();  // back to rest at the start, time 0, counters cleared

    // The segments the placement cast for `leg` (0..5) in the last frame.
    const std::vector<Segment>& cast_segments(int leg) const;
    const std::vector<Touchdown>& touchdowns() const;
    const SimCounters& counters() const;
    // The collision checker, or null with collisions off.
    const RobotCollisions* collisions() const;

    struct State;

private:
    std::unique_ptr<State> s_;
};

}  // namespace gdl::sim
