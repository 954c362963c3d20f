// Collisions of the whole robot (gdl/sim/collision.hpp): the links' meshes
// from the assembly's part models, and each frame's check against the
// terrain tiles and between non-adjacent links.
#include "gdl/sim/collision.hpp"

#include "collision/terrain_tiles.hpp"
#include "gdl/assembly_scene.hpp"
#include "gdl/diagnostics.hpp"
#include "gdl/scene_geometry.hpp"
#include "gdl/sim/leg_kinematics.hpp"

#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace gdl::sim {

using collision::Bounds;
using collision::Mesh;

CollisionMode parse_collision_mode(std::string_view name) {
    if (name == "off") return CollisionMode::Off;
    if (name == "report") return CollisionMode::Report;
    if (name == "avoid") return CollisionMode::Avoid;
    throw Error("unknown collision mode '" + std::string(name) + "' (known: off, report, avoid)");
}

const char* to_string(CollisionMode m) {
    switch (m) {
    case CollisionMode::Off: return "off";
    case CollisionMode::Report: return "report";
    case CollisionMode::Avoid: return "avoid";
    }
    return "?";
}

namespace {

// A terrain distance is looked for this far at most (cm): beyond it, a
// part's clearance is not needed (the lowest parts are always nearer).
constexpr double kTerrainSearch = 200.0;
constexpr double kTouching = kTouchingCm;
// How far beyond last frame's terrain clearance this frame's is looked for
// first (cm): more than any part moves in a frame at 30 frames a second (a
// swinging foot at full speed moves 2.3 cm).
constexpr double kCoherence = 5.0;

struct Part {
    std::string name;
    int frame = -1;
    int parent = -1;  // the parent link (a part index), -1 at the chain's root
    int leg = -1;     // the leg whose pad this is, -1 for other parts
    int chain = -1;   // the leg whose chain holds this link or pad, -1 for the body and others
    std::shared_ptr<Mesh> mesh;
    Bounds local;  // the mesh's box in its frame
    // Against the terrain a pad is its bounding cylinder (a pad is a disc:
    // the cylinder is its shape to a few millimetres, and FCL finds a
    // cylinder's distance to a dense terrain many times sooner than a
    // 558-triangle mesh's), placed by `shape_offset` in the pad's frame.
    std::shared_ptr<fcl::CollisionGeometryd> terrain_shape;
    fcl::Transform3d shape_offset = fcl::Transform3d::Identity();
};

// The link a frame belongs to: itself when it moves (a joint or free frame),
// else the nearest such frame above it.
int link_of(const Assembly& a, int frame) {
    while (frame > 0 && a.frames[std::size_t(frame)].kind == FrameKind::Static)
        frame = a.frames[std::size_t(frame)].parent;
    return frame;
}

fcl::Transform3d pose_of(const Mat4d& m) {
    fcl::Transform3d t = fcl::Transform3d::Identity();
    t.linear() = m.block<3, 3>(0, 0);
    t.translation() = m.block<3, 1>(0, 3);
    return t;
}

Bounds world_box(const Bounds& local, const Mat4d& m) {
    Bounds b;
    for (int c = 0; c < 8; ++c) {
        Vec3d p((c & 1) ? local.max.x() : local.min.x(), (c & 2) ? local.max.y() : local.min.y(),
                (c & 4) ? local.max.z() : local.min.z());
        b.extend(m.block<3, 3>(0, 0) * p + m.block<3, 1>(0, 3));
    }
    return b;
}

}  // namespace

struct RobotCollisions::Impl {
    std::vector<Part> parts;
    std::vector<std::string> names;
    std::vector<std::pair<int, int>> pairs;  // the non-adjacent pairs, a < b
    std::vector<std::vector<bool>> adjacent;
    collision::TerrainTiles terrain;
    // Per check, reused.
    std::vector<Bounds> boxes;
    std::vector<fcl::Transform3d> poses;
    std::vector<std::pair<double, std::size_t>> order;
    struct PairMemo {
        bool valid = false;
        Mat4d rel = Mat4d::Identity();
        double distance = 0;
    };
    std::vector<PairMemo> memo;                                     // by pair
    double last_terrain = std::numeric_limits<double>::infinity();  // last check's clearance
    std::vector<double> last_part;  // by part: what last check's terrain query gave

