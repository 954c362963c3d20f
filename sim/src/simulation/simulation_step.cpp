// One frame of the simulation, stage by stage: plan a step (between steps
// only), move the body along it, move the swinging feet and set them down,
// follow the ground with the body, solve the legs, record the frame.
#include "simulation/simulation_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace gdl::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kClearance = 4.0;   // cm a high swing keeps above the terrain ahead
constexpr double kPathSamples = 16;  // terrain probes along a swing path
constexpr double kHighLift = 0.25;   // share of a high swing spent lifting (and lowering)
constexpr double kDescentSpeed =
    40.0;  // cm/s: a foot still in the air after its arc keeps going down
constexpr double kMaxOvershoot = 30.0;  // cm below the planned foothold: the ground is not there
constexpr double kAttitudeTime = 0.3;   // s, the body's time constant following the ground
const PadGeometry kPad;

double approach(double v, double target, double step) {
    return v < target ? std::min(target, v + step) : std::max(target, v - step);
}

double smooth(double u) {
    u = std::clamp(u, 0.0, 1.0);
    return u * u * (3 - 2 * u);
}

std::string cm(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return b;
}

// The ground under (x, z), or, should a query on a mesh edge slip through,
// under a point a millimetre aside: "no terrain" must mean the world ends,
// not a crack between two triangles. (EmbreeTerrain's scene is watertight
// now; this costs one query where there is ground, and keeps the walker
// safe over a TerrainQuery of another make.)
// Below `below` (cm): the ground a walker sees is under its body, not the
// top of an overhang it stands beneath.
std::optional<SegmentHit> ground_at(const World& world, double x, double z, double below) {
    if (auto g = world.ground_below(x, z, kTerrainMask, below)) return g;
    for (auto [dx, dz] : {std::pair{0.1, 0.07}, std::pair{-0.07, 0.1}, std::pair{-0.1, -0.07},
                          std::pair{0.07, -0.1}})
        if (auto g = world.ground_below(x + dx, z + dz, kTerrainMask, below)) return g;
    return std::nullopt;
}

std::optional<SegmentHit> ground_at(const Simulation::State& s, double x, double z) {
    return ground_at(*s.world, x, z, s.body_y);
}

GaitView make_view(const Simulation::State& s) {
    GaitView v;
    v.body = s.body;
    for (std::size_t l = 0; l < 6; ++l) {
        v.feet[l] = s.feet[l].sole;
        v.contact[l] = s.feet[l].contact;
    }
    v.neutral = s.neutral;
    v.foothold_offset = s.foothold_offset;
    v.command = s.command;
    return v;
}

// The 1994 arc (walk.C's move_tripod_group: a sine lift capped at
// MAX_FOOT_LIFT, on a line between the lift-off and landing heights) or,
// where the terrain ahead rises above it, lift, carry over, and lower.
Vec3d swing_point(const Swing& w, double s, bool* horizontal_done = nullptr) {
    s = std::clamp(s, 0.0, 1.0);
    double h, y;
    if (!w.high) {
        h = s;
        y = w.start.y() + (w.goal_y - w.start.y()) * s +
            std::min(kMaxFootLift, w.travel / 2 * std::sin(kPi * s));
    } else if (s < kHighLift) {
        h = 0;
        y = w.start.y() + (w.top_y - w.start.y()) * smooth(s / kHighLift);
    } else if (s <= 1 - kHighLift) {
        h = smooth((s - kHighLift) / (1 - 2 * kHighLift));
        y = w.top_y;
    } else {
        h = 1;
        y = w.top_y + (w.goal_y - w.top_y) * smooth((s - (1 - kHighLift)) / kHighLift);
    }
    if (horizontal_done) *horizontal_done = h >= 1;
    return Vec3d(w.start.x() + (w.goal_x - w.start.x()) * h, y,
                 w.start.z() + (w.goal_z - w.start.z()) * h);
}

// The pad's normal at progress u of the swing: turned from its lift-off tilt
// to its landing's (walk.C levelled it at once; a levelled pad's rim would
// cut into the slope it leaves or lands on).
Vec3d swing_normal(const Swing& w, double u) {
    const Vec3d land = w.landing ? w.landing->normal : Vec3d::UnitY();
    const double turned = smooth(u);
    return ((1 - turned) * w.start_normal + turned * land).normalized();
}

