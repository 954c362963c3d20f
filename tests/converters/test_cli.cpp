// The gdl2gltf program: exit codes, diagnostics, no partial output, options,
// batch mode.
#include "support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace gdl::test;
namespace fs = std::filesystem;

namespace {

RunResult gdl2gltf(const std::string& args) { return run(quote(GDL2GLTF_EXE) + " " + args); }

}  // namespace

TEST_CASE("--help documents every exit code") {
    const RunResult r = gdl2gltf("--help");
    CHECK(r.exit_code == 0);
    for (const char* line : {"0  success", "1  usage error", "2  input error", "3  output error"})
        CHECK_THAT(r.output, Catch::Contains(line));
}

TEST_CASE("a syntax error prints the parser's diagnostic with its caret, exits 2, writes nothing") {
    const std::string dir = scratch_dir("converters/cli-syntax");
    const RunResult r = gdl2gltf(data("bad_syntax.gdl") + " -o " + dir + "/out.glb");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("bad_syntax.gdl:4:3: error: expected a number"));
    CHECK_THAT(r.output, Catch::Contains("\n    ^"));
    CHECK(listing(dir).empty());  // no output, no temporary
}

TEST_CASE("bad images, missing units and missing inputs exit 2 with no output") {
    const std::string dir = scratch_dir("converters/cli-inputs");
    struct Case {
        const char* input;
        const char* message;
    };
    for (const Case c : {Case{"bad_texture.gdl", "bad_texture.gdl:2:19: error:"},
                         Case{"bad_truncated_texture.gdl", "truncated"},
                         Case{"bad_missing_unit.gdl", "bad_missing_unit.gdl:3:10: error:"},
                         Case{"no_such_file.gdl", "no_such_file.gdl"}}) {
        for (const char* ext : {"glb", "gltf", "obj", "fbx"}) {
            INFO(c.input << " to " << ext);
            const RunResult r = gdl2gltf(data(c.input) + " -o " + dir + "/out." + ext);
            CHECK(r.exit_code == 2);
            CHECK_THAT(r.output, Catch::Contains(c.message));
        }
    }
    CHECK(listing(dir).empty());
}

TEST_CASE("a failed conversion leaves an existing output untouched") {
    const std::string dir = scratch_dir("converters/cli-keep");
    write_file(dir + "/out.glb", "previous");
    CHECK(gdl2gltf(data("bad_syntax.gdl") + " -o " + dir + "/out.glb").exit_code == 2);
    std::ifstream in(dir + "/out.glb");
    std::string text;
    std::getline(in, text);
    CHECK(text == "previous");
    CHECK(listing(dir) == std::vector<std::string>{"out.glb"});
}

TEST_CASE("an output that cannot be written exits 3 and leaves nothing behind") {
    const std::string dir = scratch_dir("converters/cli-output");
    write_file(dir + "/a_file", "not a directory");
    for (const char* ext : {"glb", "gltf", "obj", "dae"}) {
        INFO(ext);
        const RunResult r = gdl2gltf(data("textures.gdl") + " -o " + dir + "/a_file/out." + ext);
        CHECK(r.exit_code == 3);
        CHECK_THAT(r.output, Catch::Contains("cannot write"));
    }
    CHECK(listing(dir) == std::vector<std::string>{"a_file"});
}

TEST_CASE("bad options are usage errors, exit 1") {
    const std::string dir = scratch_dir("converters/cli-usage");
    CHECK(gdl2gltf(data("materials.gdl") + " -o " + dir + "/out.xyz").exit_code == 1);
    CHECK(gdl2gltf(data("materials.gdl") + " -o " + dir + "/out").exit_code == 1);
    CHECK(gdl2gltf(data("materials.gdl") + " -o " + dir + "/o.glb --scale -2").exit_code == 1);
    CHECK(gdl2gltf(data("materials.gdl")).exit_code == 1);
    CHECK(gdl2gltf("--no-such-option").exit_code == 1);
    CHECK(listing(dir).empty());
}

TEST_CASE("warnings are printed and keep exit 0; --werror makes them exit 2 with no output") {
    const std::string dir = scratch_dir("converters/cli-werror");
    const RunResult ok = gdl2gltf(data("texenv_blend.gdl") + " -o " + dir + "/ok.glb");
    CHECK(ok.exit_code == 0);
    CHECK_THAT(ok.output,
               Catch::Contains("texenv_blend.gdl:7:1: warning: texture environment BLEND"));
    CHECK(fs::exists(dir + "/ok.glb"));
    const RunResult strict =
        gdl2gltf(data("texenv_blend.gdl") + " -o " + dir + "/strict.glb --werror");
    CHECK(strict.exit_code == 2);
    CHECK_FALSE(fs::exists(dir + "/strict.glb"));
}

TEST_CASE(".gltf output is the .gltf, a .bin named after it and its PNGs, nothing else") {
    const std::string dir = scratch_dir("converters/cli-gltf");
    CHECK(gdl2gltf(data("texgen_spheremap.gdl") + " -o " + dir + "/sphere.gltf").exit_code == 0);
    CHECK(listing(dir) ==
          std::vector<std::string>{"sphere.bin", "sphere.gltf", "sphere_stripes.png"});
}