    explicit Impl(const World& world) : terrain(world) {}
};

RobotCollisions::RobotCollisions(const Assembly& assembly, const LegKinematics& kin,
                                 const World& world)
    : impl_(std::make_unique<Impl>(world)) {
    Impl& m = *impl_;
    AssemblySceneOptions options;
    // The lods' second level (torso_m, shoulder_m, upper_leg_m, lower_leg_m:
    // the shapes as drawn from 1-5 m away, within a few millimetres of the
    // detailed ones) and the other parts as modelled: the detailed torso made
    // each distance to a leg's root cost half a millisecond in FCL.
    options.lod_level = 1;
    const AssemblyScene scene = AssemblyScene::load(assembly, options);
    const Scene& sc = scene.scene();
    std::map<std::string, std::uint32_t> node_named;
    for (std::uint32_t n = 0; n < sc.nodes.size(); ++n) node_named.emplace(sc.nodes[n].name, n);

    // Each moving frame with geometry on it or on its static frames is a link.
    std::map<int, std::size_t> part_of_frame;
    std::vector<std::vector<Vec3d>> verts;
    std::vector<std::vector<std::array<int, 3>>> tris;
    for (std::size_t f = 0; f < assembly.frames.size(); ++f) {
        const AssemblyFrame& fr = assembly.frames[f];
        std::vector<std::uint32_t> hung;
        for (int p : fr.parts) {
            auto it = node_named.find(fr.name + ":" + assembly.parts[std::size_t(p)].name);
            if (it != node_named.end()) hung.push_back(it->second);
        }
        for (const LodSwitch& l : scene.lods())
            if (l.frame == int(f)) hung.push_back(l.node);
        if (hung.empty()) continue;
        const int link = link_of(assembly, int(f));
        auto [it, fresh] = part_of_frame.try_emplace(link, m.parts.size());
        if (fresh) {
            Part p;
            p.frame = link;
            p.name = assembly.frames[std::size_t(link)].name;
            m.parts.push_back(p);
            verts.emplace_back();
            tris.emplace_back();
        }
        const std::size_t pi = it->second;
        // The hung geometry in the link's own coordinates, from the rest posture.
        const Mat4d to_link = scene.world_transform(link).inverse();
        for (std::uint32_t node : hung)
            for_each_shown(sc, node, [&](const ShownNode& s) {
                const Node& c = sc.nodes[s.content];
                const Mat4d place = to_link * s.world;
                for (const Primitive& prim : c.primitives)
                    for_each_triangle(c, prim, place,
                                      [&](const Vec3d& a, const Vec3d& b, const Vec3d& d) {
                                          const int base = int(verts[pi].size());
                                          for (const Vec3d* v : {&a, &b, &d}) {
                                              verts[pi].push_back(*v);
                                              m.parts[pi].local.extend(*v);
                                          }
                                          tris[pi].push_back({base, base + 1, base + 2});
                                      });
            });
    }
    for (std::size_t pi = 0; pi < m.parts.size(); ++pi) {
        if (tris[pi].empty())
            throw Error("assembly part '" + m.parts[pi].name + "' has no triangles");
        m.parts[pi].mesh = collision::make_mesh(verts[pi], tris[pi]);
    }
    // Adjacency: a link and its parent link; a pad and the link holding its
    // ball joint (the pad hangs from the world, the ball joint from the leg).
    for (Part& p : m.parts) {
        int up = assembly.frames[std::size_t(p.frame)].parent;
        while (up > 0 && !part_of_frame.count(link_of(assembly, up)))
            up = assembly.frames[std::size_t(up)].parent;
        if (up > 0) p.parent = int(part_of_frame.at(link_of(assembly, up)));
    }
    for (int leg = 0; leg < LegKinematics::kLegs; ++leg) {
        auto pad = part_of_frame.find(link_of(assembly, kin.foot_frame(leg)));
        auto ball = part_of_frame.find(link_of(assembly, kin.ankle_frame(leg)));
        if (pad == part_of_frame.end()) continue;
        Part& p = m.parts[pad->second];
        p.leg = leg;
        // The cylinder about the box's thinnest axis, through its centre.
        const Vec3d size = p.local.max - p.local.min, centre = (p.local.max + p.local.min) / 2;
        int axis = 0;
        for (int k = 1; k < 3; ++k)
            if (size[k] < size[axis]) axis = k;
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        p.terrain_shape =
            std::make_shared<fcl::Cylinderd>(std::max(size[u], size[v]) / 2, size[axis]);
        p.shape_offset.translation() = centre;
        // FCL's cylinder stands along its own z.
        if (axis != 2) {
            Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
            r.col(2) = Vec3d::Unit(axis);
            r.col(0) = Vec3d::Unit(u);
            r.col(1) = Vec3d::Unit(v);
            p.shape_offset.linear() = r;
        }
        if (ball != part_of_frame.end()) m.parts[pad->second].parent = int(ball->second);
    }
    for (Part& p : m.parts) {
        for (int f = p.frame; f > 0 && p.chain < 0; f = assembly.frames[std::size_t(f)].parent)
            for (int leg = 0; leg < LegKinematics::kLegs; ++leg)
                if (f == kin.joint_frame(leg, 0) || f == kin.foot_frame(leg)) p.chain = leg;
        if (p.leg >= 0) p.chain = p.leg;
    }
    const std::size_t n = m.parts.size();
    m.adjacent.assign(n, std::vector<bool>(n, false));
    for (std::size_t i = 0; i < n; ++i) {
        m.names.push_back(m.parts[i].name);
        if (int up = m.parts[i].parent; up >= 0)
            m.adjacent[i][std::size_t(up)] = m.adjacent[std::size_t(up)][i] = true;
    }
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
            if (!m.adjacent[i][j]) m.pairs.emplace_back(int(i), int(j));
    m.boxes.resize(n);
    m.poses.resize(n);
    m.memo.resize(m.pairs.size());
    m.last_part.assign(n, std::numeric_limits<double>::infinity());
}

