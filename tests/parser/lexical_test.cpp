// NPSGDL2.md §1: tokens, comments, case, numbers, names, file names.
#include "support.hpp"

using namespace gdltest;

namespace {
const char* kTri = "polygon 3  0 0 0  1 0 0  0 1 0\n";
}

TEST_CASE("keywords are case-insensitive", "[lexical]") {
    auto l = load(
        "PushMatrix\nTRANSLATE 1 2 3\nPolygon 3  0 0 0  1 0 0  0 1 0\nPOPMATRIX\n"
        "pOLYGON 3 NoRmAl 0 0 1  0 0 0  1 0 0  0 1 0\n");
    REQUIRE(l.node().primitives.size() == 2);
    CHECK_VEC3(l.node().positions[0], 1, 2, 3);
    CHECK(l.prim(1).kind == gdl::PrimitiveKind::Polygon);
}

TEST_CASE("enumerated words are case-insensitive", "[lexical]") {
    auto l = load(
        "deftexture t \"tests/data/textures/checker.rgb\" MINFILTER Point MagFilter POINT "
        "WRAP Clamp DEFEND\n"
        "DefTexEnv e BLEND Color 1 1 1 1 DeFeNd\n"
        "Rotate 90 Z\n"
        "TexGen Linear 1 0 0 0  0 1 0 0\n"
        "settexture t settexenv e\n"
        "TMESH 4  0 0 0  1 0 0  0 1 0 SWAP 1 1 0\n"
        "SetTexture Off\n"
        "polygon 3  0 0 0  1 0 0  0 1 0\n");
    const auto& tex = l.scene().textures.at(0);
    CHECK(tex.min_filter == gdl::MinFilter::Point);
    CHECK(tex.mag_filter == gdl::MagFilter::Point);
    CHECK(tex.wrap_s == gdl::Wrap::Clamp);
    CHECK(tex.wrap_t == gdl::Wrap::Clamp);
    CHECK(l.scene().texenvs.at(0).mode == gdl::TexEnvMode::Blend);
    CHECK(l.state_of(l.prim(0)).texgen.mode == gdl::TexGenMode::Linear);
    CHECK(l.state_of(l.prim(0)).textured());
    // `settexture Off` is the enumerated word off, not a texture named "Off".
    CHECK(l.state_of(l.prim(1)).texture == -1);
    // rotate 90 Z: the first vertex (0 0 0) stays, (1 0 0) goes to (0 1 0).
    CHECK_VEC3(l.node().positions[l.node().positions.size() - 2], 0, 1, 0);
}

TEST_CASE("names are case-sensitive", "[lexical]") {
    auto e = error_in("defmaterial Red defend\nsetmaterial red\n");
    CHECK_ERROR_AT(e, 2, 13, "undefined material 'red'");
    auto l =
        load("defmaterial Red diffuse 1 0 0 defend\ndefmaterial red defend\nsetmaterial Red\n" +
             std::string(kTri));
    CHECK(l.material_of(l.prim(0)).name == "Red");
    CHECK(l.material_of(l.prim(0)).diffuse.x() == Approx(1));
}

TEST_CASE("names may contain digits, underscores, dots and dashes after the first letter",
          "[lexical]") {
    auto l =
        load("defmaterial _hull.v2-final defend\nsetmaterial _hull.v2-final\n" + std::string(kTri));
    CHECK(l.material_of(l.prim(0)).name == "_hull.v2-final");
}

TEST_CASE("a name that starts with a digit is an error at the name", "[lexical]") {
    CHECK_ERROR_AT(error_in("defmaterial 2brass defend\n"), 1, 13, "expected a name");
}

TEST_CASE("block and line comments are skipped anywhere between tokens", "[lexical]") {
    auto l = load(
        "/* a header\n   over two lines */\n"
        "polygon 3 // the count\n"
        "  0 0 /* z */ 0\n"
        "  1 0 0 // second\n"
        "  0 1 0/*no space*/\n"
        "// polygon 3 0 0 0 1 0 0 0 1 0 is commented out\n"
        "/**/ // the last line has no line break");
    REQUIRE(l.node().primitives.size() == 1);
    CHECK_VEC3(l.node().positions[2], 0, 1, 0);
}

TEST_CASE("a line comment ends at the line break and not before", "[lexical]") {
    auto l = load("// setcolor 1 0 0 polygon 3 0 0 0 1 0 0 0 1 0\npolygon 3 0 0 0 1 0 0 0 1 0\n");
    CHECK(l.node().primitives.size() == 1);
    CHECK(l.prim(0).loc.line == 2);
}

