// Gaits: which legs step when, and where they and the body go. A Gait is a
// researcher's plug-in point (examples/custom_gait/ implements one outside
// sim/); three come with the library:
//   "tripod"  the 1994 gait of walk.C: legs 1,3,5 and 2,4,6 alternate; each
//             step puts the moving tripod's centre STRIDE_TIME x velocity
//             ahead of the standing one's and the body half-way;
//   "ripple"  three pairs of opposite legs (1+4, 3+6, 5+2), four feet down;
//   "wave"    one leg at a time (4, 3, 2, 1, 6, 5), five feet down.
//
// The simulation asks the gait for a step only between steps (the thesis
// read the commanded velocity only then) and carries the step out itself:
// the body along the planned path at the planned speed with finite
// acceleration, the swinging feet along their arcs over the terrain, the
// foot placement, the inverse kinematics. The gait plans on the ground plane
// (world X, Z); heights are the terrain's business.
#pragma once

#include "gdl/sim/terrain.hpp"

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gdl::sim {

// The thesis' constants (robot_globals.h).
inline constexpr double kMaxSpeed = 33.33;     // cm/s, MAX_SPEED
inline constexpr double kStrideTime = 1.5;     // s, STRIDE_TIME
inline constexpr double kMaxFootLift = 20.0;   // cm, MAX_FOOT_LIFT
inline constexpr double kFootRadius = 109.0;   // cm, FOOT_RADIUS
inline constexpr double kRobotHeight = 102.0;  // cm, ROBOT_HEIGHT (joint 1 over the soles)
// Ours (walk.C states only that acceleration is finite): the body reaches
// full speed from rest in one second.
inline constexpr double kMaxAcceleration = kMaxSpeed;  // cm/s^2

// A pose on the ground plane: world x, z (cm) and the robotics heading
// (degrees, from +X toward +Z, i.e. clockwise seen from above).
struct PlanarPose {
    double x = 0, z = 0, heading_deg = 0;
};

// What the commanded motion is: a speed along a direction given relative
// to the body's heading (0 = leg 1's direction), and a turn rate.
struct GaitCommand {
    double speed_cm_s = 0;     // 0 .. kMaxSpeed
    double direction_deg = 0;  // of travel, relative to the body's heading
    double turn_deg_s = 0;     // of the heading, positive clockwise from above
    bool moving() const { return speed_cm_s > 0 || turn_deg_s != 0; }
};

// What a gait sees when it plans a step.
struct GaitView {
    PlanarPose body;                // now
    std::array<Vec3d, 6> feet;      // sole centres now, world cm
    std::array<bool, 6> contact{};  // on the ground now (between steps: all)
    // Each foot's rest place in body coordinates: (forward, rightward) cm,
    // at kFootRadius in its leg's direction.
    std::array<std::array<double, 2>, 6> neutral{};
    // Where each foot stands less where its gait planned it (world x, z,
    // cm): the simulation moved that foothold off a step's edge; zero when it
    // did not. group_centre() takes the planned places, so a moved foothold
    // does not move the walk's plan.
    std::array<std::array<double, 2>, 6> foothold_offset{};
    GaitCommand command;  // latched at this step's start
};

// One step: the legs that swing (together), where the body ends, where each
// of those legs' soles goes (x, z; the terrain gives the height), and the
// body's speed along its path (cm/s; the path's length counts a turn as the
// arc its feet describe at kFootRadius).
struct StepPlan {
    std::vector<int> legs;  // 0-based; may be empty (body only)
    PlanarPose body_goal;
    std::array<std::array<double, 2>, 6> foot_goal{};  // for the legs in `legs`
    double speed_cm_s = 0;
    double min_duration_s = 0;  // when the body hardly moves (a turn on the spot, a stop)
    bool ends_at_rest = false;  // the body decelerates to stand at the goal
};

class Gait {
public:
    virtual ~Gait();
    virtual std::string name() const = 0;
    // Called between steps. nullopt: nothing to do; the robot stands.
    virtual std::optional<StepPlan> plan(const GaitView& view) = 0;
    // The ball joint of `leg` reached its limit: its pad tilted with the leg
    // (thesis Figure 10) and its sole now lies at `sole` (world cm).
    virtual void ball_joint_limited(int leg, const Vec3d& sole);
    // The simulation was reset to the rest posture.
    virtual void reset();
};

// Gaits built from groups of legs that swing in turn, as all three of the
// library's are. Group i swings in step i mod groups. A step of the moving
// gait lasts STRIDE_TIME / (groups - 1), so every leg's stroke is
// STRIDE_TIME x velocity whatever the gait; a stop walks the feet back to
// their rest places at half MAX_SPEED, one group at a time.
class GroupGait : public Gait {
public:
    GroupGait(std::string name, std::vector<std::vector<int>> groups);
    std::string name() const override { return name_; }
    std::optional<StepPlan> plan(const GaitView& view) override;
    void reset() override { next_ = 0; }
    const std::vector<std::vector<int>>& groups() const { return groups_; }

protected:
    // The body's goal of a moving step that swings `group`: walk.C's rule
    // for two groups (half-way past the standing legs' centre), otherwise
    // one step's travel ahead of the body.
    virtual PlanarPose moving_body_goal(const GaitView&, const std::vector<int>& group,
                                        double step_s) const;

private:
    std::string name_;
    std::vector<std::vector<int>> groups_;
    std::size_t next_ = 0;
};

// The pose reached from `start` holding `command` for `seconds` (the
// direction of travel turns with the body).
PlanarPose advance(const PlanarPose& start, const GaitCommand& command, double seconds);
// A body-frame point (forward, rightward) placed by `pose` on the ground plane.
std::array<double, 2> to_world(const PlanarPose& pose, const std::array<double, 2>& body_point);
// A group's centre, walk.C's tripod position: the mean over `legs` of each
// foot's planned place less its rest offset, at the body's heading.
PlanarPose group_centre(const GaitView&, const std::vector<int>& legs);

// "tripod", "wave" or "ripple"; throws gdl::Error naming the known ones.
std::unique_ptr<Gait> make_gait(std::string_view name);
std::vector<std::string> gait_names();

}  // namespace gdl::sim
