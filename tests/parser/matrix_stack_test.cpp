// NPSGDL2.md §3: the ten-level stack of S, R, T; replace semantics;
// L = S·R·T with row vectors; M = L_k···L_0; loadmatrix; localmatrix;
// normals by the inverse transpose.
#include "support.hpp"

using namespace gdltest;

namespace {

// Where the point (x, y, z) lands after `commands`: a one-point line strip
// is appended and its first vertex read back.
Eigen::Vector3d transformed(const std::string& commands, double x, double y, double z) {
    std::ostringstream s;
    s << commands << "\nline 2  " << x << ' ' << y << ' ' << z << "  " << x << ' ' << y << ' ' << z
      << "\n";
    auto l = load(s.str());
    const auto& p = l.node().positions;
    REQUIRE(p.size() >= 2);
    return p[p.size() - 2].cast<double>();
}

// The normal stored for a triangle with the given vertex normal, after `commands`.
Eigen::Vector3d transformed_normal(const std::string& commands, double nx, double ny, double nz) {
    std::ostringstream s;
    s << commands << "\npolygon 3 vertexnormals\n";
    for (const char* v : {"0 0 0", "1 0 0", "0 1 0"})
        s << "  " << v << "  " << nx << ' ' << ny << ' ' << nz << "\n";
    auto l = load(s.str());
    return l.node().normals.back().cast<double>();
}

}  // namespace

TEST_CASE("translate moves vertices by its offset", "[matrix]") {
    CHECK_VEC3(transformed("translate 1 2 3", 1, 1, 1), 2, 3, 4);
}

TEST_CASE("scale multiplies each coordinate", "[matrix]") {
    CHECK_VEC3(transformed("scale 2 3 4", 1, 1, 1), 2, 3, 4);
}

TEST_CASE("rotate is counter-clockwise looking down its axis", "[matrix]") {
    CHECK_VEC3(transformed("rotate 90 z", 1, 0, 0), 0, 1, 0);
    CHECK_VEC3(transformed("rotate 90 x", 0, 1, 0), 0, 0, 1);
    CHECK_VEC3(transformed("rotate 90 y", 0, 0, 1), 1, 0, 0);
    const double c = std::cos(30 * M_PI / 180), s = std::sin(30 * M_PI / 180);
    CHECK_VEC3(transformed("rotate 30 z", 1, 0, 0), c, s, 0);
    CHECK_VEC3(transformed("rotate -90 z", 1, 0, 0), 0, -1, 0);
    CHECK_VEC3(transformed("rotate 450 z", 1, 0, 0), 0, 1, 0);
}

TEST_CASE("rotate accepts its arguments in both orders", "[matrix]") {
    const double c = std::cos(40 * M_PI / 180), s = std::sin(40 * M_PI / 180);
    CHECK_VEC3(transformed("rotate 40 x", 0, 1, 0), 0, c, s);
    CHECK_VEC3(transformed("rotate x 40", 0, 1, 0), 0, c, s);
    CHECK_VEC3(transformed("rotate Y -90", 1, 0, 0), 0, 0, 1);
}

TEST_CASE("a second scale, rotate or translate at one level replaces the first", "[matrix]") {
    CHECK_VEC3(transformed("scale 2 2 2 scale 3 1 1", 1, 1, 1), 3, 1, 1);
    CHECK_VEC3(transformed("rotate 90 z rotate 90 x", 1, 0, 0), 1, 0, 0);
    CHECK_VEC3(transformed("rotate 90 x rotate 90 z", 1, 0, 0), 0, 1, 0);
    CHECK_VEC3(transformed("translate 5 5 5 translate 1 0 0", 0, 0, 0), 1, 0, 0);
}

TEST_CASE("a level scales, then rotates, then translates whatever the command order", "[matrix]") {
    // L = S·R·T on row vectors: (1,0,0) -> (2,0,0) -> (0,2,0) -> (10,2,0).
    CHECK_VEC3(transformed("translate 10 0 0 rotate 90 z scale 2 1 1", 1, 0, 0), 10, 2, 0);
    CHECK_VEC3(transformed("scale 2 1 1 rotate 90 z translate 10 0 0", 1, 0, 0), 10, 2, 0);
}

