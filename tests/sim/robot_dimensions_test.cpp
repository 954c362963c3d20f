// The assembled Aquarobot against its dimensions (AQUAROBOT.md: LINK0..4,
// FOOTPAD_RADIUS, ROBOT_HEIGHT, FOOT_RADIUS), within 1 mm, both through the
// kinematics and through the geometry of the built scene.
#include "gdl/sim/leg_kinematics.hpp"
#include "../models/model_support.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace models_test;

namespace {

constexpr double kMm = 0.1;  // cm
const char* kAssembly = "models/aquarobot/aquarobot.assembly";

double horizontal(const gdl::Vec3d& p) { return std::hypot(p.x(), p.z()); }

gdl::Vec3d leg_direction(int leg) {
    // Legs at 60-degree steps from +X, turning about the robotics Z (down):
    // in GDL's world, +X toward +Z.
    double a = leg * M_PI / 3;
    return gdl::Vec3d(std::cos(a), 0, std::sin(a));
}

}  // namespace

TEST_CASE(
    "at rest the joints lie at the link lengths, and the ball joints 3 cm above the floor at 109 "
    "cm") {
    gdl::Assembly a = gdl::read_assembly(kAssembly);
    gdl::sim::LegKinematics k(a);
    gdl::Posture p = gdl::rest_posture(a);
    CHECK(k.link(0) == Approx(37.5));
    CHECK(k.link(1) == Approx(20));
    CHECK(k.link(2) == Approx(52));
    CHECK(k.link(3) == Approx(102));
    for (int leg = 0; leg < 6; ++leg) {
        INFO("leg " << leg + 1);
        gdl::Vec3d j1 = k.joint_position(p, leg, 0), j2 = k.joint_position(p, leg, 1);
        gdl::Vec3d j3 = k.joint_position(p, leg, 2), ball = k.ankle_position(p, leg);
        CHECK((j1 - gdl::Vec3d(0, 102, 0) - 37.5 * leg_direction(leg)).norm() < kMm);
        CHECK((j2 - j1).norm() == Approx(20).margin(kMm));
        CHECK((j3 - j2).norm() == Approx(52).margin(kMm));
        CHECK((ball - j3).norm() == Approx(102).margin(kMm));
        CHECK((ball - gdl::Vec3d(0, 3, 0) - 109 * leg_direction(leg)).norm() < kMm);
        // The foot pad frame (hung from the world) sits on the ball joint.
        gdl::Vec3d pad =
            gdl::world_transforms(a, p)[std::size_t(k.foot_frame(leg))].block<3, 1>(0, 3);
        CHECK((pad - ball).norm() < kMm);
    }
}

TEST_CASE("a straight leg reaches 211.5 cm from the body axis at the shoulder's height") {
    gdl::Assembly a = gdl::read_assembly(kAssembly);
    gdl::sim::LegKinematics k(a);
    gdl::Posture p = gdl::rest_posture(a);
    for (int leg = 0; leg < 6; ++leg) {
        k.set_angles(p, leg, {0, 0, 180});
        gdl::Vec3d ball = k.ankle_position(p, leg);
        CHECK(horizontal(ball) == Approx(37.5 + 20 + 52 + 102).margin(kMm));
        CHECK(ball.y() == Approx(102).margin(kMm));
    }
}

TEST_CASE("inverse kinematics finds the rest angles and returns to any reachable ball position") {
    gdl::Assembly a = gdl::read_assembly(kAssembly);
    gdl::sim::LegKinematics k(a);
    gdl::Posture rest = gdl::rest_posture(a);
    for (int leg = 0; leg < 6; ++leg) {
        auto q = k.solve(rest, leg, k.ankle_position(rest, leg));
        REQUIRE(q);
        CHECK(q->yaw == Approx(0).margin(1e-6));
        CHECK(q->pitch == Approx(a.frames[std::size_t(k.joint_frame(leg, 1))].rest).margin(1e-6));
        CHECK(q->knee == Approx(a.frames[std::size_t(k.joint_frame(leg, 2))].rest).margin(1e-6));
    }
    // A step: the ball joint 20 cm up (MAX_FOOT_LIFT), 25 cm along, body moved.
    gdl::Posture p = rest;
    k.set_body_position(p, gdl::Vec3d(10, 102, -5));
    for (int leg = 0; leg < 6; ++leg) {
        gdl::Vec3d target = gdl::Vec3d(25, 23, 0) + 109 * leg_direction(leg);
        auto q = k.solve(p, leg, target);
        REQUIRE(q);
        k.set_angles(p, leg, *q);
        CHECK((k.ankle_position(p, leg) - target).norm() < 1e-3 * kMm);
    }
    CHECK_FALSE(k.solve(p, 0, gdl::Vec3d(400, 0, 0)));  // beyond 211.5 cm
}

