// Collisions of the whole robot: every part of the posed assembly against
// the terrain and against the robot's other parts, each frame (FCL 0.7 for
// the narrow phase and the distances).
//
// Parts are the assembly's links: a joint or free frame with the geometry
// hung on it and on the static frames below it (legN.plate's number plate is
// the body's), named as the frame is (`body`, `leg1.shoulder`, `leg1.hip`,
// `leg1.knee`, `leg1.foot`, `boom_base`, `link1`, `link2`). Their meshes are
// the assembly's part models, each lod at its second level (the torso, the
// shoulder links and the legs as drawn from 1 to 5 m away; sim/README.md,
// "Collisions", says how far that is from the detailed level).
//
// Not counted: the pairs of adjacent links of one chain (a link and its
// parent link, a pad and the lower leg of its ball joint), and a stance
// pad against the terrain (the simulation counts a pad lifting off from a
// contact as standing until it is clear of the ground) (its sole on the ground is contact; the pad's
// penetration is measured by the foot placement's ground truth).
//
// The terrain is every terrain-mask surface of the world (water is no
// obstacle), binned once into square tiles on the ground plane; a tile's FCL
// BVH is built the first time a part comes near it, so the cost of a frame
// does not grow with the terrain's size (sim/README.md, "Collisions").
#pragma once

#include "gdl/assembly.hpp"
#include "gdl/sim/world.hpp"

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace gdl::sim {

class LegKinematics;

// aquasim --collisions: off (not checked: the walk and outputs as before),
// report (checked and reported; the walk unchanged), avoid (the walk stops
// before a collision would happen).
enum class CollisionMode { Off, Report, Avoid };
// "off", "report" or "avoid"; throws gdl::Error naming the known ones.
CollisionMode parse_collision_mode(std::string_view name);
const char* to_string(CollisionMode);

// Two parts in contact (indices into RobotCollisions::part_names()); b is
// kTerrain for a part against the terrain. a < b for two parts.
struct PartPair {
    static constexpr int kTerrain = -1;
    int a = 0, b = kTerrain;
    bool operator==(const PartPair& o) const { return a == o.a && b == o.b; }
    bool operator<(const PartPair& o) const { return a != o.a ? a < o.a : b < o.b; }
};

struct CollisionFrame {
    std::vector<PartPair> contacts;  // in contact this frame, sorted
    // The least distance (cm) this frame from the terrain to any part that is
    // not a stance pad, and between two non-adjacent parts; 0 in contact.
    double terrain_clearance_cm = std::numeric_limits<double>::infinity();
    double self_clearance_cm = std::numeric_limits<double>::infinity();
};

class RobotCollisions {
public:
    // Loads the parts' meshes (throws ParseError from a bad part model) and
    // bins the world's terrain.
    RobotCollisions(const Assembly&, const LegKinematics&, const World&);
    ~RobotCollisions();
    RobotCollisions(const RobotCollisions&) = delete;
    RobotCollisions& operator=(const RobotCollisions&) = delete;

    const std::vector<std::string>& part_names() const;
    // The part's name, or "terrain" for PartPair::kTerrain.
    std::string name(int part) const;
    // The frame each part is posed by (Assembly::frames index).
    int part_frame(int part) const;
    // Whether the two parts are adjacent links of one chain (never counted).
    bool adjacent(int a, int b) const;

    // Checks the posture whose world transforms are `world` (world_transforms
    // of the assembly); stance[leg] says that leg's pad stands on the ground.
    void check(const std::vector<Mat4d>& world, const std::array<bool, 6>& stance,
               CollisionFrame& out);
    // The leg whose chain holds the part (its links and its pad), -1 for the
    // body and the parts on no leg.
    int part_leg(int part) const;
    // The least distance (cm) from the terrain to leg `leg`'s links above its
    // pad in that posture, or `within` when none is nearer.
    double limb_terrain_distance(const std::vector<Mat4d>& world, int leg, double within);
    // The distance (cm) from leg `leg`'s pad to the terrain in that posture,
    // or `within` when it is no nearer; `within` too when the assembly has no
    // pad for that leg.
    double pad_terrain_distance(const std::vector<Mat4d>& world, int leg, double within);

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace gdl::sim