// The distance (up to `within`) from the terrain to `leg`'s pad with its
// sole's centre at `sole`, facing `normal`.
double pad_clearance(const Simulation::State& s, int leg, Posture& posture,
                     std::vector<Mat4d>& world, const Vec3d& sole, const Vec3d& normal,
                     double within) {
    const int foot = s.kin->foot_frame(leg);
    s.kin->place_foot(world, posture, leg, sole + kPad.ankle_height * normal, normal,
                      s.body.heading_deg);
    world[std::size_t(foot)] = world[std::size_t(s.assembly.frames[std::size_t(foot)].parent)] *
                               local_transform(s.assembly, posture, foot);
    return s.collisions->pad_terrain_distance(world, leg, within);
}

// The least lift (cm, to a twentieth of a millimetre) up to `most` at which
// `clear_at(lift)` holds: 0 where the pad is clear or only touches (reaches
// in no deeper than that), nothing where it is not clear even at `most`.
// Most pads only touch: two queries; a pad reaching in brackets its lift
// from half a centimetre up, then bisects.
template <class Clear>
std::optional<double> least_lift(Clear&& clear_at, double most) {
    constexpr double kResolution = 0.005;
    if (clear_at(0.0) || clear_at(kResolution)) return 0.0;
    double low = kResolution, high = std::min(0.5, most);
    while (!clear_at(high)) {
        if (high >= most) return std::nullopt;
        low = high;
        high = std::min(4 * high, most);
    }
    while (high - low > kResolution) {
        const double mid = (low + high) / 2;
        (clear_at(mid) ? high : low) = mid;
    }
    return high;
}

// --collisions avoid: the placement's pad rests on its samples of the
// terrain, and an edge or a point between them may still reach into the pad
// (up to a few millimetres a degree of tilt across a step's corner). The
// landing is raised along the vertical onto the terrain as the pad's own
// shape meets it: the least lift, to a twentieth of a millimetre, at which
// FCL finds the pad clear; the descent onto it then touches nothing.
void settle_landing(const Simulation::State& s, int leg, Posture& posture,
                    std::vector<Mat4d>& world, PadContact& landing) {
    // No higher than the top of the terrain under the pad and a little.
    const double top = terrain_top(*s.world, landing.sole_center.x(), landing.sole_center.z(),
                                   kPad.radius + 1, s.body_y);
    const double kMaxRaise =
        std::max(kMaxFootLift, (std::isnan(top) ? 0.0 : top - landing.sole_center.y()) + 2);
    auto clear_at = [&](double raise) {
        return pad_clearance(s, leg, posture, world, landing.sole_center + Vec3d(0, raise, 0),
                             landing.normal, 1.0) > kTouchingCm;
    };
    if (const std::optional<double> lift = least_lift(clear_at, kMaxRaise))
        landing.sole_center.y() += *lift;
}

// --collisions avoid: the pad itself (its collision shape, not only the
// terrain probes under its sole) along the swing, at 16 points between
// lift-off and landing, keeps 1 cm from the terrain: where it would not, the
// swing lifts first, carries higher (in steps of 4 cm, up to MAX_FOOT_LIFT
// more), and lowers. The landing is settled first.
void clear_swing_of_terrain(const Simulation::State& s, int leg, Swing& w) {
    constexpr double kMargin = 1.0;
    Posture posture = s.posture;
    std::vector<Mat4d> world = s.world_tf;
    if (w.landing) {
        settle_landing(s, leg, posture, world, *w.landing);
        w.goal_y = w.landing->sole_center.y();
    }
    auto clear = [&]() {
        for (int j = 2; j + 2 <= int(kPathSamples); ++j) {
            const double u = j / kPathSamples;
            if (pad_clearance(s, leg, posture, world, swing_point(w, u), swing_normal(w, u),
                              kMargin) < kMargin)
                return false;
        }
        return true;
    };
    for (double raise = 0; raise <= kMaxFootLift && !clear(); raise += 4) {
        w.high = true;
        w.top_y =
            std::max(w.top_y, std::max(w.start.y(), w.goal_y) + kClearance) + (raise > 0 ? 4 : 0);
    }
}

