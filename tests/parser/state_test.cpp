// NPSGDL2.md §4: materials, setcolor, textures, texture environments,
// texgen, and which state a primitive takes.
#include "support.hpp"

using namespace gdltest;

namespace {

const std::string kTri = "polygon 3  0 0 0  1 0 0  0 1 0\n";
const std::string kTexture = "deftexture sand \"tests/data/textures/checker.rgb\" defend\n";

// Reads images by pretending: a fixed size, or a failure for names holding "bad".
class FakeImages : public gdl::ImageReader {
public:
    mutable std::vector<std::string> asked;
    gdl::Image read(const std::string& path) const override {
        asked.push_back(path);
        if (path.find("checker") == std::string::npos) throw gdl::Error("not an SGI image");
        gdl::Image img;
        img.width = 8;
        img.height = 4;
        img.components = 3;
        img.pixels.assign(8 * 4 * 3, 0);
        return img;
    }
};

}  // namespace

// ---- materials --------------------------------------------------------------

TEST_CASE("a material without properties has the reference's defaults", "[state][material]") {
    auto l = load("defmaterial plain defend\nsetmaterial plain\n" + kTri);
    const auto& m = l.material_of(l.prim(0));
    CHECK(m.name == "plain");
    CHECK_FALSE(m.from_setcolor);
    CHECK_VEC3(m.emission, 0, 0, 0);
    CHECK_VEC3(m.ambient, 0.2, 0.2, 0.2);
    CHECK_VEC3(m.diffuse, 0.8, 0.8, 0.8);
    CHECK_VEC3(m.specular, 0, 0, 0);
    CHECK(m.shininess == 0);
    CHECK(m.alpha == 1);
}

TEST_CASE("material properties may come in any order", "[state][material]") {
    auto l = load(
        "defmaterial brass\n  alpha 0.5 shininess 27.9\n  specular 0.99 0.94 0.81\n"
        "  diffuse 0.78 0.57 0.11 ambient 0.33 0.22 0.03 emission 0.1 0 0\ndefend\n"
        "setmaterial brass\n" +
        kTri);
    const auto& m = l.material_of(l.prim(0));
    CHECK_VEC3(m.emission, 0.1, 0, 0);
    CHECK_VEC3(m.ambient, 0.33, 0.22, 0.03);
    CHECK_VEC3(m.diffuse, 0.78, 0.57, 0.11);
    CHECK_VEC3(m.specular, 0.99, 0.94, 0.81);
    CHECK(m.shininess == Approx(27.9));
    CHECK(m.alpha == Approx(0.5));
}

TEST_CASE("a material property given twice is an error at the second", "[state][material]") {
    CHECK_ERROR_AT(
        error_in("defmaterial m\n  ambient 0 0 0\n  diffuse 1 1 1 ambient 1 1 1\ndefend\n"), 3, 17,
        "'ambient' given twice");
}

TEST_CASE("material values at the ends of their ranges are accepted", "[state][material]") {
    auto l =
        load("defmaterial m ambient 0 0 1 shininess 128 alpha 0 defend setmaterial m\n" + kTri);
    CHECK(l.material_of(l.prim(0)).shininess == 128);
    CHECK(l.material_of(l.prim(0)).alpha == 0);
}

TEST_CASE("material values out of range are errors at the value", "[state][material]") {
    CHECK_ERROR_AT(error_in("defmaterial m diffuse 0.5 1.5 0 defend\n"), 1, 27, "must lie in 0..1");
    CHECK_ERROR_AT(error_in("defmaterial m\n emission -0.1 0 0\ndefend\n"), 2, 11, "0..1");
    CHECK_ERROR_AT(error_in("defmaterial m specular 0 0 2 defend\n"), 1, 28, "0..1");
    CHECK_ERROR_AT(error_in("defmaterial m ambient 0 0 1.01 defend\n"), 1, 27, "0..1");
    CHECK_ERROR_AT(error_in("defmaterial m shininess 128.5 defend\n"), 1, 25, "0..128");
    CHECK_ERROR_AT(error_in("defmaterial m shininess -1 defend\n"), 1, 25, "0..128");
    CHECK_ERROR_AT(error_in("defmaterial m alpha 1.01 defend\n"), 1, 21, "0..1");
}