RobotCollisions::~RobotCollisions() = default;

const std::vector<std::string>& RobotCollisions::part_names() const { return impl_->names; }

std::string RobotCollisions::name(int part) const {
    return part == PartPair::kTerrain ? "terrain" : impl_->names.at(std::size_t(part));
}

int RobotCollisions::part_frame(int part) const { return impl_->parts.at(std::size_t(part)).frame; }

bool RobotCollisions::adjacent(int a, int b) const {
    return impl_->adjacent.at(std::size_t(a)).at(std::size_t(b));
}

namespace {

// Every part that is not a stance pad against the terrain, none farther than
// `search`: those nearest the terrain last frame first (then the lowest
// boxes), so that the best distance found early prunes the rest.
void terrain_pass(RobotCollisions::Impl& m, const std::array<bool, 6>& stance, double search,
                  CollisionFrame& out) {
    m.order.clear();
    for (std::size_t i = 0; i < m.parts.size(); ++i) {
        const Part& p = m.parts[i];
        if (p.leg >= 0 && stance[std::size_t(p.leg)]) continue;  // a stance sole is contact
        m.order.emplace_back(std::min(m.last_part[i], m.boxes[i].min.y() + kTerrainSearch), i);
    }
    std::sort(m.order.begin(), m.order.end());
    for (auto [key, i] : m.order) {
        (void)key;
        const double within = std::min(search, out.terrain_clearance_cm);
        // Parts in contact are all wanted, not only the nearest.
        const Part& part = m.parts[i];
        const double d =
            part.terrain_shape
                ? m.terrain.distance(*part.terrain_shape, m.poses[i] * part.shape_offset,
                                     m.boxes[i], std::max(within, 2 * kTouching))
                : m.terrain.distance(*part.mesh, m.poses[i], m.boxes[i],
                                     std::max(within, 2 * kTouching));
        m.last_part[i] = d;  // its distance, or a bound below it: an order, not a figure
        if (d <= kTouching) out.contacts.push_back({int(i), PartPair::kTerrain});
        if (d < within) out.terrain_clearance_cm = std::max(0.0, d);
    }
}

}  // namespace

