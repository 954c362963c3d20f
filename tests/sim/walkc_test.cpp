// The tripod against walk.C (Goetz 1994, appendix B), whatever the foot
// placement: each step takes the body STRIDE_TIME x velocity, the swinging
// feet twice that, lifted min(MAX_FOOT_LIFT, D sin(pi d / D)), and the step
// ends when the body reaches its goal. The 1994 placement only sets the pad
// where it lands. Measured as a user would, from the frames: leg 1's
// lift-offs and touchdowns after the start-up.
#include "gdl/sim/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace gdl::sim;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Swing {
    double lift_off = 0, touchdown = 0;  // s
    double lift = 0;                     // the sole's highest over its lift-off height, cm
    double carried = 0;                  // horizontal, lift-off to touchdown, cm
    double drop = 0;                     // the sole's fall in its last frame in the air, cm
};

struct Walk {
    std::vector<Swing> swings;  // leg 1's, after the start-up
    int longest_all_down = 0;   // frames in a row with all six feet down, after the start-up
    double distance = 0;        // body, horizontal, cm
    long early_contacts = 0;
    std::string stop_reason;
};

Walk walk(const SimSettings& settings, double seconds, double startup_s = 4.5) {
    Simulation sim(settings);
    Walk w;
    const gdl::Vec3d start = sim.frame().body_pos;
    FootState last = sim.frame().feet[0];
    Swing cur;
    gdl::Vec3d stood = last.sole;
    bool in_air = false;
    int all_down = 0;
    const long frames = std::lround(seconds / settings.dt);
    for (long i = 0; i < frames && !sim.stopped(); ++i) {
        sim.step();
        const FrameRecord& f = sim.frame();
        const FootState& foot = f.feet[0];
        if (last.contact && !foot.contact) {
            cur = Swing{};
            cur.lift_off = f.t;
            stood = last.sole;
            in_air = true;
        }
        if (in_air && !foot.contact) cur.lift = std::max(cur.lift, foot.sole.y() - stood.y());
        if (in_air && foot.contact) {
            cur.touchdown = f.t;
            cur.drop = last.sole.y() - foot.sole.y();
            cur.carried = std::hypot(foot.sole.x() - stood.x(), foot.sole.z() - stood.z());
            in_air = false;
            if (cur.lift_off > startup_s) w.swings.push_back(cur);
        }
        all_down = f.feet_in_contact == 6 ? all_down + 1 : 0;
        if (f.t > startup_s) w.longest_all_down = std::max(w.longest_all_down, all_down);
        last = foot;
    }
    const gdl::Vec3d end = sim.frame().body_pos;
    w.distance = std::hypot(end.x() - start.x(), end.z() - start.z());
    w.early_contacts = sim.counters().early_contacts;
    w.stop_reason = sim.stop_reason();
    return w;
}

SimSettings flat(const char* placement, double speed) {
    SimSettings s;
    s.world = WorldFiles{{"tests/sim/data/flat.gdl"}, {}, {}, {}};
    s.placement = placement;
    s.speed = speed;
    return s;
}

}  // namespace

TEST_CASE(
    "on flat ground the tripod walks walk.C's step at 20, 60 and 100% in both placements: period, "
    "swing, lift, stride, and a touchdown no harder than the sine's last frame") {
    for (const char* placement : {"1994", "improved"}) {
        for (double speed : {0.2, 0.6, 1.0}) {
            INFO(placement << " placement, " << speed * 100 << "% of MAX_SPEED");
            SimSettings s = flat(placement, speed);
            Walk w = walk(s, 30);
            INFO("stop reason: " << w.stop_reason);
            REQUIRE(w.swings.size() >= 7);
            // walk.C: the body covers D = STRIDE_TIME x v a step, the feet
            // 2D; the lift is D sin(pi d / D) capped at MAX_FOOT_LIFT, and
            // its last frame is the sine one frame before its end.
            const double v = speed * kMaxSpeed, D = kStrideTime * v;
            const double last_frame = D * std::sin(kPi * v * s.dt / D);
            for (std::size_t k = 0; k < w.swings.size(); ++k) {
                const Swing& sw = w.swings[k];
                INFO("swing " << k << " lifting off at t = " << sw.lift_off << " s");
                if (k > 0)
                    CHECK(sw.lift_off - w.swings[k - 1].lift_off ==
                          Approx(2 * kStrideTime).margin(1.01 * s.dt));
                CHECK(sw.touchdown - sw.lift_off == Approx(kStrideTime).margin(1.01 * s.dt));
                CHECK(sw.lift == Approx(std::min(kMaxFootLift, D)).margin(0.05 * D));
                CHECK(sw.carried == Approx(2 * D).margin(0.5));
                CHECK(sw.drop <= last_frame + 0.05);
                CHECK(sw.drop >= 0);
            }
            // No pause with every foot down while walking: the next tripod
            // lifts off the frame after the last one lands.
            CHECK(w.longest_all_down <= 1);
            CHECK(w.distance == Approx(v * 30).epsilon(0.06));
        }
    }
}

TEST_CASE(
    "an early contact of the 1994 placement is counted, and the swing still ends where walk.C "
    "ends it") {
    // The thesis' segments reach 12 cm below the sole and report contact
    // within 6 cm of the ground: a foot on its way down finds the ground
    // before the sine has brought it there.
    Walk w = walk(flat("1994", 0.6), 20);
    CHECK(w.early_contacts > 0);
    REQUIRE_FALSE(w.swings.empty());
    for (const Swing& sw : w.swings)
        CHECK(sw.carried == Approx(2 * kStrideTime * 0.6 * kMaxSpeed).margin(0.5));
}

TEST_CASE(
    "over 8 cm terraces, one every 120 cm, both placements make 90% of the commanded distance, "
    "up and down") {
    for (const char* placement : {"1994", "improved"}) {
        for (double heading : {0.0, 180.0}) {
            INFO(placement << " placement, heading " << heading
                           << (heading == 0 ? " (up)" : " (down)"));
            SimSettings s;
            s.world = WorldFiles{{"tests/sim/data/terraces.gdl"}, {}, {}, {}};
            s.placement = placement;
            s.heading_deg = heading;
            Walk w = walk(s, 60);
            INFO("stop reason: " << w.stop_reason);
            CHECK(w.stop_reason.empty());
            CHECK(w.distance >= 0.9 * 0.6 * kMaxSpeed * 60);
        }
    }
}
