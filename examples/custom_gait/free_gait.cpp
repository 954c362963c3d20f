#include "free_gait.hpp"

#include <cmath>

namespace example {

using namespace gdl::sim;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kStepTime = 0.35;  // s per step; one leg at a time
}  // namespace

std::optional<StepPlan> FreeGait::plan(const GaitView& v) {
    if (!v.command.moving()) return std::nullopt;  // this simple gait stands where it is
    const double direction = (v.body.heading_deg + v.command.direction_deg) * kDeg;
    const double ux = std::cos(direction), uz = std::sin(direction);
    // How far each foot lies ahead of its rest place along the travel.
    int behind = 0;
    double worst = 1e300;
    for (int l = 0; l < 6; ++l) {
        auto rest = to_world(v.body, v.neutral[std::size_t(l)]);
        double ahead = (v.feet[std::size_t(l)].x() - rest[0]) * ux +
                       (v.feet[std::size_t(l)].z() - rest[1]) * uz;
        if (ahead < worst) worst = ahead, behind = l;
    }
    StepPlan p;
    p.legs = {behind};
    p.body_goal = advance(v.body, v.command, kStepTime);
    // Land where the rest place will be 2.5 steps later: half of a five-step
    // stance's stroke ahead, so the stroke is centred on the rest place.
    PlanarPose mid = advance(p.body_goal, v.command, 2.5 * kStepTime);
    p.foot_goal[std::size_t(behind)] = to_world(mid, v.neutral[std::size_t(behind)]);
    p.speed_cm_s = v.command.speed_cm_s + kFootRadius * std::abs(v.command.turn_deg_s) * kDeg;
    p.min_duration_s = kStepTime;
    return p;
}

void FreeGait::ball_joint_limited(int, const gdl::Vec3d&) { ++ball_joint_reports_; }

}  // namespace example
