// The builder from the scene model to OSG, checked on the graph it makes
// (no display needed).
#include "gdl/imageio.hpp"
#include "gdl/session.hpp"
#include "gdl/viewer/assembly_graph.hpp"
#include "gdl/viewer/local_origin.hpp"
#include "gdl/viewer/scene_graph.hpp"

#include <catch2/catch.hpp>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/MatrixTransform>
#include <osg/PolygonOffset>
#include <osg/TexEnv>
#include <osg/TexGen>
#include <osg/Texture2D>

#include <utility>

namespace gv = gdl::viewer;

namespace {

std::shared_ptr<gdl::Scene> load_text(const std::string& text,
                                      const std::string& base = "tests/converters/data") {
    gdl::LoadOptions o;
    o.images = &gdl::osg_image_reader();
    gdl::Session s(o);
    s.load_text(text, "inline.gdl", base);
    return std::make_shared<gdl::Scene>(std::move(s.scene()));
}

std::vector<osg::Geometry*> geometries(osg::Node* root) {
    struct Walk : osg::NodeVisitor {
        Walk() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
        void apply(osg::Geometry& g) override { out.push_back(&g); }
        std::vector<osg::Geometry*> out;
    } w;
    root->accept(w);
    return w.out;
}

}  // namespace

TEST_CASE("red white red white merges into two groups, keep-order makes four") {
    const std::string text =
        "setcolor 1 0 0 polygon 3 0 0 0 1 0 0 0 1 0\n"
        "setcolor 1 1 1 polygon 3 2 0 0 3 0 0 2 1 0\n"
        "setcolor 1 0 0 polygon 3 4 0 0 5 0 0 4 1 0\n"
        "setcolor 1 1 1 polygon 3 6 0 0 7 0 0 6 1 0\n";
    auto scene = load_text(text);
    gv::SceneGraph merged = gv::build_scene_graph(scene);
    CHECK(merged.stats.groups == 2);
    CHECK(merged.stats.triangles == 4);
    CHECK(geometries(merged.root.get()).size() == 2);
    gv::BuildOptions faithful;
    faithful.merge_groups = false;
    gv::SceneGraph kept = gv::build_scene_graph(scene, faithful);
    CHECK(kept.stats.groups == 4);
    CHECK(kept.stats.state_changes == 4);
}

TEST_CASE("each decal layer is its own Geometry, offset towards the eye more than the one below") {
    auto scene = std::make_shared<gdl::Scene>(gdl::load_scene("tests/converters/data/decals.gdl"));
    gv::SceneGraph g = gv::build_scene_graph(scene);
    auto geoms = geometries(g.root.get());
    REQUIRE(geoms.size() == 3);
    float previous = 0.f;
    for (std::size_t i = 0; i < geoms.size(); ++i) {
        auto* offset = dynamic_cast<osg::PolygonOffset*>(
            geoms[i]->getStateSet()->getAttribute(osg::StateAttribute::POLYGONOFFSET));
        if (i == 0) {
            CHECK(offset == nullptr);  // the base stays where it is
        } else {
            REQUIRE(offset != nullptr);
            CHECK(offset->getUnits() < previous);
            previous = offset->getUnits();
        }
    }
}

TEST_CASE("texture environments become OSG's modulate and decal, with the image and its filters") {
    auto scene =
        std::make_shared<gdl::Scene>(gdl::load_scene("tests/converters/data/textures.gdl"));
    gv::SceneGraph g = gv::build_scene_graph(scene);
    std::set<int> modes;
    for (osg::Geometry* geom : geometries(g.root.get())) {
        osg::StateSet* ss = geom->getStateSet();
        auto* env =
            dynamic_cast<osg::TexEnv*>(ss->getTextureAttribute(0, osg::StateAttribute::TEXENV));
        auto* tex =
            dynamic_cast<osg::Texture2D*>(ss->getTextureAttribute(0, osg::StateAttribute::TEXTURE));
        if (!env) continue;
        REQUIRE(tex != nullptr);
        CHECK(tex->getImage() != nullptr);
        CHECK(geom->getTexCoordArray(0) != nullptr);
        modes.insert(env->getMode());
    }
    CHECK(modes == std::set<int>{osg::TexEnv::MODULATE, osg::TexEnv::DECAL});
}