TEST_CASE("the built scene's geometry sits at the joints: pins on the axes, pads on the floor") {
    gdl::Assembly a = gdl::read_assembly(kAssembly);
    gdl::sim::LegKinematics k(a);
    gdl::Posture p = gdl::rest_posture(a);
    gdl::AssemblySceneOptions o;
    o.load = load_options();
    gdl::Diagnostics diags;
    gdl::Scene s = gdl::build_scene(a, p, o, &diags);
    CHECK(diags.warning_count() == 0);
    REQUIRE(s.roots.size() == 1);
    CHECK(s.nodes[s.roots[0]].name == "world");

    for (int leg = 0; leg < 6; ++leg) {
        std::string L = "leg" + std::to_string(leg + 1);
        INFO(L);
        // The pin in the shoulder link's clevis is joint 2's axis; the one in
        // the upper leg's, joint 3's: their centres are the joints.
        for (auto [frame, part, joint] :
             {std::tuple{".shoulder", "shoulder_h", 1}, std::tuple{".hip", "upper_leg_h", 2}}) {
            int n = find_node(s, L + frame + ":" + part);
            REQUIRE(n >= 0);
            int pin = -1;
            gdl::for_each_shown(s, std::uint32_t(n), [&](const gdl::ShownNode& c) {
                if (c.parent != n) return;  // the part's own units: its pins
                gdl::Box b;
                for (const gdl::Vec3f& q : s.nodes[c.content].positions)
                    b.extend((c.world * q.cast<double>().homogeneous()).head<3>());
                gdl::Vec3d centre = (b.min + b.max) / 2;
                if ((centre - k.joint_position(p, leg, joint)).norm() < kMm) pin = int(c.node);
            });
            CHECK(pin >= 0);
        }
        // The pad: radius 22.5 about the ball joint's vertical, sole on the floor.
        int pad = find_node(s, L + ".foot:foot_pad");
        REQUIRE(pad >= 0);
        gdl::Vec3d ball = k.ankle_position(p, leg);
        double r = 0, low = 1e9;
        for (const auto& q : world_positions(s, std::uint32_t(pad), true)) {
            r = std::max(r, std::hypot(q.x() - ball.x(), q.z() - ball.z()));
            low = std::min(low, q.y());
        }
        CHECK(r == Approx(22.5).margin(kMm));
        CHECK(low == Approx(0).margin(kMm));
        // The lower leg reaches along its axis to the ball joint's socket,
        // 2.2 cm short of the ball's centre.
        int lower = find_node(s, L + ".knee:lower_leg_h");
        REQUIRE(lower >= 0);
        gdl::Vec3d knee = k.joint_position(p, leg, 2), axis = (ball - knee).normalized();
        double reach = 0;
        for (const auto& q : world_positions(s, std::uint32_t(lower), false))
            reach = std::max(reach, (q - knee).dot(axis));
        CHECK(reach == Approx(102 - 2.2).margin(kMm));
    }
    // The camera boom's base stands 87 cm above the torso origin (189 cm up).
    int boom = find_node(s, "boom_base");
    REQUIRE(boom >= 0);
    CHECK((gdl::world_transform(s, std::uint32_t(boom)).block<3, 1>(0, 3) - gdl::Vec3d(0, 189, 0))
              .norm() < kMm);
}

TEST_CASE("the built scene is the part tree: a node per frame, transforms relative to the parent") {
    gdl::Assembly a = gdl::read_assembly(kAssembly);
    gdl::Posture p = gdl::rest_posture(a);
    p.set_angle(a, "leg2.hip", 30);
    gdl::AssemblySceneOptions o;
    o.load = load_options();
    o.lod_level = 1;
    gdl::Scene s = gdl::build_scene(a, p, o);
    std::vector<gdl::Mat4d> w = gdl::world_transforms(a, p);
    for (std::size_t f = 0; f < a.frames.size(); ++f) {
        int n = find_node(s, a.frames[f].name);
        INFO(a.frames[f].name);
        REQUIRE(n >= 0);
        CHECK((gdl::world_transform(s, std::uint32_t(n)) - w[f]).norm() < 1e-9);
        if (a.frames[f].parent >= 0)
            CHECK(s.nodes[std::size_t(s.nodes[std::size_t(n)].parent)].name ==
                  a.frames[std::size_t(a.frames[f].parent)].name);
    }
    // lod_level 1: a converter shows the medium parts, not the detailed ones.
    std::set<std::string> shown;
    gdl::for_each_shown(s, [&](const gdl::ShownNode& n) { shown.insert(s.nodes[n.node].name); });
    CHECK(shown.count("leg4.knee:lower_leg_m") == 1);
    CHECK(shown.count("leg4.knee:lower_leg_h") == 0);
    int pads = 0;
    for (const auto& n : s.nodes)
        pads += n.name.size() > 9 && n.name.compare(n.name.size() - 9, 9, ":foot_pad") == 0;
    CHECK(pads == 6);
}
