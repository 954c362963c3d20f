// Headless pictures (Xvfb, Mesa's llvmpipe) compared with committed
// references (tests/viewer/reference/): a one-pixel shift passes, a missing
// part fails. GDL_UPDATE_REFERENCES=1 renews the references; look at them.
#include "support.hpp"

#include "gdl/viewer/lod_forcing.hpp"
#include "gdl/viewer/model_loader.hpp"
#include "gdl/viewer/render.hpp"

#include <catch2/catch.hpp>
#include <osg/Group>

namespace gv = gdl::viewer;
using namespace gdl::viewer::test;

namespace {

// More than this many differing pixels (of 480x360) fails a comparison.
constexpr std::size_t kAllowed = 40;

gv::ModelSources robot_libraries() {
    gv::ModelSources s;
    s.libraries = {"models/aquarobot/materials.gdl", "models/aquarobot/textures.gdl"};
    return s;
}

gdl::Image render(osg::Node* node) {
    gv::Snapshot shot;
    shot.width = 480;
    shot.height = 360;
    return gv::render_offscreen(node, shot);
}

// lod_level: -1 by distance (the assembly's ranges), k level k everywhere.
gdl::Image render_robot(const std::string& hide_frame = {}, int lod_level = -1) {
    gv::LoadedModel robot = gv::load_model("models/aquarobot/aquarobot.assembly", {});
    gv::LodForcing(robot.node.get()).set(lod_level);
    if (!hide_frame.empty())
        robot.assembly->frame(robot.assembly->assembly().frame(hide_frame))->setNodeMask(0);
    return render(robot.node.get());
}

}  // namespace

TEST_CASE("a robot part renders like its reference picture") {
    ensure_display();
    gv::LoadedModel part = gv::load_model("models/aquarobot/upper_leg_lodh.gdl", robot_libraries());
    const gdl::Image got = render(part.node.get());
    CHECK(differing_pixels(got, reference("upper_leg", got)) <= kAllowed);
}

TEST_CASE("the assembled robot renders like its reference picture") {
    ensure_display();
    const gdl::Image got = render_robot();
    CHECK(differing_pixels(got, reference("robot", got)) <= kAllowed);
}

TEST_CASE("the comparison passes a picture moved by one pixel and fails one with a foot missing") {
    ensure_display();
    const gdl::Image got = render_robot();
    const gdl::Image ref = reference("robot", got);
    CHECK(differing_pixels(shifted(got, 1, 0), ref) <= kAllowed);
    CHECK(differing_pixels(shifted(got, -1, 1), ref) <= kAllowed);
    // Two pixels is no longer "the same picture".
    CHECK(differing_pixels(shifted(got, 4, 0), ref) > kAllowed);
    const gdl::Image footless = render_robot("leg4.foot");
    const std::size_t missing = differing_pixels(footless, ref);
    INFO("pixels differing without leg 4's foot pad: " << missing);
    CHECK(missing > 5 * kAllowed);
}

TEST_CASE("the robot on the textured world renders like its reference picture") {
    ensure_display();
    gv::LoadedModel world = gv::load_model("models/terrain/world.gdl", robot_libraries());
    gv::LoadedModel robot = gv::load_model("models/aquarobot/aquarobot.assembly", {});
    osg::ref_ptr<osg::Group> both = new osg::Group;
    both->addChild(world.node.get());
    both->addChild(robot.node.get());
    const gdl::Image got = render(both.get());
    CHECK(differing_pixels(got, reference("world", got)) <= kAllowed);
}

TEST_CASE("the robot converted to .glb by gdl2gltf renders like its reference picture") {
    ensure_display();
    const std::string dir = scratch_dir("glb");
    const std::string glb = dir + "/aquarobot.glb";
    REQUIRE(run(quote(std::string(GDL_BINARY_DIR) + "/converters/gdl2gltf") +
                " models/aquarobot/aquarobot.assembly -q -o " + quote(glb)) == 0);
    gv::LoadedModel robot = gv::load_model(glb, {});
    const gdl::Image got = render(robot.node.get());
    CHECK(differing_pixels(got, reference("robot_glb", got)) <= kAllowed);
    // The conversion looks like its source: the viewer reads back the
    // NPSGDL2 material gdl2gltf keeps in extras.gdl (ambient, specular,
    // shininess), which glTF and assimp have no field for. glTF has no
    // level of detail: gdl2gltf writes the most detailed level.
    const gdl::Image source = render_robot({}, 0);
    INFO("pixels differing from the .assembly's picture: " << differing_pixels(got, source));
    CHECK(differing_pixels(got, source) <= kAllowed);
}
