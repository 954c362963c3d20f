// NPSGDL2.md §5: polygon, tmesh (with swap), qstrip, line, closedline; layout
// words; normals; the thesis strip order; ear clipping; planarity; counts.
#include "support.hpp"

using namespace gdltest;
using V3 = Eigen::Vector3d;

namespace {

std::string vertices(const std::vector<V3>& pts) {
    std::ostringstream s;
    for (const auto& p : pts) s << "  " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    return s.str();
}

std::string primitive(const char* kind, const std::vector<V3>& pts, const char* layout = "") {
    return std::string(kind) + " " + std::to_string(pts.size()) + " " + layout + "\n" +
           vertices(pts);
}

// A convex polygon: n points on a circle, counter-clockwise seen from +z.
std::vector<V3> circle(int n, double r = 1) {
    std::vector<V3> out;
    for (int i = 0; i < n; ++i)
        out.emplace_back(r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n), 0);
    return out;
}

double shoelace(const std::vector<V3>& p) {
    double a = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const V3& u = p[i];
        const V3& v = p[(i + 1) % p.size()];
        a += u.x() * v.y() - v.x() * u.y();
    }
    return a / 2;
}

bool inside_polygon(const std::vector<V3>& poly, const V3& q) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const V3& a = poly[i];
        const V3& b = poly[j];
        if ((a.y() > q.y()) != (b.y() > q.y()) &&
            q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
            in = !in;
    }
    return in;
}

std::vector<std::uint32_t> local_indices(const gdl::Node& n, const gdl::Primitive& p) {
    std::vector<std::uint32_t> out;
    const std::uint32_t base = n.indices[p.first_index];
    std::uint32_t lo = base;
    for (std::uint32_t i = 0; i < p.index_count; ++i)
        lo = std::min(lo, n.indices[p.first_index + i]);
    for (std::uint32_t i = 0; i < p.index_count; ++i)
        out.push_back(n.indices[p.first_index + i] - lo);
    return out;
}

}  // namespace

// ---- polygon ------------------------------------------------------------------

TEST_CASE("a convex polygon is one strip in the thesis order 1, 2, N, 3, N-1, ...",
          "[primitive][polygon]") {
    using Idx = std::vector<std::uint32_t>;
    const std::pair<int, Idx> cases[] = {
        {3, {0, 1, 2}},          {4, {0, 1, 3, 2}},          {5, {0, 1, 4, 2, 3}},
        {6, {0, 1, 5, 2, 4, 3}}, {7, {0, 1, 6, 2, 5, 3, 4}}, {8, {0, 1, 7, 2, 6, 3, 5, 4}}};
    for (const auto& [n, want] : cases) {
        DYNAMIC_SECTION(n << " vertices") {
            auto l = load(primitive("polygon", circle(n)));
            const auto& p = l.prim(0);
            CHECK(p.kind == gdl::PrimitiveKind::Polygon);
            CHECK(p.topology == gdl::Topology::TriangleStrip);
            CHECK(p.source_vertices == std::uint32_t(n));
            CHECK(local_indices(l.node(), p) == want);
            CHECK(p.triangle_count() == std::uint32_t(n - 2));
        }
    }
}

TEST_CASE("the strip of a convex polygon covers it counter-clockwise", "[primitive][polygon]") {
    const auto pts = circle(9, 2);
    auto l = load(primitive("polygon", pts));
    double area = 0;
    for (const Tri& t : triangles(l.node(), l.prim(0))) {
        const V3 a = area_vector(l.node(), t);
        CHECK(a.z() > 0);
        area += a.norm() / 2;
    }
    CHECK(area == Approx(shoelace(pts)));
}