// A high swing carries no higher than the leg can reach: the ball joint at
// every point of the carry within the leg's joint limits, with the body where
// it will be then along the step (its height and attitude as they are now).
// Where the carry asked for is out of reach, it is lowered to the highest
// height that is not, to a millimetre; the leg then travels there instead of
// holding its last angles below it.
void fit_carry_to_reach(const Simulation::State& s, int leg, Swing& w) {
    if (!w.high) return;
    constexpr int kSamples = 8;
    const PlanarPose &a = s.body, &b = s.plan.body_goal;
    Posture posture = s.posture;
    std::array<std::vector<Mat4d>, kSamples + 1> world;
    std::array<double, kSamples + 1> at{};
    for (int j = 0; j <= kSamples; ++j) {
        // The carry's horizontal travel, from its start to its end.
        const double u = kHighLift + (1 - 2 * kHighLift) * j / kSamples;
        at[std::size_t(j)] = u;
        s.kin->set_body_pose(posture, Vec3d(a.x + (b.x - a.x) * u, s.body_y, a.z + (b.z - a.z) * u),
                             a.heading_deg + (b.heading_deg - a.heading_deg) * u, s.pitch, s.roll);
        world[std::size_t(j)] = world_transforms(s.assembly, posture);
    }
    auto reachable = [&](double top) {
        Swing trial = w;
        trial.top_y = top;
        for (int j = 0; j <= kSamples; ++j) {
            const double u = at[std::size_t(j)];
            const Vec3d ankle = swing_point(trial, u) + kPad.ankle_height * swing_normal(trial, u);
            if (!s.kin->solve_limited(world[std::size_t(j)], leg, ankle).ok()) return false;
        }
        return true;
    };
    if (reachable(w.top_y)) return;
    double low = std::max(w.start.y(), w.goal_y), high = w.top_y;
    if (!reachable(low)) return;  // out of reach at any height: the swing as it was
    while (high - low > 0.1) {
        const double mid = (low + high) / 2;
        (reachable(mid) ? low : high) = mid;
    }
    w.top_y = low;
}

void start_swing(Simulation::State& s, int leg, double gx, double gz) {
    Swing& w = s.swing[std::size_t(leg)];
    FootState& f = s.feet[std::size_t(leg)];
    w = Swing{};
    w.start = f.sole;
    w.start_normal = f.normal;
    w.goal_x = gx, w.goal_z = gz;
    // Aim at where the placement sets the pad at the goal, as it will lie at
    // the step's end (the body's heading then): the swing comes down along
    // walk.C's sine onto it. The probe starts at the highest terrain under
    // the pad, so that every segment starts above the ground.
    double top = terrain_top(*s.world, gx, gz, kPad.radius, s.body_y);
    if (!std::isnan(top)) {
        FootProbe probe{Vec3d(gx, top, gz), -s.plan.body_goal.heading_deg, true, false};
        w.landing = s.placement->place(s.world->query(), probe);
    }
    if (w.landing) {
        w.goal_y = w.landing->sole_center.y();
    } else {
        // Nothing the placement can fit here: aim at the ground under the
        // pad's centre, and let the placement find the ground on the way down.
        auto centre = ground_at(s, gx, gz);
        w.goal_y = centre ? centre->point.y() : top;
    }
    w.travel = std::hypot(gx - w.start.x(), gz - w.start.z());
    w.last_y = w.start.y();
    // Query the world along the path: where the terrain (under the whole
    // pad, a little beyond its rim) rises above the arc, swing high.
    double carry = std::max(w.start.y(), w.goal_y) + kClearance;
    for (int j = 1; j < int(kPathSamples); ++j) {
        double u = j / kPathSamples;
        Vec3d p = swing_point(w, u);
        double ground =
            terrain_top(*s.world, w.start.x() + (gx - w.start.x()) * u,
                        w.start.z() + (gz - w.start.z()) * u, kPad.radius + 2, s.body_y);
        if (std::isnan(ground)) continue;
        // The clearance asked for grows from nothing at lift-off and landing.
        if (ground + kClearance * std::sin(kPi * u) > p.y()) w.high = true;
        carry = std::max(carry, ground + kClearance);
    }
    w.top_y = carry;
    if (s.collision_mode == CollisionMode::Avoid) clear_swing_of_terrain(s, leg, w);
    fit_carry_to_reach(s, leg, w);
    f.contact = false;
    f.swinging = true;
    f.moving_down = false;
}

// How far the terrain under a pad at (x, z) departs from its own best plane
// (cm): small on flat ground, slopes and hills; large across a step's edge,
// where a pad would rest on the corner. Infinite where part of it has no
// terrain.
double foothold_roughness(const World& world, double x, double z, double below) {
    std::vector<Vec3d> pts;
    pts.reserve(17);
    auto probe = [&](double px, double pz) {
        if (auto h = ground_at(world, px, pz, below)) pts.push_back(h->point);
    };
    probe(x, z);
    for (int i = 0; i < 8; ++i) {
        double a = i * kPi / 4;
        probe(x + kPad.radius / 2 * std::cos(a + kPi / 8),
              z + kPad.radius / 2 * std::sin(a + kPi / 8));
        probe(x + kPad.radius * std::cos(a), z + kPad.radius * std::sin(a));
    }
    if (pts.size() < 17) return std::numeric_limits<double>::infinity();
    double a, b, c;
    if (!fit_ground_plane(pts, a, b, c)) return std::numeric_limits<double>::infinity();
    double worst = 0;
    for (const Vec3d& p : pts)
        worst = std::max(worst, std::abs(p.y() - (a * p.x() + b * p.z() + c)));
    return worst;
}