TEST_CASE("inner levels act first: M = L_k ... L_0", "[matrix]") {
    // Level 1 translates, then level 0 rotates the result.
    CHECK_VEC3(transformed("rotate 90 z pushmatrix translate 1 0 0", 0, 0, 0), 0, 1, 0);
    // Level 1 rotates, then level 0 translates.
    CHECK_VEC3(transformed("translate 1 0 0 pushmatrix rotate 90 z", 1, 0, 0), 1, 1, 0);
    // Three levels: scale (level 2), then rotate (1), then translate (0).
    CHECK_VEC3(
        transformed("translate 0 0 5 pushmatrix rotate 90 z pushmatrix scale 3 1 1", 1, 0, 0), 0, 3,
        5);
}

TEST_CASE("pushmatrix opens a level with identity S, R and T", "[matrix]") {
    // Were the level copied (as GL's pushmatrix does), the scale would apply twice.
    CHECK_VEC3(transformed("scale 2 2 2 pushmatrix", 1, 0, 0), 2, 0, 0);
    // Replacing T at the new level leaves level 0's T in force.
    CHECK_VEC3(transformed("translate 5 0 0 pushmatrix translate 1 0 0", 0, 0, 0), 6, 0, 0);
}

TEST_CASE("popmatrix discards the current level", "[matrix]") {
    CHECK_VEC3(
        transformed("translate 1 0 0 pushmatrix translate 0 7 0 scale 3 3 3 popmatrix", 1, 1, 1), 2,
        1, 1);
    // A level pushed again after a pop starts from identity, not from what was popped.
    CHECK_VEC3(transformed("pushmatrix translate 0 7 0 popmatrix pushmatrix", 0, 0, 0), 0, 0, 0);
}

TEST_CASE("loadmatrix takes 16 numbers row by row with the translation in the last row",
          "[matrix]") {
    CHECK_VEC3(transformed("loadmatrix 1 0 0 0  0 1 0 0  0 0 1 0  5 6 7 1", 0, 0, 0), 5, 6, 7);
    // Row vectors: (1,0,0)·M is M's first row.
    CHECK_VEC3(transformed("loadmatrix 0 1 0 0  -1 0 0 0  0 0 1 0  0 0 0 1", 1, 0, 0), 0, 1, 0);
    CHECK_VEC3(transformed("loadmatrix 1 2 3 0  4 5 6 0  7 8 9 0  0 0 0 1", 0, 1, 0), 4, 5, 6);
}

TEST_CASE("loadmatrix replaces R, between the level's S and T", "[matrix]") {
    const char* rot90z = "loadmatrix 0 1 0 0  -1 0 0 0  0 0 1 0  0 0 0 1";
    CHECK_VEC3(transformed(std::string("translate 10 0 0 scale 2 1 1 ") + rot90z, 1, 0, 0), 10, 2,
               0);
    // loadmatrix replaces an earlier rotate; a later rotate replaces loadmatrix.
    CHECK_VEC3(transformed(std::string("rotate 90 x ") + rot90z, 1, 0, 0), 0, 1, 0);
    CHECK_VEC3(transformed(std::string(rot90z) + " rotate 90 x", 1, 0, 0), 1, 0, 0);
}

TEST_CASE("localmatrix resets S, R and T of the current level only", "[matrix]") {
    CHECK_VEC3(transformed("translate 1 0 0 pushmatrix scale 3 3 3 rotate 90 z translate 0 5 0 "
                           "localmatrix",
                           1, 0, 0),
               2, 0, 0);
    CHECK_VEC3(transformed("scale 3 3 3 localmatrix translate 0 1 0", 1, 0, 0), 1, 1, 0);
}

TEST_CASE("vertices are transformed by the matrix current when they are read", "[matrix]") {
    auto l = load("line 2  1 0 0  1 0 0\ntranslate 0 0 4\nline 2  1 0 0  1 0 0\n");
    CHECK_VEC3(l.node().positions[0], 1, 0, 0);
    CHECK_VEC3(l.node().positions[2], 1, 0, 4);
}

