// Headless pictures (Xvfb, Mesa's llvmpipe) compared with committed
// references (tests/viewer/reference/): a one-pixel shift passes, a missing
// part fails. GDL_UPDATE_REFERENCES=1 renews the references; look at them.
#include "support.hpp"

#include "gdl/viewer/lod_forcing.hpp"
#include "gdl/viewer/model_loader.hpp"
#include "gdl/viewer/render.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <osg/ComputeBoundsVisitor>
#include <osg/Group>
#include <osg/NodeVisitor>
#include <osg/Geometry>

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

TEST_CASE(
    "an OBJ is drawn in its own axes (the world converted to OBJ by gdl2gltf renders like the "
    "world), and a DEM's faces without normals are lit by their own normals") {
    ensure_display();
    const std::string dir = scratch_dir("obj_world");
    const std::string obj = dir + "/world.obj";
    REQUIRE(run(quote(std::string(GDL_BINARY_DIR) + "/converters/gdl2gltf") +
                " models/terrain/world.gdl --library models/aquarobot/materials.gdl --library "
                "models/aquarobot/textures.gdl -q -o " +
                quote(obj)) == 0);
    // OSG's OBJ reader turns a file 90 degrees about X unless told not to:
    // the floor stood up as a wall, and the robot on it was drawn in the air.
    gv::LoadedModel source = gv::load_model("models/terrain/world.gdl", robot_libraries());
    gv::LoadedModel converted = gv::load_model(obj, {});
    osg::ComputeBoundsVisitor a, b;
    source.node->accept(a);
    converted.node->accept(b);
    for (int k = 0; k < 3; ++k) {
        CHECK(b.getBoundingBox()._min[k] == Approx(a.getBoundingBox()._min[k]).margin(0.01));
        CHECK(b.getBoundingBox()._max[k] == Approx(a.getBoundingBox()._max[k]).margin(0.01));
    }
    const gdl::Image from_gdl = render(source.node.get()), from_obj = render(converted.node.get());
    // 53 pixels of 172,800 differ, on the rocks: their MTL materials are
    // not the NPSGDL2 ones (no separate ambient). Turned, the floor alone
    // would differ over thousands.
    INFO("pixels differing from the NPSGDL2 world's picture: " << differing_pixels(from_obj,
                                                                                   from_gdl));
    CHECK(differing_pixels(from_obj, from_gdl) <= 3 * kAllowed);

    // A DEM as GIS tools write it: vertices and faces, no normals; here a
    // ridge of two slopes. Each face is lit by its own normal, as NPSGDL2
    // lights a polygon without normals (section 5) and as the STL path does;
    // OSG's default would smooth the ridge's normals into the slopes.
    const std::string dem = dir + "/ridge.obj";
    std::ofstream(dem) << "v 0 0 0\nv 100 0 0\nv 100 50 -100\nv 0 50 -100\nv 0 0 -200\n"
                          "v 100 0 -200\nf 1 2 3\nf 1 3 4\nf 4 3 6\nf 4 6 5\n";
    gv::LoadedModel ridge = gv::load_model(dem, {});
    struct Normals : osg::NodeVisitor {
        std::size_t geometries = 0, normals = 0;
        Normals() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
        void apply(osg::Geometry& g) override {
            ++geometries;
            const auto* n = dynamic_cast<const osg::Vec3Array*>(g.getNormalArray());
            REQUIRE(n);
            const double c = 2 / std::sqrt(5.0), s = 1 / std::sqrt(5.0);
            for (const osg::Vec3& v : *n) {
                ++normals;
                INFO(v.x() << " " << v.y() << " " << v.z());
                CHECK(v.y() == Approx(c).margin(1e-5));            // both slopes rise 1 in 2,
                CHECK(std::abs(v.z()) == Approx(s).margin(1e-5));  // one toward +Z, one -Z
            }
        }
    } visit;
    ridge.node->accept(visit);
    CHECK(visit.geometries == 1);
    CHECK(visit.normals >= 4);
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