TEST_CASE("line breaks do not matter outside line comments", "[lexical]") {
    auto l = load("polygon\n3\n0\n0\n0\n1 0\n0 0\n1\n0");
    REQUIRE(l.node().primitives.size() == 1);
    CHECK_VEC3(l.node().positions[1], 1, 0, 0);
}

TEST_CASE("block comments do not nest", "[lexical]") {
    // The first */ closes the comment; what follows it is read as commands.
    auto e = error_in("/* outer /* inner */ rest */\n");
    CHECK_ERROR_AT(e, 1, 22, "unknown command 'rest'");
}

TEST_CASE("an unterminated block comment is an error at its opening", "[lexical]") {
    auto e = error_in(std::string(kTri) + "  /* never closed\npolygon 3 0 0 0 1 0 0 0 1 0\n");
    CHECK_ERROR_AT(e, 2, 3, "unterminated comment");
}

TEST_CASE("an empty file and a file of comments load as no geometry", "[lexical]") {
    CHECK(load("").node().primitives.empty());
    CHECK(load("  \n\t\n").node().primitives.empty());
    CHECK(load("/* nothing */ // here\n").node().primitives.empty());
}

TEST_CASE("numbers are C floating-point literals", "[lexical]") {
    auto l = load("polygon 3  -1 0.5 .5   5. 1e-3 2.5E+2   0 1 -0.25e1\n");
    const auto& p = l.node().positions;
    CHECK(p[0].x() == -1.0f);
    CHECK(p[0].y() == 0.5f);
    CHECK(p[0].z() == 0.5f);
    CHECK(p[1].x() == 5.0f);
    CHECK(p[1].y() == 1e-3f);
    CHECK(p[1].z() == 250.0f);
    CHECK(p[2].z() == -2.5f);
}

TEST_CASE("NaN is an error at its line and column", "[lexical]") {
    CHECK_ERROR_AT(error_in("translate 1 nan 0\n"), 1, 13, "NaN");
    CHECK_ERROR_AT(error_in("polygon 3\n 0 0 0\n 1 0 NaN\n 0 1 0\n"), 3, 6, "NaN");
}

TEST_CASE("infinity is an error at its line and column", "[lexical]") {
    CHECK_ERROR_AT(error_in("scale inf 1 1\n"), 1, 7, "infinity");
    CHECK_ERROR_AT(error_in("scale 1 -Infinity 1\n"), 1, 9, "infinity");
    CHECK_ERROR_AT(error_in("setcolor 1 1 1\npolygon 3  0 0 0  1 0 0  0 1 +INF\n"), 2, 30,
                   "infinity");
}

TEST_CASE("a number too large for a double is an error, not infinity", "[lexical]") {
    CHECK_ERROR_AT(error_in("translate 1e999 0 0\n"), 1, 11, "out of range");
}

TEST_CASE("a malformed number is an error at its column", "[lexical]") {
    CHECK_ERROR_AT(error_in("translate 1.5x 0 0\n"), 1, 11, "expected a number");
    CHECK_ERROR_AT(error_in("translate 1 2e 0\n"), 1, 13, "expected a number");
    CHECK_ERROR_AT(error_in("translate 1 . 0\n"), 1, 13, "expected a number");
}

TEST_CASE("vertex counts are unsigned decimal integers", "[lexical]") {
    CHECK_ERROR_AT(error_in("polygon 3.0 0 0 0 1 0 0 0 1 0\n"), 1, 9, "vertex count");
    CHECK_ERROR_AT(error_in("polygon -3 0 0 0 1 0 0 0 1 0\n"), 1, 9, "vertex count");
    CHECK_ERROR_AT(error_in("line 2e0 0 0 0 1 0 0\n"), 1, 6, "vertex count");
}

TEST_CASE("a quoted file name may not span lines", "[lexical]") {
    CHECK_ERROR_AT(error_in("loadunit \"tests/data/\nunits/tri.gdl\"\n"), 1, 10,
                   "unterminated file name");
}

TEST_CASE("columns count bytes and lines count line feeds, CR LF included", "[lexical]") {
    auto e = error_in("polygon 3 0 0 0 1 0 0 0 1 0\r\n\r\n\tfrobnicate\r\n");
    CHECK_ERROR_AT(e, 3, 2, "unknown command 'frobnicate'");
}
