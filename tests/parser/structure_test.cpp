// NPSGDL2.md §6 (and the session rules of §1 and §4): loadunit as a scope,
// include directories, library files, bounds, origin, lights, light models,
// decals, unknown commands.
#include "support.hpp"

#include <filesystem>
#include <unistd.h>

using namespace gdltest;

namespace {
const std::string kTri = "polygon 3  0 0 0  1 0 0  0 1 0\n";
}

// ---- loadunit -----------------------------------------------------------------

TEST_CASE("loadunit reads the unit into a child node placed by the includer's matrix",
          "[structure][loadunit]") {
    auto l = load(
        "pushmatrix\n  translate 10 0 0 rotate 90 z\n  loadunit \"tests/data/units/tri.gdl\"\n"
        "popmatrix\nloadunit tests/data/units/tri.gdl\n");
    REQUIRE(l.node().children.size() == 2);
    const auto& placed = l.child(0);
    CHECK(placed.parent == int(l.root));
    CHECK(placed.name == "tri");
    CHECK(l.scene().files.at(placed.file) == "tests/data/units/tri.gdl");
    CHECK_VEC3(placed.positions[0], 10, 0, 0);
    CHECK_VEC3(placed.positions[1], 10, 1, 0);
    CHECK_VEC3(placed.positions[2], 9, 0, 0);
    // The placement is recorded in column-vector form.
    const Eigen::Vector4d p = placed.placement * Eigen::Vector4d(1, 0, 0, 1);
    CHECK_VEC3(Eigen::Vector3d(p.head<3>()), 10, 1, 0);
    // The second instance, after the pop, is untransformed.
    CHECK_VEC3(l.child(1).positions[1], 1, 0, 0);
    CHECK(l.node().primitives.empty());
}

TEST_CASE("a unit's normals follow the includer's matrix by the inverse transpose",
          "[structure][loadunit]") {
    auto l = load("scale 2 1 1\nloadunit tests/data/units/slanted.gdl\n");
    const Eigen::Vector3d want = Eigen::Vector3d(0.5, 1, 0).normalized();
    for (const auto& n : l.child(0).normals) CHECK_VEC3(n, want.x(), want.y(), want.z());
    CHECK_VEC3(l.child(0).positions[2], 2, -1, 0);
}

TEST_CASE("a unit has its own ten fresh stack levels", "[structure][loadunit]") {
    // Five levels pushed here, nine more in the unit: no overflow; and the
    // unit's level-0 translate does not reach the includer.
    auto l = load(
        "pushmatrix pushmatrix pushmatrix pushmatrix pushmatrix\n"
        "loadunit tests/data/units/deep.gdl\n"
        "line 2  0 0 0  0 0 0\n");
    CHECK_VEC3(l.child(0).positions[0], 100, 0, 0);
    CHECK_VEC3(l.node().positions[0], 0, 0, 0);
}

TEST_CASE("a unit's popmatrix at its own level 0 is an error in the unit",
          "[structure][loadunit]") {
    auto e = error_in("pushmatrix pushmatrix\nloadunit tests/bad/units/pops_level_0.gdl\n");
    CHECK(e.file() == "tests/bad/units/pops_level_0.gdl");
    CHECK_ERROR_AT(e, 3, 1, "popmatrix at level 0");
}

TEST_CASE("a unit that ends with levels pushed is warned about in the unit",
          "[structure][loadunit]") {
    auto l = load("loadunit tests/data/units/leaves_pushed.gdl\n" + kTri);
    auto w = l.warnings();
    REQUIRE(w.size() == 1);
    CHECK(w[0].file == "tests/data/units/leaves_pushed.gdl");
    CHECK(w[0].line == 2);
    // And the includer's stack is untouched: its triangle is at the origin.
    CHECK_VEC3(l.node().positions[1], 1, 0, 0);
}

