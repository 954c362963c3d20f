// The robot walking: the bundled world, flat ground, a ledge, the world's
// edge, gait switches, the two foot placements side by side.
#include "gdl/install_paths.hpp"
#include "gdl/sim/simulation.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>

using namespace gdl::sim;

namespace {

SimSettings on(const std::string& terrain_file = "") {
    SimSettings s;
    if (!terrain_file.empty()) s.world = WorldFiles{{terrain_file}, {}, {}, {}};
    return s;
}

struct Run {
    double distance = 0;
    bool finite = true;
    double max_foot_step = 0;    // the largest move of any sole between two frames, cm
    double max_stance_step = 0;  // ... of a sole on the ground in both frames
};

Run walk(Simulation& sim, double seconds) {
    Run r;
    const gdl::Vec3d start = sim.frame().body_pos;
    FrameRecord last = sim.frame();
    const long frames = std::lround(seconds / sim.settings().dt);
    for (long i = 0; i < frames && !sim.stopped(); ++i) {
        sim.step();
        const FrameRecord& f = sim.frame();
        r.finite = r.finite && f.body_pos.allFinite() && f.body_rpy_deg.allFinite() &&
                   std::isfinite(f.stability_margin_cm);
        for (std::size_t l = 0; l < 6; ++l) {
            r.finite = r.finite && f.feet[l].sole.allFinite() && f.feet[l].normal.allFinite() &&
                       std::isfinite(f.legs[l].yaw + f.legs[l].pitch + f.legs[l].knee);
            double moved = (f.feet[l].sole - last.feet[l].sole).norm();
            r.max_foot_step = std::max(r.max_foot_step, moved);
            if (f.feet[l].contact && last.feet[l].contact)
                r.max_stance_step = std::max(r.max_stance_step, moved);
        }
        last = f;
    }
    const gdl::Vec3d end = sim.frame().body_pos;
    r.distance = std::hypot(end.x() - start.x(), end.z() - start.z());
    return r;
}

double p95(const Simulation& sim, double PadTruth::*field) {
    std::vector<double> v;
    for (const Touchdown& t : sim.touchdowns())
        if (t.truth.valid) v.push_back(t.truth.*field);
    REQUIRE(!v.empty());
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(std::ceil(0.95 * double(v.size()))) - 1)];
}

}  // namespace

TEST_CASE(
    "40 s from the origin on the bundled world at 60% speed advance 800 cm within 5%, no IK "
    "failure, no NaN") {
    Simulation sim(SimSettings{});
    Run r = walk(sim, 40);
    INFO("stop reason: " << sim.stop_reason());
    CHECK(r.finite);
    CHECK(sim.counters().ik_failures == 0);
    CHECK(r.distance == Approx(800).epsilon(0.05));
    CHECK(sim.counters().min_stability_margin_cm > 20);
    CHECK(sim.counters().touchdowns > 60);
}

TEST_CASE(
    "the bundled world holds the first walks: 60 s at 60% in each axis heading, 40 s at full speed "
    "along +X, each ended by its duration") {
    struct Case {
        double heading, speed, seconds;
    };
    for (Case c : {Case{0, 0.6, 60}, Case{90, 0.6, 60}, Case{180, 0.6, 60}, Case{-90, 0.6, 60},
                   Case{0, 1.0, 40}}) {
        INFO("heading " << c.heading << ", " << c.speed * 100 << "%, " << c.seconds << " s");
        SimSettings s;
        s.heading_deg = c.heading;
        s.speed = c.speed;
        Simulation sim(s);
        Run r = walk(sim, c.seconds);
        INFO("stop reason: " << sim.stop_reason());
        CHECK_FALSE(sim.stopped());
        CHECK(r.finite);
        CHECK(r.distance > 0.85 * c.speed * kMaxSpeed * c.seconds);
    }
}

TEST_CASE(
    "on flat ground the touchdowns sit flat: p95 orientation error under 0.5 degree, penetration "
    "and gap under 0.2 cm") {
    for (const char* placement : {"1994", "improved"}) {
        INFO(placement);
        SimSettings s = on("tests/sim/data/flat.gdl");
        s.placement = placement;
        Simulation sim(s);
        Run r = walk(sim, 30);
        CHECK(r.finite);
        CHECK(sim.counters().ik_failures == 0);
        CHECK(sim.touchdowns().size() > 50);
        CHECK(p95(sim, &PadTruth::orientation_error_deg) < 0.5);
        CHECK(p95(sim, &PadTruth::penetration_cm) < 0.2);
        CHECK(p95(sim, &PadTruth::gap_cm) < 0.2);
        // walk.C on flat ground: 60% of 33.33 cm/s for 30 s, less the first half step.
        CHECK(r.distance == Approx(0.6 * kMaxSpeed * 30).epsilon(0.03));
    }
}