TEST_CASE("a polygon without normals gets its Newell face normal", "[primitive][polygon]") {
    auto ccw = load("polygon 4  0 0 0  2 0 0  2 1 0  0 1 0\n");
    for (const auto& n : ccw.node().normals) CHECK_VEC3(n, 0, 0, 1);
    auto cw = load("polygon 4  0 0 0  0 1 0  2 1 0  2 0 0\n");
    for (const auto& n : cw.node().normals) CHECK_VEC3(n, 0, 0, -1);
    // A tilted quad: the plane y = z, wound counter-clockwise about (0, -1, 1).
    auto tilt = load("polygon 4  0 0 0  1 0 0  1 1 1  0 1 1\n");
    const double h = std::sqrt(0.5);
    for (const auto& n : tilt.node().normals) CHECK_VEC3(n, 0, -h, h);
}

TEST_CASE("a polygon's normal applies to all its vertices", "[primitive][polygon]") {
    auto l = load("polygon 3 normal 0 1 0  0 0 0  1 0 0  0 1 0\n");
    REQUIRE(l.node().normals.size() == 3);
    for (const auto& n : l.node().normals) CHECK_VEC3(n, 0, 1, 0);
}

TEST_CASE("vertex normals take precedence over the polygon's normal", "[primitive][polygon]") {
    auto l = load(
        "polygon 3 normal 0 1 0 vertexnormals\n"
        "  0 0 0  1 0 0\n  1 0 0  0 0 1\n  0 1 0  0 0 -1\n");
    const auto& n = l.node().normals;
    CHECK_VEC3(n[0], 1, 0, 0);
    CHECK_VEC3(n[1], 0, 0, 1);
    CHECK_VEC3(n[2], 0, 0, -1);
}

TEST_CASE("layout words may come in any order; fields keep the fixed order", "[primitive]") {
    // Fields: X Y Z [NX NY NZ] [S T] [R G B A], whatever order the words are in.
    auto l = load(
        "polygon 3 colors texcoords vertexnormals\n"
        "  0 0 0   0 0 1   0.0 0.5   1 0 0 1\n"
        "  1 0 0   0 0 1   1.0 0.5   0 1 0 1\n"
        "  0 1 0   0 0 1   0.5 1.0   0 0 1 0.5\n");
    const auto& n = l.node();
    REQUIRE(n.texcoords.size() == 3);
    REQUIRE(n.colors.size() == 3);
    CHECK_VEC3(n.positions[1], 1, 0, 0);
    CHECK_VEC3(n.normals[2], 0, 0, 1);
    CHECK(n.texcoords[1] == gdl::Vec2f(1.0f, 0.5f));
    CHECK(n.texcoords[2] == gdl::Vec2f(0.5f, 1.0f));
    CHECK(n.colors[0] == gdl::Vec4f(1, 0, 0, 1));
    CHECK(n.colors[2] == gdl::Vec4f(0, 0, 1, 0.5f));
    CHECK(l.prim(0).has_texcoords);
    CHECK(l.prim(0).has_colors);
}

TEST_CASE("a layout word given twice is an error at the second", "[primitive]") {
    CHECK_ERROR_AT(error_in("polygon 3 texcoords colors texcoords\n"), 1, 28,
                   "'texcoords' given twice");
    CHECK_ERROR_AT(error_in("polygon 3 normal 0 0 1 normal 0 0 1\n"), 1, 24,
                   "'normal' given twice");
}

TEST_CASE("a concave polygon triangulates to its own area", "[primitive][polygon]") {
    // An L, an arrow head and a comb: every triangle inside, together the area.
    const std::vector<std::vector<V3>> shapes = {
        {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}},
        {{0, 0, 0}, {2, 1, 0}, {0, 2, 0}, {0.5, 1, 0}},
        {{0, 0, 0},
         {5, 0, 0},
         {5, 3, 0},
         {4, 3, 0},
         {4, 1, 0},
         {3, 1, 0},
         {3, 3, 0},
         {2, 3, 0},
         {2, 1, 0},
         {1, 1, 0},
         {1, 3, 0},
         {0, 3, 0}},
    };
    for (std::size_t k = 0; k < shapes.size(); ++k) {
        DYNAMIC_SECTION("shape " << k) {
            const auto& pts = shapes[k];
            auto l = load(primitive("polygon", pts));
            const auto& p = l.prim(0);
            CHECK(p.topology == gdl::Topology::Triangles);
            auto tris = triangles(l.node(), p);
            // At most n - 2: an ear that became a straight angle clips away freely.
            CHECK(tris.size() <= pts.size() - 2);
            CHECK(tris.size() >= pts.size() / 2);
            double area = 0;
            for (const Tri& t : tris) {
                const V3 a = area_vector(l.node(), t);
                CHECK(a.z() > 0);  // counter-clockwise, as the polygon
                area += a.z() / 2;
                const V3 c = (pos(l.node(), t[0]) + pos(l.node(), t[1]) + pos(l.node(), t[2])) / 3;
                CHECK(inside_polygon(pts, c));
            }
            CHECK(area == Approx(shoelace(pts)));
            for (const auto& n : l.node().normals) CHECK_VEC3(n, 0, 0, 1);
        }
    }
}