// Whether `leg` can stand on the ground at (x, z) through its coming
// stance: its ball joint within reach and the joints' limits with the body
// at both ends of that stance, as the plane of the footholds will carry it.
// The stance is centred where the gait planned the foothold, at the leg's
// rest place: it starts with the body at the step's goal and ends as far
// past that middle. `plane` is the footholds' ground plane (y = a x + b z + c).
bool holds_through_stance(const Simulation::State& s, int leg, double x, double z,
                          const std::array<double, 3>& plane) {
    auto ground = ground_at(s, x, z);
    if (!ground) return false;
    const std::size_t l = std::size_t(leg);
    const PlanarPose& start = s.plan.body_goal;
    // The body in the middle of the stance: the planned foothold less the
    // leg's rest offset at the goal's heading.
    const auto planned = s.plan.foot_goal[l];
    const auto offset = to_world(PlanarPose{0, 0, start.heading_deg}, s.neutral[l]);
    const PlanarPose mid{planned[0] - offset[0], planned[1] - offset[1], start.heading_deg};
    // Margins: a fifth of the stance beyond either end, and the body's pitch
    // and roll 5 degrees either way, since its height and attitude then are
    // the plane's estimate from the footholds known now.
    constexpr double kMargin = 1.2, kTilt = 5.0;
    const PlanarPose first{mid.x + kMargin * (start.x - mid.x), mid.z + kMargin * (start.z - mid.z),
                           start.heading_deg};
    const PlanarPose end{mid.x - kMargin * (start.x - mid.x), mid.z - kMargin * (start.z - mid.z),
                         start.heading_deg};
    const auto [a, b, c] = plane;
    const Vec3d up = Vec3d(-a, 1, -b).normalized();
    const Vec3d ankle = ground->point + kPad.ankle_height * Vec3d::UnitY();
    Posture posture = s.posture;
    for (const PlanarPose& body : {first, end}) {
        double roll, pitch;
        attitude_from_normal(up, body.heading_deg, roll, pitch);
        const double y = a * body.x + b * body.z + c + kRobotHeight;
        for (auto [dp, dr] : {std::pair{0.0, 0.0}, std::pair{kTilt, 0.0}, std::pair{-kTilt, 0.0},
                              std::pair{0.0, kTilt}, std::pair{0.0, -kTilt}}) {
            s.kin->set_body_pose(posture, Vec3d(body.x, y, body.z), body.heading_deg, pitch + dp,
                                 roll + dr);
            if (!s.kin->solve_limited(world_transforms(s.assembly, posture), leg, ankle).ok())
                return false;
        }
    }
    return true;
}

// The gait's foothold, or the nearest one around it (up to a pad radius and
// a bit, along the swing and across it) whose terrain is close to a plane,
// that keeps clear of the other pads (`pads`: their centres, standing or
// planned), and that the leg can hold through its stance: a pad does not
// land astride a step's edge, on another pad, nor where the moved foothold
// would stretch the leg past its reach. Returns whether it moved.
bool choose_foothold(const Simulation::State& s, int leg, const Vec3d& from, double& gx, double& gz,
                     const std::array<double, 3>& plane,
                     const std::vector<std::array<double, 2>>& pads) {
    constexpr double kFlatEnough = 1.5;  // cm from the pad's plane
    // Two pads' centres at least this far apart (cm): their rims 2 cm apart.
    const double spacing = 2 * kPad.radius + 2;
    auto clear = [&](double x, double z) {
        for (const auto& p : pads)
            if (std::hypot(x - p[0], z - p[1]) < spacing) return false;
        return true;
    };
    const World& world = *s.world;
    const double heading_deg = s.body.heading_deg;
    const bool planned_clear = clear(gx, gz);
    double best = planned_clear ? foothold_roughness(world, gx, gz, s.body_y)
                                : std::numeric_limits<double>::infinity();
    // A flat foothold the leg cannot hold (the top of a pillar, the floor
    // far below a ledge) is no foothold.
    if (best <= kFlatEnough && holds_through_stance(s, leg, gx, gz, plane)) return false;
    if (best <= kFlatEnough) best = std::numeric_limits<double>::infinity();
    double dx = gx - from.x(), dz = gz - from.z(), len = std::hypot(dx, dz);
    if (len < 1) dx = std::cos(heading_deg * kDeg), dz = std::sin(heading_deg * kDeg), len = 1;
    dx /= len, dz /= len;
    double bx = gx, bz = gz;
    // Rings of candidates, nearest first; on each, beyond the goal (a moved
    // foothold then shortens the coming stance rather than lengthening it
    // past the leg's limits), short of it, then to either side. Out to a pad
    // diameter and a bit: a ledge or a wall up to that thick is stepped over
    // or onto, not straddled.
    for (double step = 4; step <= 2 * kPad.radius + 8; step += 4) {
        for (auto [along, across] :
             {std::pair{1.0, 0.0}, std::pair{-1.0, 0.0}, std::pair{0.0, -1.0}, std::pair{0.0, 1.0},
              std::pair{-0.7071, -0.7071}, std::pair{-0.7071, 0.7071}, std::pair{0.7071, -0.7071},
              std::pair{0.7071, 0.7071}}) {
            double x = gx + step * (along * dx - across * dz),
                   z = gz + step * (along * dz + across * dx);
            if (!clear(x, z)) continue;
            double r = foothold_roughness(world, x, z, s.body_y);
            if (r < best && holds_through_stance(s, leg, x, z, plane)) best = r, bx = x, bz = z;
        }
        if (best <= kFlatEnough) break;
    }
    bool moved = bx != gx || bz != gz;
    gx = bx, gz = bz;
    return moved;
}

