// The command-line paths of this area: gdl2gltf --animate (a walk from a
// posture file) and batch --emit-jobs (a job list that GNU parallel runs to
// the same files, byte for byte, as the batch itself writes).
#include "support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

using namespace gdl::test;
namespace fs = std::filesystem;

namespace {

const std::string kExe = quote(GDL2GLTF_EXE);

std::map<std::string, std::string> tree_bytes(const std::string& dir) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) {
            std::ifstream in(e.path(), std::ios::binary);
            files[fs::relative(e.path(), dir).string()] =
                std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
    return files;
}

void write_text(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

}  // namespace

TEST_CASE("a job list run through GNU parallel writes the batch's files byte for byte",
          "[record][cli][batch]") {
    INFO("GNU parallel is missing: run tools/setup-deps.sh (Debian package parallel)");
    REQUIRE(run("parallel --version").exit_code == 0);
    const std::string dir = scratch_dir("emit-jobs");
    const std::string libs =
        " --library models/aquarobot/materials.gdl --library models/aquarobot/textures.gdl";
    const std::string inputs = " models tests/converters/data";
    const RunResult direct =
        run(kExe + inputs + " -o " + quote(dir + "/direct/") + libs + " --no-progress");
    INFO(direct.output);
    CHECK(direct.exit_code == 2);  // tests/converters/data has files that fail on purpose

    const std::string jobs = dir + "/jobs.txt";
    const RunResult emit =
        run(kExe + inputs + " -o " + quote(dir + "/jobs/") + libs + " --emit-jobs " + quote(jobs));
    INFO(emit.output);
    REQUIRE(emit.exit_code == 0);
    CHECK_FALSE(fs::exists(dir + "/jobs"));  // nothing converted yet
    std::ifstream in(jobs);
    std::size_t lines = 0;
    for (std::string line; std::getline(in, line);) {
        ++lines;
        CHECK(line.find(" --skip-empty") != std::string::npos);
    }
    CHECK(emit.output.find("wrote " + std::to_string(lines) + " job lines") != std::string::npos);
    CHECK(lines > 20);

    const RunResult par = run("parallel --will-cite -j 2 < " + quote(jobs));
    INFO(par.output);
    CHECK(par.exit_code > 0);  // parallel's exit status: the number of failed jobs
    const auto expected = tree_bytes(dir + "/direct"), got = tree_bytes(dir + "/jobs");
    CHECK(expected.size() > 20);
    CHECK(got.size() == expected.size());
    for (const auto& [name, bytes] : expected) {
        INFO(name);
        const auto it = got.find(name);
        REQUIRE(it != got.end());
        CHECK((it->second == bytes));
    }
}

TEST_CASE("--emit-jobs outside batch mode or to an unwritable file is refused", "[record][cli]") {
    const std::string dir = scratch_dir("emit-jobs-bad");
    const RunResult single = run(kExe + " models/terrain/rock.gdl -o " + quote(dir + "/rock.glb") +
                                 " --emit-jobs " + quote(dir + "/jobs.txt"));
    CHECK(single.exit_code == 1);
    CHECK(single.output.find("--emit-jobs needs batch mode") != std::string::npos);
    const RunResult nowhere =
        run(kExe + " models/terrain -o " + quote(dir + "/out/") + " --emit-jobs /proc/no/jobs.txt");
    CHECK(nowhere.exit_code == 3);
    CHECK(fs::is_empty(dir));
    const RunResult to_stdout =
        run(kExe + " models/terrain -o " + quote(dir + "/out/") + " --emit-jobs -");
    CHECK(to_stdout.exit_code == 0);
    CHECK(to_stdout.output.find("'models/terrain/rock.gdl' -o ") != std::string::npos);
}

TEST_CASE("gdl2gltf --animate records a posture file; bad ones fail at their line",
          "[record][cli]") {
    const std::string dir = scratch_dir("animate");
    const std::string walk = dir + "/walk.json";
    write_text(walk, R"({"samples": [
  {"t": 0, "joints": {"leg1.knee": 80}, "free": {"body": {"translation": [0, 0, -102]}}},
  {"t": 0.5, "joints": {"leg1.knee": 100}, "free": {"body": {"translation": [10, 0, -102],
                                                             "rotation": [0, 0, 0.0871557, 0.9961947]}}}
]})");
    const std::string out = dir + "/walk.gltf";
    const RunResult ok = run(kExe + " models/aquarobot/aquarobot.assembly --animate " +
                             quote(walk) + " -o " + quote(out));
    INFO(ok.output);
    REQUIRE(ok.exit_code == 0);
    CHECK(ok.output.find("2 samples over 0.500 s, 35 channels, 70 keys") != std::string::npos);
    const GltfFile file(out);
    const auto& j = file.json();
    REQUIRE(j["animations"].size() == 1);
    // The knee's second key: Rz(180 + 100) about its local Z, x y z w.
    for (const auto& ch : j["animations"][0]["channels"]) {
        const std::string name = j["nodes"][ch["target"]["node"].get<std::size_t>()]["name"];
        if (name != "leg1.knee") continue;
        const auto values =
            file.floats(j["animations"][0]["samplers"][ch["sampler"].get<std::size_t>()]["output"]);
        REQUIRE(values.size() == 8);
        CHECK(std::abs(values[6]) == Approx(std::sin(280 * 3.14159265358979 / 360)).margin(1e-6));
    }
    for (const ValidatorReport& r : validate({out})) {
        INFO(r.messages);
        CHECK(r.total() == 0);
    }

    struct Bad {
        const char* text;
        const char* message;
    };
    const Bad bad[] = {
        {"{\"samples\": [\n  {\"t\": 0,, }\n]}", "walk_bad.json:2:11: error: syntax error"},
        {R"({"samples": [{"t": 0, "joints": {"leg9.knee": 1}}]})",
         "sample 0: 'leg9.knee' is not a frame of the assembly 'aquarobot'"},
        {R"({"samples": [{"t": 0, "joints": {"body": 1}}]})",
         "'body' is a free frame, not a joint frame"},
        {R"({"samples": [{"t": 0, "free": {"body": {"rotation": [0, 0, 0, 2]}}}]})",
         "'body.rotation' is not a unit quaternion"},
        {R"({"samples": [{"joints": {}}]})", "sample 0: 't' is missing"},
        {R"({"samples": [{"t": 1}, {"t": 0.5}]})",
         "posture sample 1: time 0.500000 s does not come after"},
        {R"([1, 2])", "a posture file is an object with a \"samples\" array"},
    };
    for (const Bad& b : bad) {
        INFO(b.text);
        const std::string bad_file = dir + "/walk_bad.json";
        write_text(bad_file, b.text);
        const RunResult r = run(kExe + " models/aquarobot/aquarobot.assembly --animate " +
                                quote(bad_file) + " -o " + quote(dir + "/bad/walk.glb"));
        INFO(r.output);
        CHECK(r.exit_code == 2);
        CHECK(r.output.find(b.message) != std::string::npos);
        CHECK_FALSE(fs::exists(dir + "/bad/walk.glb"));
    }
    const RunResult not_assembly = run(kExe + " models/terrain/rock.gdl --animate " + quote(walk) +
                                       " -o " + quote(dir + "/x.glb"));
    CHECK(not_assembly.exit_code == 1);
    CHECK(not_assembly.output.find("--animate needs one .assembly input") != std::string::npos);
}
