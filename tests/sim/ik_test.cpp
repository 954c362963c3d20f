// The leg's inverse solution against its forward kinematics, the joint and
// ball-joint limits the assembly names.
#include "gdl/sim/leg_kinematics.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using gdl::Vec3d;
using gdl::sim::LegAngles;
using gdl::sim::LegFault;
using gdl::sim::LegKinematics;

namespace {
const char* kAssembly = "models/aquarobot/aquarobot.assembly";
}

TEST_CASE(
    "the inverse solution returns to over 10,000 random reachable ball-joint positions within a "
    "micrometre") {
    gdl::Assembly a = gdl::read_assembly(kAssembly);
    LegKinematics k(a);
    std::mt19937_64 rng(1994);
    std::uniform_real_distribution<double> yaw(-45, 45), pitch(-45, 75), knee(5, 179),
        body(-200, 200), att(-15, 15), height(60, 140);
    double worst = 0;
    int solved = 0;
    for (int i = 0; i < 14000; ++i) {
        gdl::Posture p = gdl::rest_posture(a);
        k.set_body_pose(p, Vec3d(body(rng), height(rng), body(rng)), 4 * body(rng), att(rng),
                        att(rng));
        int leg = i % 6;
        LegAngles q{yaw(rng), pitch(rng), knee(rng)};
        k.set_angles(p, leg, q);
        Vec3d target = k.ankle_position(p, leg);
        // The thesis' solution (a yaw from the top view, then the law of
        // cosines) covers the leg's working space: the ball joint outward of
        // joint 2, the knee bent downward. Folded back past joint 2 is not it.
        Vec3d j1 = k.joint_position(p, leg, 0), j2 = k.joint_position(p, leg, 1);
        Vec3d out = j2 - j1;
        if ((target - j1).dot(out) <= out.squaredNorm()) continue;
        auto s = k.solve(p, leg, target);
        INFO("leg " << leg + 1 << " angles " << q.yaw << " " << q.pitch << " " << q.knee);
        REQUIRE(s);
        k.set_angles(p, leg, *s);
        worst = std::max(worst, (k.ankle_position(p, leg) - target).norm());
        ++solved;
    }
    CHECK(solved >= 10000);
    CHECK(worst < 1e-4);  // cm: one micrometre
    CHECK(worst > 0);     // measured, not skipped
}

TEST_CASE("a target past a joint's limit is named, not clamped; one out of reach is out of reach") {
    gdl::Assembly a = gdl::read_assembly(kAssembly);
    LegKinematics k(a);
    gdl::Posture p = gdl::rest_posture(a);
    // 60 degrees of yaw: the angles exist, the shoulder's limit is 45.
    gdl::Posture q = p;
    k.set_angles(q, 0, {60, 3.3, 86.5});
    auto s = k.solve_limited(p, 0, k.ankle_position(q, 0));
    CHECK(s.fault == LegFault::YawLimit);
    CHECK(s.angles.yaw == Approx(60).margin(1e-6));  // the unlimited solution, for the report
    CHECK(k.solve_limited(p, 0, Vec3d(400, 0, 0)).fault == LegFault::OutOfReach);
    CHECK(k.solve_limited(p, 0, k.ankle_position(p, 0)).ok());
}

TEST_CASE(
    "the assembly's balljoint statement gives each pad a 30-degree limit, and a tilt past it is "
    "turned back") {
    gdl::Assembly a = gdl::read_assembly(kAssembly);
    LegKinematics k(a);
    for (int leg = 0; leg < 6; ++leg) CHECK(k.ball_joint_limit(leg) == 30);
    Vec3d axis(0, 1, 0);
    Vec3d steep = Vec3d(std::sin(50 * M_PI / 180), std::cos(50 * M_PI / 180), 0);
    Vec3d n = gdl::sim::limit_tilt(steep, axis, 30);
    CHECK(std::acos(n.dot(axis)) * 180 / M_PI == Approx(30).margin(1e-9));
    CHECK(n.z() == Approx(0).margin(1e-12));
    CHECK(n.x() > 0);  // tilted the same way, only less
    Vec3d mild = Vec3d(std::sin(0.3), std::cos(0.3), 0);
    CHECK((gdl::sim::limit_tilt(mild, axis, 30) - mild).norm() < 1e-15);
}

TEST_CASE("a balljoint on a frame that is not free is an error at its name") {
    auto parse = [](const char* text) {
        return gdl::parse_assembly(text, "t.assembly", "models/aquarobot");
    };
    CHECK_THROWS_WITH(
        parse("assembly t\nroot w\nscs a w\nballjoint a 30\n"),
        Catch::Contains("t.assembly:4:11: error: the ball joint's frame 'a' is not a free frame"));
    CHECK_THROWS_WITH(
        parse("assembly t\nroot w\nfree f w\nballjoint f 95\n"),
        Catch::Contains(
            "t.assembly:4:13: error: a ball-joint limit must lie between 0 and 90 degrees"));
    gdl::Assembly ok = parse("assembly t\nroot w\nfree f w\nballjoint f 25\n");
    CHECK(ok.frames[std::size_t(ok.frame("f"))].tilt_limit == 25);
}