TEST_CASE("a unit inherits the includer's state and its own state ends with it",
          "[structure][loadunit]") {
    auto l = load("setcolor 1 0 0\nloadunit tests/data/units/stateful.gdl\n" + kTri);
    const auto& unit = l.child(0);
    REQUIRE(unit.primitives.size() == 2);
    // The unit's first triangle is drawn in the includer's red.
    const auto& first = l.scene().states[unit.primitives[0].state];
    CHECK_VEC3(l.scene().materials[std::size_t(first.material)].diffuse, 1, 0, 0);
    // Its second one in everything it set.
    const auto& second = l.scene().states[unit.primitives[1].state];
    CHECK(l.scene().materials[std::size_t(second.material)].name == "unit_blue");
    CHECK(second.textured());
    CHECK(second.texgen.mode == gdl::TexGenMode::Linear);
    // Back in the includer: red, no texture, no environment, no texgen.
    const auto& after = l.state_of(l.prim(0));
    CHECK_VEC3(l.material_of(l.prim(0)).diffuse, 1, 0, 0);
    CHECK(after.texture == -1);
    CHECK(after.texenv == -1);
    CHECK(after.texgen.mode == gdl::TexGenMode::Off);
}

TEST_CASE("definitions made in a unit are shared with the includer", "[structure][loadunit]") {
    auto l = load(
        "loadunit tests/data/units/stateful.gdl\n"
        "setmaterial unit_blue settexture unit_tex settexenv unit_env\n" +
        kTri);
    CHECK(l.material_of(l.prim(0)).name == "unit_blue");
    CHECK(l.state_of(l.prim(0)).textured());
    // The unit's texture resolved against the unit's own directory.
    CHECK(l.scene().textures.at(0).path == "tests/data/textures/checker.rgb");
}

TEST_CASE("a unit that includes itself is an error at its loadunit", "[structure][loadunit]") {
    auto e = error_in_file("tests/bad/self_include.gdl");
    CHECK(e.file() == "tests/bad/self_include.gdl");
    CHECK_ERROR_AT(e, 2, 10, "includes itself");
}

TEST_CASE("an include cycle is an error at the loadunit that closes it", "[structure][loadunit]") {
    auto e = error_in("loadunit tests/bad/include_cycle_a.gdl\n");
    CHECK(e.file() == "tests/bad/units/include_cycle_b.gdl");
    CHECK_ERROR_AT(e, 2, 10, "includes itself");
}

TEST_CASE("including the same unit twice in a row is not a cycle", "[structure][loadunit]") {
    auto l = load("loadunit tests/data/units/tri.gdl loadunit tests/data/units/tri.gdl\n");
    CHECK(l.node().children.size() == 2);
}

TEST_CASE("a missing unit is an error at its file name", "[structure][loadunit]") {
    CHECK_ERROR_AT(error_in("setcolor 1 1 1\n  loadunit \"tests/data/units/absent.gdl\"\n"), 2, 12,
                   "cannot find unit 'tests/data/units/absent.gdl'");
}

TEST_CASE("an unreadable unit is an error at its loadunit", "[structure][loadunit]") {
    gdl::LoadOptions o;
    o.max_file_bytes = 16;  // tri.gdl is larger: it cannot be read
    CHECK_ERROR_AT(error_in("\nloadunit tests/data/units/tri.gdl\n", o), 2, 10, "cannot read");
}

TEST_CASE("an unreadable file given to load is an error naming it", "[structure][loadunit]") {
    auto dir = error_in_file("tests/data/units");
    CHECK(dir.file() == "tests/data/units");
    CHECK(dir.line() == 0);
    CHECK_THAT(dir.message(), Catch::Matchers::Contains("directory"));
    auto missing = error_in_file("tests/data/units/absent.gdl");
    CHECK(missing.file() == "tests/data/units/absent.gdl");
    CHECK_THAT(missing.message(), Catch::Matchers::Contains("cannot open"));
    if (::geteuid() != 0) {  // root reads any file
        const std::string path = "tests/data/units/unreadable.tmp.gdl";
        { std::ofstream(path) << kTri; }
        std::filesystem::permissions(path, std::filesystem::perms::none);
        auto e = error_in("loadunit " + path + "\n");
        std::filesystem::remove(path);
        CHECK_ERROR_AT(e, 1, 10, "cannot open");
    }
}

// ---- include directories --------------------------------------------------------

TEST_CASE("a relative name resolves beside its file before the include directories",
          "[structure][include]") {
    gdl::LoadOptions o;
    o.include_dirs = {"tests/data/include_dirs/first", "tests/data/include_dirs/second"};
    auto l = load_file("tests/data/include_dirs/beside/model.gdl", o);
    CHECK_VEC3(l.child(0).positions[0], 0, 0, 0);
}

