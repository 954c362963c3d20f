// The example's free gait drives the simulation like the library's own.
#include "free_gait.hpp"

#include "gdl/sim/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace gdl::sim;

TEST_CASE(
    "a gait written outside sim/ walks the robot: every leg steps, five feet stay down, no IK "
    "failure") {
    SimSettings s;
    s.world = WorldFiles{{"tests/sim/data/flat.gdl"}, {}, {}, {}};
    Simulation sim(s);
    sim.set_gait(std::make_unique<example::FreeGait>());
    CHECK(sim.gait().name() == "free");
    std::array<int, 6> lifts{};
    std::array<bool, 6> was_down{};
    was_down.fill(true);
    int fewest = 6;
    for (int i = 0; i < 600; ++i) {
        sim.step();
        const FrameRecord& f = sim.frame();
        fewest = std::min(fewest, f.feet_in_contact);
        for (std::size_t l = 0; l < 6; ++l) {
            if (was_down[l] && !f.feet[l].contact) ++lifts[l];
            was_down[l] = f.feet[l].contact;
        }
    }
    CHECK(fewest == 5);
    for (int n : lifts) CHECK(n >= 5);
    CHECK(sim.counters().ik_failures == 0);
    CHECK(sim.frame().body_pos.x() == Approx(0.6 * kMaxSpeed * 20).epsilon(0.05));
    CHECK(sim.frame().stability_margin_cm > 0);
}

TEST_CASE("the free gait takes over from the tripod while walking") {
    SimSettings s;
    s.world = WorldFiles{{"tests/sim/data/flat.gdl"}, {}, {}, {}};
    Simulation sim(s);
    for (int i = 0; i < 100; ++i) sim.step();
    sim.set_gait(std::make_unique<example::FreeGait>());
    double x0 = sim.frame().body_pos.x();
    for (int i = 0; i < 300; ++i) sim.step();
    CHECK(sim.counters().ik_failures == 0);
    CHECK(sim.frame().body_pos.x() - x0 > 150);
}