TEST_CASE("the robot climbs onto a 40 cm ledge and walks on along its top, in every gait") {
    for (const char* gait : {"tripod", "ripple", "wave"}) {
        INFO(gait);
        SimSettings s = on("tests/sim/data/ledge.gdl");
        s.gait = gait;
        Simulation sim(s);
        Run r = walk(sim, 40);
        INFO("stop reason: " << sim.stop_reason());
        CHECK_FALSE(sim.stopped());
        CHECK(r.finite);
        CHECK(sim.counters().ik_failures == 0);
        const FrameRecord& f = sim.frame();
        CHECK(f.body_pos.x() > 600);  // well past the face at x = 250
        CHECK(f.body_pos.y() == Approx(40 + kRobotHeight).margin(1.0));
        for (const FootState& foot : f.feet) {
            CHECK(foot.sole.x() > 260);
            if (foot.contact) CHECK(foot.sole.y() == Approx(40).margin(0.2));
        }
        CHECK(sim.counters().min_stability_margin_cm > 0);
    }
}

TEST_CASE(
    "where the world ends under a planned foothold the step is not taken and the robot stops, "
    "saying why") {
    Simulation sim(on("tests/sim/data/island.gdl"));  // ground to x = 300
    Run r = walk(sim, 60);
    REQUIRE(sim.stopped());
    CHECK_THAT(sim.stop_reason(),
               Catch::StartsWith("no terrain under leg 1's planned foothold at ("));
    CHECK_THAT(sim.stop_reason(), Catch::EndsWith("the step was not taken"));
    CHECK(r.distance > 100);
    CHECK(sim.frame().body_pos.x() < 300 - kFootRadius);
    // Every foot still on the island, and down.
    for (const FootState& f : sim.frame().feet) {
        CHECK(f.sole.x() <= 300);
        CHECK(f.contact);
    }
    double t = sim.time();
    sim.step();
    CHECK(sim.time() == t);  // nothing moves once stopped
}

TEST_CASE("no ground under the start is an error naming it and where the world is") {
    CHECK_THROWS_WITH(Simulation(on("tests/sim/data/offside.gdl")),
                      Catch::Contains("no ground under the robot's start (x = 0, z = 0)") &&
                          Catch::Contains("the world spans x 1000..1400, z -200..200 cm"));
    SimSettings s = on("tests/sim/data/offside.gdl");
    s.start = {1400, 0, 0};  // the body over the edge: three legs' rest places off it
    CHECK_THROWS_WITH(Simulation(s), Catch::Contains("no ground under leg 1's rest place at "
                                                     "(1509, 0)"));
    s.start = {std::nan(""), 0, 0};
    CHECK_THROWS_WITH(Simulation(s), Catch::Contains("the start must be finite numbers"));
}