TEST_CASE("a misspelt material property is an error at the word", "[state][material]") {
    CHECK_ERROR_AT(error_in("defmaterial m\n  ambiant 0 0 0\ndefend\n"), 2, 3,
                   "expected a material property");
    CHECK_ERROR_AT(error_in("defmaterial m ambient 1 1 1 0.5 defend\n"), 1, 29, "found '0.5'");
    CHECK_ERROR_AT(error_in("defmaterial m ambient 1 1 defend\n"), 1, 27, "expected a number");
}

TEST_CASE("setmaterial of an undefined name is an error at the name", "[state][material]") {
    CHECK_ERROR_AT(error_in(kTri + "setmaterial   steel\n"), 2, 15, "undefined material 'steel'");
}

TEST_CASE("a material used before its definition is an error", "[state][material]") {
    CHECK_ERROR_AT(error_in("setmaterial brass\ndefmaterial brass defend\n"), 1, 13,
                   "undefined material 'brass'");
}

TEST_CASE("redefining a material replaces it from then on, with a warning", "[state][material]") {
    auto l = load("defmaterial m diffuse 1 0 0 defend\nsetmaterial m\n" + kTri +
                  "defmaterial  m diffuse 0 0 1 defend\nsetmaterial m\n" + kTri);
    auto w = l.warnings();
    REQUIRE(w.size() == 1);
    CHECK(w[0].line == 4);
    CHECK(w[0].column == 14);
    CHECK_THAT(w[0].message, Catch::Matchers::Contains("material 'm' redefined"));
    CHECK_VEC3(l.material_of(l.prim(0)).diffuse, 1, 0, 0);
    CHECK_VEC3(l.material_of(l.prim(1)).diffuse, 0, 0, 1);
}

TEST_CASE("setmaterial binds a material only after it is re-set", "[state][material]") {
    // A redefinition does not change the material already current.
    auto l = load(
        "defmaterial m diffuse 1 0 0 defend\nsetmaterial m\n"
        "defmaterial m diffuse 0 0 1 defend\n" +
        kTri);
    CHECK_VEC3(l.material_of(l.prim(0)).diffuse, 1, 0, 0);
}

// ---- setcolor ---------------------------------------------------------------

TEST_CASE("setcolor makes an anonymous lit material current", "[state][setcolor]") {
    auto l = load("setcolor 1 0.5 0.25\n" + kTri + "setcolor 0 1 0 0.5\n" + kTri);
    const auto& a = l.material_of(l.prim(0));
    CHECK(a.from_setcolor);
    CHECK(a.name.empty());
    CHECK_VEC3(a.ambient, 1, 0.5, 0.25);
    CHECK_VEC3(a.diffuse, 1, 0.5, 0.25);
    CHECK_VEC3(a.specular, 0, 0, 0);
    CHECK_VEC3(a.emission, 0, 0, 0);
    CHECK(a.alpha == 1);
    CHECK(l.material_of(l.prim(1)).alpha == Approx(0.5));
}

TEST_CASE("setcolor materials of equal colour are one material", "[state][setcolor]") {
    auto l =
        load("setcolor 1 0 0\n" + kTri + "setcolor 0 0 1\n" + kTri + "setcolor 1 0 0 1\n" + kTri);
    CHECK(l.state_of(l.prim(0)).material == l.state_of(l.prim(2)).material);
    CHECK(l.state_of(l.prim(0)).material != l.state_of(l.prim(1)).material);
    CHECK(l.scene().materials.size() == 2);
    // Across files of one session too.
    l.session->load_text("setcolor 1 0 0\n" + kTri, "other.gdl");
    CHECK(l.scene().materials.size() == 2);
}

TEST_CASE("setcolor components outside 0..1 are errors at the component", "[state][setcolor]") {
    CHECK_ERROR_AT(error_in("setcolor 1 2 0\n"), 1, 12, "0..1");
    CHECK_ERROR_AT(error_in("setcolor 0 0 0 -0.5\n"), 1, 16, "0..1");
    CHECK_ERROR_AT(error_in("setcolor 0 0\n" + kTri), 2, 1, "expected a number");
}

TEST_CASE("a primitive takes the state current when it is read", "[state]") {
    auto l = load("setcolor 1 0 0\n" + kTri + "setcolor 0 1 0\n");
    CHECK_VEC3(l.material_of(l.prim(0)).diffuse, 1, 0, 0);
    auto bare = load(kTri);
    CHECK(bare.state_of(bare.prim(0)).material == -1);
}

