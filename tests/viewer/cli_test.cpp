// gdlview's command line, picking in a real view, and osgconv through the
// osgdb_gdl plugin: what a user runs.
#include "support.hpp"
#include "test_support.hpp"

#include "gdl/imageio.hpp"
#include "gdl/viewer/model_loader.hpp"
#include "gdl/viewer/picking.hpp"
#include "gdl/viewer/render.hpp"

#include <catch2/catch.hpp>
#include <osg/Geometry>
#include <osgDB/ReadFile>
#include <osgViewer/Viewer>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
namespace gv = gdl::viewer;
using namespace gdl::viewer::test;

namespace {

std::string gdlview() { return quote(std::string(GDL_BINARY_DIR) + "/viewer/gdlview"); }

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::size_t triangles(osg::Node* node) {
    struct Count : osg::NodeVisitor {
        Count() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
        void apply(osg::Geometry& g) override {
            for (unsigned i = 0; i < g.getNumPrimitiveSets(); ++i)
                if (g.getPrimitiveSet(i)->getMode() == GL_TRIANGLES)
                    n += g.getPrimitiveSet(i)->getNumIndices() / 3;
        }
        std::size_t n = 0;
    } c;
    node->accept(c);
    return c.n;
}

}  // namespace

TEST_CASE("gdlview --screenshot writes the PNG it was asked for, and nothing else") {
    ensure_display();
    const std::string dir = scratch_dir("shot");
    const std::string out = dir + "/pad.png";
    REQUIRE(
        run(gdlview() +
            " models/aquarobot/foot_pad.gdl --library models/aquarobot/materials.gdl --size 200x150"
            " --screenshot " +
            quote(out)) == 0);
    const gdl::Image png = gdl::osg_image_reader().read(out);
    CHECK(png.width == 200);
    CHECK(png.height == 150);
    CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}

TEST_CASE("gdlview exit codes: usage 1, bad input 2 with file:line:col, unwritable screenshot 3") {
    ensure_display();
    const std::string dir = scratch_dir("codes");
    CHECK(run(gdlview() + " > /dev/null 2>&1") == 1);
    CHECK(run(gdlview() + " models/aquarobot/foot_pad.gdl --size 12 > /dev/null 2>&1") == 1);
    CHECK(run(gdlview() + " --help > /dev/null") == 0);
    // foot_pad.gdl names materials of materials.gdl: without it, an error at its line.
    CHECK(run(gdlview() + " models/aquarobot/foot_pad.gdl --screenshot " + quote(dir + "/x.png") +
              " 2> " + quote(dir + "/err.txt")) == 2);
    CHECK_THAT(slurp(dir + "/err.txt"), Catch::Contains("models/aquarobot/foot_pad.gdl:") &&
                                            Catch::Contains("error: undefined material"));
    CHECK(run(gdlview() + " no/such/file.glb 2> /dev/null") == 2);
    CHECK(run(gdlview() + " models/aquarobot/aquarobot.assembly --size 64x64 --screenshot " +
              quote(dir + "/missing_dir/x.png") + " 2> /dev/null") == 3);
    CHECK(!fs::exists(dir + "/x.png"));
    CHECK(!fs::exists(dir + "/missing_dir"));
}

TEST_CASE("gdlview --help lists the keys") {
    const std::string dir = scratch_dir("help");
    REQUIRE(run(gdlview() + " --help > " + quote(dir + "/help.txt")) == 0);
    const std::string help = slurp(dir + "/help.txt");
    for (const char* key : {"statistics", "wireframe", "normals", "bounding boxes", "texturing",
                            "lighting", "fog", "level of detail", "screenshot", "pick a face"})
        CHECK_THAT(help, Catch::Contains(key));
}

TEST_CASE(
    "clicking the hull picks a primitive of the torso level on screen and names its line and "
    "material") {
    ensure_display();
    gv::LoadedModel robot = gv::load_model("models/aquarobot/aquarobot.assembly", {});
    osgViewer::Viewer viewer;
    osg::ref_ptr<osg::GraphicsContext> gc = gv::make_context(480, 360, true);
    viewer.getCamera()->setGraphicsContext(gc.get());
    viewer.getCamera()->setViewport(0, 0, 480, 360);
    viewer.getCamera()->setProjectionMatrixAsPerspective(30, 480.0 / 360, 1, 10000);
    const gv::ViewPoint v = gv::home_view(robot.node->getBound());
    viewer.getCamera()->setViewMatrixAsLookAt(v.eye, v.center, v.up);
    viewer.setSceneData(robot.node.get());
    viewer.realize();
    viewer.frame();
    // The hull above leg 2's number plate (tests/viewer/reference/robot.png;
    // window y counts from the bottom).
    std::optional<gv::Pick> p = gv::pick(viewer, 240, 225);
    REQUIRE(p);
    INFO(p->description);
    // From 6 m the torso's lod draws its medium level (ranges 1 100 10000):
    // the pick finds the level on screen.
    CHECK_THAT(p->description, Catch::StartsWith("models/aquarobot/torso_lodm.gdl:"));
    CHECK_THAT(p->description, Catch::Contains("material hull_yellow"));
    CHECK(p->highlight.valid());
    // The digit on the plate: the decal layer drawn over the plate, nearest.
    std::optional<gv::Pick> digit = gv::pick(viewer, 240, 190);
    REQUIRE(digit);
    CHECK_THAT(digit->description, Catch::StartsWith("models/aquarobot/numplate2.gdl:"));
    CHECK_THAT(digit->description, Catch::Contains("decal set"));
    // Off the model: nothing.
    CHECK(!gv::pick(viewer, 5, 5));
}