TEST_CASE(
    "a start elsewhere is the same walk there: the bundled world moved and turned, the "
    "start with it") {
    // The bundled world as a unit moved 52 m along +X and 31 m along -Z
    // and turned 90 degrees about +Y (+X onto -Z): a walk started at the
    // moved origin heading -Z (-90 degrees) meets the same ground.
    const std::string root = gdl::bundled_data_root();
    const std::string dir = gdl::test::scratch_dir("sim/start_elsewhere");
    const std::string moved = dir + "/moved_world.gdl";
    gdl::test::write_file(moved, "pushmatrix\nrotate 90 y\ntranslate 5200 0 -3100\nloadunit \"" +
                                     root + "/models/terrain/world.gdl\"\npopmatrix\n");
    SimSettings here, there;
    there.world.terrain = {moved};
    there.start = {5200, -3100, -90};
    Simulation a(here), b(there);
    // A world point of the original at (x, z) is at (5200 + z, -3100 - x).
    auto mapped = [](const gdl::Vec3d& p) {
        return gdl::Vec3d(5200 + p.z(), p.y(), -3100 - p.x());
    };
    double worst = 0;
    for (int i = 0; i < 450 && !a.stopped(); ++i) {  // 15 s: a metre and a half of the world
        a.step();
        b.step();
        worst = std::max(worst, (mapped(a.frame().body_pos) - b.frame().body_pos).norm());
        for (std::size_t l = 0; l < 6; ++l) {
            worst =
                std::max(worst, (mapped(a.frame().feet[l].sole) - b.frame().feet[l].sole).norm());
            CHECK(a.frame().feet[l].contact == b.frame().feet[l].contact);
        }
    }
    CHECK(!b.stopped());
    CHECK(a.frame().body_pos.x() > 250);          // it walked, along +X here
    CHECK(b.frame().body_pos.z() < -3100 - 250);  // and along -Z there
    CHECK(worst < 1e-3);
    CHECK(a.counters().touchdowns == b.counters().touchdowns);
    CHECK(b.frame().body_rpy_deg.z() == Approx(a.frame().body_rpy_deg.z() - 90).margin(1e-6));
    // reset() goes back to the start, not to the origin.
    b.reset();
    CHECK(b.frame().body_pos.x() == Approx(5200).margin(1e-9));
    CHECK(b.frame().body_pos.z() == Approx(-3100).margin(1e-9));
}

TEST_CASE(
    "measured terrain in UTM coordinates, 500 km out, is walked as the same terrain at the "
    "origin, with the same contacts, steps and collisions") {
    // One rolling 60 m square of 1 m cells, in metres as a GIS exports it:
    // once at the origin, once at easting 512 km, northing 4,100 km. The
    // vertices are whole metres there, which a float holds exactly, so the
    // two worlds are the same triangles and only the simulation's own
    // arithmetic is far from the origin.
    const std::string dir = gdl::test::scratch_dir("sim/utm");
    auto dem = [&](const std::string& name, double x0, double z0, double heading) {
        gdl::test::write_file(dir + "/" + name, gdl::test::dem_obj(x0, z0));
        SimSettings s = on(dir + "/" + name);
        s.world.unit = "m";
        s.start = {100 * x0 + 3000, 100 * z0 + 3000, heading};
        return s;
    };
    const double east = 512000, north = 4100000;  // m
    const std::pair<const char*, double> walks[] = {{"tripod", 0}, {"wave", 0}, {"ripple", 30}};
    for (const auto& [gait, heading] : walks) {
        INFO(gait << " heading " << heading);
        SimSettings near = dem("near.obj", 0, 0, heading);
        SimSettings far = dem("far.obj", east, north, heading);
        near.gait = far.gait = gait;
        Simulation a(near), b(far);
        const gdl::Vec3d shift(100 * east, 0, 100 * north);
        double worst = 0;
        for (int i = 0; i < 600; ++i) {  // 20 s
            a.step();
            b.step();
            worst = std::max(worst, (a.frame().body_pos + shift - b.frame().body_pos).norm());
            for (std::size_t l = 0; l < 6; ++l) {
                worst = std::max(worst,
                                 (a.frame().feet[l].sole + shift - b.frame().feet[l].sole).norm());
                CHECK(a.frame().feet[l].contact == b.frame().feet[l].contact);
            }
        }
        CHECK(!b.stopped());
        CHECK(worst < 1e-3);
        CHECK(b.counters().steps == a.counters().steps);
        CHECK(b.counters().touchdowns == a.counters().touchdowns);
        CHECK(b.counters().early_contacts == a.counters().early_contacts);
        CHECK(b.counters().terrain_collisions == a.counters().terrain_collisions);
        CHECK(b.counters().self_collisions == 0);
        CHECK(b.counters().min_stability_margin_cm ==
              Approx(a.counters().min_stability_margin_cm).margin(1e-3));
    }
}

