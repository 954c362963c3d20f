// The frame's collision stage: the posed robot against the terrain and
// itself (gdl/sim/collision.hpp), counted as onsets.
#include "simulation/simulation_state.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace gdl::sim {

std::vector<PartPair> check_collisions(Simulation::State& s) {
    FrameRecord& r = s.frame;
    if (!s.collisions) return {};
    // The pads' frames were placed after the legs' transforms were taken.
    const std::vector<Mat4d> world = world_transforms(s.assembly, s.posture);
    std::array<bool, 6> stance{};
    for (std::size_t l = 0; l < 6; ++l) {
        const bool down = s.feet[l].contact;
        if (down)
            s.leaving_ground[l] = false;
        else if (s.stood[l] || s.leaving_ground[l])
            s.leaving_ground[l] = s.collisions->pad_terrain_distance(world, int(l), 1.0) <= 1e-6;
        s.stood[l] = down;
        stance[l] = down || s.leaving_ground[l];
    }
    std::vector<PartPair> before = std::move(r.collisions.contacts);
    s.collisions->check(world, stance, r.collisions);
    r.collisions_checked = true;
    SimCounters& c = s.counters;
    c.min_terrain_clearance_cm =
        std::min(c.min_terrain_clearance_cm, r.collisions.terrain_clearance_cm);
    c.min_self_clearance_cm = std::min(c.min_self_clearance_cm, r.collisions.self_clearance_cm);
    // Onsets: the pairs in contact now that were not in the last frame.
    std::vector<PartPair> onsets;
    std::set_difference(r.collisions.contacts.begin(), r.collisions.contacts.end(), before.begin(),
                        before.end(), std::back_inserter(onsets));
    for (const PartPair& p : onsets) {
        (p.b == PartPair::kTerrain ? c.terrain_collisions : c.self_collisions) += 1;
        if (!c.first_collision) {
            c.first_collision = true;
            c.first_collision_t = s.t;
            c.first_collision_a = s.collisions->name(p.a);
            c.first_collision_b = s.collisions->name(p.b);
        }
    }
    return onsets;
}

RobotSnapshot snapshot(const Simulation::State& s) {
    RobotSnapshot k;
    k.t = s.t;
    k.frame = s.frame;
    k.counters = s.counters;
    k.touchdowns = s.touchdowns.size();
    k.cast = s.cast;
    k.stopped = s.stopped, k.stop_reason = s.stop_reason;
    k.leaving_ground = s.leaving_ground, k.stood = s.stood;
    k.posture = s.posture;
    k.body = s.body;
    k.body_y = s.body_y, k.pitch = s.pitch, k.roll = s.roll, k.body_speed = s.body_speed;
    k.in_step = s.in_step;
    k.plan = s.plan;
    k.step_start = s.step_start;
    k.path_length = s.path_length, k.path_done = s.path_done, k.step_time = s.step_time;
    k.swing = s.swing;
    k.feet = s.feet;
    k.target_sole = s.target_sole, k.target_normal = s.target_normal;
    k.foot_heading = s.foot_heading;
    k.foothold_offset = s.foothold_offset;
    k.angles = s.angles;
    k.world_tf = s.world_tf;
    return k;
}

void restore(Simulation::State& s, const RobotSnapshot& k) {
    s.t = k.t;
    s.frame = k.frame;
    s.counters = k.counters;
    s.touchdowns.resize(k.touchdowns);
    s.cast = k.cast;
    s.stopped = k.stopped, s.stop_reason = k.stop_reason;
    s.leaving_ground = k.leaving_ground, s.stood = k.stood;
    s.posture = k.posture;
    s.body = k.body;
    s.body_y = k.body_y, s.pitch = k.pitch, s.roll = k.roll, s.body_speed = k.body_speed;
    s.in_step = k.in_step;
    s.plan = k.plan;
    s.step_start = k.step_start;
    s.path_length = k.path_length, s.path_done = k.path_done, s.step_time = k.step_time;
    s.swing = k.swing;
    s.feet = k.feet;
    s.target_sole = k.target_sole, s.target_normal = k.target_normal;
    s.foot_heading = k.foot_heading;
    s.foothold_offset = k.foothold_offset;
    s.angles = k.angles;
    s.world_tf = k.world_tf;
}

