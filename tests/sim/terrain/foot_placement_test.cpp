// Foot placement, 1994 and improved, and the dense ground truth.
#include "gdl/diagnostics.hpp"
#include "gdl/sim/foot_placement.hpp"
#include "gdl/sim/ground_truth.hpp"
#include "gdl/sim/world.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace gdl::sim;

namespace {

constexpr double kPi = 3.14159265358979323846;

World load_terrain(const std::string& name) {
    WorldFiles f;
    f.terrain = {"tests/sim/data/" + name};
    return World::load(f);
}

FootProbe descending(double x, double y, double z, double heading_deg) {
    FootProbe p;
    p.sole_center = Vec3d(x, y, z);
    p.heading_deg = heading_deg;
    p.moving_down = true;
    p.in_contact = false;
    return p;
}

double angle_deg(const Vec3d& a, const Vec3d& b) {
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / kPi;
}

double p95(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[std::size_t(0.95 * double(v.size() - 1))];
}

}  // namespace

TEST_CASE("placement names are 1994 and improved; others are an error", "[sim][placement]") {
    CHECK(make_placement("1994")->name() == "1994");
    CHECK(make_placement("improved")->name() == "improved");
    CHECK_THROWS_WITH(make_placement("1995"), Catch::Contains("unknown foot placement '1995'"));
}

TEST_CASE("only a descending foot not yet in contact casts segments", "[sim][placement]") {
    const World world = load_terrain("flat.gdl");
    for (const std::string name : {"1994", "improved"}) {
        const auto placement = make_placement(name);
        std::vector<Segment> cast;
        FootProbe p = descending(0, 2, 0, 0);
        p.in_contact = true;
        CHECK_FALSE(placement->place(world.query(), p, &cast));
        p.in_contact = false;
        p.moving_down = false;
        CHECK_FALSE(placement->place(world.query(), p, &cast));
        CHECK(cast.empty());
        p.moving_down = true;
        CHECK(placement->place(world.query(), p, &cast));
        CHECK(cast.size() == (name == "1994" ? 30u : 133u));
    }
}

TEST_CASE("the 1994 pattern is the thesis' 30 segments", "[sim][placement]") {
    const World world = load_terrain("flat.gdl");
    std::vector<Segment> cast;
    make_placement("1994")->place(world.query(), descending(100, 4, -50, 30), &cast);
    REQUIRE(cast.size() == 30);
    int inner = 0, rim = 0;
    for (const Segment& s : cast) {
        const double r = std::hypot(s.from.x() - 100, s.from.z() + 50);
        inner += std::abs(r - 3.0) < 1e-9;
        rim += std::abs(r - 22.5) < 1e-9;
        CHECK(s.from.y() == Approx(4 + 3 + 5));  // 5 cm above the ball joint
        CHECK(s.from.y() - s.to.y() == Approx(20));
        CHECK(s.from.x() == s.to.x());
    }
    CHECK(inner == 3);
    CHECK(rim == 27);
    // Segment 0: sector 0's inner one, 60 degrees counter-clockwise of the heading.
    const double a = (30 + 60) * kPi / 180;
    CHECK(cast[0].from.x() == Approx(100 + 3 * std::cos(a)));
    CHECK(cast[0].from.z() == Approx(-50 - 3 * std::sin(a)));
}

TEST_CASE("on planes of known slope the pad's normal is within 0.5 degree", "[sim][placement]") {
    for (int slope : {0, 10, 20, 30}) {
        char file[32];
        std::snprintf(file, sizeof file, "slope_%02d.gdl", slope);
        const World world = load_terrain(file);
        const double s = slope * kPi / 180;
        const Vec3d truth(-std::sin(s), std::cos(s), 0);
        for (const std::string name : {"1994", "improved"}) {
            const auto placement = make_placement(name);
            for (double heading : {0.0, 37.0, 90.0, 145.0, 270.0}) {
                for (double x : {-60.0, 0.0, 85.0}) {
                    INFO(name << " slope " << slope << " heading " << heading << " x " << x);
                    const double ground = x * std::tan(s);
                    const auto c =
                        placement->place(world.query(), descending(x, ground + 4, 20, heading));
                    REQUIRE(c);
                    CHECK(angle_deg(c->normal, truth) < 0.5);
                    CHECK(c->sole_center.y() == Approx(ground).margin(0.01));
                    // 4 cm above: the 1994 rule touches down within 6 cm, the
                    // improved one within 1 cm (it keeps descending).
                    CHECK(c->contact == (name == "1994"));
                    const PadTruth t = measure_pad(world.query(), *c);
                    REQUIRE(t.valid);
                    CHECK(t.orientation_error_deg < 0.5);
                    CHECK(t.penetration_cm < 0.01);
                }
            }
        }
    }
}