TEST_CASE("include directories are searched in the order given", "[structure][include]") {
    gdl::LoadOptions o;
    o.include_dirs = {"tests/data/include_dirs/first", "tests/data/include_dirs/second"};
    auto a = load("loadunit part.gdl\nloadunit only_second.gdl\n", o, "tests/data");
    CHECK_VEC3(a.child(0).positions[0], 1, 0, 0);
    CHECK_VEC3(a.child(1).positions[0], 20, 0, 0);
    o.include_dirs = {"tests/data/include_dirs/second", "tests/data/include_dirs/first"};
    auto b = load("loadunit part.gdl\n", o, "tests/data");
    CHECK_VEC3(b.child(0).positions[0], 2, 0, 0);
    // Without include directories the name is not found, and the error says where it looked.
    CHECK_ERROR_AT(error_in("loadunit part.gdl\n", {}, "tests/data"), 1, 10,
                   "looked for tests/data/part.gdl");
}

TEST_CASE("a unit's relative names resolve beside the unit", "[structure][include]") {
    gdl::LoadOptions o;
    o.include_dirs = {"tests/data/include_dirs/second"};
    auto l = load("loadunit tests/data/include_dirs/first/nested.gdl\n", o);
    const auto& nested = l.child(0);
    REQUIRE(nested.children.size() == 1);
    CHECK_VEC3(l.scene().nodes[nested.children[0]].positions[0], 1, 0, 0);
}

TEST_CASE("texture images are searched in the include directories too", "[structure][include]") {
    gdl::LoadOptions o;
    o.include_dirs = {"tests/data/include_dirs/second", "tests/data/include_dirs/first"};
    auto l = load("deftexture t first_only.rgb defend\n", o);
    CHECK(l.scene().textures.at(0).path == "tests/data/include_dirs/first/first_only.rgb");
}

// ---- libraries and sessions ------------------------------------------------------

TEST_CASE("definitions are shared by the files of one session", "[structure][library]") {
    gdl::Session s;
    s.load("tests/data/library/materials.gdl");
    s.load("tests/data/library/textures.gdl");
    auto root = s.load("tests/data/library/model.gdl");
    const auto& scene = s.scene();
    const auto& n = scene.nodes[root];
    REQUIRE(n.primitives.size() == 2);
    const auto& st = scene.states[n.primitives[0].state];
    CHECK(scene.materials[std::size_t(st.material)].name == "brass");
    CHECK(scene.materials[std::size_t(st.material)].shininess == Approx(27.9));
    const auto& tex = scene.states[n.primitives[1].state];
    CHECK(tex.textured());
    CHECK(scene.textures[std::size_t(tex.texture)].path == "tests/data/textures/sand.rgb");
    CHECK(scene.roots.size() == 3);
}

TEST_CASE("load_scene preloads library files before the model", "[structure][library]") {
    gdl::Scene scene =
        gdl::load_scene("tests/data/library/model.gdl",
                        {"tests/data/library/materials.gdl", "tests/data/library/textures.gdl"});
    const auto& model = scene.nodes[scene.roots.back()];
    CHECK(model.primitives.size() == 2);
    CHECK(scene.materials[std::size_t(scene.states[model.primitives[0].state].material)].name ==
          "brass");
}

TEST_CASE("a model without its libraries fails at the first undefined name",
          "[structure][library]") {
    auto e = error_in_file("tests/data/library/model.gdl");
    CHECK(e.file() == "tests/data/library/model.gdl");
    CHECK_ERROR_AT(e, 2, 13, "undefined material 'brass'");
}

TEST_CASE("the reference's example loads as described", "[structure]") {
    auto l = load_file("tests/data/example.gdl");
    REQUIRE(l.node().primitives.size() == 2);
    CHECK(l.material_of(l.prim(0)).name == "brass");
    CHECK_VEC3(l.node().positions[0], -0.5, 1, 0.5);
    for (int i = 0; i < 4; ++i) CHECK_VEC3(l.node().normals[std::size_t(i)], 0, 1, 0);
    const auto& floor = l.state_of(l.prim(1));
    CHECK(floor.textured());
    CHECK(floor.material == l.state_of(l.prim(0)).material);
    // s = 0.01 x, t = 0.01 z on the tile's corners.
    const auto& tc = l.node().texcoords;
    CHECK(tc[4].x() == Approx(-1));
    CHECK(tc[4].y() == Approx(1));
    CHECK(tc[6].x() == Approx(1));
    CHECK(tc[6].y() == Approx(-1));
    CHECK(l.warnings().empty());
}

