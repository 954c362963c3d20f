// Large files (4 MB and more) are read on a second thread while the first
// lowers them: the model, the order of errors and their positions must be
// exactly what the small-file path gives.
#include "support.hpp"

using namespace gdltest;

namespace {

// `n` triangles, one per polygon (5 lines each after a first comment line),
// with a material change after the first half: well over 4 MB for n = 100000.
std::string big_text(std::size_t n, std::string_view after_half = {}) {
    std::string t =
        "// a large file\ndefmaterial red diffuse 1 0 0 defend\n"
        "defmaterial blue diffuse 0 0 1 defend\nsetmaterial red\n";
    char buf[160];
    for (std::size_t i = 0; i < n; ++i) {
        if (i == n / 2) {
            t += "setmaterial blue\n";
            t += after_half;
        }
        const double x = double(i % 1000), z = double(i / 1000);
        std::snprintf(buf, sizeof buf, "polygon 3\n  %.1f 0 %.1f\n  %.1f 0 %.1f\n  %.1f 0 %.1f\n",
                      x, z, x, z + 1, x + 1, z);
        t += buf;
    }
    return t;
}

// The line of the first polygon of the second half (after the line that
// sets blue): 4 header lines, 4 lines per polygon.
std::uint32_t second_half_line(std::size_t n) { return std::uint32_t(4 + 4 * (n / 2) + 2); }

}  // namespace

TEST_CASE("a large file lowers completely and in order", "[parse][large]") {
    const std::size_t n = 100000;
    const std::string text = big_text(n);
    REQUIRE(text.size() > (std::size_t(4) << 20));
    Loaded l = load(text);
    const gdl::Node& node = l.node();
    REQUIRE(node.primitives.size() == n);
    for (std::size_t i : {std::size_t(0), n / 2 - 1, n / 2, n - 1}) {
        INFO("polygon " << i);
        const gdl::Primitive& p = node.primitives[i];
        const double x = double(i % 1000), z = double(i / 1000);
        CHECK(pos(node, node.indices[p.first_index]).isApprox(Eigen::Vector3d(x, 0, z)));
        const gdl::State& s = l.state_of(p);
        CHECK(l.scene().materials.at(std::size_t(s.material)).name == (i < n / 2 ? "red" : "blue"));
        CHECK(p.loc.line == std::uint32_t(5 + 4 * i + (i >= n / 2 ? 1 : 0)));
    }
    CHECK(node.merged_groups().size() == 2);
}

TEST_CASE("in a large file an error in lowering comes before a later syntax error",
          "[parse][large]") {
    std::string text = big_text(100000, "setmaterial green\n");
    text += "bogus\n";
    const gdl::ParseError e = error_in(text);
    CHECK(e.message() == "undefined material 'green'");
    CHECK(e.line() == second_half_line(100000));
    CHECK(e.column() == 13);
}

TEST_CASE("in a large file a syntax error is found at its line, with its hint", "[parse][large]") {
    std::string text = big_text(100000);
    const auto lines = std::uint32_t(std::count(text.begin(), text.end(), '\n'));
    text += "polygon 3 0 0 0 1 0 0 0 1 0 7\n";
    const gdl::ParseError e = error_in(text);
    CHECK(e.line() == lines + 1);
    CHECK(e.column() == 29);
    CHECK(e.message() == "expected a command, found the number '7'; the polygon at line " +
                             std::to_string(lines + 1) +
                             " has more numbers than its count of 3 vertices");
}

TEST_CASE("in a large file primitives, warnings and definitions after them keep their columns",
          "[parse][large]") {
    // The reader's thread counts the primitives' lines; the lowering's own
    // count (a warning, a setcolor's material) goes on from them.
    const std::size_t n = 100000;
    const std::string text = big_text(n, "   polygon 4 0 0 0 1 0 0 1 1 1 0 1 0\nsetcolor 0 1 0\n");
    Loaded l = load(text);
    const std::uint32_t line = second_half_line(n);
    const gdl::Primitive& odd = l.prim(n / 2);
    CHECK(odd.loc.line == line);
    CHECK(odd.loc.column == 4);
    const auto w = l.warnings();
    REQUIRE(w.size() == 1);
    CHECK(w[0].message.rfind("polygon is not planar", 0) == 0);
    CHECK(w[0].line == line);
    CHECK(w[0].column == 4);
    const gdl::Material& green = l.material_of(l.prim(n / 2 + 1));
    CHECK(green.defined_at.line == line + 1);
    CHECK(green.defined_at.column == 1);
    CHECK(l.prim(n / 2 + 1).loc.line == line + 2);
    CHECK(l.prim(n).loc.line == line + 2 + 4 * (n / 2 - 1));
}
