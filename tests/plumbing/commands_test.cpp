// Every command, run as a user runs it, exits with the codes of the README's
// table (gdl::ExitCode) and prints its errors in one shape.
#include "test_support.hpp"

#include "gdl/version.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <unistd.h>

using namespace gdl::test;
namespace fs = std::filesystem;

namespace {

const char* const kCanonical = "polygon 3\n  0 0 0\n  1 0 0\n  0 1 0\n";
const char* const kLoose = "POLYGON 3 0 0 0  1 0 0  0 1 0\n";

std::string cmd(const char* exe, const std::string& args) { return quote(exe) + " " + args; }

}  // namespace

TEST_CASE("every command: --help is 0, an unknown option is 1", "[plumbing][cli]") {
    for (const char* exe : {GDLINFO_EXE, GDLFMT_EXE, GDL2GLTF_EXE, GDL_TERRAIN_GEN_EXE}) {
        INFO(exe);
        const RunResult help = run(cmd(exe, "--help"));
        CHECK(help.exit_code == 0);
        CHECK_THAT(help.output, Catch::Contains("xit"));  // each documents its exit codes
        CHECK(run(cmd(exe, "--no-such-option")).exit_code == 1);
        // --version: the program's name and the project's version, on stdout.
        const RunResult version = run(cmd(exe, "--version 2>/dev/null"));
        CHECK(version.exit_code == 0);
        CHECK(version.output == fs::path(exe).filename().string() + " " + gdl::version() + "\n");
    }
    CHECK(run(cmd(GDLINFO_EXE, "")).exit_code == 1);              // no input
    CHECK(run(cmd(GDL_TERRAIN_GEN_EXE, "-c 3")).exit_code == 1);  // no output asked for
}

TEST_CASE("gdlfmt --check: 0 when canonical, 5 when not, 2 for a syntax error", "[plumbing][cli]") {
    const std::string dir = scratch_dir("plumbing/gdlfmt-check");
    write_file(dir + "/canonical.gdl", kCanonical);
    write_file(dir + "/loose.gdl", kLoose);
    write_file(dir + "/bad.gdl", "polygon 3 0 0 0 1 0 0 0 x 0\n");
    const RunResult ok = run_in(dir, cmd(GDLFMT_EXE, "--check canonical.gdl"));
    INFO(ok.output);
    CHECK(ok.exit_code == 0);
    CHECK(ok.output.empty());
    const RunResult loose = run_in(dir, cmd(GDLFMT_EXE, "--check canonical.gdl loose.gdl"));
    CHECK(loose.exit_code == 5);
    CHECK(loose.output == "loose.gdl: not canonically formatted\n");
    const RunResult bad = run_in(dir, cmd(GDLFMT_EXE, "--check bad.gdl"));
    CHECK(bad.exit_code == 2);
    CHECK(first_line(bad.output) ==
          "bad.gdl:1:25: error: expected a number (vertex 3 of 3 of the polygon), found 'x'");
    const RunResult missing = run_in(dir, cmd(GDLFMT_EXE, "absent.gdl"));
    CHECK(missing.exit_code == 2);
    CHECK_THAT(missing.output, Catch::Contains("absent.gdl"));
}

TEST_CASE("gdlfmt -i rewrites a file whole and leaves no temporary; 3 when it cannot",
          "[plumbing][cli][output]") {
    const std::string dir = scratch_dir("plumbing/gdlfmt-in-place");
    write_file(dir + "/loose.gdl", kLoose);
    write_file(dir + "/canonical.gdl", kCanonical);
    const RunResult r = run_in(dir, cmd(GDLFMT_EXE, "-i loose.gdl canonical.gdl"));
    INFO(r.output);
    CHECK(r.exit_code == 0);
    CHECK(read_file(dir + "/loose.gdl") == kCanonical);
    CHECK(read_file(dir + "/canonical.gdl") == kCanonical);
    CHECK(listing(dir) == (std::vector<std::string>{"canonical.gdl", "loose.gdl"}));

    // A directory nobody may write to (the program runs as nobody when the
    // tests run as root, who writes everywhere).
    const std::string locked = dir + "/locked";
    write_file(locked + "/loose.gdl", kLoose);
    fs::permissions(locked, fs::perms(0555));
    std::string as;
    if (::geteuid() == 0) {
        as = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
        fs::permissions(locked + "/loose.gdl", fs::perms(0644));
        if (run_in(locked, as + cmd(GDLFMT_EXE, "--help >/dev/null")).exit_code != 0) {
            WARN("running as root without a usable setpriv: the unwritable case is skipped");
            return;
        }
    }
    const RunResult denied = run_in(locked, as + cmd(GDLFMT_EXE, "-i loose.gdl"));
    INFO(denied.output);
    fs::permissions(locked, fs::perms::owner_all, fs::perm_options::add);
    CHECK(denied.exit_code == 3);
    CHECK_THAT(denied.output,
               Catch::StartsWith("gdlfmt: error: cannot write 'loose.gdl': Permission denied"));
    CHECK(read_file(locked + "/loose.gdl") == kLoose);
    CHECK(listing(locked) == std::vector<std::string>{"loose.gdl"});
}