TEST_CASE("normals are transformed by the inverse transpose under non-uniform scale", "[matrix]") {
    // The plane x + y = 0 scaled by 2 in x becomes x/2 + y = 0: normal (0.5, 1, 0).
    const Eigen::Vector3d n = transformed_normal("scale 2 1 1", 1, 1, 0);
    const Eigen::Vector3d want = Eigen::Vector3d(0.5, 1, 0).normalized();
    CHECK_VEC3(n, want.x(), want.y(), want.z());
    // The rotation alone (the thesis loader's rule) would have kept (1,1,0)/sqrt 2.
    CHECK(std::abs(n.x() - n.y()) > 0.1);
}

TEST_CASE("normals are rotated with the geometry and renormalized", "[matrix]") {
    CHECK_VEC3(transformed_normal("rotate 90 z", 1, 0, 0), 0, 1, 0);
    CHECK_VEC3(transformed_normal("scale 5 5 5", 0, 0, 3), 0, 0, 1);
    auto l = load("rotate 90 x\npolygon 3 normal 0 0 2  0 0 0  1 0 0  0 1 0\n");
    for (const auto& n : l.node().normals) CHECK_VEC3(n, 0, -1, 0);
}

TEST_CASE("face normals follow the transformed geometry", "[matrix]") {
    // A triangle in the plane x + y = 1 under scale 2 1 1 lies in x/2 + y = 1.
    auto l = load("scale 2 1 1\npolygon 3  1 0 0  0 1 0  0 0 1\n");
    const Eigen::Vector3d want = Eigen::Vector3d(0.5, 1, 1).normalized();
    for (const auto& n : l.node().normals) CHECK_VEC3(n, want.x(), want.y(), want.z());
}

TEST_CASE("nine pushes fill the ten levels without error", "[matrix]") {
    std::string text;
    for (int i = 0; i < 9; ++i) text += "pushmatrix translate 1 0 0\n";
    CHECK_VEC3(transformed(text, 0, 0, 0), 9, 0, 0);
}

TEST_CASE("pushmatrix beyond level 9 is an error at its line", "[matrix]") {
    std::string text;
    for (int i = 0; i < 9; ++i) text += "pushmatrix\n";
    text += "  pushmatrix\n";
    CHECK_ERROR_AT(error_in(text), 10, 3, "pushmatrix beyond level 9");
}

TEST_CASE("popmatrix at level 0 is an error at its line", "[matrix]") {
    CHECK_ERROR_AT(error_in("pushmatrix\npopmatrix\n popmatrix\n"), 3, 2, "popmatrix at level 0");
    CHECK_ERROR_AT(error_in("popmatrix\n"), 1, 1, "popmatrix at level 0");
}

TEST_CASE("a file that ends with levels still pushed gets a warning", "[matrix]") {
    auto l = load("pushmatrix\npopmatrix\npushmatrix\n  pushmatrix\npolygon 3 0 0 0 1 0 0 0 1 0\n");
    auto w = l.warnings();
    REQUIRE(w.size() == 1);
    CHECK(w[0].line == 4);
    CHECK(w[0].column == 3);
    CHECK_THAT(w[0].message, Catch::Matchers::Contains("2 matrix level(s) still pushed"));
    CHECK(load("pushmatrix popmatrix").warnings().empty());
}

TEST_CASE("each file starts with a fresh stack", "[matrix]") {
    gdl::Session s;
    s.load_text("translate 5 0 0 pushmatrix scale 2 2 2 line 2 1 0 0 1 0 0\n", "a.gdl");
    auto b = s.load_text("line 2  1 0 0  1 0 0\n", "b.gdl");
    CHECK_VEC3(s.scene().nodes[b].positions[0], 1, 0, 0);
}

TEST_CASE("matrix commands with a word where a number belongs are errors at the word", "[matrix]") {
    CHECK_ERROR_AT(error_in("translate 1 2 polygon\n"), 1, 15, "expected a number");
    CHECK_ERROR_AT(error_in("scale 1 1\n"), 2, 1, "expected a number");
    CHECK_ERROR_AT(error_in("rotate 90 w\n"), 1, 11, "expected an axis");
    CHECK_ERROR_AT(error_in("rotate z q\n"), 1, 10, "expected an angle");
    CHECK_ERROR_AT(error_in("rotate 90 90\n"), 1, 11, "expected an axis");
    CHECK_ERROR_AT(error_in("loadmatrix 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0\npolygon"), 2, 1,
                   "expected a number");
}
