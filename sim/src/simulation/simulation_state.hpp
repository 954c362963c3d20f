// The simulation's state between frames (private to sim/src).
#pragma once

#include "gdl/sim/simulation.hpp"

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gdl::sim {

// One swinging foot's path for the current step.
struct Swing {
    Vec3d start = Vec3d::Zero();                // sole at lift-off
    Vec3d start_normal = Vec3d::UnitY();        // the pad's normal at lift-off
    double goal_x = 0, goal_z = 0, goal_y = 0;  // goal_y: highest terrain under the pad there
    double travel = 0;                          // horizontal, cm
    bool high = false;  // terrain ahead rises above the 1994 arc: lift first, then carry
    double top_y = 0;   // the carry height of a high swing
    double last_y = 0;  // sole height last frame (for the moving-down flag)
    // Where the placement sets the pad at the goal, found when the swing
    // starts: the swing ends there, on walk.C's timing. Without it (no
    // ground the placement can fit under the goal) the foot descends until
    // the placement reports contact.
    std::optional<PadContact> landing;
    double early_contact_cm = 0;  // see Touchdown; 0 until the placement reports contact
};

struct Simulation::State {
    SimSettings settings;
    std::shared_ptr<const World> world;
    Assembly assembly;
    std::unique_ptr<LegKinematics> kin;
    Posture posture;
    std::unique_ptr<Gait> gait, next_gait;  // next_gait: takes over between steps
    std::unique_ptr<FootPlacement> placement;
    CollisionMode collision_mode = CollisionMode::Report;
    std::unique_ptr<RobotCollisions> collisions;  // null when off
    // Pads that lifted off while touching the ground (a 1994 pad sunk into a
    // slope, a pad resting on a step's corner): counted as standing until
    // they are clear of it, since leaving a contact is not a collision.
    std::array<bool, 6> leaving_ground{};
    std::array<bool, 6> stood{};  // each pad in contact in the last checked frame
    GaitCommand command;
    std::array<std::array<double, 2>, 6> neutral{};

    double t = 0;
    FrameRecord frame;
    SimCounters counters;
    std::vector<Touchdown> touchdowns;
    std::array<std::vector<Segment>, 6> cast;
    bool stopped = false;
    std::string stop_reason;

    // The body: on the ground plane, its height and attitude (filtered).
    PlanarPose body;
    double body_y = 0, pitch = 0, roll = 0;
    double body_speed = 0;  // along the step's path, cm/s

    // The step in progress.
    bool in_step = false;
    StepPlan plan;
    PlanarPose step_start;
    double path_length = 0, path_done = 0, step_time = 0;
    std::array<Swing, 6> swing;

    std::array<FootState, 6> feet;  // as they are (after the ball-joint limit)
    std::array<Vec3d, 6> target_sole{}, target_normal{};  // as the ground or the swing wants them
    std::array<double, 6> foot_heading{};  // the pad's heading (robotics yaw), degrees
    std::array<std::array<double, 2>, 6> foothold_offset{};  // see GaitView
    std::array<LegAngles, 6> angles{};
    std::vector<Mat4d> world_tf;  // the posture's world transforms this frame
    // look_ahead's frames: the gait is not told of them, the ball-joint
    // limits met are kept in `limits_seen`.
    bool looking_ahead = false;
    std::vector<std::pair<int, Vec3d>> limits_seen;
    // The frames of the step look_ahead took, as it walked them: Simulation::step
    // takes them one by one instead of computing them again.
    struct Ahead;
    std::vector<Ahead> ahead;
    std::size_t ahead_next = 0;
};

// Everything a frame changes: --collisions avoid takes a frame back when it
// would collide, and walks a step ahead before it takes it.
struct RobotSnapshot {
    double t = 0;
    FrameRecord frame;
    SimCounters counters;
    std::size_t touchdowns = 0;
    std::array<std::vector<Segment>, 6> cast;
    bool stopped = false;
    std::string stop_reason;
    std::array<bool, 6> leaving_ground{}, stood{};
    Posture posture;
    PlanarPose body;
    double body_y = 0, pitch = 0, roll = 0, body_speed = 0;
    bool in_step = false;
    StepPlan plan;
    PlanarPose step_start;
    double path_length = 0, path_done = 0, step_time = 0;
    std::array<Swing, 6> swing;
    std::array<FootState, 6> feet;
    std::array<Vec3d, 6> target_sole{}, target_normal{};
    std::array<double, 6> foot_heading{};
    std::array<std::array<double, 2>, 6> foothold_offset{};
    std::array<LegAngles, 6> angles{};
    std::vector<Mat4d> world_tf;
};
// A frame look_ahead walked, the ball-joint limits the gait is told of
// when it is taken (leg, sole), and the touchdowns it set down (measured as
// it was walked: taking it appends them).
struct Simulation::State::Ahead {
    RobotSnapshot state;
    std::vector<std::pair<int, Vec3d>> limits;
    std::vector<Touchdown> touchdowns;
};
RobotSnapshot snapshot(const Simulation::State& s);
void restore(Simulation::State& s, const RobotSnapshot& was);

// The robot stops for good, saying why.
void stop(Simulation::State& s, std::string why);

// Stages of one frame (simulation_step.cpp; check_collisions in
// collision_step.cpp).
void begin_frame_step(Simulation::State& s);
void advance_body(Simulation::State& s, double dt);
void advance_swings(Simulation::State& s, double dt);
void settle_body(Simulation::State& s, double dt, bool immediate);
void solve_legs(Simulation::State& s);
void finish_frame(Simulation::State& s);
// advance_body, advance_swings, settle_body and solve_legs, at the settings' dt.
void move_robot(Simulation::State& s);
// Returns the pairs that came into contact this frame.
std::vector<PartPair> check_collisions(Simulation::State& s);
// --collisions avoid, just after begin_frame_step planned a step: walks the
// step ahead, frame by frame, on the robot's geometry, and lifts a swing
// that would touch the terrain. Returns what the step would still collide
// with ("leg1.knee would touch terrain"), or nothing when it is clear.
std::optional<std::string> look_ahead(Simulation::State& s);
// Takes the next frame look_ahead walked, if any is left: true when it did.
bool take_frame_ahead(Simulation::State& s);

// Ground-plane geometry (support.cpp).
// Signed distance (cm) from `point` to the nearest edge of the convex hull of
// `points` (x, z): positive inside, negative outside (also with fewer than
// three points, measured to the segment or point they make).
double support_margin(const std::array<double, 2>& point,
                      std::vector<std::array<double, 2>> points);
// The least-squares plane y = a x + b z + c through the points; false with
// fewer than three or when they are collinear on the ground plane.
bool fit_ground_plane(const std::vector<Vec3d>& points, double& a, double& b, double& c);
// Roll and pitch (robotics convention, degrees) that carry the body's up
// axis onto `up` (world, unit) at `heading_deg`.
void attitude_from_normal(const Vec3d& up, double heading_deg, double& roll_deg, double& pitch_deg);
// The highest terrain under a pad of `radius` centred at (x, z): the centre
// and eight points on a circle a little beyond the rim. NaN where none of
// them finds ground.
double terrain_top(const World& world, double x, double z, double radius,
                   double below = std::numeric_limits<double>::infinity());

}  // namespace gdl::sim
