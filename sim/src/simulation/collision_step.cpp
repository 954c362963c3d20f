// The frame's collision stage: the posed robot against the terrain and
// itself (gdl/sim/collision.hpp), counted as onsets.
#include "simulation/simulation_state.hpp"

#include <algorithm>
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
    k.frame = s.frame;
    k.counters = s.counters;
    k.touchdowns = s.touchdowns.size();
    k.posture = s.posture;
    k.body = s.body;
    k.body_y = s.body_y, k.pitch = s.pitch, k.roll = s.roll;
    k.feet = s.feet;
    k.target_sole = s.target_sole, k.target_normal = s.target_normal;
    k.angles = s.angles;
    k.world_tf = s.world_tf;
    return k;
}

void restore(Simulation::State& s, const RobotSnapshot& k) {
    s.frame = k.frame;
    s.counters = k.counters;
    s.touchdowns.resize(k.touchdowns);
    s.posture = k.posture;
    s.body = k.body;
    s.body_y = k.body_y, s.pitch = k.pitch, s.roll = k.roll;
    s.feet = k.feet;
    s.target_sole = k.target_sole, s.target_normal = k.target_normal;
    s.angles = k.angles;
    s.world_tf = k.world_tf;
}

}  // namespace gdl::sim
