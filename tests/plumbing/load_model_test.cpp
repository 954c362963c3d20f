// gdl::load_model / gdl::load_models (gdl/load_model.hpp): one entry point
// for an NPSGDL2 model and an assembly, with what each kind of bad path gives.
#include "gdl/assembly.hpp"
#include "gdl/exit_code.hpp"
#include "gdl/imageio.hpp"
#include "gdl/load_model.hpp"
#include "gdl/printer.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

using namespace gdl::test;

namespace {

const std::vector<std::string> kLibraries{"models/aquarobot/materials.gdl",
                                          "models/aquarobot/textures.gdl"};
const char* const kAssembly = "models/aquarobot/aquarobot.assembly";

gdl::LoadOptions with_images() {
    gdl::LoadOptions o;
    o.images = &gdl::osg_image_reader();
    return o;
}

}  // namespace

TEST_CASE("an NPSGDL2 file loads after its libraries, as one session loads it",
          "[plumbing][load_model]") {
    gdl::Diagnostics diagnostics;
    const gdl::Scene scene =
        gdl::load_model("models/terrain/pond.gdl", with_images(), diagnostics, kLibraries);
    gdl::Session session(with_images());
    for (const std::string& l : kLibraries) session.load(l);
    session.load("models/terrain/pond.gdl");
    CHECK(gdl::compare_scenes(scene, session.scene()).empty());
    CHECK(scene.roots.size() == 3);  // each library is a root, then the model
    CHECK_FALSE(scene.materials.empty());
}

TEST_CASE("an .assembly loads in its rest posture at its most detailed level",
          "[plumbing][load_model]") {
    gdl::Diagnostics diagnostics;
    const gdl::Scene scene = gdl::load_model(kAssembly, with_images(), diagnostics);
    const gdl::Assembly a = gdl::read_assembly(kAssembly);
    gdl::AssemblySceneOptions options;
    options.load = with_images();
    const gdl::Scene built = gdl::build_scene(a, gdl::rest_posture(a), options);
    CHECK(gdl::compare_scenes(scene, built).empty());
    REQUIRE(scene.roots.size() == 1);
    CHECK(scene.nodes.at(scene.roots[0]).name == a.frames.at(0).name);
    // Libraries are the assembly's own: those given are not loaded.
    gdl::Diagnostics d2;
    const gdl::Scene again =
        gdl::load_model(kAssembly, with_images(), d2, {"tests/data/library/no_such.gdl"});
    CHECK(gdl::compare_scenes(again, scene).empty());
}

TEST_CASE("bad paths: a missing model or unit is a ParseError, a missing assembly a gdl::Error",
          "[plumbing][load_model]") {
    gdl::Diagnostics d;
    try {
        gdl::load_model("tests/no_such_model.gdl", {}, d);
        FAIL("no ParseError");
    } catch (const gdl::ParseError& e) {
        CHECK(e.file() == "tests/no_such_model.gdl");
        CHECK(e.line() == 0);
        CHECK_THAT(e.message(), Catch::StartsWith("cannot open 'tests/no_such_model.gdl'"));
    }
    try {
        gdl::load_model("tests/no_such.assembly", {}, d);
        FAIL("no gdl::Error");
    } catch (const gdl::ParseError&) {
        FAIL("an assembly that cannot be opened is not a ParseError");
    } catch (const gdl::Error& e) {
        CHECK_THAT(e.what(),
                   Catch::StartsWith("cannot open assembly file 'tests/no_such.assembly'"));
    }
    // An error inside the model: its file, line and column.
    const std::string dir = scratch_dir("plumbing/load_model");
    write_file(dir + "/bad.gdl", "setcolor 1 1 1\npolygn 3 0 0 0 1 0 0 0 1 0\n");
    try {
        gdl::load_model(dir + "/bad.gdl", {}, d);
        FAIL("no ParseError");
    } catch (const gdl::ParseError& e) {
        CHECK(e.line() == 2);
        CHECK(e.column() == 1);
        CHECK(e.message() == "unknown command 'polygn'");
    }
}

TEST_CASE("several files load into one session; an assembly among them is a usage error",
          "[plumbing][load_model]") {
    gdl::Diagnostics d;
    const gdl::Scene two = gdl::load_models(
        {"models/terrain/rock.gdl", "models/terrain/pond_water.gdl"}, with_images(), d, kLibraries);
    CHECK(two.roots.size() == 4);
    CHECK_THROWS_AS(gdl::load_models({kAssembly, "models/terrain/rock.gdl"}, {}, d),
                    gdl::UsageError);
}

TEST_CASE("warnings reach the caller's Diagnostics as they are made, all counted",
          "[plumbing][load_model]") {
    const std::string dir = scratch_dir("plumbing/warnings");
    write_file(dir + "/w.gdl", "defmaterial m defend\ndefmaterial m defend\npushmatrix\n");
    gdl::Diagnostics d;
    std::vector<std::uint32_t> lines;
    d.on_report = [&](const gdl::Diagnostic& w) { lines.push_back(w.line); };
    gdl::load_model(dir + "/w.gdl", {}, d);
    CHECK(lines == (std::vector<std::uint32_t>{2, 3}));
    CHECK(d.warning_count() == 2);
    CHECK(d.all().size() == 2);
}