TEST_CASE("texgen spheremap is OSG TexGen state, texgen linear keeps the baked coordinates") {
    auto scene =
        std::make_shared<gdl::Scene>(gdl::load_scene("tests/converters/data/texgen_spheremap.gdl"));
    gv::SceneGraph g = gv::build_scene_graph(scene);
    bool sphere = false;
    for (osg::Geometry* geom : geometries(g.root.get()))
        if (auto* tg = dynamic_cast<osg::TexGen*>(
                geom->getStateSet()->getTextureAttribute(0, osg::StateAttribute::TEXGEN)))
            sphere |= tg->getMode() == osg::TexGen::SPHERE_MAP;
    CHECK(sphere);
    gv::BuildOptions baked;
    baked.texgen_as_state = false;
    const gv::SceneGraph plain = gv::build_scene_graph(scene, baked);
    for (osg::Geometry* geom : geometries(plain.root.get()))
        CHECK(geom->getStateSet()->getTextureAttribute(0, osg::StateAttribute::TEXGEN) == nullptr);
}

TEST_CASE("every triangle maps back to the primitive and source line that made it") {
    const std::string text =
        "setcolor 1 0 0\n"
        "polygon 4 0 0 0 1 0 0 1 1 0 0 1 0\n"
        "tmesh 5 2 0 0 3 0 0 2 1 0 3 1 0 2 2 0\n";
    auto scene = load_text(text);
    gv::SceneGraph g = gv::build_scene_graph(scene);
    auto geoms = geometries(g.root.get());
    REQUIRE(geoms.size() == 1);
    const gv::PrimitiveMap* map = gv::primitive_map(geoms[0]);
    REQUIRE(map != nullptr);
    CHECK(map->count == 5);
    const gdl::Node& n = scene->nodes[map->node()];
    CHECK(n.primitives[std::size_t(map->primitive_of(0))].loc.line == 2);
    CHECK(n.primitives[std::size_t(map->primitive_of(1))].loc.line == 2);
    CHECK(n.primitives[std::size_t(map->primitive_of(2))].loc.line == 3);
    CHECK(n.primitives[std::size_t(map->primitive_of(4))].loc.line == 3);
    CHECK(map->primitive_of(5) == -1);
}

TEST_CASE("lines are their own unlit Geometry in the material's colour") {
    auto scene =
        load_text("setcolor 0 1 0\nline 3 0 0 0 1 0 0 1 1 0\npolygon 3 0 0 0 1 0 0 0 1 0\n");
    gv::SceneGraph g = gv::build_scene_graph(scene);
    CHECK(g.stats.line_segments == 2);
    CHECK(g.stats.triangles == 1);
    int lines = 0;
    for (osg::Geometry* geom : geometries(g.root.get()))
        if (geom->getPrimitiveSet(0)->getMode() == GL_LINES) {
            ++lines;
            CHECK((geom->getStateSet()->getMode(GL_LIGHTING) & osg::StateAttribute::ON) == 0);
            auto* c = dynamic_cast<osg::Vec4Array*>(geom->getColorArray());
            REQUIRE(c != nullptr);
            CHECK((*c)[0] == osg::Vec4(0, 1, 0, 1));
        }
    CHECK(lines == 1);
}

TEST_CASE("a posture change sets the frames' matrices and nothing else") {
    gdl::Assembly a = gdl::read_assembly("models/aquarobot/aquarobot.assembly");
    gdl::AssemblySceneOptions load;
    load.load.images = &gdl::osg_image_reader();
    gv::AssemblyGraph robot(a, gdl::rest_posture(a), load);
    const auto before = geometries(robot.root());
    gdl::Posture p = gdl::rest_posture(a);
    p.set_angle(a, "leg2.knee", 40);
    robot.set_posture(p);
    const int knee = a.frame("leg2.knee");
    const osg::Matrixd expected = gv::to_osg(gdl::local_transform(a, p, knee));
    const osg::Matrixd& got = robot.frame(knee)->getMatrix();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) CHECK(got(r, c) == Approx(expected(r, c)).margin(1e-12));
    CHECK(geometries(robot.root()) == before);  // the same Geometry objects, none rebuilt
}

