// gdl/assembly_scene.hpp on the Aquarobot: loaded once, frames and nodes
// mapped both ways, each part stored once, every lod level kept, postures
// set in place.
#include "gdl/assembly_scene.hpp"
#include "gdl/scene_geometry.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

namespace {
const char* const kAssembly = "models/aquarobot/aquarobot.assembly";
}  // namespace

TEST_CASE("every frame has a node named like it, and the node knows its frame") {
    const gdl::Assembly a = gdl::read_assembly(kAssembly);
    const gdl::AssemblyScene live = gdl::AssemblyScene::load(a);
    const gdl::Scene& s = live.scene();
    CHECK(gdl::validate(s).empty());
    REQUIRE(s.roots.size() == 1);
    CHECK(int(s.roots[0]) == live.node_of_frame(0));
    int frames_seen = 0;
    for (std::size_t n = 0; n < s.nodes.size(); ++n) {
        const int f = live.frame_of_node(int(n));
        if (f < 0) continue;
        ++frames_seen;
        CHECK(live.node_of_frame(f) == int(n));
        CHECK(s.nodes[n].name == a.frames[std::size_t(f)].name);
        const int parent = a.frames[std::size_t(f)].parent;
        CHECK(s.nodes[n].parent == (parent < 0 ? -1 : live.node_of_frame(parent)));
    }
    CHECK(frames_seen == int(a.frames.size()));
}

TEST_CASE("a part hung on six legs is stored once and shown six times") {
    const gdl::Assembly a = gdl::read_assembly(kAssembly);
    const gdl::AssemblyScene live = gdl::AssemblyScene::load(a);
    const gdl::Scene& s = live.scene();
    const int pad = live.node_of_part(a.find_part("foot_pad"));
    REQUIRE(pad >= 0);
    CHECK_FALSE(s.nodes[std::size_t(pad)].positions.empty());
    int instances = 0;
    for (const gdl::Node& n : s.nodes) {
        if (n.instance_of != pad) continue;
        ++instances;
        CHECK(n.positions.empty());
        CHECK(n.name.size() > 9);
        CHECK(n.name.substr(n.name.size() - 9) == ":foot_pad");
    }
    CHECK(instances == 6);
    int shown = 0;
    gdl::for_each_shown(s, [&](const gdl::ShownNode& n) { shown += int(n.content) == pad; });
    CHECK(shown == 6);
}

TEST_CASE(
    "each lod keeps its ranges and all its levels; a converter's level is fixed by the options") {
    const gdl::Assembly a = gdl::read_assembly(kAssembly);
    gdl::AssemblySceneOptions o;
    o.lod_level = 7;  // clamped to each lod's last level
    const gdl::AssemblyScene live = gdl::AssemblyScene::load(a, o);
    const gdl::Scene& s = live.scene();
    std::size_t hung = 0;
    for (const gdl::AssemblyFrame& f : a.frames) hung += f.lods.size();
    REQUIRE(live.lods().size() == hung);
    for (const gdl::LodSwitch& sw : live.lods()) {
        const gdl::AssemblyLod& lod = a.lods[std::size_t(sw.lod)];
        INFO(lod.name);
        CHECK(sw.ranges == lod.ranges);
        REQUIRE(sw.levels.size() == lod.parts.size());
        const gdl::Node& node = s.nodes[sw.node];
        CHECK(node.lod_ranges == lod.ranges);
        CHECK(node.children == sw.levels);
        CHECK(node.parent == live.node_of_frame(sw.frame));
        CHECK(node.fixed_level == int(lod.parts.size()) - 1);
        for (std::size_t l = 0; l < sw.levels.size(); ++l)
            CHECK(s.nodes[sw.levels[l]].instance_of == live.node_of_part(lod.parts[l]));
    }
}

TEST_CASE("set_posture moves the frames as forward kinematics does, and only their transforms") {
    const gdl::Assembly a = gdl::read_assembly(kAssembly);
    gdl::AssemblyScene live = gdl::AssemblyScene::load(a);
    const gdl::Scene& s = live.scene();
    const std::size_t nodes = s.nodes.size();
    const int pad = live.node_of_part(a.find_part("foot_pad"));
    const gdl::Vec3f* geometry = s.nodes[std::size_t(pad)].positions.data();

    gdl::Posture p = gdl::rest_posture(a);
    p.set_angle(a, "leg2.hip", 30);
    p.set_angle(a, "leg5.knee", -40);
    p.placements[std::size_t(a.frame("body"))].block<3, 1>(0, 3) += gdl::Vec3d(5, 10, -3);
    live.set_posture(p);

    const std::vector<gdl::Mat4d> expect = gdl::world_transforms(a, p);
    for (std::size_t f = 0; f < a.frames.size(); ++f) {
        INFO(a.frames[f].name);
        CHECK(live.world_transform(int(f)) == expect[f]);
        const gdl::Mat4d in_scene =
            gdl::world_transform(s, std::uint32_t(live.node_of_frame(int(f))));
        CHECK((in_scene - expect[f]).cwiseAbs().maxCoeff() < 1e-9);
    }
    CHECK(live.posture().angle(a, "leg5.knee") == -40);
    CHECK(s.nodes.size() == nodes);
    CHECK(s.nodes[std::size_t(pad)].positions.data() == geometry);  // not reloaded or copied

    live.set_posture(gdl::rest_posture(a));
    const gdl::Scene rebuilt = gdl::build_scene(a, gdl::rest_posture(a));
    CHECK(s.bounding_box().min == rebuilt.bounding_box().min);
    CHECK(s.bounding_box().max == rebuilt.bounding_box().max);
}

TEST_CASE("a posture of another assembly's length is an error that says so") {
    const gdl::Assembly a = gdl::read_assembly(kAssembly);
    gdl::AssemblyScene live = gdl::AssemblyScene::load(a);
    gdl::Posture p = gdl::rest_posture(a);
    p.angles.pop_back();
    CHECK_THROWS_WITH(live.set_posture(p), Catch::Matchers::Contains("frames"));
    CHECK(live.world_transform(0) == gdl::Mat4d::Identity());
}
