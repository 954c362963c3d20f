// The library's gaits: legs in groups that swing in turn (walk.C's tripod,
// a ripple and a wave), planned on the ground plane.
#include "gdl/sim/gait.hpp"

#include "gdl/diagnostics.hpp"

#include <algorithm>
#include <cmath>

namespace gdl::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// A foot within this of its rest place counts as at rest (cm).
constexpr double kRestTolerance = 0.5;

double distance(const std::array<double, 2>& a, double x, double z) {
    return std::hypot(a[0] - x, a[1] - z);
}

// How fast the feet move along the ground for a command: with the body,
// and along the turn's arc at FOOT_RADIUS (cm/s).
double feet_speed(const GaitCommand& c) {
    return c.speed_cm_s + kFootRadius * std::abs(c.turn_deg_s) * kDeg;
}

bool at_neutral(const GaitView& v, const PlanarPose& pose, int leg) {
    std::array<double, 2> n = to_world(pose, v.neutral[std::size_t(leg)]);
    const Vec3d& f = v.feet[std::size_t(leg)];
    return distance(n, f.x(), f.z()) <= kRestTolerance;
}

}  // namespace

Gait::~Gait() = default;
void Gait::ball_joint_limited(int, const Vec3d&) {}
void Gait::reset() {}

PlanarPose advance(const PlanarPose& start, const GaitCommand& c, double seconds) {
    PlanarPose p = start;
    double phi0 = (start.heading_deg + c.direction_deg) * kDeg;  // direction of travel
    double w = c.turn_deg_s * kDeg;
    double v = c.speed_cm_s;
    if (std::abs(w * seconds) < 1e-9) {
        p.x += v * seconds * std::cos(phi0);
        p.z += v * seconds * std::sin(phi0);
    } else {
        // The direction of travel turns with the body: an arc of radius v / w.
        p.x += v / w * (std::sin(phi0 + w * seconds) - std::sin(phi0));
        p.z -= v / w * (std::cos(phi0 + w * seconds) - std::cos(phi0));
    }
    p.heading_deg = start.heading_deg + c.turn_deg_s * seconds;
    return p;
}

std::array<double, 2> to_world(const PlanarPose& pose, const std::array<double, 2>& q) {
    // Forward is (cos h, sin h) on (x, z); rightward (-sin h, cos h): the
    // robotics frame's X north, Y east, seen from above.
    double c = std::cos(pose.heading_deg * kDeg), s = std::sin(pose.heading_deg * kDeg);
    return {pose.x + c * q[0] - s * q[1], pose.z + s * q[0] + c * q[1]};
}

PlanarPose group_centre(const GaitView& v, const std::vector<int>& legs) {
    // walk.C's tripod position: the mean of the feet less their offsets from
    // the centre, at the body's heading. The heading is the body's, not fitted
    // to the feet: a foothold moved off an edge must not turn the robot.
    if (legs.empty()) return v.body;
    PlanarPose out;
    out.heading_deg = v.body.heading_deg;
    double c = std::cos(out.heading_deg * kDeg), s = std::sin(out.heading_deg * kDeg);
    for (int l : legs) {
        const auto& q = v.neutral[std::size_t(l)];
        const auto& moved = v.foothold_offset[std::size_t(l)];
        out.x += v.feet[std::size_t(l)].x() - moved[0] - (c * q[0] - s * q[1]);
        out.z += v.feet[std::size_t(l)].z() - moved[1] - (s * q[0] + c * q[1]);
    }
    out.x /= double(legs.size());
    out.z /= double(legs.size());
    return out;
}

GroupGait::GroupGait(std::string name, std::vector<std::vector<int>> groups)
    : name_(std::move(name)), groups_(std::move(groups)) {
    if (groups_.size() < 2) throw Error("gait '" + name_ + "': needs at least two groups of legs");
}

PlanarPose GroupGait::moving_body_goal(const GaitView& v, const std::vector<int>& group,
                                       double step_s) const {
    if (groups_.size() == 2) {
        // walk.C's plan_motion: the body's goal is half a stride past the
        // standing tripod's centre.
        const std::vector<int>& standing = groups_[&group == &groups_[0] ? 1 : 0];
        return advance(group_centre(v, standing), v.command, step_s / 2);
    }
    return advance(v.body, v.command, step_s);
}