TEST_CASE("thesis Figure 16: the step poking through the pad is corrected", "[sim][placement]") {
    const World world = load_terrain("step.gdl");
    // The centre 5 cm off the 10 cm step, on the low side. A single centre
    // segment (the thesis' first attempt) finds the low floor: the pad lies
    // level at y = 0 and the step pokes 10 cm through it.
    const SegmentHit centre =
        world.query().intersect(Segment{{-5, 13, 0}, {-5, -7, 0}}, kTerrainMask);
    REQUIRE(centre.hit);
    PadContact single;
    single.sole_center = centre.point;
    CHECK(measure_pad(world.query(), single).penetration_cm == Approx(10).margin(0.01));

    // The 1994 sectors see the step; the correction moves the plane onto it.
    const auto c = make_placement("1994")->place(world.query(), descending(-5, 5, 0, 0));
    REQUIRE(c);
    CHECK(c->contact);
    CHECK(c->corrected);
    const PadTruth t = measure_pad(world.query(), *c);
    REQUIRE(t.valid);
    CHECK(t.penetration_cm < 2.5);  // 1.39 cm: the plane through the step's nearest hits
    CHECK(t.gap_cm < 0.01);

    // One correction is not always enough (here 6.3 cm remain at heading 20:
    // the first plane ran through sector 1's inner hit, 3 cm from the centre);
    // the support plane leaves no more than the spacing of its samples allows.
    const auto w = make_placement("1994")->place(world.query(), descending(-5, 5, 0, 20));
    REQUIRE(w);
    CHECK(measure_pad(world.query(), *w).penetration_cm > 2.5);
    for (double heading : {0.0, 20.0, 180.0}) {
        INFO("heading " << heading);
        const auto i =
            make_placement("improved")->place(world.query(), descending(-5, 5, 0, heading));
        REQUIRE(i);
        const PadTruth ti = measure_pad(world.query(), *i);
        CHECK(ti.penetration_cm < 0.5);
        CHECK(ti.gap_cm < 0.01);
    }
}

TEST_CASE("thesis Figure 20: three contact points on one half; the support plane tips the pad",
          "[sim][placement]") {
    // The step again, heading 180: every sector's highest hit is on the
    // step, all on the half x > 0, while the centre is over the low floor.
    const World step = load_terrain("step.gdl");
    const auto old = make_placement("1994")->place(step.query(), descending(-5, 5, 0, 180));
    REQUIRE(old);
    for (const Vec3d& p : old->contact_points) CHECK(p.x() > 0);
    // 1994: level on the step's top, leaning on nothing under its centre.
    CHECK(angle_deg(old->normal, Vec3d::UnitY()) < 0.01);
    CHECK(old->sole_center.y() == Approx(10));
    // Improved: the pad tips over the edge down to the floor (19.6 degrees,
    // toward -X), its centre inside its three contact points.
    const auto now = make_placement("improved")->place(step.query(), descending(-5, 5, 0, 180));
    REQUIRE(now);
    CHECK(angle_deg(now->normal, Vec3d::UnitY()) == Approx(19.6).margin(0.5));
    CHECK(now->normal.x() < 0);
    int low = 0, high = 0;
    for (const Vec3d& p : now->contact_points) {
        low += p.y() < 0.01;
        high += p.y() > 9.99;
    }
    CHECK(low >= 1);
    CHECK(high >= 1);
    const PadTruth t = measure_pad(step.query(), *now);
    CHECK(t.penetration_cm < 0.5);
    CHECK(t.gap_cm < 0.01);

    // A ridge across the pad 8 cm off its centre (heading 0): 1994's one
    // correction leaves the pad level on the floor with the ridge 8 cm
    // through it; the support plane rests it on the crest and the floor.
    const World ridge = load_terrain("ridge.gdl");
    const auto r_old = make_placement("1994")->place(ridge.query(), descending(0, 4, 0, 0));
    const auto r_now = make_placement("improved")->place(ridge.query(), descending(0, 4, 0, 0));
    REQUIRE(r_old);
    REQUIRE(r_now);
    CHECK(measure_pad(ridge.query(), *r_old).penetration_cm > 7.5);
    CHECK(measure_pad(ridge.query(), *r_now).penetration_cm < 1.0);
    CHECK(measure_pad(ridge.query(), *r_now).gap_cm < 0.01);
}

