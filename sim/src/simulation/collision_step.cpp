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
            s.leaving_ground[l] =
                s.collisions->pad_terrain_distance(world, int(l), 1.0) <= kTouchingCm;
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

namespace {

// What a frame changes, copied from one to the other: the state and its
// snapshot name their fields alike (the touchdowns apart: the snapshot keeps
// their count, a frame only appends).
template <class To, class From>
void copy_motion(To& to, const From& from) {
    to.t = from.t;
    to.frame = from.frame;
    to.counters = from.counters;
    to.cast = from.cast;
    to.stopped = from.stopped, to.stop_reason = from.stop_reason;
    to.leaving_ground = from.leaving_ground, to.stood = from.stood;
    to.posture = from.posture;
    to.body = from.body;
    to.body_y = from.body_y, to.pitch = from.pitch, to.roll = from.roll;
    to.body_speed = from.body_speed;
    to.in_step = from.in_step;
    to.plan = from.plan;
    to.step_start = from.step_start;
    to.path_length = from.path_length, to.path_done = from.path_done;
    to.step_time = from.step_time;
    to.swing = from.swing;
    to.feet = from.feet;
    to.target_sole = from.target_sole, to.target_normal = from.target_normal;
    to.foot_heading = from.foot_heading;
    to.foothold_offset = from.foothold_offset;
    to.angles = from.angles;
    to.world_tf = from.world_tf;
}

}  // namespace

RobotSnapshot snapshot(const Simulation::State& s) {
    RobotSnapshot k;
    copy_motion(k, s);
    k.touchdowns = s.touchdowns.size();
    return k;
}

void restore(Simulation::State& s, const RobotSnapshot& k) {
    copy_motion(s, k);
    s.touchdowns.resize(k.touchdowns);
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
StepOutcome walk_step(Simulation::State& s, double margin,
                      std::vector<Simulation::State::Ahead>& frames) {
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
        const std::size_t set_down = s.touchdowns.size();
        move_robot(s);
        ++s.counters.frames;
        finish_frame(s);
        const std::vector<PartPair> onsets = check_collisions(s);
        frames.push_back({snapshot(s),
                          std::move(s.limits_seen),
                          {s.touchdowns.begin() + std::ptrdiff_t(set_down), s.touchdowns.end()}});
        s.limits_seen.clear();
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
    std::vector<Simulation::State::Ahead> frames, clear_frames;  // and its frames
    long long clear_ik = 0;
    std::array<int, 6> raised{};
    s.looking_ahead = true;
    std::optional<std::string> blocked;
    for (;;) {
        restore(s, start);  // the step as planned, with the swings lifted so far
        frames.clear();
        const StepOutcome o = walk_step(s, kMargin, frames);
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
            clear_frames = std::move(frames);
            frames = {};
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
    s.ahead = std::move(clear_frames);
    s.ahead_next = 0;
    return blocked;
}

bool take_frame_ahead(Simulation::State& s) {
    if (s.ahead_next >= s.ahead.size()) return false;
    const Simulation::State::Ahead& a = s.ahead[s.ahead_next++];
    // The frame's touchdowns as they were measured when it was walked
    // (restore alone would only grow the list to their count).
    s.touchdowns.insert(s.touchdowns.end(), a.touchdowns.begin(), a.touchdowns.end());
    restore(s, a.state);
    for (const auto& [leg, sole] : a.limits) s.gait->ball_joint_limited(leg, sole);
    if (s.ahead_next == s.ahead.size()) s.ahead.clear(), s.ahead_next = 0;
    return true;
}

}  // namespace gdl::sim
