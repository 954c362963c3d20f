// The sweep's plan: the product of worlds and option values, and run seeds
// and ids that stay the same whatever else the spec holds.
#include "gdl/diagnostics.hpp"
#include "gdl/experiments/sweep.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <utility>

namespace {

namespace fs = std::filesystem;

std::string write_spec(const std::string& name, const std::string& text) {
    fs::path dir = fs::path(GDL_BINARY_DIR) / "tests" / "sweep_spec_test";
    fs::create_directories(dir);
    std::ofstream(dir / name) << text;
    return (dir / name).string();
}

const std::string kSlope = std::string(GDL_SOURCE_DIR) + "/experiments/sweeps/worlds/slope.gdl";

std::string spec_text(int seed, const std::string& gaits, const std::string& extra_world) {
    return "seed = " + std::to_string(seed) + "\n[options]\nduration = 2\ngait = [" + gaits +
           "]\nplacement = [\"1994\", \"improved\"]\nspeed = [0.3, 0.60]\n"
           "[[worlds]]\nname = \"bundled\"\n[[worlds]]\nname = \"slope\"\nterrain = [\"" +
           kSlope + "\"]\n" + extra_world;
}

const gdl::experiments::SweepRun* find(const std::vector<gdl::experiments::SweepRun>& runs,
                                       const std::string& world, const std::string& gait,
                                       const std::string& placement, const std::string& speed) {
    for (const auto& r : runs) {
        auto has = [&](const char* k, const std::string& v) {
            return std::find(r.params.begin(), r.params.end(), std::make_pair(std::string(k), v)) !=
                   r.params.end();
        };
        if (r.world == world && has("gait", gait) && has("placement", placement) &&
            has("speed", speed))
            return &r;
    }
    return nullptr;
}

}  // namespace

TEST_CASE("every combination of worlds and option values is one run, worlds outermost") {
    auto spec = gdl::experiments::load_sweep_spec(
        write_spec("a.toml", spec_text(1, "\"tripod\", \"wave\", \"ripple\"", "")));
    auto runs = gdl::experiments::expand_sweep(spec);
    REQUIRE(runs.size() == 2 * 3 * 2 * 2);
    CHECK(runs.front().world == "bundled");
    CHECK(runs.back().world == "slope");
    for (std::size_t i = 0; i < runs.size(); ++i) CHECK(runs[i].index == i);
    // The last option in kSweepOptions order turns fastest: speed before gait and placement.
    CHECK(runs[0].params ==
          std::vector<std::pair<std::string, std::string>>{
              {"duration", "2"}, {"speed", "0.3"}, {"gait", "tripod"}, {"placement", "1994"}});
    CHECK(runs[1].params[3].second == "improved");
    // Numbers in their canonical text: 0.60 is 0.6.
    CHECK(find(runs, "slope", "wave", "1994", "0.6") != nullptr);
    std::vector<std::string> ids;
    for (const auto& r : runs) ids.push_back(r.id);
    std::sort(ids.begin(), ids.end());
    CHECK(std::adjacent_find(ids.begin(), ids.end()) == ids.end());
}

TEST_CASE("a run's seed and id depend on the spec's seed, its world and its values only") {
    std::string other = std::string(GDL_SOURCE_DIR) + "/experiments/sweeps/worlds/rough.gdl";
    std::string text = spec_text(1, "\"tripod\"", "");
    std::string moved = text;
    moved.replace(moved.find(kSlope), kSlope.size(), other);  // "slope" now names other files
    auto as_given = gdl::experiments::expand_sweep(
        gdl::experiments::load_sweep_spec(write_spec("given.toml", text)));
    auto renamed = gdl::experiments::expand_sweep(
        gdl::experiments::load_sweep_spec(write_spec("moved.toml", moved)));
    CHECK(as_given[0].id == renamed[0].id);          // bundled: unchanged
    CHECK(as_given.back().id != renamed.back().id);  // slope: other files, other runs

    auto small = gdl::experiments::expand_sweep(gdl::experiments::load_sweep_spec(
        write_spec("small.toml", spec_text(1, "\"tripod\"", ""))));
    auto big = gdl::experiments::expand_sweep(gdl::experiments::load_sweep_spec(write_spec(
        "big.toml",
        spec_text(1, "\"wave\", \"tripod\"",
                  "[[worlds]]\nname = \"steps\"\nterrain = [\"" + std::string(GDL_SOURCE_DIR) +
                      "/experiments/sweeps/worlds/steps.gdl\"]\n"))));
    auto reseeded = gdl::experiments::expand_sweep(gdl::experiments::load_sweep_spec(
        write_spec("reseeded.toml", spec_text(2, "\"tripod\"", ""))));
    for (const auto& r : small) {
        const auto* same = find(big, r.world, "tripod", r.params[3].second, r.params[1].second);
        REQUIRE(same != nullptr);
        CHECK(same->id == r.id);
        CHECK(same->seed == r.seed);
        CHECK(same->index != r.index);  // its place in the product moved, its seed did not
        CHECK(reseeded[r.index].seed != r.seed);
    }
}

