// NPSGDL2.md §7 (grouping, faithful and merged) and the source position every
// primitive keeps (issue 2: the viewer points from a face to its line).
#include "support.hpp"

using namespace gdltest;

namespace {
const std::string kTri = "polygon 3  0 0 0  1 0 0  0 1 0\n";
const std::string kRed = "setcolor 1 0 0\n";
const std::string kWhite = "setcolor 1 1 1\n";

std::vector<std::vector<std::uint32_t>> members(const std::vector<gdl::Group>& groups) {
    std::vector<std::vector<std::uint32_t>> out;
    for (const auto& g : groups) out.push_back(g.primitives);
    return out;
}
}  // namespace

TEST_CASE("red, white, red, white gives four faithful groups and two merged", "[grouping]") {
    auto l = load(kRed + kTri + kWhite + kTri + kRed + kTri + kWhite + kTri);
    const auto faithful = l.node().faithful_groups();
    const auto merged = l.node().merged_groups();
    CHECK(faithful.size() == 4);
    CHECK(members(faithful) == std::vector<std::vector<std::uint32_t>>{{0}, {1}, {2}, {3}});
    REQUIRE(merged.size() == 2);
    // Merged groups come in order of first appearance.
    CHECK(members(merged) == std::vector<std::vector<std::uint32_t>>{{0, 2}, {1, 3}});
    CHECK(l.material_of(l.prim(merged[0].primitives[0])).diffuse.y() == 0);
    CHECK(merged[1].state == l.prim(1).state);
}

TEST_CASE("consecutive primitives of one state form one group", "[grouping]") {
    auto l = load(kRed + kTri + kTri + "line 2 0 0 0 1 1 1\n" + kWhite + kTri + kTri);
    CHECK(members(l.node().faithful_groups()) ==
          std::vector<std::vector<std::uint32_t>>{{0, 1, 2}, {3, 4}});
    CHECK(l.node().merged_groups().size() == 2);
}

TEST_CASE("setting the state current again does not start a group", "[grouping]") {
    auto l = load(kRed + kTri + kRed + kTri + "defmaterial m defend setmaterial m\n" + kTri +
                  "setmaterial m\n" + kTri);
    CHECK(members(l.node().faithful_groups()) ==
          std::vector<std::vector<std::uint32_t>>{{0, 1}, {2, 3}});
}

TEST_CASE("every part of the state separates groups", "[grouping]") {
    auto l = load(
        "deftexture t \"tests/data/textures/checker.rgb\" defend\n"
        "deftexenv e modulate defend\n" +
        kTri +                                       // 0: nothing
        "setcolor 0.5 0.5 0.5\n" + kTri +            // 1: material
        "settexture t\n" + kTri +                    // 2: + texture
        "settexenv e\n" + kTri +                     // 3: + environment
        "texgen linear 1 0 0 0  0 1 0 0\n" + kTri +  // 4: + texgen
        "texgen linear 1 0 0 0  0 2 0 0\n" + kTri +  // 5: new plane
        "texgen off\n" + kTri);                      // 6: as 3
    const auto faithful = l.node().faithful_groups();
    CHECK(faithful.size() == 7);
    CHECK(l.node().merged_groups().size() == 6);
    CHECK(l.prim(6).state == l.prim(3).state);
}

TEST_CASE("groups are per node: a unit's primitives are grouped in the unit", "[grouping]") {
    auto l = load(kRed + kTri + "loadunit tests/data/units/tri.gdl\n" + kTri);
    CHECK(l.node().faithful_groups().size() == 1);  // the includer's two red triangles
    CHECK(l.child(0).faithful_groups().size() == 1);
    CHECK(l.child(0).primitives[0].state == l.prim(0).state);  // the unit inherits red
}

TEST_CASE("every primitive keeps its file and line", "[grouping][source]") {
    auto l = load("// header\n" + kTri +
                  "\n  line 2\n 0 0 0\n 1 1 1\n"
                  "tmesh 3 0 0 0 1 0 0 0 1 0 qstrip 4 0 0 0 1 0 0 0 1 0 1 1 0\n"
                  "\tclosedline 3 0 0 0 1 0 0 0 1 0\n");
    const auto& ps = l.node().primitives;
    REQUIRE(ps.size() == 5);
    const std::uint32_t want[][2] = {{2, 1}, {4, 3}, {7, 1}, {7, 27}, {8, 2}};
    for (std::size_t i = 0; i < ps.size(); ++i) {
        INFO("primitive " << i);
        CHECK(l.scene().files.at(ps[i].loc.file) == "test.gdl");
        CHECK(ps[i].loc.line == want[i][0]);
        CHECK(ps[i].loc.column == want[i][1]);
    }
}

TEST_CASE("a unit's primitives point into the unit's file", "[grouping][source]") {
    auto l = load("\n\nloadunit tests/data/units/stateful.gdl\n");
    const auto& unit = l.child(0);
    REQUIRE(unit.primitives.size() == 2);
    CHECK(l.scene().files.at(unit.primitives[0].loc.file) == "tests/data/units/stateful.gdl");
    CHECK(unit.primitives[0].loc.line == 4);
    CHECK(unit.primitives[1].loc.line == 11);
    CHECK(unit.file == unit.primitives[0].loc.file);
}

TEST_CASE("materials keep where they were defined", "[grouping][source]") {
    auto l = load("\n  defmaterial m defend\nsetcolor 1 0 0\n");
    const auto& m = l.scene().materials;
    REQUIRE(m.size() == 2);
    CHECK(m[0].defined_at.line == 2);
    CHECK(m[0].defined_at.column == 15);
    CHECK(m[1].defined_at.line == 3);
}