TEST_CASE(
    "switching gait while walking moves no foot faster than the new gait's own swings, no standing "
    "foot at all") {
    for (const char* to : {"wave", "ripple", "tripod"}) {
        INFO("tripod to " << to);
        // The new gait's own fastest sole, walking from the start.
        SimSettings own = on("tests/sim/data/flat.gdl");
        own.gait = to;
        Simulation steady(own);
        walk(steady, 3);
        Run reference = walk(steady, 12);

        Simulation sim(on("tests/sim/data/flat.gdl"));
        walk(sim, 5.2);  // mid-step: the switch waits for the step's end
        sim.set_gait(to);
        Run after = walk(sim, 15);
        CHECK(after.finite);
        CHECK(sim.counters().ik_failures == 0);
        CHECK(sim.gait().name() == to);
        CHECK(after.max_stance_step < 1e-6);
        CHECK(after.max_foot_step < 1.25 * reference.max_foot_step);
        CHECK(after.distance > 0.8 * 0.6 * kMaxSpeed * 15);
    }
}

TEST_CASE("wave and ripple walk at the commanded speed with more feet down than the tripod") {
    for (auto [name, least_down] : {std::pair{"wave", 5}, std::pair{"ripple", 4}}) {
        INFO(name);
        SimSettings s = on("tests/sim/data/flat.gdl");
        s.gait = name;
        Simulation sim(s);
        int fewest = 6;
        for (int i = 0; i < 600; ++i) {
            sim.step();
            if (i > 60) fewest = std::min(fewest, sim.frame().feet_in_contact);
        }
        CHECK(fewest == least_down);
        CHECK(sim.counters().ik_failures == 0);
        CHECK(sim.frame().body_pos.x() == Approx(0.6 * kMaxSpeed * 20).epsilon(0.05));
    }
}

TEST_CASE("a heading and a turn rate: the robot walks toward the heading and turns as commanded") {
    SimSettings s = on("tests/sim/data/flat.gdl");
    s.heading_deg = 90;  // toward +Z
    Simulation sim(s);
    walk(sim, 20);
    CHECK(sim.frame().body_pos.z() > 300);
    CHECK(std::abs(sim.frame().body_pos.x()) < 1);
    CHECK(sim.counters().ik_failures == 0);

    SimSettings t = on("tests/sim/data/flat.gdl");
    t.speed = 0;
    t.turn_deg_per_s = 6;
    Simulation spin(t);
    walk(spin, 30);
    CHECK(spin.frame().body_rpy_deg.z() == Approx(6 * 30).margin(15));
    CHECK(spin.frame().body_pos.head<1>().norm() + std::abs(spin.frame().body_pos.z()) < 5);
    CHECK(spin.counters().ik_failures == 0);
}

TEST_CASE("a stop walks back to the rest posture and the robot stands") {
    Simulation sim(on("tests/sim/data/flat.gdl"));
    walk(sim, 6);
    sim.set_speed(0);
    walk(sim, 10);
    const FrameRecord& f = sim.frame();
    for (int l = 0; l < 6; ++l) {
        double a = l * M_PI / 3;
        gdl::Vec3d rest = f.body_pos + gdl::Vec3d(kFootRadius * std::cos(a), -f.body_pos.y(),
                                                  kFootRadius * std::sin(a));
        CHECK((f.feet[std::size_t(l)].sole - rest).norm() < 1.0);
        CHECK(f.feet[std::size_t(l)].contact);
    }
    const gdl::Vec3d at = f.body_pos;
    walk(sim, 3);
    CHECK((sim.frame().body_pos - at).norm() < 1e-9);
}

TEST_CASE(
    "on the bundled world the improved placement beats the 1994 one at p95 penetration and "
    "orientation, and is no worse at gap") {
    auto run = [](const char* placement) {
        SimSettings s;
        s.placement = placement;
        auto sim = std::make_unique<Simulation>(s);
        walk(*sim, 38);
        return sim;
    };
    auto old = run("1994"), improved = run("improved");
    CHECK(p95(*improved, &PadTruth::penetration_cm) < p95(*old, &PadTruth::penetration_cm));
    CHECK(p95(*improved, &PadTruth::orientation_error_deg) <
          p95(*old, &PadTruth::orientation_error_deg));
    // The 1994 pads sink into the terrain, so they have no gap; the improved
    // ones touch it at the segments' hits, between the dense samples: a gap
    // of micrometres to a tenth of a millimetre.
    CHECK(p95(*improved, &PadTruth::gap_cm) <= std::max(p95(*old, &PadTruth::gap_cm), 0.02));
}

