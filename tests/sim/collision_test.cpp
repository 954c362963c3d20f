// Collisions of the whole robot: its parts against the terrain and each
// other (gdl/sim/collision.hpp), in the modes of aquasim --collisions.
#include "gdl/sim/collision.hpp"
#include "gdl/sim/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace gdl::sim;

namespace {

SimSettings on(const std::string& terrain, const std::string& mode = "report") {
    SimSettings s;
    s.world = WorldFiles{{terrain}, {}, {}, {}};
    s.collisions = mode;
    return s;
}

struct Walked {
    long terrain = 0, self = 0;
    bool first = false;
    double first_t = 0;
    std::string first_a, first_b;
    double terrain_min = 0, self_min = 0;
    bool stopped = false;
    std::string stop_reason;
    double distance = 0;
    bool any_contact_seen = false;  // a frame listing a pair in contact
    long ik_failures = 0;
    int feet_down = 0;  // in the last frame
};

Walked walk(const SimSettings& s, double seconds) {
    Simulation sim(s);
    Walked w;
    const gdl::Vec3d start = sim.frame().body_pos;
    for (long i = 0; i < std::lround(seconds / s.dt) && !sim.stopped(); ++i) {
        sim.step();
        w.any_contact_seen = w.any_contact_seen || !sim.frame().collisions.contacts.empty();
    }
    const SimCounters& c = sim.counters();
    w.terrain = c.terrain_collisions, w.self = c.self_collisions;
    w.first = c.first_collision, w.first_t = c.first_collision_t;
    w.first_a = c.first_collision_a, w.first_b = c.first_collision_b;
    w.terrain_min = c.min_terrain_clearance_cm, w.self_min = c.min_self_clearance_cm;
    w.stopped = sim.stopped(), w.stop_reason = sim.stop_reason();
    w.ik_failures = c.ik_failures;
    w.feet_down = sim.frame().feet_in_contact;
    const gdl::Vec3d end = sim.frame().body_pos;
    w.distance = std::hypot(end.x() - start.x(), end.z() - start.z());
    return w;
}

const double kMaxTurn = kMaxSpeed / kFootRadius * 180 / 3.14159265358979323846;  // deg/s

}  // namespace

TEST_CASE("the parts are the assembly's links, named by their frames; adjacent links are paired") {
    Simulation sim(on("tests/sim/data/flat.gdl"));
    const RobotCollisions* c = sim.collisions();
    REQUIRE(c);
    const auto& names = c->part_names();
    auto index = [&](const std::string& n) {
        auto it = std::find(names.begin(), names.end(), n);
        REQUIRE(it != names.end());
        return int(it - names.begin());
    };
    for (int leg = 1; leg <= 6; ++leg)
        for (const char* link : {"shoulder", "hip", "knee", "foot"})
            index("leg" + std::to_string(leg) + "." + link);
    const int body = index("body"), boom = index("boom_base");
    index("link1");
    index("link2");
    CHECK(names.size() == 28);  // the body, 6 x 4 leg links, the boom's three
    CHECK(c->adjacent(body, index("leg1.shoulder")));
    CHECK(c->adjacent(index("leg1.shoulder"), index("leg1.hip")));
    CHECK(c->adjacent(index("leg1.hip"), index("leg1.knee")));
    CHECK(c->adjacent(index("leg1.knee"), index("leg1.foot")));  // the ball joint
    CHECK(c->adjacent(body, boom));
    CHECK_FALSE(c->adjacent(body, index("leg1.hip")));
    CHECK_FALSE(c->adjacent(index("leg1.foot"), index("leg2.foot")));
    CHECK_FALSE(c->adjacent(index("leg1.knee"), index("leg2.knee")));
    // At rest nothing touches, and the stance pads are not charged.
    CHECK(sim.frame().collisions_checked);
    CHECK(sim.frame().collisions.contacts.empty());
    CHECK(sim.frame().collisions.self_clearance_cm > 0);
}

TEST_CASE("two pads set onto each other are reported as the pair, and only they") {
    Simulation sim(on("tests/sim/data/flat.gdl"));
    RobotCollisions collisions(sim.assembly(), sim.kinematics(), sim.world());
    std::vector<gdl::Mat4d> world = gdl::world_transforms(sim.assembly(), sim.posture());
    const int pad2 = sim.kinematics().foot_frame(1), pad3 = sim.kinematics().foot_frame(2);
    // Leg 3's pad 30 cm from leg 2's (the pads are 45 cm across), level.
    gdl::Vec3d at = world[std::size_t(pad2)].block<3, 1>(0, 3);
    gdl::Vec3d toward = world[std::size_t(pad3)].block<3, 1>(0, 3) - at;
    toward.y() = 0;
    world[std::size_t(pad3)].block<3, 1>(0, 3) = at + 30 * toward.normalized();
    CollisionFrame f;
    collisions.check(world, {true, true, true, true, true, true}, f);
    REQUIRE(f.contacts.size() == 1);
    CHECK(collisions.name(f.contacts[0].a) + "+" + collisions.name(f.contacts[0].b) ==
          "leg2.foot+leg3.foot");
    CHECK(f.self_clearance_cm == 0);
    // Apart again: nothing.
    world = gdl::world_transforms(sim.assembly(), sim.posture());
    collisions.check(world, {true, true, true, true, true, true}, f);
    CHECK(f.contacts.empty());
}