// ---- textures ---------------------------------------------------------------

TEST_CASE("a texture without properties filters bilinear and repeats", "[state][texture]") {
    auto l = load(kTexture);
    const auto& t = l.scene().textures.at(0);
    CHECK(t.name == "sand");
    CHECK(t.file == "tests/data/textures/checker.rgb");
    CHECK(t.path == "tests/data/textures/checker.rgb");
    CHECK(t.min_filter == gdl::MinFilter::Bilinear);
    CHECK(t.mag_filter == gdl::MagFilter::Bilinear);
    CHECK(t.wrap_s == gdl::Wrap::Repeat);
    CHECK(t.wrap_t == gdl::Wrap::Repeat);
}

TEST_CASE("texture properties set filters and wrap modes", "[state][texture]") {
    auto l = load(
        "deftexture a tests/data/textures/checker.rgb minfilter trilinear magfilter point "
        "wrap clamp defend\n"
        "deftexture b \"tests/data/textures/checker.rgb\" wrapt clamp minfilter point "
        "defend\n"
        "deftexture c \"tests/data/textures/checker.rgb\" wraps clamp defend\n");
    const auto& t = l.scene().textures;
    CHECK(t[0].min_filter == gdl::MinFilter::Trilinear);
    CHECK(t[0].mag_filter == gdl::MagFilter::Point);
    CHECK(t[0].wrap_s == gdl::Wrap::Clamp);
    CHECK(t[0].wrap_t == gdl::Wrap::Clamp);
    CHECK(t[1].min_filter == gdl::MinFilter::Point);
    CHECK(t[1].wrap_s == gdl::Wrap::Repeat);
    CHECK(t[1].wrap_t == gdl::Wrap::Clamp);
    CHECK(t[2].wrap_s == gdl::Wrap::Clamp);
    CHECK(t[2].wrap_t == gdl::Wrap::Repeat);
}

TEST_CASE("a texture property outside its choices is an error at the value", "[state][texture]") {
    CHECK_ERROR_AT(error_in("deftexture a \"tests/data/textures/checker.rgb\" magfilter trilinear "
                            "defend\n"),
                   1, 58, "expected a filter (point or bilinear)");
    CHECK_ERROR_AT(error_in("deftexture a \"tests/data/textures/checker.rgb\"\n wrap mirror\n"
                            "defend\n"),
                   2, 7, "expected a wrap mode");
    CHECK_ERROR_AT(error_in("deftexture a \"tests/data/textures/checker.rgb\" wrap clamp wrap "
                            "repeat defend\n"),
                   1, 59, "'wrap' given twice");
}

// "An error at the deftexture that names it": on the deftexture's line, the
// caret at the file name it could not use.
TEST_CASE("a texture image that cannot be found is an error at the deftexture",
          "[state][texture]") {
    CHECK_ERROR_AT(error_in("\n  deftexture sand \"tests/data/textures/missing.rgb\" defend\n"), 2,
                   19, "cannot find texture image 'tests/data/textures/missing.rgb'");
}

TEST_CASE("a texture image that cannot be decoded is an error at the deftexture",
          "[state][texture]") {
    FakeImages images;
    gdl::LoadOptions o;
    o.images = &images;
    // Any existing file will do: the fake reader refuses names without "checker".
    auto e = error_in("setcolor 1 1 1\ndeftexture bad \"tests/data/units/tri.gdl\" defend\n", o);
    CHECK_ERROR_AT(e, 2, 16, "not an SGI image");
}

TEST_CASE("the image reader decodes the resolved path and its size is kept", "[state][texture]") {
    FakeImages images;
    gdl::LoadOptions o;
    o.images = &images;
    auto l = load(kTexture, o);
    REQUIRE(images.asked.size() == 1);
    CHECK(images.asked[0] == "tests/data/textures/checker.rgb");
    CHECK(l.scene().textures[0].width == 8);
    CHECK(l.scene().textures[0].height == 4);
    CHECK(l.scene().textures[0].components == 3);
}

TEST_CASE("settexture of an undefined name is an error at the name", "[state][texture]") {
    CHECK_ERROR_AT(error_in("settexture sand\n"), 1, 12, "undefined texture 'sand'");
}