TEST_CASE("a run's arguments are aquasim's options, the world's files absolute") {
    auto runs = gdl::experiments::expand_sweep(
        gdl::experiments::load_sweep_spec(write_spec("args.toml", spec_text(3, "\"wave\"", ""))));
    const auto* r = find(runs, "slope", "wave", "improved", "0.3");
    REQUIRE(r != nullptr);
    std::vector<std::string> expected = {
        "--terrain",   fs::path(kSlope).lexically_normal().string(),
        "--duration",  "2",
        "--speed",     "0.3",
        "--gait",      "wave",
        "--placement", "improved",
        "--seed",      std::to_string(r->seed)};
    CHECK(r->args == expected);
    CHECK(r->seed <= 0xffffffffull);
    const auto* bundled = find(runs, "bundled", "wave", "improved", "0.3");
    REQUIRE(bundled != nullptr);
    CHECK(bundled->args.front() == "--duration");  // no files: aquasim's bundled world
}

TEST_CASE("a world's start is its runs' --start and part of their identity, only when given") {
    const std::string text = spec_text(3, "\"wave\"", "");
    std::string started = text;
    started.insert(started.find("terrain = [", started.find("name = \"slope\"")),
                   "start = [1200, -30.50, 90]\n");
    auto plain = gdl::experiments::expand_sweep(
        gdl::experiments::load_sweep_spec(write_spec("plain.toml", text)));
    auto runs = gdl::experiments::expand_sweep(
        gdl::experiments::load_sweep_spec(write_spec("started.toml", started)));
    const auto* r = find(runs, "slope", "wave", "improved", "0.3");
    const auto* before = find(plain, "slope", "wave", "improved", "0.3");
    REQUIRE(r != nullptr);
    REQUIRE(before != nullptr);
    // The numbers' canonical texts, as one argument (a negative x is no option).
    CHECK(std::count(r->args.begin(), r->args.end(), "--start=1200,-30.5,90") == 1);
    CHECK(r->id != before->id);
    CHECK(runs[0].id == plain[0].id);  // the bundled world, no start: its runs as before
    CHECK(runs[0].args == plain[0].args);

    // A world key that becomes an option of each run of that world, and
    // part of their identity only when given: the option's value.
    auto option_of = [&](const std::string& key, const char* option) {
        std::string keyed = text;
        keyed.insert(keyed.find("terrain = [", keyed.find("name = \"slope\"")), key + "\n");
        auto with = gdl::experiments::expand_sweep(
            gdl::experiments::load_sweep_spec(write_spec("keyed.toml", keyed)));
        const auto* k = find(with, "slope", "wave", "improved", "0.3");
        REQUIRE(k != nullptr);
        CHECK(k->id != before->id);
        CHECK(with[0].id == plain[0].id);  // a world without the key keeps its runs
        const auto at = std::find(k->args.begin(), k->args.end(), option);
        REQUIRE(at != k->args.end());
        REQUIRE(at + 1 != k->args.end());
        return *(at + 1);
    };
    CHECK(option_of("unit = \"m\"", "--world-unit") == "m");
    CHECK(option_of("up = \"z\"", "--world-up") == "z");
    const std::pair<const char*, const char*> bad_keys[] = {
        {"unit = \"furlong\"", "a world's 'unit' is a length unit: m, cm"},
        {"unit = 3", "a world's 'unit' is a length unit: m, cm"},
        {"up = \"x\"", "a world's 'up' is \"y\" or \"z\""},
        {"up = 1", "a world's 'up' is \"y\" or \"z\""}};
    for (const auto& [bad, message] : bad_keys) {
        INFO(bad);
        std::string path = write_spec("bad_key.toml",
                                      "seed = 1\n[options]\nspeed = 0.5\n"
                                      "[[worlds]]\nname = \"w\"\n" +
                                          std::string(bad) + "\n");
        CHECK_THROWS_WITH(gdl::experiments::load_sweep_spec(path),
                          Catch::Contains(":6:") && Catch::Contains(message));
    }

    for (const char* bad : {"start = [1200]", "start = [1, 2, 3, 4]", "start = [1, \"a\"]",
                            "start = 5", "start = [nan, 0]"}) {
        INFO(bad);
        std::string path = write_spec("bad_start.toml",
                                      "seed = 1\n[options]\nspeed = 0.5\n"
                                      "[[worlds]]\nname = \"w\"\n" +
                                          std::string(bad) + "\n");
        try {
            gdl::experiments::load_sweep_spec(path);
            FAIL("no error");
        } catch (const gdl::ParseError& e) {
            CHECK(e.line() == 6);
            CHECK(e.message().find("a world's 'start' is [x, z] or [x, z, heading]") !=
                  std::string::npos);
        }
    }
}

