// The Khronos glTF-Validator on real conversions: every model in models/ and
// every feature test file, as .glb and as .gltf, must draw not a single
// message (error, warning, info or hint).
#include "support.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace gdl::test;
namespace fs = std::filesystem;

namespace {

const char* const kFeatureFiles[] = {"materials.gdl",    "textures.gdl",   "texgen_spheremap.gdl",
                                     "texenv_blend.gdl", "primitives.gdl", "structure.gdl",
                                     "decals.gdl",       "state_runs.gdl", "normals.gdl"};

void require_clean(const std::vector<std::string>& outputs) {
    for (const ValidatorReport& r : validate(outputs)) {
        INFO(r.file << ": " << r.errors << " errors, " << r.warnings << " warnings, " << r.infos
                    << " infos, " << r.hints << " hints\n"
                    << r.messages);
        CHECK(r.total() == 0);
    }
}

}  // namespace

TEST_CASE("every model in models/ converts to glb and gltf with no validator message",
          "[validator]") {
    const auto models = all_models();
    REQUIRE(!models.empty());
    const std::string dir = scratch_dir("converters/validator-models");
    std::vector<std::string> outputs;
    for (const std::string& m : models) {
        const std::string stem =
            fs::path(m).parent_path().filename().string() + "_" + fs::path(m).stem().string();
        const auto libs = model_libraries(fs::path(m).parent_path().string());
        for (const char* ext : {".glb", ".gltf"}) {
            const std::string out = dir + "/" + stem + ext;
            INFO("converting " << m);
            REQUIRE_NOTHROW(convert_to(m, out, libs));
            outputs.push_back(out);
        }
    }
    require_clean(outputs);
}

TEST_CASE("every feature test file converts to glb and gltf with no validator message",
          "[validator]") {
    const std::string dir = scratch_dir("converters/validator-features");
    std::vector<std::string> outputs;
    for (const char* f : kFeatureFiles) {
        const std::string stem = fs::path(f).stem().string();
        for (const char* ext : {".glb", ".gltf"}) {
            const std::string out = dir + "/" + stem + ext;
            INFO("converting " << f);
            REQUIRE_NOTHROW(convert_to(data(f), out));
            outputs.push_back(out);
        }
        // The 1994 grouping and a scale must stay clean too.
        const std::string faithful = dir + "/" + stem + "_keep_order.glb";
        REQUIRE_NOTHROW(convert_to(data(f), faithful, {}, true, 0.01));
        outputs.push_back(faithful);
    }
    require_clean(outputs);
}

TEST_CASE("gdl2gltf batch mode writes validator-clean glb for the whole models tree",
          "[validator][cli]") {
    const std::string dir = scratch_dir("converters/validator-batch");
    std::string cmd = quote(GDL2GLTF_EXE) + " models -o " + quote(dir + "/") + " --no-progress";
    for (const std::string& lib : model_libraries("models/aquarobot"))
        cmd += " --library " + quote(lib);
    const RunResult r = run(cmd);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    std::vector<std::string> outputs;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.path().extension() == ".glb") outputs.push_back(e.path().string());
    // Every model, and the robot's assembly (models/aquarobot/aquarobot.assembly).
    REQUIRE(outputs.size() == all_models().size() + 1);
    REQUIRE(fs::exists(dir + "/aquarobot/aquarobot.glb"));
    require_clean(outputs);
}

TEST_CASE("a large model, whose BIN two threads write in pieces, reads back whole and clean",
          "[validator]") {
    // 120,000 triangles of a 300 x 200 grid, half flat (no NORMAL) and half
    // with vertex normals: a .glb of about 7 MB and a .bin beside a .gltf,
    // both over the size at which the writer goes parallel (4 MiB).
    const std::string dir = scratch_dir("converters/validator-large");
    std::string text = "setcolor 0.5 0.6 0.7\n";
    std::vector<float> want;  // every triangle's positions, in file order
    auto corner = [&](int x, int z, std::string& out) {
        const float y = float((x * 7 + z * 3) % 11) / 4.f;
        char buf[64];
        std::snprintf(buf, sizeof buf, " %d %.2f %d", x, double(y), z);
        out += buf;
        want.insert(want.end(), {float(x), y, float(z)});
    };
    for (int z = 0; z < 200; ++z) {
        if (z == 100) text += "setcolor 0.7 0.6 0.5\n";
        for (int x = 0; x < 300; ++x) {
            for (int t = 0; t < 2; ++t) {
                text += z < 100 ? "polygon 3" : "polygon 3 vertexnormals";
                const int c[2][3][2] = {{{0, 0}, {0, 1}, {1, 0}}, {{1, 0}, {0, 1}, {1, 1}}};
                for (const auto& v : c[t]) {
                    corner(x + v[0], z + v[1], text);
                    if (z >= 100) text += " 0 1 0";
                }
                text += "\n";
            }
        }
    }
    { std::ofstream(dir + "/grid.gdl") << text; }
    std::vector<std::string> outputs;
    for (const char* out : {"/grid.glb", "/grid.gltf"}) {
        REQUIRE_NOTHROW(convert_to(dir + "/grid.gdl", dir + out));
        outputs.push_back(dir + out);
        GltfFile g(dir + out);
        std::vector<float> got;
        for (const auto& p : g.primitives()) {
            const auto pos = g.floats(p["attributes"]["POSITION"]);
            for (std::uint32_t i : g.indices(p["indices"]))
                got.insert(got.end(), {pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]});
        }
        CHECK(g.triangle_count() == 120000);
        CHECK((got == want));  // (not decomposed: no listing of 360,000 floats)
    }
    REQUIRE(fs::file_size(dir + "/grid.bin") > (std::uintmax_t(4) << 20));
    require_clean(outputs);
}