TEST_CASE("redefining a texture warns and replaces it", "[state][texture]") {
    auto l = load(kTexture +
                  "deftexture sand \"tests/data/textures/checker.rgb\" wrap clamp defend\n"
                  "deftexenv e modulate defend settexture sand settexenv e\n" +
                  kTri);
    REQUIRE(l.warnings().size() == 1);
    CHECK(l.warnings()[0].line == 2);
    CHECK(l.scene().textures.at(std::size_t(l.state_of(l.prim(0)).texture)).wrap_s ==
          gdl::Wrap::Clamp);
}

// ---- texture environments -----------------------------------------------------

TEST_CASE("texture environments keep their mode and colour", "[state][texenv]") {
    auto l = load(
        "deftexenv m modulate defend\ndeftexenv d decal defend\n"
        "deftexenv b blend color 1 0.5 0 1 defend\n");
    const auto& e = l.scene().texenvs;
    REQUIRE(e.size() == 3);
    CHECK(e[0].mode == gdl::TexEnvMode::Modulate);
    CHECK(e[1].mode == gdl::TexEnvMode::Decal);
    CHECK(e[2].mode == gdl::TexEnvMode::Blend);
    CHECK(e[2].color == gdl::Vec4f(1, 0.5f, 0, 1));
}

TEST_CASE("a texture environment needs a mode and a colour of four components in range",
          "[state][texenv]") {
    CHECK_ERROR_AT(error_in("deftexenv e defend\n"), 1, 13, "texture environment mode");
    CHECK_ERROR_AT(error_in("deftexenv e replace defend\n"), 1, 13, "texture environment mode");
    CHECK_ERROR_AT(error_in("deftexenv e blend color 1 1 1 defend\n"), 1, 31, "expected a number");
    CHECK_ERROR_AT(error_in("deftexenv e blend color 1 1 1.5 1 defend\n"), 1, 29, "0..1");
}

TEST_CASE("settexenv of an undefined name is an error at the name", "[state][texenv]") {
    CHECK_ERROR_AT(error_in("settexenv  mod\n"), 1, 12, "undefined texture environment 'mod'");
}

TEST_CASE("texturing is on only while both a texture and a texture environment are current",
          "[state][texenv]") {
    auto l = load(kTexture +
                  "deftexenv e modulate defend\n"
                  "settexture sand\n" +
                  kTri +                        // 0: texture only
                  "settexenv e\n" + kTri +      // 1: both
                  "settexture off\n" + kTri +   // 2: environment only
                  "settexture sand\n" + kTri);  // 3: both again
    CHECK_FALSE(l.state_of(l.prim(0)).textured());
    CHECK(l.state_of(l.prim(1)).textured());
    CHECK_FALSE(l.state_of(l.prim(2)).textured());
    CHECK(l.state_of(l.prim(2)).texture == -1);
    CHECK(l.state_of(l.prim(3)).textured());
    CHECK(l.state_of(l.prim(3)).texenv == 0);
}

// ---- texgen -------------------------------------------------------------------

TEST_CASE("texgen linear evaluates its planes on positions before transformation",
          "[state][texgen]") {
    auto l = load(
        "translate 10 20 0 scale 2 2 2\ntexgen linear 1 0 0 0.5  0 0.5 0 1\n"
        "polygon 3  1 2 0  3 2 0  1 4 0\n");
    const auto& n = l.node();
    REQUIRE(n.texcoords.size() == n.positions.size());
    CHECK(l.prim(0).has_texcoords);
    CHECK(n.texcoords[0].x() == Approx(1.5));  // s = x + 0.5 on x = 1, not on x = 12
    CHECK(n.texcoords[0].y() == Approx(2.0));  // t = y/2 + 1 on y = 2
    CHECK(n.texcoords[1].x() == Approx(3.5));
    CHECK(n.texcoords[2].y() == Approx(3.0));
    const auto& g = l.state_of(l.prim(0)).texgen;
    CHECK(g.mode == gdl::TexGenMode::Linear);
    CHECK(g.s_plane == gdl::Vec4d(1, 0, 0, 0.5));
    CHECK(g.t_plane == gdl::Vec4d(0, 0.5, 0, 1));
}