TEST_CASE("a concave polygon off the axis planes triangulates to its own area",
          "[primitive][polygon]") {
    // The L in the plane x = z, placed by a rotation.
    auto l = load("rotate 30 y\npolygon 6  0 0 0  2 0 0  2 1 0  1 1 0  1 2 0  0 2 0\n");
    double area = 0;
    for (const Tri& t : triangles(l.node(), l.prim(0))) area += area_vector(l.node(), t).norm() / 2;
    CHECK(area == Approx(3.0));
}

TEST_CASE("a non-planar polygon gets a warning at its line", "[primitive][polygon]") {
    auto l = load("setcolor 1 1 1\n  polygon 4  0 0 0  1 0 0  1 1 0.5  0 1 0\n");
    auto w = l.warnings();
    REQUIRE(w.size() == 1);
    CHECK(w[0].line == 2);
    CHECK(w[0].column == 3);
    CHECK_THAT(w[0].message, Catch::Matchers::Contains("not planar"));
    CHECK(l.node().primitives.size() == 1);
    CHECK(load("polygon 4  0 0 0  1 0 0  1 1 0  0 1 0\n").warnings().empty());
}

TEST_CASE("a degenerate polygon is an error at its line", "[primitive][polygon]") {
    CHECK_ERROR_AT(error_in("\n polygon 3  0 0 0  1 1 1  2 2 2\n"), 2, 2, "degenerate polygon");
    CHECK_ERROR_AT(error_in("polygon 4  1 1 1  1 1 1  1 1 1  1 1 1\n"), 1, 1, "degenerate");
    // A zero scale flattens a polygon to nothing.
    CHECK_ERROR_AT(error_in("scale 1 0 1\npolygon 3  0 0 0  1 0 0  0 1 0\n"), 2, 1, "degenerate");
}

TEST_CASE("a polygon of fewer than three vertices is an error at its count",
          "[primitive][polygon]") {
    CHECK_ERROR_AT(error_in("polygon 2  0 0 0  1 0 0\n"), 1, 9, "at least 3");
    CHECK_ERROR_AT(error_in("polygon  0\n"), 1, 10, "at least 3");
}

TEST_CASE("a vertex count larger than the numbers given is an error where a number is missing",
          "[primitive]") {
    auto e = error_in("polygon 4\n  0 0 0\n  1 0 0\n  0 1 0\npolygon 3  0 0 0 1 0 0 0 1 0\n");
    CHECK_ERROR_AT(e, 5, 1, "vertex 4 of 4");
    CHECK_ERROR_AT(error_in("polygon 3 texcoords  0 0 0 0 0  1 0 0 1 0  0 1 0 0\n"), 2, 1,
                   "expected a number");
}

TEST_CASE("a vertex count smaller than the numbers given is an error at the first extra number",
          "[primitive]") {
    auto e = error_in("polygon 3\n  0 0 0  1 0 0  0 1 0\n  1 1 0\n");
    CHECK_ERROR_AT(e, 3, 3, "the polygon at line 1 has more numbers than its count of 3");
}