TEST_CASE(
    "on flat ground the gaits walk with no collision and no IK failure: full speed, turning on "
    "the spot at the largest rate, and turning while walking") {
    for (const char* gait : {"tripod", "ripple", "wave"}) {
        struct Command {
            double speed, turn;
        };
        for (Command c : {Command{1.0, 0}, Command{0, kMaxTurn}, Command{0, -kMaxTurn},
                          Command{0.6, 15}, Command{0.6, -15}, Command{1.0, -10}}) {
            INFO(gait << " at " << c.speed * 100 << "%, turning " << c.turn << " deg/s");
            SimSettings s = on("tests/sim/data/flat.gdl");
            s.gait = gait;
            s.speed = c.speed;
            s.turn_deg_per_s = c.turn;
            Walked w = walk(s, 30);
            INFO("first: " << w.first_a << " and " << w.first_b << " at " << w.first_t << " s");
            CHECK(w.terrain == 0);
            CHECK(w.self == 0);
            CHECK_FALSE(w.any_contact_seen);
            CHECK(w.self_min > 0);
            CHECK(w.terrain_min > 0);
            CHECK(w.ik_failures == 0);
        }
    }
}

TEST_CASE("report leaves the walk as it is with collisions off") {
    SimSettings off = on("tests/sim/data/pillar.gdl", "off");
    SimSettings report = on("tests/sim/data/pillar.gdl", "report");
    Simulation a(off), b(report);
    CHECK_FALSE(a.collisions());
    for (int i = 0; i < 600; ++i) {
        a.step();
        b.step();
        REQUIRE(a.frame().body_pos == b.frame().body_pos);
        for (std::size_t l = 0; l < 6; ++l)
            REQUIRE(a.frame().feet[l].sole == b.frame().feet[l].sole);
    }
    CHECK_FALSE(a.frame().collisions_checked);
}

TEST_CASE(
    "an obstacle in the path is reported when a part first touches it: a pillar, a low "
    "overhang") {
    for (const char* world : {"pillar", "overhang"}) {
        INFO(world);
        SimSettings s = on(std::string("tests/sim/data/") + world + ".gdl");
        Simulation sim(s);
        double before = 0;  // the terrain clearance in the frame before the first touch
        for (int i = 0; i < 900 && !sim.counters().first_collision; ++i) {
            before = sim.frame().collisions.terrain_clearance_cm;
            sim.step();
        }
        REQUIRE(sim.counters().first_collision);
        CHECK(sim.counters().first_collision_b == "terrain");
        CHECK(before > 0);
        CHECK(sim.frame().collisions.terrain_clearance_cm == 0);
        // The part that touches is at the obstacle (x = 370..430, 400..700):
        // its frame within a limb's length of it.
        const RobotCollisions& c = *sim.collisions();
        const auto& names = c.part_names();
        const int part =
            int(std::find(names.begin(), names.end(), sim.counters().first_collision_a) -
                names.begin());
        REQUIRE(part < int(names.size()));
        const std::vector<gdl::Mat4d> tf = gdl::world_transforms(sim.assembly(), sim.posture());
        const double x = tf[std::size_t(c.part_frame(part))](0, 3);
        CHECK(x > 370 - 110);
        CHECK(x < 700 + 110);
    }
}