TEST_CASE("texgen contour evaluates its planes on transformed positions", "[state][texgen]") {
    auto l = load(
        "translate 10 20 0 scale 2 2 2\ntexgen contour 1 0 0 0.5  0 0.5 0 1\n"
        "polygon 3  1 2 0  3 2 0  1 4 0\n");
    const auto& n = l.node();
    CHECK_VEC3(n.positions[0], 12, 24, 0);
    CHECK(n.texcoords[0].x() == Approx(12.5));
    CHECK(n.texcoords[0].y() == Approx(13.0));
    CHECK(l.state_of(l.prim(0)).texgen.mode == gdl::TexGenMode::Contour);
}

TEST_CASE("generated texture coordinates replace those given per vertex", "[state][texgen]") {
    auto l = load(
        "texgen linear 0 0 0 0.25  0 0 0 0.75\n"
        "polygon 3 texcoords  0 0 0 9 9  1 0 0 9 9  0 1 0 9 9\n"
        "texgen off\n"
        "polygon 3 texcoords  0 0 0 0.1 0.2  1 0 0 0.3 0.4  0 1 0 0.5 0.6\n"
        "polygon 3  0 0 0  1 0 0  0 1 0\n");
    const auto& tc = l.node().texcoords;
    for (int i = 0; i < 3; ++i) {
        CHECK(tc[std::size_t(i)].x() == Approx(0.25));
        CHECK(tc[std::size_t(i)].y() == Approx(0.75));
    }
    CHECK(tc[3].x() == Approx(0.1));
    CHECK(tc[5].y() == Approx(0.6));
    CHECK(l.state_of(l.prim(1)).texgen.mode == gdl::TexGenMode::Off);
    CHECK_FALSE(l.prim(2).has_texcoords);
    CHECK(l.prim(1).has_texcoords);
}

TEST_CASE("texgen spheremap gives texcoords from the normal, replacing those given",
          "[state][texgen]") {
    // A triangle facing +Z (normal 0 0 1) maps to the sphere map's centre; a
    // face turned to +X by given vertex normals maps to its right edge.
    auto l = load("texgen spheremap\n" + kTri +
                  "polygon 3 vertexnormals texcoords\n"
                  "  0 0 0  1 0 0  7 7   1 0 0  1 0 0  7 7   0 1 0  0.6 0.8 0  7 7\n");
    const gdl::Node& n = l.node();
    REQUIRE(n.texcoords.size() == n.positions.size());
    for (std::uint32_t k = 0; k < 3; ++k) {
        const gdl::Vec2f tc = n.texcoords[n.indices[l.prim(0).first_index + k]];
        CHECK(tc.x() == Approx(0.5));
        CHECK(tc.y() == Approx(0.5));
    }
    CHECK(l.prim(1).has_texcoords);
    const gdl::Vec2f a = n.texcoords[n.indices[l.prim(1).first_index]];
    CHECK(a.x() == Approx(1.0));
    CHECK(a.y() == Approx(0.5));
    const gdl::Vec2f c = n.texcoords[n.indices[l.prim(1).first_index + 2]];
    CHECK(c.x() == Approx(0.8));
    CHECK(c.y() == Approx(0.9));
}

TEST_CASE("texgen spheremap takes no numbers and is kept in the state", "[state][texgen]") {
    auto l = load("texgen spheremap\n" + kTri + "texgen off\n" + kTri);
    CHECK(l.state_of(l.prim(0)).texgen.mode == gdl::TexGenMode::SphereMap);
    CHECK(l.state_of(l.prim(1)).texgen.mode == gdl::TexGenMode::Off);
    CHECK_ERROR_AT(error_in("texgen spheremap 1 0 0 0\n"), 1, 18, "expected a command");
}

TEST_CASE("texgen linear and contour take exactly eight numbers", "[state][texgen]") {
    CHECK_ERROR_AT(error_in("texgen linear 1 0 0 0  0 1 0\n" + kTri), 2, 1, "expected a number");
    CHECK_ERROR_AT(error_in("texgen contour 1 0 0 0  0 1 0 0 0\n"), 1, 33, "expected a command");
    CHECK_ERROR_AT(error_in("texgen planar 1 0 0 0 0 1 0 0\n"), 1, 8, "texgen mode");
}

TEST_CASE("a new texgen plane is a new state", "[state][texgen]") {
    auto l = load("texgen linear 1 0 0 0 0 1 0 0\n" + kTri + kTri +
                  "texgen linear 2 0 0 0 0 1 0 0\n" + kTri);
    CHECK(l.prim(0).state == l.prim(1).state);
    CHECK(l.prim(1).state != l.prim(2).state);
}