TEST_CASE("a word where a vertex number should be is an error at the word", "[primitive]") {
    CHECK_ERROR_AT(error_in("polygon 3  0 0 0  1 0 0  0 x 0\n"), 1, 28, "expected a number");
    CHECK_ERROR_AT(error_in("polygon 3  0 0 0  swap 1 0 0  0 1 0\n"), 1, 19, "found 'swap'");
    CHECK_ERROR_AT(error_in("polygon normals 3\n"), 1, 9, "vertex count");
}

// ---- tmesh --------------------------------------------------------------------

TEST_CASE("a tmesh without swaps is a triangle strip keeping the first triangle's winding",
          "[primitive][tmesh]") {
    const std::vector<V3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}, {1, 2, 0}};
    auto l = load(primitive("tmesh", pts));
    const auto& p = l.prim(0);
    CHECK(p.kind == gdl::PrimitiveKind::TMesh);
    auto tris = source_triangles(l.node(), p, pts);
    REQUIRE(tris.size() == 4);
    CHECK(tris[0] == Tri{0, 1, 2});  // v0 v1 v2 exactly
    const Tri want[] = {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}, {3, 5, 4}};
    for (std::size_t i = 0; i < 4; ++i) CHECK(rotate_min_first(tris[i]) == want[i]);
    for (const Tri& t : triangles(l.node(), p)) CHECK(area_vector(l.node(), t).z() > 0);
    for (const auto& n : l.node().normals) CHECK_VEC3(n, 0, 0, 1);
}

TEST_CASE("tmesh swap exchanges the registers: a fan about one vertex", "[primitive][tmesh]") {
    // c p1 swap p2 swap p3 swap p4: each new vertex pairs with c.
    std::vector<V3> pts = {{0, 0, 0}};
    for (int i = 0; i < 4; ++i) pts.emplace_back(std::cos(M_PI * i / 4), std::sin(M_PI * i / 4), 0);
    std::string text = "tmesh 5\n" + vertices({pts[0], pts[1]}) + "swap\n" + vertices({pts[2]}) +
                       "swap\n" + vertices({pts[3]}) + " SWAP " + vertices({pts[4]});
    auto l = load(text);
    auto tris = source_triangles(l.node(), l.prim(0), pts);
    REQUIRE(tris.size() == 3);
    CHECK(tris[0] == Tri{0, 1, 2});
    CHECK(rotate_min_first(tris[1]) == Tri{0, 2, 3});
    CHECK(rotate_min_first(tris[2]) == Tri{0, 3, 4});
    for (const Tri& t : triangles(l.node(), l.prim(0))) CHECK(area_vector(l.node(), t).z() > 0);
}

TEST_CASE("a swap before the first or after the last tmesh vertex: no effect, a warning",
          "[primitive][tmesh]") {
    const std::vector<V3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}};
    const auto plain = load("tmesh 5\n" + vertices(pts));
    for (const std::string& text :
         {"tmesh 5\nswap " + vertices(pts), "tmesh 5\n" + vertices(pts) + " swap\n",
          "tmesh 5 swap swap\n" + vertices(pts) + " swap swap\n"}) {
        INFO(text);
        auto l = load(text);
        CHECK(triangles(l.node(), l.prim(0)) == triangles(plain.node(), plain.prim(0)));
        const auto& w = l.warnings();
        REQUIRE_FALSE(w.empty());
        CHECK(w[0].line == 1);
        CHECK(w[0].column == 1);
        CHECK_THAT(w[0].message, Catch::Matchers::Contains("has no effect"));
    }
    CHECK(plain.warnings().empty());
}

