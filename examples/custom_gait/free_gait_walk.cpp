// free_gait_walk: the Aquarobot walks 20 s over the bundled world with the
// example's free gait and prints where it got to.
#include "free_gait.hpp"

#include "gdl/sim/simulation.hpp"

#include <cstdio>
#include <exception>

int main() {
    try {
        gdl::sim::Simulation sim(gdl::sim::SimSettings{});
        sim.set_gait(std::make_unique<example::FreeGait>());
        for (int i = 0; i < 600 && !sim.stopped(); ++i) sim.step();
        const auto& f = sim.frame();
        std::printf(
            "free gait: %.1f s, body at (%.1f, %.1f, %.1f) cm, %ld touchdowns, %ld IK failures\n",
            sim.time(), f.body_pos.x(), f.body_pos.y(), f.body_pos.z(), sim.counters().touchdowns,
            sim.counters().ik_failures);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "free_gait_walk: %s\n", e.what());
        return 2;
    }
}