TEST_CASE(
    "OpenSceneGraph and assimp are loaded only when a job needs them, from beside the program") {
    // The dynamic loader's own log names every library it maps.
    const auto loads = [](const std::string& exe, const std::string& args) {
        return run("LD_DEBUG=files " + quote(exe) + " " + args);
    };
    const std::string dir = scratch_dir("converters/cli-modules");
    const RunResult plain = loads(GDL2GLTF_EXE, data("materials.gdl") + " -o " + dir + "/m.glb");
    CHECK(plain.exit_code == 0);
    for (const char* library : {"libosg", "libgdl_osg_images", "libassimp", "libgdl_assimp_writer"})
        CHECK_THAT(plain.output, !Catch::Contains(library));

    // A copy of the program elsewhere takes the modules copied beside it.
    fs::copy_file(GDL2GLTF_EXE, dir + "/gdl2gltf");
    for (const char* module : {OSG_IMAGES_MODULE, ASSIMP_WRITER_MODULE})
        fs::copy_file(module, dir + "/" + fs::path(module).filename().string());
    const RunResult textured =
        loads(dir + "/gdl2gltf", data("textures.gdl") + " -o " + dir + "/t.glb");
    CHECK(textured.exit_code == 0);
    CHECK_THAT(textured.output, Catch::Contains("file=" + dir + "/libgdl_osg_images.so"));
    CHECK_THAT(textured.output, Catch::Contains("libosgDB"));
    CHECK_THAT(textured.output, !Catch::Contains("libassimp"));
    CHECK_THAT(textured.output, !Catch::Contains("/modules/"));

    const RunResult fbx = loads(dir + "/gdl2gltf", data("materials.gdl") + " -o " + dir + "/m.fbx");
    CHECK(fbx.exit_code == 0);
    CHECK_THAT(fbx.output, Catch::Contains("file=" + dir + "/libgdl_assimp_writer.so"));
    CHECK_THAT(fbx.output, Catch::Contains("libassimp"));
    CHECK_THAT(fbx.output, !Catch::Contains("libosg"));
    CHECK_THAT(fbx.output, !Catch::Contains("/modules/"));
}

TEST_CASE("--library preloads definitions and -I finds units") {
    const std::string dir = scratch_dir("converters/cli-library");
    write_file(dir + "/lib/materials.gdl",
               "defmaterial paint diffuse 0.1 0.5 0.9 defend\n"
               "defmaterial rubber diffuse 0.1 0.1 0.1 defend\n");
    write_file(dir + "/model.gdl",
               "setmaterial paint\npolygon 3 0 0 0 1 0 0 0 1 0\nloadunit \"wheel.gdl\"\n");
    const std::string base = dir + "/model.gdl -o " + dir + "/out/model.glb";
    CHECK(gdl2gltf(base).exit_code == 2);  // paint is not defined
    const RunResult r =
        gdl2gltf(base + " --library " + dir + "/lib/materials.gdl" + " -I " + data("units"));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    GltfFile g(dir + "/out/model.glb");
    bool paint = false;
    for (const auto& m : g.json()["materials"]) paint = paint || m["name"] == "paint";
    CHECK(paint);
}

TEST_CASE("repeated --library and -I take one value each, so inputs may follow them") {
    const std::string dir = scratch_dir("converters/cli-library-order");
    write_file(dir + "/lib/materials.gdl", "defmaterial paint diffuse 0.1 0.5 0.9 defend\n");
    write_file(dir + "/lib/more.gdl", "defmaterial rubber diffuse 0.1 0.1 0.1 defend\n");
    write_file(dir + "/model.gdl", "setmaterial paint\npolygon 3 0 0 0 1 0 0 0 1 0\n");
    const RunResult r =
        gdl2gltf("--library " + dir + "/lib/materials.gdl --library " + dir + "/lib/more.gdl -I " +
                 dir + " -I " + dir + "/lib " + dir + "/model.gdl -o " + dir + "/out/model.glb");
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(fs::exists(dir + "/out/model.glb"));
}

TEST_CASE("batch mode mirrors the tree, continues past a bad file and exits 2 with a summary") {
    const std::string dir = scratch_dir("converters/cli-batch");
    const std::string in = dir + "/in";
    fs::create_directories(in);
    for (const char* f : {"materials.gdl", "primitives.gdl", "decals.gdl"})
        fs::copy_file(data(f), in + "/" + f);
    write_file(in + "/sub/deeper/decals_copy.gdl", "setcolor 1 1 1 polygon 3 0 0 0 1 0 0 0 1 0\n");
    write_file(in + "/sub/broken.gdl", "polygon 2 0 0 0 1 1 1\n");
    write_file(in + "/definitions.gdl", "defmaterial m diffuse 1 1 1 defend\n");
    const RunResult r = gdl2gltf(in + " -o " + dir + "/out/ --jobs 2");
    INFO(r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains("broken.gdl:1:"));
    CHECK_THAT(r.output, Catch::Contains("4 of 6 files converted"));
    CHECK_THAT(r.output, Catch::Contains("1 without geometry skipped, 1 failed"));
    CHECK(listing(dir + "/out") == std::vector<std::string>{"decals.glb", "materials.glb",
                                                            "primitives.glb", "sub", "sub/deeper",
                                                            "sub/deeper/decals_copy.glb"});
}