void touch_down(Simulation::State& s, int leg, const PadContact& c, double early_contact_cm) {
    FootState& f = s.feet[std::size_t(leg)];
    f.sole = c.sole_center;
    f.normal = c.normal;
    f.in_water = c.in_water;
    f.contact = true;
    f.swinging = false;
    f.moving_down = false;
    s.target_sole[std::size_t(leg)] = c.sole_center;
    s.target_normal[std::size_t(leg)] = c.normal;
    s.foot_heading[std::size_t(leg)] = s.body.heading_deg;
    auto g = ground_at(s, c.sole_center.x(), c.sole_center.z());
    f.ground_y = g ? g->point.y() : std::numeric_limits<double>::quiet_NaN();
    ++s.counters.touchdowns;
    if (c.in_water) ++s.counters.water_touchdowns;
    Touchdown td;
    td.t = s.t;
    td.leg = leg;
    td.pad = c;
    td.early_contact_cm = early_contact_cm;
    if (early_contact_cm > 0) ++s.counters.early_contacts;
    if (s.settings.ground_truth) td.truth = measure_pad(s.world->query(), c, kPad);
    s.touchdowns.push_back(std::move(td));
}

}  // namespace

void stop(Simulation::State& s, std::string why) {
    s.stopped = true;
    s.stop_reason = std::move(why);
    s.in_step = false;
    s.body_speed = 0;
}

void begin_frame_step(Simulation::State& s) {
    if (s.next_gait) s.gait = std::move(s.next_gait);  // between steps: every foot is down
    std::optional<StepPlan> plan = s.gait->plan(make_view(s));
    if (!plan) return;
    // Where the ground ends under a planned foothold, the step is not taken.
    for (int leg : plan->legs) {
        auto [gx, gz] = plan->foot_goal[std::size_t(leg)];
        if (!ground_at(s, gx, gz)) {
            stop(s, "no terrain under leg " + std::to_string(leg + 1) + "'s planned foothold at (" +
                        cm(gx) + ", " + cm(gz) + ") cm: the step was not taken");
            return;
        }
    }
    s.plan = *plan;
    s.in_step = true;
    s.step_start = s.body;
    double dx = plan->body_goal.x - s.body.x, dz = plan->body_goal.z - s.body.z;
    s.path_length = std::hypot(dx, dz) +
                    kFootRadius * std::abs(plan->body_goal.heading_deg - s.body.heading_deg) * kDeg;
    s.path_done = 0;
    s.step_time = 0;
    // The ground plane the body will follow: the standing soles and the
    // planned footholds (for a moved foothold's reach).
    std::vector<Vec3d> footholds;
    for (int leg = 0; leg < 6; ++leg) {
        auto swings = std::find(plan->legs.begin(), plan->legs.end(), leg) != plan->legs.end();
        auto [gx, gz] = plan->foot_goal[std::size_t(leg)];
        auto g = swings ? ground_at(s, gx, gz) : std::nullopt;
        footholds.push_back(g ? g->point : s.feet[std::size_t(leg)].sole);
    }
    std::array<double, 3> plane{0, 0, s.body_y - kRobotHeight};
    fit_ground_plane(footholds, plane[0], plane[1], plane[2]);
    // The pads a foothold keeps clear of: those that stand through this
    // step, and the footholds already chosen for it.
    std::vector<std::array<double, 2>> pads;
    for (int leg = 0; leg < 6; ++leg)
        if (std::find(plan->legs.begin(), plan->legs.end(), leg) == plan->legs.end())
            pads.push_back({s.feet[std::size_t(leg)].sole.x(), s.feet[std::size_t(leg)].sole.z()});
    std::vector<int> moving;
    for (int leg : plan->legs) {
        auto [gx, gz] = plan->foot_goal[std::size_t(leg)];
        const Vec3d& f = s.feet[std::size_t(leg)].sole;
        if (std::hypot(gx - f.x(), gz - f.z()) < 0.5) {  // already there: stays down
            pads.push_back({f.x(), f.z()});
            continue;
        }
        const auto planned = plan->foot_goal[std::size_t(leg)];
        if (choose_foothold(s, leg, f, gx, gz, plane, pads)) ++s.counters.footholds_moved;
        pads.push_back({gx, gz});
        s.foothold_offset[std::size_t(leg)] = {gx - planned[0], gz - planned[1]};
        s.plan.foot_goal[std::size_t(leg)] = {gx, gz};
        start_swing(s, leg, gx, gz);
        moving.push_back(leg);
    }
    s.plan.legs = moving;
}