namespace {

// What walking a step ahead found.
struct StepOutcome {
    std::optional<PartPair> onset;  // the first pair to come into contact
    std::array<bool, 6> tight{};    // a swinging leg's links came within the margin
    long long ik_failures = 0;      // in the step's frames
};

bool swings(const StepPlan& plan, int leg) {
    return std::find(plan.legs.begin(), plan.legs.end(), leg) != plan.legs.end();
}

// The step's frames from this one (begin_frame_step has planned it) to the
// last, as Simulation::step runs them; the state is left as they leave it.
StepOutcome walk_step(Simulation::State& s, double margin) {
    constexpr double kCarried = 5.0;  // cm above lift-off and landing: the carry
    StepOutcome o;
    const long long ik = s.counters.ik_failures;
    // A step lasts seconds; this bounds a foot that never finds the ground.
    const int most = int(std::ceil(30.0 / s.settings.dt));
    for (int frame = 0; frame < most; ++frame) {
        if (frame > 0) {
            s.t += s.settings.dt;
            for (auto& c : s.cast) c.clear();
        }
        move_robot(s);
        ++s.counters.frames;
        finish_frame(s);
        const std::vector<PartPair> onsets = check_collisions(s);
        if (!onsets.empty()) {
            o.onset = onsets.front();
            break;
        }
        // The margin is kept where the leg is carried over the ground, not
        // as it lifts off or comes down (the lower leg's end is 3 cm above
        // the sole).
        if (s.frame.collisions.terrain_clearance_cm < margin)
            for (int leg = 0; leg < 6; ++leg) {
                const FootState& f = s.feet[std::size_t(leg)];
                const Swing& w = s.swing[std::size_t(leg)];
                const double above = f.sole.y() - std::max(w.start.y(), w.goal_y);
                if (swings(s.plan, leg) && !f.contact && above > kCarried &&
                    s.collisions->limb_terrain_distance(s.world_tf, leg, margin) < margin)
                    o.tight[std::size_t(leg)] = true;
            }
        if (s.stopped || !s.in_step) break;
    }
    o.ik_failures = s.counters.ik_failures - ik;
    return o;
}

// A swing lifted once more: it rises first, carries 4 cm higher, and lowers.
void raise_swing(Swing& w) {
    constexpr double kClearance = 4.0, kRaise = 4.0;
    w.high = true;
    w.top_y = std::max(w.top_y, std::max(w.start.y(), w.goal_y) + kClearance) + kRaise;
}

}  // namespace

std::optional<std::string> look_ahead(Simulation::State& s) {
    // A swinging leg's links keep this far (cm) from the terrain where a
    // higher swing gives it without more IK failures; each swing is lifted
    // at most kRaises times (24 cm above the 1994 arc's carry).
    constexpr double kMargin = 2.0;
    constexpr int kRaises = 6;
    RobotSnapshot start = snapshot(s);
    std::optional<RobotSnapshot> clear;  // the last clear version of the step
    long long clear_ik = 0;
    std::array<int, 6> raised{};
    s.looking_ahead = true;
    std::optional<std::string> blocked;
    for (;;) {
        restore(s, start);  // the step as planned, with the swings lifted so far
        const StepOutcome o = walk_step(s, kMargin);
        bool lifted = false;
        if (o.onset) {
            const int leg =
                o.onset->b == PartPair::kTerrain ? s.collisions->part_leg(o.onset->a) : -1;
            if (!clear && leg >= 0 && swings(start.plan, leg) &&
                raised[std::size_t(leg)] < kRaises) {
                raise_swing(start.swing[std::size_t(leg)]);
                ++raised[std::size_t(leg)];
                lifted = true;
            } else if (!clear) {
                blocked = s.collisions->name(o.onset->a) + " would touch " +
                          s.collisions->name(o.onset->b) +
                          (o.onset->b == PartPair::kTerrain ? "" : " (self)");
            }
        } else if (!clear || o.ik_failures <= clear_ik) {
            clear = start;
            clear_ik = o.ik_failures;
            for (int leg = 0; leg < 6; ++leg)
                if (o.tight[std::size_t(leg)] && raised[std::size_t(leg)] < kRaises) {
                    raise_swing(start.swing[std::size_t(leg)]);
                    ++raised[std::size_t(leg)];
                    lifted = true;
                }
        }
        if (!lifted) break;
    }
    s.looking_ahead = false;
    restore(s, clear ? *clear : start);
    return blocked;
}

}  // namespace gdl::sim