TEST_CASE("batch mode takes --format, and a clean batch exits 0") {
    const std::string dir = scratch_dir("converters/cli-batch-obj");
    const RunResult r = gdl2gltf(data("materials.gdl") + " " + data("decals.gdl") + " -o " + dir +
                                 "/ --format obj -j 1");
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(listing(dir) ==
          std::vector<std::string>{"decals.mtl", "decals.obj", "materials.mtl", "materials.obj"});
}

TEST_CASE("--unit converts a model's numbers to glTF's metres and the file says which unit",
          "[cli][unit]") {
    const std::string dir = scratch_dir("converters/cli-unit");
    const std::string input = data("decals.gdl");  // a 4 x 4 base
    const RunResult kept =
        run(quote(GDL2GLTF_EXE) + " " + quote(input) + " -q -o " + quote(dir + "/kept.glb"));
    const RunResult cm = run(quote(GDL2GLTF_EXE) + " " + quote(input) + " -q --unit cm -o " +
                             quote(dir + "/cm.glb"));
    INFO(kept.output << cm.output);
    REQUIRE(kept.exit_code == 0);
    REQUIRE(cm.exit_code == 0);
    const nlohmann::json k = read_gltf_json(dir + "/kept.glb");
    const nlohmann::json m = read_gltf_json(dir + "/cm.glb");
    CHECK(k["asset"]["extras"]["gdl"]["unit"] == "unknown");
    CHECK(m["asset"]["extras"]["gdl"]["unit"] == "m");
    CHECK(m["asset"]["extras"]["gdl"]["source_unit"] == "cm");
    // The numbers stay the model's; one root node makes the scene metres.
    CHECK(k["accessors"] == m["accessors"]);
    CHECK(k["scenes"][0]["nodes"] == nlohmann::json::array({0}));
    const int unit = m["scenes"][0]["nodes"][0].get<int>();
    CHECK(m["nodes"][unit]["name"] == "gdl2gltf unit: cm");
    CHECK(m["nodes"][unit]["matrix"] ==
          nlohmann::json::array({0.01, 0, 0, 0, 0, 0.01, 0, 0, 0, 0, 0.01, 0, 0, 0, 0, 1}));
    CHECK(m["nodes"][unit]["children"] == nlohmann::json::array({0}));
    for (const ValidatorReport& v : validate({dir + "/cm.glb"})) {
        INFO(v.messages);
        CHECK(v.total() == 0);
    }

    const RunResult bad = run(quote(GDL2GLTF_EXE) + " " + quote(input) + " --unit furlong -o " +
                              quote(dir + "/bad.glb"));
    CHECK(bad.exit_code == 1);
    CHECK(bad.output.find("--unit 'furlong' is not one of m, cm, mm, km, in, ft") !=
          std::string::npos);
    CHECK(!std::filesystem::exists(dir + "/bad.glb"));
}

TEST_CASE(
    "a gdl-unit file states the unit of the models below it; a bad one is an error at "
    "its line",
    "[cli][unit]") {
    const std::string dir = scratch_dir("converters/cli-gdl-unit");
    std::filesystem::create_directories(dir + "/models/sub");
    std::ofstream(dir + "/models/sub/square.gdl") << "polygon 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
    std::ofstream(dir + "/models/gdl-unit") << "# the unit of the models below\nmm\n";
    const RunResult r = run(quote(GDL2GLTF_EXE) + " " + quote(dir + "/models/sub/square.gdl") +
                            " -q -o " + quote(dir + "/square.glb"));
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    const nlohmann::json j = read_gltf_json(dir + "/square.glb");
    CHECK(j["asset"]["extras"]["gdl"]["source_unit"] == "mm");
    CHECK(j["nodes"][j["scenes"][0]["nodes"][0].get<int>()]["matrix"][0] == 0.001);
    // The bundled models say centimetres.
    const RunResult pad =
        run(quote(GDL2GLTF_EXE) +
            " models/aquarobot/foot_pad.gdl --library models/aquarobot/materials.gdl"
            " -q -o " +
            quote(dir + "/pad.glb"));
    REQUIRE(pad.exit_code == 0);
    CHECK(read_gltf_json(dir + "/pad.glb")["asset"]["extras"]["gdl"]["source_unit"] == "cm");

    std::ofstream(dir + "/models/gdl-unit") << "# the unit\n  furlongs\n";
    const RunResult bad = run(quote(GDL2GLTF_EXE) + " " + quote(dir + "/models/sub/square.gdl") +
                              " -o " + quote(dir + "/bad.glb"));
    CHECK(bad.exit_code == 2);
    CHECK(bad.output.find("gdl-unit:2:3: expected a length unit (m, cm, mm, km, in, ft), found "
                          "'furlongs'") != std::string::npos);
    CHECK(!std::filesystem::exists(dir + "/bad.glb"));
}
