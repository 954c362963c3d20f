// gdl::OutputFile / gdl::OutputSet (gdl/output_file.hpp): the files of one
// output appear whole on commit, or not at all, temporaries included.
#include "gdl/output_file.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <sys/stat.h>

using namespace gdl::test;
namespace fs = std::filesystem;

TEST_CASE("a committed set: every file appears with its bytes, no temporary is left",
          "[plumbing][output]") {
    const std::string dir = scratch_dir("plumbing/commit");
    gdl::OutputSet out;
    out.add(dir + "/robot.gltf").write("{\"asset\":{}}");
    gdl::OutputFile& bin = out.add(dir + "/robot.bin");
    bin.write(std::string(3, '\0'));
    bin.write("tail", 4);
    // Until the commit nothing is at the targets.
    CHECK_FALSE(fs::exists(dir + "/robot.gltf"));
    CHECK_FALSE(fs::exists(dir + "/robot.bin"));
    out.commit();
    CHECK(listing(dir) == (std::vector<std::string>{"robot.bin", "robot.gltf"}));
    CHECK(read_file(dir + "/robot.gltf") == "{\"asset\":{}}");
    CHECK(read_file(dir + "/robot.bin") == std::string(3, '\0') + "tail");
}

TEST_CASE("a set never committed leaves nothing, and an existing target is untouched",
          "[plumbing][output]") {
    const std::string dir = scratch_dir("plumbing/abandoned");
    write_file(dir + "/old.gdl", "polygon 3 0 0 0 1 0 0 0 1 0\n");
    {
        gdl::OutputSet out;
        out.add(dir + "/old.gdl").write("half of a new");
        out.add(dir + "/new.bin").write("half");
        // Gone out of scope, as when a writer throws half-way.
    }
    CHECK(listing(dir) == std::vector<std::string>{"old.gdl"});
    CHECK(read_file(dir + "/old.gdl") == "polygon 3 0 0 0 1 0 0 0 1 0\n");
}

TEST_CASE("a file that cannot be opened throws OutputError; the set's other files vanish",
          "[plumbing][output]") {
    const std::string dir = scratch_dir("plumbing/open-fails");
    try {
        gdl::OutputSet out;
        out.add(dir + "/a.png").write("png");
        out.add(dir + "/missing/b.gltf");  // no such directory
        FAIL("no OutputError");
    } catch (const gdl::OutputError& e) {
        CHECK(std::string(e.what()) ==
              "cannot write '" + dir + "/missing/b.gltf': No such file or directory");
    }
    CHECK(listing(dir).empty());
}

TEST_CASE("a rename that fails at commit takes back the files already renamed",
          "[plumbing][output]") {
    const std::string dir = scratch_dir("plumbing/rename-fails");
    fs::create_directories(dir + "/b.bin/occupied");  // a non-empty directory: rename(2) fails
    gdl::OutputSet out;
    out.add(dir + "/a.gltf").write("json");
    out.add(dir + "/b.bin").write("bin");
    out.add(dir + "/c.png").write("png");
    CHECK_THROWS_WITH(out.commit(), Catch::StartsWith("cannot write '" + dir + "/b.bin': "));
    // At once, not only when the set goes: a batch goes on meanwhile.
    CHECK(listing(dir) == (std::vector<std::string>{"b.bin", "b.bin/occupied"}));
}

TEST_CASE("a device target is written in place, not replaced by a file", "[plumbing][output]") {
    struct stat before {};
    REQUIRE(::stat("/dev/null", &before) == 0);
    gdl::OutputSet out;
    gdl::OutputFile& f = out.add("/dev/null");
    CHECK(f.direct());
    f.write("discarded");
    out.commit();
    struct stat after {};
    REQUIRE(::stat("/dev/null", &after) == 0);
    CHECK(S_ISCHR(after.st_mode));
    CHECK(after.st_rdev == before.st_rdev);

    // Buffered, the failure shows at the commit's flush; past the 1 MiB
    // buffer, at the write itself.
    gdl::OutputSet full;
    full.add("/dev/full").write("x");
    CHECK_THROWS_WITH(full.commit(), "cannot write '/dev/full': No space left on device");
    gdl::OutputSet big;
    CHECK_THROWS_WITH(big.add("/dev/full").write(std::string(1 << 21, 'x')),
                      "cannot write '/dev/full': No space left on device");
}

TEST_CASE("random access: the file has its size, pieces land at their offsets, the rest is zero",
          "[plumbing][output]") {
    const std::string dir = scratch_dir("plumbing/random");
    gdl::OutputSet out;
    gdl::OutputFile& f = out.add(dir + "/out.glb");
    f.write("head");
    f.begin_random_access(12);
    f.write_at(8, "tail", 4);
    f.write_at(4, "mid", 3);
    out.commit();
    CHECK(read_file(dir + "/out.glb") == std::string("headmid\0tail", 12));
}