TEST_CASE(
    "an improved landing rests on what rises between its samples: rolling ground and the bundled "
    "world's rocks under 0.25 and 0.1 cm of penetration at p95") {
    // Rolling ground of planar 25 cm cells (its creases fall between any
    // pattern's samples), written out as the terrain a user would bring.
    std::string gdl;
    auto h = [](int i, int k) {
        return 8 * std::sin(i * 0.7) + 6 * std::cos(k * 0.9) + 3 * std::sin((i + k) * 1.3);
    };
    char line[96];
    for (int i = 0; i < 40; ++i)
        for (int k = 0; k < 40; ++k) {
            auto v = [&](int a, int b) {
                std::snprintf(line, sizeof line, " %.4f %.4f %.4f\n", -500 + 25.0 * a, h(a, b),
                              -500 + 25.0 * b);
                return std::string(line);
            };
            gdl += "polygon 3\n" + v(i, k) + v(i, k + 1) + v(i + 1, k + 1);
            gdl += "polygon 3\n" + v(i, k) + v(i + 1, k + 1) + v(i + 1, k);
        }
    const std::string dir = gdl::test::scratch_dir("sim/rolling");
    gdl::test::write_file(dir + "/rolling.gdl", gdl);
    Simulation rolling(on(dir + "/rolling.gdl"));
    walk(rolling, 30);
    // 0.45 cm when landings were fitted to the descent's 49 samples.
    CHECK(p95(rolling, &PadTruth::penetration_cm) < 0.25);
    SimSettings rocks;
    rocks.heading_deg = 270;
    Simulation south(rocks);
    walk(south, 40);
    CHECK(p95(south, &PadTruth::penetration_cm) < 0.1);  // 0.455 cm with the 49
}

namespace {
// A tripod that keeps a note of what the simulation tells it.
class ListeningTripod : public GroupGait {
public:
    ListeningTripod() : GroupGait("listening tripod", {{0, 2, 4}, {1, 3, 5}}) {}
    void ball_joint_limited(int leg, const gdl::Vec3d& sole) override {
        told.push_back({leg, sole});
    }
    std::vector<std::pair<int, gdl::Vec3d>> told;
};
}  // namespace

TEST_CASE(
    "a pad the terrain would tilt past the ball joint's limit tilts with the leg, and the gait is "
    "told") {
    Simulation sim(on("tests/sim/data/wedge.gdl"));
    auto gait = std::make_unique<ListeningTripod>();
    ListeningTripod* listening = gait.get();
    sim.set_gait(std::move(gait));
    sim.reset();  // the pads are placed again, with the listening gait in charge
    const FootState& pad = sim.frame().feet[0];
    REQUIRE(pad.contact);
    CHECK(pad.ball_joint_limited);
    CHECK(sim.counters().ball_joint_limits >= 1);
    REQUIRE_FALSE(listening->told.empty());
    CHECK(listening->told.front().first == 0);
    CHECK((listening->told.front().second - pad.sole).norm() < 1e-9);
    // The pad's tilt from the lower leg is the limit, 30 degrees, not the wedge's 45.
    const LegKinematics& k = sim.kinematics();
    const gdl::Vec3d axis = k.lower_leg_axis(sim.posture(), 0);
    CHECK(std::acos(pad.normal.dot(axis)) * 180 / M_PI ==
          Approx(k.ball_joint_limit(0)).margin(1e-6));
    // The other pads stand level.
    for (int l = 1; l < 6; ++l) CHECK_FALSE(sim.frame().feet[std::size_t(l)].ball_joint_limited);
}

TEST_CASE(
    "walking into the bundled world's pond, the feet stand on its bottom and are flagged in "
    "water") {
    SimSettings s;
    s.heading_deg = 47;  // toward the pond in the north-east cell
    Simulation sim(s);
    bool bottom_seen = false;
    for (int i = 0; i < 1500 && !sim.stopped(); ++i) {
        sim.step();
        for (const FootState& f : sim.frame().feet) {
            if (!f.contact || !f.in_water) continue;
            CHECK(f.sole.y() < 0);  // below the water's surface at y = 0, on the bottom
            // On the bottom under its centre (a bowl: the pad rests on its rim
            // a little above the lowest point).
            CHECK(f.sole.y() - f.ground_y > -0.2);
            CHECK(f.sole.y() - f.ground_y < 2.0);
            bottom_seen = true;
        }
    }
    CHECK(bottom_seen);
    CHECK(sim.counters().water_touchdowns > 10);
    CHECK(sim.counters().ik_failures == 0);
}