TEST_CASE("gdl_terrain_gen: an output that cannot be written is 3, with the tool's name",
          "[plumbing][cli][output]") {
    const std::string dir = scratch_dir("plumbing/terrain");
    const RunResult r = run_in(dir, cmd(GDL_TERRAIN_GEN_EXE, "-c 2 --gdl missing/t.gdl"));
    CHECK(r.exit_code == 3);
    CHECK(r.output ==
          "gdl_terrain_gen: error: cannot write 'missing/t.gdl': No such file or directory\n");
    CHECK(listing(dir).empty());
    const RunResult ok = run_in(dir, cmd(GDL_TERRAIN_GEN_EXE, "-c 2 --gdl t.gdl --obj t.obj"));
    CHECK(ok.exit_code == 0);
    CHECK(listing(dir) == (std::vector<std::string>{"t.gdl", "t.obj"}));
}

TEST_CASE("gdl_terrain_gen --mesh quads: a polygon 4 normal a cell, the OBJ's quads the same",
          "[plumbing][cli]") {
    const std::string dir = scratch_dir("plumbing/terrain-quads");
    const RunResult ok =
        run_in(dir, cmd(GDL_TERRAIN_GEN_EXE, "-c 2 --mesh quads -o q.gdl --obj q.obj"));
    REQUIRE(ok.exit_code == 0);
    CHECK_THAT(ok.output, Catch::StartsWith("8 triangles, 9 vertices"));
    const std::string gdl = read_file(dir + "/q.gdl"), obj = read_file(dir + "/q.obj");
    auto count = [](const std::string& text, const std::string& what) {
        std::size_t n = 0;
        for (std::size_t at = text.find(what); at != std::string::npos;
             at = text.find(what, at + 1))
            ++n;
        return n;
    };
    CHECK(count(gdl, "\npolygon 4 normal ") == 4);
    CHECK(count(obj, "\nvn ") == 4);
    CHECK(count(obj, "\nf ") == 4);
    // The first cell: rows 0 and 1, counter-clockwise from above, normal 1.
    CHECK(obj.find("\nf 1//1 4//1 5//1 2//1\n") != std::string::npos);
    const RunResult both = run_in(dir, cmd(GDL_TERRAIN_GEN_EXE, "-c 2 --mesh quads -n -o n.gdl"));
    CHECK(both.exit_code == 1);
    CHECK_THAT(both.output, Catch::Contains("--vertex-normals does not apply to --mesh quads"));
}

TEST_CASE("gdlinfo: 0, 2 for an input error, 1 for an assembly given with others",
          "[plumbing][cli]") {
    CHECK(run(cmd(GDLINFO_EXE, "models/aquarobot/aquarobot.assembly")).exit_code == 0);
    const RunResult missing = run(cmd(GDLINFO_EXE, "tests/no_such.assembly"));
    CHECK(missing.exit_code == 2);
    CHECK_THAT(missing.output, Catch::StartsWith("gdlinfo: error: cannot open assembly file"));
    const RunResult both =
        run(cmd(GDLINFO_EXE, "models/aquarobot/aquarobot.assembly models/terrain/rock.gdl"));
    CHECK(both.exit_code == 1);
    CHECK(both.output ==
          "gdlinfo: error: an .assembly file is summarized on its own (it names its own "
          "libraries)\n");
}

TEST_CASE("huge pages: the same bytes and the same exit codes with and without them",
          "[plumbing][cli]") {
    // The tools run themselves again with glibc.malloc.hugetlb=1
    // (gdl/huge_pages.hpp); what a user sees must not change.
    const std::string dir = scratch_dir("plumbing/huge-pages");
    write_file(dir + "/model.gdl", kCanonical);
    write_file(dir + "/bad.gdl", "polygon 3 0 0 0 1 0 0 0 x 0\n");
    fs::create_directories(dir + "/on");
    fs::create_directories(dir + "/off");
    const RunResult on = run_in(dir, cmd(GDL2GLTF_EXE, "model.gdl -o on/model.glb"));
    const RunResult off = run_in(dir, "GLIBC_TUNABLES=glibc.malloc.hugetlb=0 " +
                                          cmd(GDL2GLTF_EXE, "model.gdl -o off/model.glb"));
    CHECK(on.exit_code == 0);
    CHECK(off.exit_code == 0);
    CHECK(read_file(dir + "/on/model.glb") == read_file(dir + "/off/model.glb"));
    const RunResult bad = run_in(dir, cmd(GDLINFO_EXE, "bad.gdl"));
    CHECK(bad.exit_code == 2);
    CHECK(first_line(bad.output) ==
          "bad.gdl:1:25: error: expected a number (vertex 3 of 3 of the polygon), found 'x'");
}
