// The gaits' plans on the ground plane: walk.C's tripod rule, the stop, the
// wave and ripple groups.
#include "gdl/sim/gait.hpp"

#include "gdl/diagnostics.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace gdl::sim;

namespace {

GaitView at_rest(double speed_fraction) {
    GaitView v;
    for (int l = 0; l < 6; ++l) {
        double a = l * M_PI / 3;
        v.neutral[std::size_t(l)] = {kFootRadius * std::cos(a), kFootRadius * std::sin(a)};
        v.feet[std::size_t(l)] =
            gdl::Vec3d(v.neutral[std::size_t(l)][0], 0, v.neutral[std::size_t(l)][1]);
        v.contact[std::size_t(l)] = true;
    }
    v.command.speed_cm_s = speed_fraction * kMaxSpeed;
    return v;
}

// Where each planned foot goes, and the body, once the step is done.
void take(GaitView& v, const StepPlan& p) {
    v.body = p.body_goal;
    for (int l : p.legs)
        v.feet[std::size_t(l)] =
            gdl::Vec3d(p.foot_goal[std::size_t(l)][0], 0, p.foot_goal[std::size_t(l)][1]);
}

double centre_x(const GaitView& v, std::initializer_list<int> legs) {
    double x = 0;
    for (int l : legs) x += v.feet[std::size_t(l)].x();
    return x / double(legs.size());
}

}  // namespace

TEST_CASE(
    "tripod: each step puts the moving tripod STRIDE_TIME x velocity past the standing one, the "
    "body half-way") {
    auto gait = make_gait("tripod");
    GaitView v = at_rest(0.6);
    const double D = kStrideTime * 0.6 * kMaxSpeed;  // 30 cm
    // walk.C's first step from rest: legs 1, 3, 5.
    auto p = gait->plan(v);
    REQUIRE(p);
    CHECK(p->legs == std::vector<int>{0, 2, 4});
    CHECK(p->body_goal.x == Approx(D / 2));
    CHECK(p->speed_cm_s == Approx(0.6 * kMaxSpeed));
    take(v, *p);
    CHECK(centre_x(v, {0, 2, 4}) == Approx(D));
    for (int step = 0; step < 5; ++step) {
        double standing = step % 2 == 0 ? centre_x(v, {0, 2, 4}) : centre_x(v, {1, 3, 5});
        p = gait->plan(v);
        REQUIRE(p);
        CHECK(p->legs == (step % 2 == 0 ? std::vector<int>{1, 3, 5} : std::vector<int>{0, 2, 4}));
        CHECK(p->body_goal.x == Approx(standing + D / 2));
        take(v, *p);
        double moved = step % 2 == 0 ? centre_x(v, {1, 3, 5}) : centre_x(v, {0, 2, 4});
        CHECK(moved == Approx(standing + D));
        CHECK(v.body.z == Approx(0).margin(1e-9));
    }
}

TEST_CASE("tripod: a stop walks back to the rest posture at half speed, then stands") {
    auto gait = make_gait("tripod");
    GaitView v = at_rest(1.0);
    for (int i = 0; i < 3; ++i) take(v, *gait->plan(v));
    v.command.speed_cm_s = 0;
    auto p = gait->plan(v);
    REQUIRE(p);
    CHECK(p->speed_cm_s == Approx(0.5 * kMaxSpeed));
    CHECK(p->ends_at_rest);
    take(v, *p);
    // Both tripod centres under the body: at rest.
    CHECK(centre_x(v, {0, 2, 4}) == Approx(v.body.x));
    CHECK(centre_x(v, {1, 3, 5}) == Approx(v.body.x));
    CHECK_FALSE(gait->plan(v));
}

TEST_CASE(
    "wave and ripple swing one leg and two opposite legs at a time, every leg once per cycle") {
    for (auto [name, per_step] : {std::pair{"wave", 1}, std::pair{"ripple", 2}}) {
        INFO(name);
        auto gait = make_gait(name);
        GaitView v = at_rest(0.5);
        std::array<int, 6> swings{};
        int steps = 6 / per_step;
        for (int i = 0; i < steps; ++i) {
            auto p = gait->plan(v);
            REQUIRE(p);
            CHECK(int(p->legs.size()) == per_step);
            if (per_step == 2) CHECK(std::abs(p->legs[0] - p->legs[1]) == 3);  // opposite legs
            for (int l : p->legs) ++swings[std::size_t(l)];
            take(v, *p);
        }
        for (int n : swings) CHECK(n == 1);
    }
}

TEST_CASE("a turn on the spot turns the body and keeps it in place") {
    auto gait = make_gait("tripod");
    GaitView v = at_rest(0);
    v.command.turn_deg_s = 10;
    auto p = gait->plan(v);
    REQUIRE(p);
    CHECK(p->body_goal.heading_deg == Approx(10 * kStrideTime / 2));
    CHECK(std::hypot(p->body_goal.x, p->body_goal.z) < 1e-9);
}

TEST_CASE("make_gait names the gaits it knows") {
    CHECK(gait_names() == std::vector<std::string>{"tripod", "wave", "ripple"});
    CHECK_THROWS_WITH(make_gait("gallop"), "unknown gait 'gallop' (known: tripod, wave, ripple)");
}