void advance_body(Simulation::State& s, double dt) {
    const double accel = kMaxAcceleration * dt;
    if (!s.in_step) {
        s.body_speed = approach(s.body_speed, 0, accel);
        return;
    }
    double remaining = s.path_length - s.path_done;
    double target = s.plan.speed_cm_s;
    if (s.plan.ends_at_rest) target = std::min(target, std::sqrt(2 * kMaxAcceleration * remaining));
    if (remaining <= 0) target = 0;  // waiting for a foot to find the ground
    s.body_speed = approach(s.body_speed, target, accel);
    // The last frame of a step may carry the body a little past its goal:
    // walk.C's body did not pause between steps, and the next step starts
    // from where it is. Past the goal it waits for the feet.
    if (remaining > 0) s.path_done += s.body_speed * dt;
    // A step of a whole number of frames ends on its last one, not a
    // rounding error short of it (which would hold the feet a frame over
    // their landing). The path's length is a difference of world positions,
    // so its rounding grows with their distance from the origin: 2e-8 cm
    // for terrain in UTM coordinates, 500 km out.
    const PlanarPose &a = s.step_start, &b = s.plan.body_goal;
    const double far = std::abs(a.x) + std::abs(a.z) + std::abs(b.x) + std::abs(b.z);
    const double rounding = 8 * std::numeric_limits<double>::epsilon() * far;
    if (s.path_length - s.path_done <= std::max(1e-9 * std::max(1.0, s.path_length), rounding))
        s.path_done = std::max(s.path_done, s.path_length);
    if (s.plan.ends_at_rest) s.path_done = std::min(s.path_done, s.path_length);
    s.step_time += dt;
    double u = s.path_length > 1e-9 ? s.path_done / s.path_length : 1.0;
    s.body.x = a.x + (b.x - a.x) * u;
    s.body.z = a.z + (b.z - a.z) * u;
    s.body.heading_deg = a.heading_deg + (b.heading_deg - a.heading_deg) * u;
}