TEST_CASE("tmesh swap follows IRIS GL register semantics", "[primitive][tmesh]") {
    // v0 v1 v2 swap v3 v4: after v2 the registers hold (v1 older, v2 newer); the
    // swap makes v2 the older, so v3 replaces v2 and v4 pairs with v1 and v3.
    const std::vector<V3> pts = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {2, 2, 0}, {3, 1, 0}};
    std::string text =
        "tmesh 5\n" + vertices({pts[0], pts[1], pts[2]}) + "swap\n" + vertices({pts[3], pts[4]});
    auto l = load(text);
    auto tris = source_triangles(l.node(), l.prim(0), pts);
    REQUIRE(tris.size() == 3);
    CHECK(tris[0] == Tri{0, 1, 2});
    CHECK(rotate_min_first(tris[1]) == Tri{1, 3, 2});
    CHECK(rotate_min_first(tris[2]) == Tri{1, 4, 3});
    for (const Tri& t : triangles(l.node(), l.prim(0))) CHECK(area_vector(l.node(), t).z() > 0);
}

TEST_CASE("every triangle of a planar tmesh with swaps faces the way of the first",
          "[primitive][tmesh]") {
    // A fan with a swap before every vertex from the third on, wound clockwise:
    // all normals agree with the first triangle's, here -z.
    std::vector<V3> pts = {{0, 0, 0}};
    for (int i = 0; i < 6; ++i)
        pts.emplace_back(std::cos(-M_PI * i / 6), std::sin(-M_PI * i / 6), 0);
    std::string text = "tmesh 7 vertexnormals\n";
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (i >= 2) text += " swap ";
        std::ostringstream s;
        s << pts[i].x() << ' ' << pts[i].y() << " 0  0 0 1\n";
        text += s.str();
    }
    auto l = load(text);
    const auto& p = l.prim(0);
    CHECK(p.topology == gdl::Topology::Triangles);
    auto tris = triangles(l.node(), p);
    REQUIRE(tris.size() == 5);
    for (const Tri& t : tris) CHECK(area_vector(l.node(), t).z() < 0);
    // Given vertex normals are kept as written.
    for (const auto& n : l.node().normals) CHECK_VEC3(n, 0, 0, 1);
}

TEST_CASE("a tmesh with vertex normals and no swaps stays a strip of its vertices",
          "[primitive][tmesh]") {
    auto l = load(
        "tmesh 4 vertexnormals\n  0 0 0 0 0 1\n  1 0 0 0 0 1\n  0 1 0 0 0 1\n"
        "  1 1 0 0 0 1\n");
    const auto& p = l.prim(0);
    CHECK(p.topology == gdl::Topology::TriangleStrip);
    CHECK(local_indices(l.node(), p) == std::vector<std::uint32_t>{0, 1, 2, 3});
    CHECK(l.node().positions.size() == 4);
}

TEST_CASE("a tmesh without normals gets a face normal per triangle", "[primitive][tmesh]") {
    // A folded strip: the first triangle in z = 0, the second rising in z.
    auto l = load("tmesh 4  0 0 0  1 0 0  0 1 0  1 1 1\n");
    auto tris = triangles(l.node(), l.prim(0));
    REQUIRE(tris.size() == 2);
    const auto& n = l.node().normals;
    for (std::uint32_t i : tris[0]) CHECK_VEC3(n[i], 0, 0, 1);
    const V3 want = area_vector(l.node(), tris[1]).normalized();
    for (std::uint32_t i : tris[1]) CHECK_VEC3(n[i], want.x(), want.y(), want.z());
    CHECK(want.z() > 0);
}

TEST_CASE("a tmesh of fewer than three vertices is an error at its count", "[primitive][tmesh]") {
    CHECK_ERROR_AT(error_in("tmesh 2  0 0 0  1 0 0\n"), 1, 7, "at least 3");
}

// ---- qstrip -------------------------------------------------------------------