std::optional<StepPlan> GroupGait::plan(const GaitView& view) {
    // A command whose feet would move faster than at MAX_SPEED (a speed and a
    // turn together: the feet's arc at FOOT_RADIUS adds to the body's
    // travel) walks the same arc at MAX_SPEED: its stroke stays within
    // MAX_SPEED x STRIDE_TIME (robot_globals.h), which the legs' reach allows.
    GaitView v = view;
    const double feet = feet_speed(v.command);
    if (feet > kMaxSpeed) {
        v.command.speed_cm_s *= kMaxSpeed / feet;
        v.command.turn_deg_s *= kMaxSpeed / feet;
    }
    const double groups = double(groups_.size());
    const double step_s = kStrideTime / (groups - 1);
    StepPlan p;
    if (v.command.moving()) {
        const std::vector<int>& group = groups_[next_ % groups_.size()];
        next_ = (next_ + 1) % groups_.size();
        p.legs = group;
        p.body_goal = moving_body_goal(v, group, step_s);
        // Each swinging foot lands where its rest place will be in the middle
        // of its coming stance, so the stroke is centred on the rest place.
        PlanarPose mid = advance(p.body_goal, v.command, (groups - 1) * step_s / 2);
        for (int l : group) p.foot_goal[std::size_t(l)] = to_world(mid, v.neutral[std::size_t(l)]);
        p.speed_cm_s = feet_speed(v.command);
        p.min_duration_s = step_s / 2;
        // A swing longer than this gait's own (the first after a switch, or
        // after a change of speed) takes longer, and the body slows to match:
        // no foot moves faster than in the gait's steady walk. What a foothold
        // moved off a step's edge adds is not counted: that foot swings a
        // little faster once, and the walk keeps its speed over steps.
        double travel = 0;
        for (int l : group)
            travel =
                std::max(travel, distance(p.foot_goal[std::size_t(l)], v.feet[std::size_t(l)].x(),
                                          v.feet[std::size_t(l)].z()) -
                                     std::hypot(v.foothold_offset[std::size_t(l)][0],
                                                v.foothold_offset[std::size_t(l)][1]));
        double own = p.speed_cm_s * step_s * groups;  // a steady swing's travel
        if (own > 0 && travel > 1.1 * own) {
            p.min_duration_s = std::max(p.min_duration_s, step_s * travel / own);
            double path =
                std::hypot(p.body_goal.x - v.body.x, p.body_goal.z - v.body.z) +
                kFootRadius * std::abs(p.body_goal.heading_deg - v.body.heading_deg) * kDeg;
            p.speed_cm_s =
                std::min(p.speed_cm_s, std::max(path / p.min_duration_s, 0.1 * p.speed_cm_s));
        }
        return p;
    }
    // A stop walks back to the rest posture at half speed (walk.C).
    bool rest = true;
    for (int l = 0; l < 6; ++l) rest = rest && at_neutral(v, v.body, l);
    if (rest) {
        next_ = 0;
        return std::nullopt;
    }
    p.speed_cm_s = 0.5 * kMaxSpeed;
    p.min_duration_s = step_s / 2;
    p.ends_at_rest = true;
    if (groups_.size() == 2) {
        // The moving tripod goes to the standing one's centre, the body too.
        const std::vector<int>& group = groups_[next_];
        const std::vector<int>& standing = groups_[1 - next_];
        next_ = 1 - next_;
        p.legs = group;
        p.body_goal = group_centre(v, standing);
        for (int l : group)
            p.foot_goal[std::size_t(l)] = to_world(p.body_goal, v.neutral[std::size_t(l)]);
        return p;
    }
    // More groups: the body stays; the groups not at rest step home in turn.
    p.body_goal = v.body;
    for (std::size_t k = 0; k < groups_.size(); ++k) {
        const std::vector<int>& group = groups_[next_];
        next_ = (next_ + 1) % groups_.size();
        bool home = true;
        for (int l : group) home = home && at_neutral(v, v.body, l);
        if (home) continue;
        p.legs = group;
        for (int l : group)
            p.foot_goal[std::size_t(l)] = to_world(v.body, v.neutral[std::size_t(l)]);
        return p;
    }
    return std::nullopt;
}

std::vector<std::string> gait_names() { return {"tripod", "wave", "ripple"}; }

std::unique_ptr<Gait> make_gait(std::string_view name) {
    if (name == "tripod")
        return std::make_unique<GroupGait>("tripod",
                                           std::vector<std::vector<int>>{{0, 2, 4}, {1, 3, 5}});
    if (name == "ripple")
        return std::make_unique<GroupGait>("ripple",
                                           std::vector<std::vector<int>>{{0, 3}, {2, 5}, {4, 1}});
    if (name == "wave")
        return std::make_unique<GroupGait>(
            "wave", std::vector<std::vector<int>>{{3}, {2}, {1}, {0}, {5}, {4}});
    throw Error("unknown gait '" + std::string(name) + "' (known: tripod, wave, ripple)");
}

}  // namespace gdl::sim