TEST_CASE(
    "avoid: no collision happens; before an obstacle the robot stops and names the part and what "
    "it would touch") {
    for (const char* world : {"pillar", "overhang"}) {
        INFO(world);
        Walked w = walk(on(std::string("tests/sim/data/") + world + ".gdl", "avoid"), 30);
        CHECK(w.terrain == 0);
        CHECK(w.self == 0);
        CHECK_FALSE(w.any_contact_seen);
        REQUIRE(w.stopped);
        CHECK_THAT(w.stop_reason, Catch::StartsWith("collision avoided: "));
        CHECK_THAT(w.stop_reason, Catch::Contains(" would touch terrain"));
        // The step was walked ahead and not taken: it stands on six feet,
        // with no leg asked for more than it can reach.
        CHECK_THAT(w.stop_reason, Catch::EndsWith("the step was not taken"));
        CHECK(w.feet_down == 6);
        CHECK(w.ik_failures == 0);
        CHECK(w.distance > 100);
    }
    // The pillar stops a foot (which would meet its face), the overhang the
    // torso (its lid is 40 cm above the slab's underside).
    CHECK_THAT(walk(on("tests/sim/data/overhang.gdl", "avoid"), 30).stop_reason,
               Catch::StartsWith("collision avoided: body would touch terrain"));
    // Where nothing is in the way it walks on; a 45 cm wall, 20 cm thick,
    // its legs step over.
    for (const char* world : {"flat", "wall"}) {
        INFO(world);
        for (const char* mode : {"avoid", "report"}) {
            Walked w = walk(on(std::string("tests/sim/data/") + world + ".gdl", mode), 30);
            INFO(mode << ": " << w.stop_reason);
            CHECK_FALSE(w.stopped);
            CHECK(w.terrain + w.self == 0);
            CHECK(w.ik_failures == 0);  // the swing over the wall is carried within reach
            CHECK(w.distance > 0.9 * 0.6 * kMaxSpeed * 30);
        }
    }
}

TEST_CASE(
    "avoid walks the bundled world's rocks and steps and the terraces at the commanded speed, in "
    "both placements") {
    // Headings 180 and 270 cross the rocks and the blocks where a pad would
    // land astride a corner (its landing is settled onto the terrain as the
    // pad's shape meets it).
    for (const char* placement : {"improved", "1994"})
        for (double heading : {180.0, 270.0}) {
            SimSettings s;
            s.collisions = "avoid";
            s.placement = placement;
            s.heading_deg = heading;
            INFO(placement << ", heading " << heading);
            Walked w = walk(s, 60);
            INFO(w.stop_reason);
            CHECK_FALSE(w.stopped);
            CHECK(w.terrain + w.self == 0);
            CHECK(w.distance > 0.95 * 0.6 * kMaxSpeed * 60);
        }
    for (double heading : {0.0, 180.0}) {
        SimSettings s = on("tests/sim/data/terraces.gdl", "avoid");
        s.heading_deg = heading;
        s.speed = 1.0;
        INFO("terraces at full speed, heading " << heading);
        Walked w = walk(s, 30);
        INFO(w.stop_reason);
        CHECK_FALSE(w.stopped);
        CHECK(w.terrain + w.self == 0);
        CHECK(w.distance > 0.9 * kMaxSpeed * 30);
    }
}

TEST_CASE("avoid keeps every touchdown as it was walked ahead: its time, its leg, its measure") {
    // Flat ground: nothing to avoid, so avoid walks report's walk, and sets
    // down and measures the same feet at the same times.
    Simulation report(on("tests/sim/data/flat.gdl", "report")),
        avoid(on("tests/sim/data/flat.gdl", "avoid"));
    for (int i = 0; i < 600; ++i) {
        report.step();
        avoid.step();
    }
    const std::vector<Touchdown>&a = report.touchdowns(), &b = avoid.touchdowns();
    REQUIRE(b.size() == std::size_t(avoid.counters().touchdowns));
    REQUIRE(b.size() == a.size());
    REQUIRE(b.size() >= 6 * 5);
    for (std::size_t k = 0; k < b.size(); ++k) {
        INFO("touchdown " << k);
        CHECK(b[k].t == a[k].t);
        CHECK(b[k].leg == a[k].leg);
        CHECK(b[k].pad.sole_center == a[k].pad.sole_center);
        CHECK(b[k].truth.valid);
        CHECK(b[k].truth.penetration_cm == a[k].truth.penetration_cm);
        CHECK(b[k].early_contact_cm == a[k].early_contact_cm);
    }
    CHECK(b.front().t > 0);
    // And where avoid changes the walk (the bundled world's rocks), each of
    // its touchdowns is still one the walk made, in order and measured.
    SimSettings bundled;
    bundled.collisions = "avoid";
    bundled.heading_deg = 180;
    Simulation rocks(bundled);
    for (int i = 0; i < 900; ++i) rocks.step();
    const std::vector<Touchdown>& r = rocks.touchdowns();
    REQUIRE(r.size() == std::size_t(rocks.counters().touchdowns));
    for (std::size_t k = 0; k < r.size(); ++k) {
        INFO("touchdown " << k);
        CHECK(r[k].truth.valid);
        CHECK(r[k].t > (k ? r[k - 1].t - 1e-9 : 0.0));
    }
}

TEST_CASE("an unknown collision mode is an error naming the known ones") {
    CHECK_THROWS_WITH(Simulation(on("tests/sim/data/flat.gdl", "maybe")),
                      Catch::Contains("known: off, report, avoid"));
}