TEST_CASE("each lod of the assembly is an osg::LOD with the file's ranges") {
    gdl::Assembly a = gdl::read_assembly("models/aquarobot/aquarobot.assembly");
    gdl::AssemblySceneOptions load;
    load.load.images = &gdl::osg_image_reader();
    gv::AssemblyGraph robot(a, gdl::rest_posture(a), load);
    // torso once, shoulder, upper and lower leg six times each
    REQUIRE(robot.lods().size() == 19);
    const osg::LOD& torso = *robot.lods().front();
    REQUIRE(torso.getNumChildren() == 2);
    CHECK(torso.getMinRange(0) == 1.f);
    CHECK(torso.getMaxRange(0) == 100.f);
    CHECK(torso.getMaxRange(1) == 10000.f);
}

TEST_CASE(
    "geometry far from the origin is moved to small numbers under a transform back, with the "
    "same world positions and the same generated texture coordinates") {
    // A quad 40 km out with object-linear texture generation, in a geode
    // of its own, and one near the origin.
    auto quad = [](float x0, float z0) {
        osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
        osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array;
        for (auto [dx, dz] : {std::pair{0.f, 0.f}, {100.f, 0.f}, {100.f, 100.f}, {0.f, 100.f}})
            v->push_back({x0 + dx, 5.f, z0 + dz});
        g->setVertexArray(v.get());
        g->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, 4));
        osg::ref_ptr<osg::Geode> geode = new osg::Geode;
        geode->addDrawable(g.get());
        return geode;
    };
    osg::ref_ptr<osg::Group> root = new osg::Group;
    osg::ref_ptr<osg::Geode> far = quad(4000000.f, -4000000.f), near = quad(0, 0);
    osg::ref_ptr<osg::TexGen> tg = new osg::TexGen;
    tg->setMode(osg::TexGen::OBJECT_LINEAR);
    tg->setPlane(osg::TexGen::S, osg::Plane(0.01, 0, 0, 0.5));
    tg->setPlane(osg::TexGen::T, osg::Plane(0, 0.02, 0.01, 0));
    far->getOrCreateStateSet()->setTextureAttributeAndModes(0, tg.get());
    root->addChild(far.get());
    root->addChild(near.get());
    const osg::Vec3 corner =
        (*static_cast<osg::Vec3Array*>(far->getDrawable(0)->asGeometry()->getVertexArray()))[2];
    const double s = tg->getPlane(osg::TexGen::S).distance(corner),
                 t = tg->getPlane(osg::TexGen::T).distance(corner);

    CHECK(gv::recentre_far_geometry(*root, 10000) == 1);
    // The near quad stays as it was; the far one hangs under a translation
    // to its grid point, its vertices within a grid step of zero.
    CHECK(root->getChild(1) == near.get());
    auto* back = dynamic_cast<osg::MatrixTransform*>(root->getChild(0));
    REQUIRE(back);
    CHECK(back->getChild(0) == far.get());
    CHECK(back->getMatrix().getTrans() == osg::Vec3d(4000000, 0, -4000000));
    const osg::Vec3 local =
        (*static_cast<osg::Vec3Array*>(far->getDrawable(0)->asGeometry()->getVertexArray()))[2];
    CHECK(local == osg::Vec3(100, 5, 100));  // (4,000,100, 5, -3,999,900) from the grid point
    const auto* moved = dynamic_cast<const osg::TexGen*>(
        far->getStateSet()->getTextureAttribute(0, osg::StateAttribute::TEXGEN));
    REQUIRE(moved);
    CHECK(moved != tg.get());  // a copy: the original may be shared
    CHECK(moved->getPlane(osg::TexGen::S).distance(local) == Approx(s));
    CHECK(moved->getPlane(osg::TexGen::T).distance(local) == Approx(t));
    // Done again, nothing more moves.
    CHECK(gv::recentre_far_geometry(*root, 10000) == 0);
}