TEST_CASE("a qstrip draws quads (2i, 2i+1, 2i+3, 2i+2)", "[primitive][qstrip]") {
    const std::vector<V3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}, {1, 2, 0}};
    auto l = load(primitive("qstrip", pts));
    const auto& p = l.prim(0);
    CHECK(p.kind == gdl::PrimitiveKind::QStrip);
    auto tris = source_triangles(l.node(), p, pts);
    REQUIRE(tris.size() == 4);
    // Each quad's two triangles use exactly its four vertices, wound as the
    // quad 2i, 2i+1, 2i+3, 2i+2 (counter-clockwise here).
    for (int q = 0; q < 2; ++q) {
        std::set<std::uint32_t> used;
        for (int k = 0; k < 2; ++k)
            for (auto i : tris[std::size_t(2 * q + k)]) used.insert(i);
        const std::uint32_t b = std::uint32_t(2 * q);
        CHECK(used == std::set<std::uint32_t>{b, b + 1, b + 2, b + 3});
    }
    double area = 0;
    for (const Tri& t : triangles(l.node(), p)) {
        const V3 a = area_vector(l.node(), t);
        CHECK(a.z() > 0);
        area += a.z() / 2;
    }
    CHECK(area == Approx(2.0));
    for (const auto& n : l.node().normals) CHECK_VEC3(n, 0, 0, 1);
}

TEST_CASE("a qstrip's quad normal is its Newell normal", "[primitive][qstrip]") {
    // A non-planar quad: (0,0,0) (1,0,0) (1,1,1) (0,1,0) in quad order.
    auto l = load("qstrip 4  0 0 0  1 0 0  0 1 0  1 1 1\n");
    const V3 q[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0}};
    V3 newell = V3::Zero();
    for (int i = 0; i < 4; ++i) {
        const V3& a = q[i];
        const V3& b = q[(i + 1) % 4];
        newell += V3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                     (a.x() - b.x()) * (a.y() + b.y()));
    }
    newell.normalize();
    for (const auto& n : l.node().normals) CHECK_VEC3(n, newell.x(), newell.y(), newell.z());
}

TEST_CASE("a qstrip with vertex normals is a strip of its vertices", "[primitive][qstrip]") {
    auto l = load(
        "qstrip 4 vertexnormals\n  0 0 0 0 0 1\n  1 0 0 0 0 1\n  0 1 0 0 0 1\n"
        "  1 1 0 0 0 1\n");
    const auto& p = l.prim(0);
    CHECK(p.topology == gdl::Topology::TriangleStrip);
    CHECK(local_indices(l.node(), p) == std::vector<std::uint32_t>{0, 1, 2, 3});
}

TEST_CASE("a qstrip needs an even count of at least four, an error at its count",
          "[primitive][qstrip]") {
    CHECK_ERROR_AT(error_in("qstrip 5  0 0 0  1 0 0  0 1 0  1 1 0  0 2 0\n"), 1, 8, "even");
    CHECK_ERROR_AT(error_in("qstrip 2  0 0 0  1 0 0\n"), 1, 8, "at least 4");
}

// ---- lines --------------------------------------------------------------------

TEST_CASE("line is a line strip and closedline a line loop", "[primitive][line]") {
    auto l = load("line 3  0 0 0  1 0 0  1 1 0\nclosedline 3  0 0 1  1 0 1  1 1 1\n");
    CHECK(l.prim(0).kind == gdl::PrimitiveKind::Line);
    CHECK(l.prim(0).topology == gdl::Topology::LineStrip);
    CHECK(l.prim(0).index_count == 3);
    CHECK(l.prim(0).triangle_count() == 0);
    CHECK(l.prim(1).kind == gdl::PrimitiveKind::ClosedLine);
    CHECK(l.prim(1).topology == gdl::Topology::LineLoop);
    CHECK(l.prim(1).index_count == 3);
    CHECK_VEC3(l.node().positions[l.node().indices[l.prim(1).first_index + 2]], 1, 1, 1);
}

TEST_CASE("lines keep per-vertex colours", "[primitive][line]") {
    auto l = load("line 2 colors  0 0 0 1 0 0 1  1 0 0 0 0 1 1\n");
    CHECK(l.node().colors.at(1) == gdl::Vec4f(0, 0, 1, 1));
}

TEST_CASE("too few vertices for a line or closed line is an error at the count",
          "[primitive][line]") {
    CHECK_ERROR_AT(error_in("line 1  0 0 0\n"), 1, 6, "at least 2");
    CHECK_ERROR_AT(error_in("closedline 2  0 0 0  1 0 0\n"), 1, 12, "at least 3");
}