TEST_CASE("a JSON spec gives the runs of the same TOML spec") {
    auto toml = gdl::experiments::expand_sweep(gdl::experiments::load_sweep_spec(
        write_spec("same.toml", spec_text(9, "\"tripod\", \"ripple\"", ""))));
    auto json = gdl::experiments::expand_sweep(gdl::experiments::load_sweep_spec(write_spec(
        "same.json",
        "{\"seed\": 9, \"options\": {\"duration\": 2.0, \"gait\": [\"tripod\", \"ripple\"],\n"
        "\"placement\": [\"1994\", \"improved\"], \"speed\": [0.3, 0.6]},\n"
        "\"worlds\": [{\"name\": \"bundled\"}, {\"name\": \"slope\", \"terrain\": [\"" +
            kSlope + "\"]}]}\n")));
    REQUIRE(json.size() == toml.size());
    for (std::size_t i = 0; i < json.size(); ++i) {
        CHECK(json[i].id == toml[i].id);
        CHECK(json[i].args == toml[i].args);
    }
}

TEST_CASE("a spec naming a world file that is not there is an error at that name's line") {
    std::string path = write_spec("gone.toml",
                                  "seed = 1\n[options]\nspeed = 0.5\n[[worlds]]\nname = \"w\"\n"
                                  "water = [\"gone.gdl\"]\n");
    try {
        gdl::experiments::load_sweep_spec(path);
        FAIL("no error");
    } catch (const gdl::ParseError& e) {
        CHECK(e.line() == 6);
        CHECK(e.column() == 10);
        CHECK(e.message().find("'gone.gdl' does not exist") != std::string::npos);
    }
}

TEST_CASE("the example specs in experiments/sweeps load, each world's files found") {
    auto example = gdl::experiments::load_sweep_spec(std::string(GDL_SOURCE_DIR) +
                                                     "/experiments/sweeps/example.toml");
    CHECK(gdl::experiments::expand_sweep(example).size() == 5 * 3 * 2 * 2);
    CHECK(example.worlds.back().water.size() == 1);
    auto quick = gdl::experiments::load_sweep_spec(std::string(GDL_SOURCE_DIR) +
                                                   "/experiments/sweeps/quick.json");
    CHECK(gdl::experiments::expand_sweep(quick).size() == 4 * 3 * 2 * 2);
    for (const auto& w : quick.worlds)
        for (const auto& f : w.terrain) CHECK(fs::is_regular_file(f));
}

TEST_CASE(
    "physics and medium: --physics mujoco --medium per run; a kinematic run once, without "
    "a medium") {
    const std::string text =
        "[options]\nduration = 2\nphysics = [\"off\", \"mujoco\"]\n"
        "medium = [\"water\", \"air\"]\n[[worlds]]\nname = \"slope\"\n"
        "terrain = [\"" +
        kSlope + "\"]\n";
    auto runs = gdl::experiments::expand_sweep(
        gdl::experiments::load_sweep_spec(write_spec("physics.toml", text)));
    REQUIRE(runs.size() == 3);  // off; mujoco in water; mujoco in air
    auto args_of = [](const gdl::experiments::SweepRun& r) {
        return std::vector<std::string>(r.args.begin() + 2, r.args.end() - 2);  // no files, seed
    };
    CHECK(args_of(runs[0]) == std::vector<std::string>{"--duration", "2"});
    CHECK(args_of(runs[1]) ==
          std::vector<std::string>{"--duration", "2", "--physics", "mujoco", "--medium", "water"});
    CHECK(args_of(runs[2]) ==
          std::vector<std::string>{"--duration", "2", "--physics", "mujoco", "--medium", "air"});
    CHECK(runs[0].params[2] == std::make_pair(std::string("medium"), std::string()));
    for (std::size_t i = 0; i < runs.size(); ++i) CHECK(runs[i].index == i);
    CHECK(runs[1].id != runs[2].id);
}

TEST_CASE("a medium without physics = \"mujoco\" is an error at the medium's line") {
    const std::string path =
        write_spec("medium.toml",
                   "[options]\nduration = 2\nmedium = \"air\"\n[[worlds]]\nname = \"bundled\"\n");
    try {
        gdl::experiments::load_sweep_spec(path);
        FAIL("no error");
    } catch (const gdl::ParseError& e) {
        CHECK(e.diagnostic().line == 3);
        CHECK(std::string(e.what()).find("needs physics = \"mujoco\"") != std::string::npos);
    }
    const std::string bad = write_spec(
        "engine.toml", "[options]\nphysics = \"bullet\"\n[[worlds]]\nname = \"bundled\"\n");
    CHECK_THROWS_WITH(gdl::experiments::load_sweep_spec(bad),
                      Catch::Contains("unknown physics 'bullet' (known: off, mujoco)"));
}