int RobotCollisions::part_leg(int part) const { return impl_->parts.at(std::size_t(part)).chain; }

double RobotCollisions::limb_terrain_distance(const std::vector<Mat4d>& world, int leg,
                                              double within) {
    Impl& m = *impl_;
    double best = within;
    for (const Part& p : m.parts) {
        if (p.chain != leg || p.leg >= 0) continue;
        const Mat4d& w = world[std::size_t(p.frame)];
        best = std::min(best, m.terrain.distance(*p.mesh, pose_of(w), world_box(p.local, w), best));
    }
    return best;
}

double RobotCollisions::pad_terrain_distance(const std::vector<Mat4d>& world, int leg,
                                             double within) {
    Impl& m = *impl_;
    for (const Part& p : m.parts) {
        if (p.leg != leg) continue;
        const Mat4d& w = world[std::size_t(p.frame)];
        return m.terrain.distance(*p.terrain_shape, pose_of(w) * p.shape_offset,
                                  world_box(p.local, w), within);
    }
    return within;
}

void RobotCollisions::check(const std::vector<Mat4d>& world, const std::array<bool, 6>& stance,
                            CollisionFrame& out) {
    Impl& m = *impl_;
    out = CollisionFrame{};
    const std::size_t n = m.parts.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Mat4d& w = world[std::size_t(m.parts[i].frame)];
        m.poses[i] = pose_of(w);
        m.boxes[i] = world_box(m.parts[i].local, w);
    }
    // Against the terrain, first within a little more than last frame's
    // clearance (the parts move a few centimetres a frame); where nothing is
    // found so near, once more as far as kTerrainSearch.
    const double guess = std::min(kTerrainSearch, m.last_terrain + kCoherence);
    terrain_pass(m, stance, guess, out);
    if (!(out.terrain_clearance_cm < guess) && guess < kTerrainSearch) {
        out.contacts.clear();
        terrain_pass(m, stance, kTerrainSearch, out);
    }
    m.last_terrain = out.terrain_clearance_cm;
    // Between the parts: the pairs whose boxes are nearest first. A heap,
    // not a sort: the walk stops at the first pair whose boxes are farther
    // apart than the nearest distance found, a few pairs in, and the pairs
    // come off it in the order a sort would give (by bound, then index).
    m.order.clear();
    for (std::size_t k = 0; k < m.pairs.size(); ++k) {
        auto [a, b] = m.pairs[k];
        m.order.emplace_back(m.boxes[std::size_t(a)].distance(m.boxes[std::size_t(b)]), k);
    }
    const std::greater<> nearest_on_top;
    std::make_heap(m.order.begin(), m.order.end(), nearest_on_top);
    for (auto end = m.order.end(); end != m.order.begin(); --end) {
        std::pop_heap(m.order.begin(), end, nearest_on_top);
        const auto [lower, k] = *(end - 1);
        if (lower > out.self_clearance_cm) break;
        auto [a, b] = m.pairs[k];
        // A pair whose relative pose has not changed (the boom on the lid,
        // a leg whose joints held) keeps last frame's distance.
        Impl::PairMemo& memo = m.memo[k];
        const Mat4d rel = world[std::size_t(m.parts[std::size_t(a)].frame)].inverse() *
                          world[std::size_t(m.parts[std::size_t(b)].frame)];
        double d;
        if (memo.valid && (memo.rel - rel).cwiseAbs().maxCoeff() < 1e-12 &&
            (memo.distance < out.self_clearance_cm || memo.distance <= kTouching)) {
            d = memo.distance;
        } else {
            d = collision::mesh_distance(*m.parts[std::size_t(a)].mesh, m.poses[std::size_t(a)],
                                         *m.parts[std::size_t(b)].mesh, m.poses[std::size_t(b)],
                                         out.self_clearance_cm);
            // Only a distance below the bound it was asked within is exact.
            memo.valid = d < out.self_clearance_cm;
            memo.rel = rel;
            memo.distance = d;
        }
        if (d <= kTouching) out.contacts.push_back({a, b});
        out.self_clearance_cm = std::min(out.self_clearance_cm, d);
    }
    std::sort(out.contacts.begin(), out.contacts.end());
}

}  // namespace gdl::sim