// ---- bounds and origin ------------------------------------------------------------

TEST_CASE("bounds and origin are kept as metadata", "[structure][bounds]") {
    auto l = load("bounds -1 -2 -3 4 5 6\norigin 0.5 0 -0.5\n" + kTri);
    REQUIRE(l.node().bounds);
    CHECK_VEC3(l.node().bounds->first, -1, -2, -3);
    CHECK_VEC3(l.node().bounds->second, 4, 5, 6);
    REQUIRE(l.node().origin);
    CHECK_VEC3(*l.node().origin, 0.5, 0, -0.5);
    CHECK(l.warnings().empty());
}

TEST_CASE("geometry outside the declared bounds gets a warning at the bounds",
          "[structure][bounds]") {
    auto l = load(kTri + "  bounds 0 0 0  1 1 1\npolygon 3  0 0 0  2 0 0  0 1 0\n");
    auto w = l.warnings();
    REQUIRE(w.size() == 1);
    CHECK(w[0].line == 2);
    CHECK(w[0].column == 3);
    CHECK_THAT(w[0].message, Catch::Matchers::Contains("outside the declared bounds"));
}

TEST_CASE("geometry of a unit counts against the includer's bounds", "[structure][bounds]") {
    auto l = load("bounds 0 0 0 1 1 1\ntranslate 5 0 0\nloadunit tests/data/units/tri.gdl\n");
    CHECK(l.warnings().size() == 1);
}

TEST_CASE("bounds and origin need all their numbers", "[structure][bounds]") {
    CHECK_ERROR_AT(error_in("bounds 0 0 0 1 1\n" + kTri), 2, 1, "expected a number");
    CHECK_ERROR_AT(error_in("origin 0 0 z\n"), 1, 12, "expected a number");
}

// ---- lights and light models ---------------------------------------------------------

TEST_CASE("deflight and setlight place a light in the model", "[structure][light]") {
    auto l = load(
        "deflight sun lcolor 1 0.9 0.8 position 0 1 0 0 defend\n"
        "deflight lamp position 1 2 3 1 lcolor 1 1 1 spotdirection 0 -1 0 "
        "spotlight 2 45 defend\n"
        "setlight sun\ntranslate 10 0 0\nsetlight lamp\n");
    const auto& n = l.node();
    REQUIRE(n.lights.size() == 2);
    const auto& sun = l.scene().lights.at(std::size_t(n.lights[0]));
    CHECK(sun.name == "sun");
    CHECK_VEC3(sun.color, 1, 0.9, 0.8);
    CHECK(sun.position == gdl::Vec4d(0, 1, 0, 0));  // w = 0: directional
    CHECK_FALSE(sun.spot_direction);
    const auto& lamp = l.scene().lights.at(std::size_t(n.lights[1]));
    CHECK(lamp.position.w() == 1);
    CHECK_VEC3(Eigen::Vector3d(lamp.position.head<3>()), 11, 2, 3);  // placed where it is set
    REQUIRE(lamp.spot_direction);
    CHECK_VEC3(*lamp.spot_direction, 0, -1, 0);
    CHECK(lamp.spot_exponent == 2);
    CHECK(lamp.spot_spread == 45);
}

TEST_CASE("a light needs its colour and position", "[structure][light]") {
    CHECK_ERROR_AT(error_in("\n deflight l position 0 0 1 0 defend\n"), 2, 2, "needs 'lcolor'");
    CHECK_ERROR_AT(error_in("deflight l lcolor 1 1 1 position 0 0 1 defend\n"), 1, 40,
                   "expected a number");
    CHECK_ERROR_AT(error_in("deflight l lcolor 1 1 2 position 0 0 1 0 defend\n"), 1, 23, "0..1");
    CHECK_ERROR_AT(error_in("deflight l lcolor 1 1 1 position 0 0 1 0 color 1 defend\n"), 1, 42,
                   "a light property");
}