TEST_CASE("on flat ground the p95 metrics are near 0 for both modes", "[sim][placement]") {
    const World world = load_terrain("flat.gdl");
    std::mt19937_64 rng(1994);
    std::uniform_real_distribution<double> pos(-400, 400), height(0.2, 5.5), turn(0, 360);
    for (const std::string name : {"1994", "improved"}) {
        INFO(name);
        const auto placement = make_placement(name);
        std::vector<double> pen, gap, ori;
        for (int i = 0; i < 300; ++i) {
            const auto c = placement->place(world.query(),
                                            descending(pos(rng), height(rng), pos(rng), turn(rng)));
            REQUIRE(c);
            const PadTruth t = measure_pad(world.query(), *c);
            REQUIRE(t.valid);
            REQUIRE(t.samples >= 1000);
            pen.push_back(t.penetration_cm);
            gap.push_back(t.gap_cm);
            ori.push_back(t.orientation_error_deg);
        }
        CHECK(p95(pen) < 0.01);
        CHECK(p95(gap) < 0.01);
        CHECK(p95(ori) < 0.01);
    }
}

TEST_CASE("the ground truth measures a pad held above or sunk into the ground", "[sim][truth]") {
    const World world = load_terrain("slope_10.gdl");
    const double s = 10 * kPi / 180;
    PadContact pad;
    pad.sole_center = Vec3d(0, 2, 0);  // level, 2 cm above the plane's height at its centre
    pad.normal = Vec3d::UnitY();
    const PadTruth t = measure_pad(world.query(), pad);
    REQUIRE(t.valid);
    CHECK(t.hits == t.samples);
    // The uphill rim is 22.5 tan 10 = 3.97 cm above the centre's ground.
    CHECK(t.penetration_cm == Approx(22.5 * std::tan(s) - 2).margin(0.05));
    CHECK(t.gap_cm == 0);
    CHECK(t.orientation_error_deg == Approx(10).margin(0.01));
    pad.sole_center.y() = 5;
    CHECK(measure_pad(world.query(), pad).gap_cm == Approx(5 - 22.5 * std::tan(s)).margin(0.05));
}

TEST_CASE("a foot over the pond stands on the bottom, flagged in water", "[sim][placement]") {
    const World world = World::load(World::bundled());
    const auto water = world.ground_below(740, 700, kWaterMask);
    const auto bottom = world.ground_below(740, 700, kTerrainMask);
    REQUIRE(water);
    REQUIRE(bottom);
    for (const std::string name : {"1994", "improved"}) {
        INFO(name);
        const auto c = make_placement(name)->place(world.query(),
                                                   descending(740, bottom->point.y() + 3, 700, 0));
        REQUIRE(c);
        CHECK(c->in_water);
        CHECK(c->sole_center.y() < water->point.y() - 1.0);
        CHECK(c->sole_center.y() == Approx(bottom->point.y()).margin(1.0));
    }
    // On the floor at the origin: not in water.
    const auto dry = make_placement("improved")->place(world.query(), descending(0, 5, 0, 0));
    REQUIRE(dry);
    CHECK_FALSE(dry->in_water);
}

TEST_CASE("water over a flat bottom: the foot stands on the bottom, in water only under it",
          "[sim][placement]") {
    WorldFiles f;
    f.terrain = {"tests/sim/data/flat.gdl"};
    f.water = {"tests/sim/data/water_sheet.gdl"};
    const World world = World::load(f);
    for (const std::string name : {"1994", "improved"}) {
        INFO(name);
        const auto placement = make_placement(name);
        const auto wet = placement->place(world.query(), descending(20, 0.5, -30, 0));
        REQUIRE(wet);
        CHECK(wet->in_water);
        CHECK(wet->sole_center.y() == Approx(0).margin(1e-6));
        const auto dry = placement->place(world.query(), descending(300, 0.5, 0, 0));
        REQUIRE(dry);
        CHECK_FALSE(dry->in_water);
    }
}

TEST_CASE("at the world's edge the improved pad stays level on the ground it has",
          "[sim][placement]") {
    const World world = load_terrain("flat.gdl");  // ends at x = 500
    std::vector<Segment> cast;
    const auto c =
        make_placement("improved")->place(world.query(), descending(495, 0.5, 0, 0), &cast);
    REQUIRE(c);
    CHECK(c->contact);
    CHECK(c->sole_center.y() == Approx(0).margin(1e-6));
    CHECK(angle_deg(c->normal, Vec3d::UnitY()) < 0.01);
    // Beyond the edge the segments found nothing.
    std::size_t beyond = 0;
    for (const Segment& s : cast) beyond += s.from.x() > 500;
    CHECK(beyond > 10);
}