void advance_swings(Simulation::State& s, double dt) {
    if (!s.in_step) return;
    double u_body = s.path_length > 1e-9 ? s.path_done / s.path_length : 1.0;
    double u_time = s.plan.min_duration_s > 0 ? s.step_time / s.plan.min_duration_s : 1.0;
    // The feet keep pace with the body (walk.C's distance to go), but take
    // at least the step's minimum time when the body hardly moves.
    double u = s.path_length > 1.0 ? std::min(u_body, u_time) : u_time;
    u = std::min(u, 1.0);
    bool all_down = true;
    for (int leg : s.plan.legs) {
        FootState& f = s.feet[std::size_t(leg)];
        if (f.contact) continue;
        Swing& w = s.swing[std::size_t(leg)];
        if (w.landing && u >= 1) {
            // walk.C's end of the step: the foot is at its goal, the pad as
            // the placement sets it there.
            touch_down(s, leg, *w.landing, w.early_contact_cm);
            continue;
        }
        Vec3d p = swing_point(w, u);
        if (u >= 1 && p.y() >= w.last_y - 1e-9)
            p.y() = w.last_y - kDescentSpeed * dt;  // keep going down
        f.moving_down = p.y() < w.last_y - 1e-9;
        w.last_y = p.y();
        f.sole = p;
        f.normal = swing_normal(w, u);
        s.target_sole[std::size_t(leg)] = p;
        s.target_normal[std::size_t(leg)] = f.normal;
        auto g = ground_at(s, p.x(), p.z());
        f.ground_y = g ? g->point.y() : std::numeric_limits<double>::quiet_NaN();
        f.in_water = false;
        if (auto wsurf = s.world->ground_below(p.x(), p.z(), kWaterMask))
            f.in_water = wsurf->point.y() > p.y();
        if (f.moving_down) {
            // The thesis' two flags: only a descending foot not in contact
            // casts. Its first contact is reported (the thesis set the foot
            // down there); the foot goes on along its swing.
            FootProbe probe{p, -s.body.heading_deg, true, false, w.landing.has_value()};
            std::optional<PadContact> c =
                s.placement->place(s.world->query(), probe, &s.cast[std::size_t(leg)]);
            if (c && c->contact) {
                if (!w.landing) {
                    touch_down(s, leg, *c, 0);
                } else if (w.early_contact_cm <= 0) {
                    w.early_contact_cm = std::max(p.y() - w.goal_y, 1e-6);
                }
            }
        }
        if (!f.contact) {
            all_down = false;
            if (u >= 1 && p.y() < w.goal_y - kMaxOvershoot) {
                stop(s, "leg " + std::to_string(leg + 1) + " found no ground within " +
                            cm(kMaxOvershoot) + " cm below its foothold at (" + cm(w.goal_x) +
                            ", " + cm(w.goal_z) + ") cm");
                return;
            }
        }
    }
    if (u >= 1 && u_body >= 1 && all_down) {
        s.in_step = false;
        ++s.counters.steps;
    }
}

void settle_body(Simulation::State& s, double dt, bool immediate) {
    // The ground under the feet: where a foot stands, its sole; where it
    // swings, the foothold it is going to. The body so rises and tilts onto a
    // ledge as its feet plan to, not only once they are up, and no lifted
    // foot makes it drop.
    std::vector<Vec3d> standing;
    for (std::size_t l = 0; l < 6; ++l) {
        const FootState& f = s.feet[l];
        if (f.contact)
            standing.push_back(f.sole);
        else if (f.swinging)
            standing.push_back(Vec3d(s.swing[l].goal_x, s.swing[l].goal_y, s.swing[l].goal_z));
    }
    double a, b, c;
    if (!fit_ground_plane(standing, a, b, c)) return;  // hold the last attitude
    double target_y = a * s.body.x + b * s.body.z + c + kRobotHeight;
    Vec3d up = Vec3d(-a, 1, -b).normalized();
    double roll, pitch;
    attitude_from_normal(up, s.body.heading_deg, roll, pitch);
    double k = immediate ? 1.0 : 1.0 - std::exp(-dt / kAttitudeTime);
    s.body_y += k * (target_y - s.body_y);
    s.roll += k * (roll - s.roll);
    s.pitch += k * (pitch - s.pitch);
}

void solve_legs(Simulation::State& s) {
    const LegKinematics& kin = *s.kin;
    kin.set_body_pose(s.posture, Vec3d(s.body.x, s.body_y, s.body.z), s.body.heading_deg, s.pitch,
                      s.roll);
    s.world_tf = world_transforms(s.assembly, s.posture);
    for (int leg = 0; leg < 6; ++leg) {
        FootState& f = s.feet[std::size_t(leg)];
        Vec3d ankle =
            s.target_sole[std::size_t(leg)] + kPad.ankle_height * s.target_normal[std::size_t(leg)];
        LegSolution sol = kin.solve_limited(s.world_tf, leg, ankle);
        f.ik_failed = !sol.ok();
        if (sol.ok())
            s.angles[std::size_t(leg)] = sol.angles;
        else
            ++s.counters.ik_failures;  // never clamped: the leg holds its last angles
        kin.set_angles(s.posture, leg, s.angles[std::size_t(leg)]);
    }
    s.world_tf = world_transforms(s.assembly, s.posture);
    for (int leg = 0; leg < 6; ++leg) {
        FootState& f = s.feet[std::size_t(leg)];
        const Vec3d ankle = s.world_tf[std::size_t(kin.ankle_frame(leg))].block<3, 1>(0, 3);
        const Vec3d knee = s.world_tf[std::size_t(kin.joint_frame(leg, 2))].block<3, 1>(0, 3);
        const Vec3d axis = (knee - ankle).normalized();
        // The pad tilts with the leg once the ball joint is at its limit
        // (thesis Figure 10); the gait is told when that begins.
        Vec3d n = limit_tilt(s.target_normal[std::size_t(leg)], axis, kin.ball_joint_limit(leg));
        bool limited = (n - s.target_normal[std::size_t(leg)]).norm() > 1e-9;
        f.normal = n;
        f.sole = ankle - kPad.ankle_height * n;
        if (limited && f.contact && !f.ball_joint_limited) {
            ++s.counters.ball_joint_limits;
            if (s.looking_ahead)
                s.limits_seen.emplace_back(leg, f.sole);
            else
                s.gait->ball_joint_limited(leg, f.sole);
        }
        f.ball_joint_limited = limited;
        double heading = f.contact ? s.foot_heading[std::size_t(leg)] : s.body.heading_deg;
        kin.place_foot(s.world_tf, s.posture, leg, ankle, n, heading);
    }
}