TEST_CASE("setlight of an undefined light is an error at the name", "[structure][light]") {
    CHECK_ERROR_AT(error_in("setlight sun\n"), 1, 10, "undefined light 'sun'");
}

TEST_CASE("deflmodel keeps its properties and setlmodel binds it", "[structure][light]") {
    auto l = load(
        "deflmodel plain defend\n"
        "deflmodel sea ambient 0 0.1 0.3 localviewer 1 twoside 1 attenuation 1 0.5 defend\n"
        "setlmodel sea\n");
    const auto& plain = l.scene().light_models.at(0);
    CHECK_VEC3(plain.ambient, 0.2, 0.2, 0.2);
    CHECK_FALSE(plain.local_viewer);
    CHECK_FALSE(plain.two_side);
    const auto& sea = l.scene().light_models.at(std::size_t(l.node().light_model));
    CHECK(sea.name == "sea");
    CHECK_VEC3(sea.ambient, 0, 0.1, 0.3);
    CHECK(sea.local_viewer);
    CHECK(sea.two_side);
    CHECK(sea.attenuation_constant == 1);
    CHECK(sea.attenuation_linear == 0.5f);
}

TEST_CASE("light model flags take 0 or 1 and names must be defined", "[structure][light]") {
    CHECK_ERROR_AT(error_in("deflmodel m twoside 2 defend\n"), 1, 21, "0 or 1");
    CHECK_ERROR_AT(error_in("deflmodel m localviewer 0.5 defend\n"), 1, 25, "0 or 1");
    CHECK_ERROR_AT(error_in("setlmodel  m\n"), 1, 12, "undefined light model 'm'");
}

// ---- decals ---------------------------------------------------------------------

TEST_CASE("a decal's first primitive is its base and the rest lie on it", "[structure][decal]") {
    auto l = load(kTri + "begindecal\n" + kTri + kTri + kTri + "enddecal\n" + kTri + "begindecal " +
                  kTri + kTri + "enddecal\n");
    const auto& ps = l.node().primitives;
    REQUIRE(ps.size() == 7);
    CHECK(ps[0].decal_set == 0);
    CHECK(ps[1].decal_set > 0);
    CHECK(ps[1].decal_set == ps[2].decal_set);
    CHECK(ps[2].decal_set == ps[3].decal_set);
    CHECK(ps[1].decal_layer == 0);
    CHECK(ps[2].decal_layer == 1);
    CHECK(ps[3].decal_layer == 2);
    CHECK(ps[4].decal_set == 0);
    CHECK(ps[5].decal_set > 0);
    CHECK(ps[5].decal_set != ps[1].decal_set);
    CHECK(ps[5].decal_layer == 0);
    CHECK(ps[6].decal_layer == 1);
}

TEST_CASE("decals do not nest: begindecal inside a decal is an error at it", "[structure][decal]") {
    CHECK_ERROR_AT(error_in("begindecal\n" + kTri + "  begindecal\n"), 3, 3, "do not nest");
}

TEST_CASE("enddecal without begindecal is an error at it", "[structure][decal]") {
    CHECK_ERROR_AT(error_in(kTri + "enddecal\n"), 2, 1, "enddecal without begindecal");
}

TEST_CASE("a decal left open at the end of the file is an error at its begindecal",
          "[structure][decal]") {
    CHECK_ERROR_AT(error_in(kTri + "  begindecal\n" + kTri + kTri), 2, 3, "never closed");
}

// ---- unknown commands ------------------------------------------------------------

TEST_CASE("any other word where a command should be is an error, not skipped", "[structure]") {
    CHECK_ERROR_AT(error_in(kTri + "   frobnicate 1 2 3\n" + kTri), 2, 4,
                   "unknown command 'frobnicate'");
    // Words of older dialects the thesis loader did not know either.
    CHECK_ERROR_AT(error_in("defline l defend\n"), 1, 1, "unknown command 'defline'");
    CHECK_ERROR_AT(error_in("polygons 3 0 0 0 1 0 0 0 1 0\n"), 1, 1, "unknown command 'polygons'");
    CHECK_ERROR_AT(error_in(kTri + "12 polygon\n"), 2, 1, "expected a command, found the number");
    CHECK_ERROR_AT(error_in("{ }\n"), 1, 1, "expected a command");
}