TEST_CASE(
    "gdlview --pick reaches a world seen whole from beyond the camera's far plane, and the same "
    "world 50 km out") {
    ensure_display();
    const std::string dir = scratch_dir("pick_world");
    // The world with its 48 m apron, seen whole from 118 m: beyond the 100 m
    // far plane the camera is given (OSG draws with the planes it computes).
    const std::string libs =
        " --library models/aquarobot/materials.gdl --library models/aquarobot/textures.gdl";
    const std::string far = dir + "/far_world.gdl";
    std::ofstream(far) << "pushmatrix translate 5000000 0 -4000000\nloadunit \""
                       << fs::absolute("models/terrain/world.gdl").string() << "\"\npopmatrix\n";
    for (const std::string& world : {std::string("models/terrain/world.gdl"), far}) {
        INFO(world);
        const gdl::test::RunResult r =
            gdl::test::run(gdlview() + libs + " " + quote(world) + " --screenshot " +
                           quote(dir + "/w.png") + " --pick 640,360 -q");
        CHECK(r.exit_code == 0);
        CHECK_THAT(r.output, Catch::Contains("models/terrain/test_floor.gdl:13:1: polygon of 4 "
                                             "vertices, 2 triangles, node test_floor"));
    }
}

TEST_CASE("osgconv converts a .gdl and an .assembly through the osgdb_gdl plugin") {
    const std::string dir = scratch_dir("osgconv");
    const std::string env = "OSG_LIBRARY_PATH=" + quote(std::string(GDL_BINARY_DIR) + "/lib") + " ";
    REQUIRE(run(env + "osgconv -O " +
                quote("library=models/aquarobot/materials.gdl;models/aquarobot/textures.gdl") +
                " models/terrain/world.gdl " + quote(dir + "/world.osgt") + " > /dev/null") == 0);
    REQUIRE(run(env + "osgconv models/aquarobot/aquarobot.assembly " + quote(dir + "/robot.osgb") +
                " > /dev/null") == 0);
    // Read back by OSG's own serializer: the triangles the builder made.
    gv::ModelSources libs;
    libs.libraries = {"models/aquarobot/materials.gdl", "models/aquarobot/textures.gdl"};
    gv::LoadedModel world = gv::load_model("models/terrain/world.gdl", libs);
    osg::ref_ptr<osg::Node> back = osgDB::readRefNodeFile(dir + "/world.osgt");
    REQUIRE(back);
    CHECK(triangles(back.get()) == world.stats.triangles);
    osg::ref_ptr<osg::Node> robot = osgDB::readRefNodeFile(dir + "/robot.osgb");
    REQUIRE(robot);
    CHECK(triangles(robot.get()) > 13000);  // both levels of detail are kept
    // A bad model fails osgconv with the parser's diagnostic.
    CHECK(run(env + "osgconv models/terrain/world.gdl " + quote(dir + "/bad.osgt") + " > " +
              quote(dir + "/err.txt") + " 2>&1") != 0);
    CHECK_THAT(slurp(dir + "/err.txt"),
               Catch::Contains("test_floor.gdl:8:13: error: undefined material 'sand'"));
}

TEST_CASE("the installed plugin decodes textures with the module installed beside it") {
    const std::string dir = scratch_dir("plugin-install");
    REQUIRE(run(quote(CMAKE_COMMAND) + " --install " + quote(GDL_BINARY_DIR) + " --prefix " +
                quote(dir) + " > /dev/null") == 0);
    const std::string plugins = dir + "/lib/osgPlugins-3.6.5";
    // The dynamic loader's log names the file each library is mapped from.
    REQUIRE(run("LD_DEBUG=files OSG_LIBRARY_PATH=" + quote(dir + "/lib") + " osgconv " +
                "tests/converters/data/textures.gdl " + quote(dir + "/t.osgt") + " > " +
                quote(dir + "/log.txt") + " 2>&1") == 0);
    const std::string log = slurp(dir + "/log.txt");
    CHECK_THAT(log, Catch::Contains("file=" + plugins + "/osgdb_gdl.so"));
    CHECK_THAT(log, Catch::Contains("file=" + plugins + "/libgdl_osg_images.so"));
    CHECK_THAT(log, !Catch::Contains("/modules/libgdl_osg_images.so"));
    // Every one of the file's images, read back from OSG's own format.
    const std::string written = slurp(dir + "/t.osgt");
    std::size_t images = 0;
    for (std::size_t at = written.find("osg::Image"); at != std::string::npos;
         at = written.find("osg::Image", at + 1))
        ++images;
    CHECK(images >= 8);
}