// --collisions avoid: a pad coming down onto its foothold stops where its
// shape first meets the terrain, and stands there (walk.C's foot stopped at
// its first contact too). Its landing was settled onto the terrain with the
// tilt the placement gave; where the ball joint's limit tilts the pad
// otherwise (a leg reaching down a steep slope), its rim meets the ground
// first. The pad is raised back to the height where it touches, to a
// twentieth of a millimetre, and its leg solved for that.
void land_on_contact(Simulation::State& s) {
    constexpr double kNear = 6.0;  // cm from its foothold, across and above: the landing
    constexpr double kStepBack = 6.0;
    bool posed = false;
    for (int leg : s.plan.legs) {
        FootState& f = s.feet[std::size_t(leg)];
        const Swing& w = s.swing[std::size_t(leg)];
        if (f.contact || !f.swinging || !f.moving_down) continue;
        // Over its foothold, and near the landing found for it (without one,
        // the foot comes down until the placement finds the ground).
        if (std::hypot(f.sole.x() - w.goal_x, f.sole.z() - w.goal_z) > kNear ||
            (w.landing && f.sole.y() - w.goal_y > kNear))
            continue;
        // solve_legs placed the pads in the posture, after its transforms.
        if (!posed) s.world_tf = world_transforms(s.assembly, s.posture), posed = true;
        if (s.collisions->pad_terrain_distance(s.world_tf, leg, 1.0) > kTouchingCm) continue;
        Posture posture = s.posture;
        std::vector<Mat4d> world = s.world_tf;
        auto clear_at = [&](double raise) {
            return pad_clearance(s, leg, posture, world, f.sole + Vec3d(0, raise, 0), f.normal,
                                 1.0) > kTouchingCm;
        };
        const double high = least_lift(clear_at, kStepBack).value_or(0.0);
        PadContact c;
        c.sole_center = f.sole + Vec3d(0, high, 0);
        c.normal = f.normal;
        c.in_water = f.in_water;
        c.contact = true;
        const Vec3d ankle = c.sole_center + kPad.ankle_height * c.normal;
        const LegSolution sol = s.kin->solve_limited(s.world_tf, leg, ankle);
        if (!sol.ok()) continue;  // the pad stays in the air this frame: the frame guard stops it
        s.angles[std::size_t(leg)] = sol.angles;
        s.kin->set_angles(s.posture, leg, sol.angles);
        s.kin->place_foot(s.world_tf, s.posture, leg, ankle, c.normal, s.body.heading_deg);
        s.world_tf = world_transforms(s.assembly, s.posture);
        touch_down(s, leg, c, 0);  // not the placement's early contact
    }
}

void move_robot(Simulation::State& s) {
    const double dt = s.settings.dt;
    advance_body(s, dt);
    advance_swings(s, dt);
    settle_body(s, dt, false);
    solve_legs(s);
    if (s.collision_mode == CollisionMode::Avoid && s.in_step) land_on_contact(s);
}

void finish_frame(Simulation::State& s) {
    FrameRecord& r = s.frame;
    r.t = s.t;
    r.body_pos = Vec3d(s.body.x, s.body_y, s.body.z);
    r.body_rpy_deg = Vec3d(s.roll, s.pitch, s.body.heading_deg);
    r.legs = s.angles;
    r.feet = s.feet;
    std::vector<std::array<double, 2>> support;
    for (const FootState& f : s.feet)
        if (f.contact) support.push_back({f.sole.x(), f.sole.z()});
    r.feet_in_contact = int(support.size());
    // The torso's centre stands for the centre of mass (see sim/README.md).
    r.stability_margin_cm = support_margin({s.body.x, s.body.z}, std::move(support));
    s.counters.min_stability_margin_cm =
        std::min(s.counters.min_stability_margin_cm, r.stability_margin_cm);
}

}  // namespace gdl::sim
