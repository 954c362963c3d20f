// The Khronos glTF-Validator on real conversions: every model in models/ and
// every feature test file, as .glb and as .gltf, must draw not a single
// message (error, warning, info or hint).
#include "support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace gdl::test;
namespace fs = std::filesystem;

namespace {

const char* const kFeatureFiles[] = {"materials.gdl", "textures.gdl", "texgen_spheremap.gdl",
                                     "texenv_blend.gdl", "primitives.gdl", "structure.gdl",
                                     "decals.gdl", "state_runs.gdl", "normals.gdl"};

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
    const std::string dir = scratch_dir("validator-models");
    std::vector<std::string> outputs;
    for (const std::string& m : models) {
        const std::string stem = fs::path(m).parent_path().filename().string() + "_" +
                                 fs::path(m).stem().string();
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
    const std::string dir = scratch_dir("validator-features");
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
    const std::string dir = scratch_dir("validator-batch");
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
