// The bad-input corpus (issue 5, with the parser's golden errors of issue 2
// merged in: the one corpus of error diagnostics) and the converter's output
// safety.
//
// tests/bad/expected.txt pins the first diagnostic of every .gdl file in
// tests/bad/: file, line, column and message. Each is checked through the
// library (gdl::Session, with the real image reader, as the tools load) and
// through gdlinfo; a representative subset also through gdl2gltf, which must
// exit 2 and write nothing. Files a repository cannot hold are made at test
// time: an unreadable file (chmod 000) and a missing one. The programs run in
// tests/bad/, so the diagnostics name the files as the manifest does.
#include "gdl/imageio.hpp"
#include "gdl/session.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace gdl::test;
namespace fs = std::filesystem;

namespace {

const std::string kCorpus = std::string(GDL_SOURCE_DIR) + "/tests/bad";

// One line of expected.txt.
struct Expected {
    std::string input;  // the file given to load, relative to tests/bad
    bool ok = false;    // loads without errors or warnings
    std::string text;   // the diagnostic's first line, as printed
    std::string file;   // the diagnostic's file
    std::uint32_t line = 0, column = 0;
    std::string message;
};

std::map<std::string, Expected> manifest() {
    std::ifstream in(kCorpus + "/expected.txt");
    REQUIRE(in);
    static const std::regex with_position(R"(^(\S+):(\d+):(\d+): error: (.+)$)");
    static const std::regex whole_file(R"(^(\S+): error: (.+)$)");
    std::map<std::string, Expected> out;
    for (std::string l; std::getline(in, l);) {
        if (l.empty() || l[0] == '#') continue;
        Expected e;
        const auto arrow = l.find(" -> ");
        std::string diag = l;
        if (arrow != std::string::npos) {
            e.input = l.substr(0, arrow);
            diag = l.substr(arrow + 4);
        }
        std::smatch m;
        if (arrow == std::string::npos && l.size() > 4 && l.compare(l.size() - 4, 4, ": ok") == 0) {
            e.input = l.substr(0, l.size() - 4);
            e.ok = true;
        } else if (std::regex_match(diag, m, with_position)) {
            e.file = m[1];
            e.line = std::uint32_t(std::stoul(m[2]));
            e.column = std::uint32_t(std::stoul(m[3]));
            e.message = m[4];
        } else if (std::regex_match(diag, m, whole_file)) {
            e.file = m[1];
            e.message = m[2];
        } else {
            FAIL("expected.txt: cannot read the line '" << l << "'");
        }
        if (e.input.empty()) e.input = e.file;
        e.text = diag;
        INFO("expected.txt names " << e.input << " twice");
        CHECK(out.count(e.input) == 0);
        out[e.input] = e;
    }
    return out;
}

// The .gdl entries of tests/bad itself (files and the directory that is an
// input), not the units and images they use.
std::set<std::string> corpus_files() {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(kCorpus))
        if (e.path().extension() == ".gdl") names.insert(e.path().filename().string());
    return names;
}

// Changes the working directory for one scope.
class InDirectory {
public:
    explicit InDirectory(const std::string& dir) : saved_(fs::current_path()) {
        fs::current_path(dir);
    }
    ~InDirectory() { fs::current_path(saved_); }

private:
    fs::path saved_;
};

struct Outcome {
    bool threw = false;
    gdl::Diagnostic diag;
    std::string what;  // first line of what()
    std::size_t warnings = 0;
};

// Loads `path` as gdlinfo does: one session, the real image reader.
Outcome load(const std::string& path, gdl::LoadOptions options = {}) {
    options.images = &gdl::osg_image_reader();
    gdl::Session session(options);
    Outcome o;
    try {
        session.load(path);
    } catch (const gdl::ParseError& e) {
        o.threw = true;
        o.diag = e.diagnostic();
        o.what = first_line(e.what());
    }
    o.warnings = session.diagnostics().all().size();
    return o;
}

void check_against(const Outcome& got, const Expected& want) {
    if (want.ok) {
        CHECK_FALSE(got.threw);
        CHECK(got.what.empty());
        CHECK(got.warnings == 0);
        return;
    }
    REQUIRE(got.threw);
    CHECK(got.diag.severity == gdl::Severity::Error);
    CHECK(got.diag.file == want.file);
    CHECK(got.diag.line == want.line);
    CHECK(got.diag.column == want.column);
    CHECK(got.diag.message == want.message);
    CHECK(got.what == want.text);
}

// ---- programs ---------------------------------------------------------------

std::string gdlinfo(const std::string& args) { return quote(GDLINFO_EXE) + " " + args; }
std::string gdl2gltf(const std::string& args) { return quote(GDL2GLTF_EXE) + " " + args; }

const char* const kGood = "setcolor 1 0 0\npolygon 3 0 0 0 1 0 0 0 1 0\n";

// Root reads and writes any file whatever its permissions, so checks of
// "permission denied" run the program as nobody (setpriv) when the tests run
// as root, and are skipped if that is not possible. Returns the prefix for
// the command line, or nullopt to skip.
bool unprivileged_prefix(std::string& prefix, const std::string& dir) {
    if (::geteuid() != 0) {
        prefix.clear();
        return true;
    }
    prefix = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
    // nobody must be able to run the programs and reach `dir`.
    const RunResult probe = run_in(
        dir, prefix + gdlinfo("--help") + " >/dev/null && " + prefix + "test -x " + quote(dir));
    if (probe.exit_code != 0) {
        WARN("running as root without a usable setpriv: permission checks skipped (" << probe.output
                                                                                     << ")");
        return false;
    }
    return true;
}

}  // namespace

TEST_CASE("the corpus has the files the issue asks for, each with a line in expected.txt",
          "[bad]") {
    const auto want = manifest();
    const auto files = corpus_files();
    CHECK(files.size() >= 100);  // the corpus of issue 5 and the golden errors of issue 2
    for (const std::string& f : files) {
        INFO(f << " has no line in tests/bad/expected.txt");
        CHECK(want.count(f) == 1);
    }
    for (const auto& [name, e] : want) {
        INFO("expected.txt names " << name << ", which is not in tests/bad");
        CHECK(files.count(name) == 1);
    }
    // The kinds of input issue 5 lists (the unreadable and the missing file
    // are made by the tests below).
    for (const char* name :
         {"truncated_in_vertices.gdl", "truncated_in_definition.gdl", "truncated_mid_keyword.gdl",
          "truncated_mid_number.gdl", "binary_garbage.gdl", "zero_bytes.gdl", "a_directory.gdl",
          "missing_unit.gdl", "texture_not_an_image.gdl", "huge_count.gdl", "non_utf8_name.gdl",
          "non_utf8_in_number.gdl", "long_line.gdl"}) {
        INFO(name);
        CHECK(files.count(name) == 1);
    }
    CHECK(fs::is_directory(kCorpus + "/a_directory.gdl"));
    CHECK(fs::file_size(kCorpus + "/zero_bytes.gdl") == 0);
    CHECK(fs::file_size(kCorpus + "/long_line.gdl") > 100000);
    CHECK(read_file(kCorpus + "/long_line.gdl").find('\n') ==
          fs::file_size(kCorpus + "/long_line.gdl") - 1);
}

TEST_CASE("every corpus file gives its expected diagnostic through the library", "[bad]") {
    const auto want = manifest();
    InDirectory here(kCorpus);
    for (const auto& [name, e] : want) {
        DYNAMIC_SECTION(name) { check_against(load(name), e); }
    }
}

TEST_CASE("every corpus file gives its expected diagnostic through gdlinfo, exit 2", "[bad][cli]") {
    for (const auto& [name, e] : manifest()) {
        DYNAMIC_SECTION(name) {
            const RunResult r = run_in(kCorpus, gdlinfo(quote(name)));
            INFO(r.output);
            if (e.ok) {
                CHECK(r.exit_code == 0);
                CHECK_THAT(r.output, Catch::Contains("files:       1"));
            } else {
                CHECK(r.exit_code == 2);
                CHECK(first_line(r.output) == e.text);
            }
        }
    }
}

TEST_CASE("gdl2gltf on corpus files: the diagnostic, exit 2, no output file", "[bad][cli]") {
    const auto want = manifest();
    const std::string out = scratch_dir("bad/gdl2gltf-corpus");
    for (const char* name : {"binary_garbage.gdl",
                             "utf16.gdl",
                             "nul_byte.gdl",
                             "non_utf8_name.gdl",
                             "truncated_in_vertices.gdl",
                             "truncated_in_definition.gdl",
                             "unterminated_comment.gdl",
                             "huge_count.gdl",
                             "count_beyond_32_bits.gdl",
                             "long_line.gdl",
                             "missing_unit.gdl",
                             "include_cycle_a.gdl",
                             "include_too_deep.gdl",
                             "unit_with_error.gdl",
                             "unit_is_device.gdl",
                             "texture_not_an_image.gdl",
                             "texture_truncated_sgi.gdl",
                             "texture_is_device.gdl",
                             "texture_huge_jpeg.gdl",
                             "texture_huge_png.gdl",
                             "degenerate_polygon.gdl",
                             "vertex_beyond_float.gdl"}) {
        REQUIRE(want.count(name) == 1);
        for (const char* ext : {"glb", "gltf", "obj"}) {
            DYNAMIC_SECTION(name << " to ." << ext) {
                const RunResult r =
                    run_in(kCorpus, gdl2gltf(quote(name) + " -o " + quote(out + "/out." + ext)));
                INFO(r.output);
                CHECK(r.exit_code == 2);
                CHECK(first_line(r.output) == want.at(name).text);
                CHECK(listing(out).empty());  // no output, no temporary
            }
        }
    }
}

TEST_CASE("gdl2gltf on a zero-byte file writes an empty scene; on a directory finds nothing",
          "[bad][cli]") {
    const std::string out = scratch_dir("bad/gdl2gltf-empty");
    const RunResult empty =
        run_in(kCorpus, gdl2gltf("zero_bytes.gdl -o " + quote(out + "/empty.glb")));
    INFO(empty.output);
    CHECK(empty.exit_code == 0);
    CHECK_THAT(empty.output, Catch::Contains("no geometry"));
    CHECK(listing(out) == std::vector<std::string>{"empty.glb"});
    // A directory given as input is batch mode: it holds no .gdl file.
    const RunResult dir = run_in(kCorpus, gdl2gltf("a_directory.gdl -o " + quote(out + "/dir/")));
    INFO(dir.output);
    CHECK(dir.exit_code == 2);
    CHECK_THAT(dir.output, Catch::Contains("no .gdl or .assembly files to convert"));
    CHECK_FALSE(fs::exists(out + "/dir/a_directory.glb"));
}

TEST_CASE("a missing input and a missing unit name the file", "[bad]") {
    const std::string dir = scratch_dir("bad/missing");
    write_file(dir + "/includer.gdl", "\nloadunit \"absent.gdl\"\n");
    InDirectory here(dir);
    const Outcome missing = load("absent.gdl");
    REQUIRE(missing.threw);
    CHECK(missing.diag.file == "absent.gdl");
    CHECK(missing.diag.line == 0);
    CHECK(missing.what == "absent.gdl: error: cannot open 'absent.gdl': No such file or directory");
    const Outcome unit = load("includer.gdl");
    REQUIRE(unit.threw);
    CHECK(unit.what ==
          "includer.gdl:2:10: error: cannot find unit 'absent.gdl' (looked for absent.gdl)");
}

TEST_CASE("an unreadable file and an unreadable unit: the file named, exit 2, no output",
          "[bad][cli]") {
    const std::string dir = scratch_dir("bad/unreadable");
    write_file(dir + "/unreadable.gdl", kGood);
    write_file(dir + "/includer.gdl", "setcolor 1 1 1\nloadunit \"unreadable.gdl\"\n");
    fs::permissions(dir + "/unreadable.gdl", fs::perms::none);
    fs::create_directories(dir + "/out");
    fs::permissions(dir + "/out", fs::perms::all);  // nobody may write here

    const std::string denied =
        "unreadable.gdl: error: cannot open 'unreadable.gdl': Permission denied";
    const std::string unit_denied =
        "includer.gdl:2:10: error: cannot open 'unreadable.gdl': Permission denied";
    if (::geteuid() != 0) {  // root reads every file: the library check needs a user
        InDirectory here(dir);
        const Outcome o = load("unreadable.gdl");
        REQUIRE(o.threw);
        CHECK(o.what == denied);
        CHECK(load("includer.gdl").what == unit_denied);
    }
    std::string as;
    if (!unprivileged_prefix(as, dir)) return;
    struct Case {
        std::string command, first_line;
    };
    for (const Case& c : {Case{as + gdlinfo("unreadable.gdl"), denied},
                          Case{as + gdlinfo("includer.gdl"), unit_denied},
                          Case{as + gdl2gltf("unreadable.gdl -o out/a.glb"), denied},
                          Case{as + gdl2gltf("includer.gdl -o out/b.glb"), unit_denied}}) {
        INFO(c.command);
        const RunResult r = run_in(dir, c.command);
        INFO(r.output);
        CHECK(r.exit_code == 2);
        CHECK(first_line(r.output) == c.first_line);
    }
    CHECK(listing(dir + "/out").empty());
}

TEST_CASE("an endless stream of bytes no command starts with (/dev/zero) fails at once",
          "[bad][cli]") {
    // Not read on to the 2 GiB limit: the first token is already the error.
    const std::string dir = scratch_dir("bad/endless");
    for (const std::string& cmd : {gdlinfo("/dev/zero"), gdl2gltf("/dev/zero -o out.glb"),
                                   "cat /dev/zero | " + gdlinfo("/dev/stdin")}) {
        INFO(cmd);
        const RunResult r = run_in(dir, "timeout 20 " + cmd);
        INFO(r.output);
        CHECK(r.exit_code == 2);
        CHECK_THAT(first_line(r.output),
                   Catch::Contains(":1:1: error: expected a command, found '"));
    }
    CHECK(listing(dir).empty());
}

TEST_CASE("limits: include depth, one file's size and a session's total input, with clear messages",
          "[bad]") {
    InDirectory here(kCorpus);
    gdl::LoadOptions shallow;
    shallow.max_include_depth = 3;
    const Outcome deep = load("include_too_deep.gdl", shallow);
    REQUIRE(deep.threw);
    CHECK(deep.what == "units/deep/02.gdl:2:10: error: units nest deeper than 3 levels");

    gdl::LoadOptions small_file;
    small_file.max_file_bytes = 1000;
    const Outcome big = load("long_line.gdl", small_file);
    REQUIRE(big.threw);
    CHECK(big.what == "long_line.gdl: error: cannot read 'long_line.gdl': " +
                          std::to_string(fs::file_size("long_line.gdl")) +
                          " bytes is more than the limit of 1000");

    gdl::LoadOptions small_total;
    small_total.max_total_bytes = 200;  // the chain's units are 40 bytes or so each
    const Outcome total = load("include_too_deep.gdl", small_total);
    REQUIRE(total.threw);
    CHECK(total.diag.file.rfind("units/deep/", 0) == 0);
    CHECK(total.diag.message == "the input exceeds the session's limit of 200 bytes");
    CHECK(total.diag.line == 2);
    CHECK(total.diag.column == 10);
}

// ---- output safety -------------------------------------------------------------

TEST_CASE("an unwritable output directory: exit 3, a clear error, nothing left behind",
          "[bad][output][cli]") {
    const std::string dir = scratch_dir("bad/unwritable");
    write_file(dir + "/in.gdl", kGood);
    fs::create_directories(dir + "/locked");
    std::string as;
    if (::geteuid() != 0) fs::permissions(dir + "/locked", fs::perms(0555));
    // As root, nobody cannot write to root's 0755 directory.
    if (!unprivileged_prefix(as, dir)) return;
    struct Case {
        const char* output;
        const char* message;  // a .gltf's .bin and an .obj's .mtl are opened first
    };
    for (const Case& c :
         {Case{"locked/out.glb",
               "gdl2gltf: error: cannot write 'locked/out.glb': Permission denied"},
          Case{"locked/out.gltf",
               "gdl2gltf: error: cannot write 'locked/out.bin': Permission denied"},
          Case{"locked/out.obj",
               "gdl2gltf: error: cannot write 'locked/out.mtl': Permission denied"},
          Case{"locked/out.stl",
               "gdl2gltf: error: cannot write 'locked/out.stl': Permission denied"},
          Case{"locked/sub/out.glb",
               "gdl2gltf: error: cannot write 'locked/sub/out.glb': cannot create directory "
               "'locked/sub': Permission denied"}}) {
        INFO(c.output);
        const RunResult r = run_in(dir, as + gdl2gltf("in.gdl -o " + std::string(c.output)));
        INFO(r.output);
        CHECK(r.exit_code == 3);
        CHECK(first_line(r.output) == c.message);
    }
    fs::permissions(dir + "/locked", fs::perms::owner_all, fs::perm_options::add);
    CHECK(listing(dir + "/locked").empty());
    CHECK(read_file(dir + "/in.gdl") == kGood);
}

TEST_CASE("a full disk (/dev/full): exit 3, 'No space left on device', the device untouched",
          "[bad][output][cli]") {
    const std::string dir = scratch_dir("bad/full");
    write_file(dir + "/in.gdl", kGood);
    // First through a link in the scratch directory: a converter that renamed
    // a temporary over its target would replace the link here, not /dev/full.
    fs::create_symlink("/dev/full", dir + "/full.glb");
    const RunResult link = run_in(dir, gdl2gltf("in.gdl -o full.glb"));
    INFO(link.output);
    CHECK(link.exit_code == 3);
    CHECK_THAT(link.output, Catch::Contains("cannot write 'full.glb': No space left on device"));
    REQUIRE(fs::is_symlink(dir + "/full.glb"));
    REQUIRE(listing(dir) == (std::vector<std::string>{"full.glb", "in.gdl"}));

    struct stat before {};
    REQUIRE(::stat("/dev/full", &before) == 0);
    REQUIRE(S_ISCHR(before.st_mode));
    for (const char* format : {"glb", "gltf", "obj", "fbx", "stl"}) {
        INFO(format);
        const RunResult r =
            run_in(dir, gdl2gltf("in.gdl -o /dev/full --format " + std::string(format)));
        INFO(r.output);
        CHECK(r.exit_code == 3);
        // glTF and OBJ are written to the device and fail on it; assimp's
        // formats refuse anything but a regular file (assimp ignores failed
        // writes).
        // (The .gltf's .bin and the .obj's .mtl go beside it, to /dev: as a
        // user that fails first, with EACCES.)
        CHECK_THAT(r.output, Catch::Contains("gdl2gltf: error: cannot write '/dev/full"));
        if (std::string(format) == "glb")
            CHECK_THAT(r.output,
                       Catch::Contains("cannot write '/dev/full': No space left on device"));
        struct stat after {};
        REQUIRE(::stat("/dev/full", &after) == 0);
        CHECK(S_ISCHR(after.st_mode));
        CHECK(after.st_rdev == before.st_rdev);
    }
    for (const char* leftover : {"/dev/full.bin", "/dev/full.mtl", "/dev/full.glb"})
        CHECK_FALSE(fs::exists(leftover));
    CHECK(read_file(dir + "/in.gdl") == kGood);
}

TEST_CASE("a disk that fills while two threads write a large .glb: exit 3, nothing left behind",
          "[bad][output][cli]") {
    // 150,000 triangles: a 10.8 MB .glb, whose BIN is written in pieces on
    // two threads, onto a 2 MiB tmpfs mounted in a private mount namespace
    // (it vanishes with the namespace; no clean-up, no root needed where
    // user namespaces are allowed).
    const std::string dir = scratch_dir("bad/fills");
    std::string text;
    for (int i = 0; i < 150000; ++i) {
        const std::string x = std::to_string(i % 1000), z = std::to_string(i / 1000);
        text +=
            "polygon 3 " + x + " 0 " + z + "  " + x + " 0 " + z + ".5  " + x + ".5 0 " + z + "\n";
    }
    write_file(dir + "/big.gdl", text);
    fs::create_directories(dir + "/small");
    const RunResult probe = run_in(dir,
                                   "unshare -rm sh -c 'mount -t tmpfs -o size=2m tmpfs small' || "
                                   "unshare -m sh -c 'mount -t tmpfs -o size=2m tmpfs small'");
    if (probe.exit_code != 0) {
        WARN("skipped: cannot mount a small tmpfs in a mount namespace here: " << probe.output);
        return;
    }
    const std::string script = "mount -t tmpfs -o size=2m tmpfs small && " +
                               gdl2gltf("big.gdl -o small/out.glb") +
                               "; echo \"exit=$?\"; echo \"left=$(ls -A small)\"";
    RunResult r = run_in(dir, "unshare -rm sh -c " + quote(script));
    if (r.output.find("exit=") == std::string::npos)
        r = run_in(dir, "unshare -m sh -c " + quote(script));
    INFO(r.output);
    CHECK_THAT(r.output, Catch::Contains("gdl2gltf: error: cannot write 'small/out.glb': No "
                                         "space left on device"));
    CHECK_THAT(r.output, Catch::Contains("exit=3"));
    CHECK_THAT(r.output, Catch::Contains("left=\n") || Catch::EndsWith("left="));
    CHECK(listing(dir + "/small").empty());  // the mount never showed outside
}

TEST_CASE("an output that is the input: a clear error, no output, the input untouched",
          "[bad][output][cli]") {
    const std::string dir = scratch_dir("bad/same");
    write_file(dir + "/in.gdl", kGood);
    write_file(dir + "/lib.gdl", "defmaterial m diffuse 1 1 1 defend\n");
    write_file(dir + "/model.obj", kGood);  // a GDL2 file with another extension
    fs::create_symlink("in.gdl", dir + "/link.glb");
    struct Case {
        std::string args;
        int exit_code;
        std::string message;
    };
    for (const Case& c : {
             Case{"in.gdl -o in.gdl --format glb", 3,
                  "gdl2gltf: error: cannot write 'in.gdl': it is the input file 'in.gdl'; nothing "
                  "written"},
             Case{"in.gdl -o ./in.gdl --format obj", 3, "it is the input file 'in.gdl'"},
             Case{"model.obj -o model.obj", 3, "it is the input file 'model.obj'"},
             Case{"in.gdl -o link.glb", 3,
                  "cannot write 'link.glb': it is the input file 'in.gdl'"},
             Case{"in.gdl --library lib.gdl -o lib.gdl --format gltf", 3,
                  "cannot write 'lib.gdl': it is the input file 'lib.gdl'"},
             // Without --format, .gdl is no output format at all.
             Case{"in.gdl -o in.gdl", 1, "unknown output format 'gdl'"},
         }) {
        INFO(c.args);
        const RunResult r = run_in(dir, gdl2gltf(c.args));
        INFO(r.output);
        CHECK(r.exit_code == c.exit_code);
        CHECK_THAT(r.output, Catch::Contains(c.message));
    }
    CHECK(read_file(dir + "/in.gdl") == kGood);
    CHECK(read_file(dir + "/model.obj") == kGood);
    CHECK(read_file(dir + "/lib.gdl") == "defmaterial m diffuse 1 1 1 defend\n");
    CHECK(fs::is_symlink(dir + "/link.glb"));
    CHECK(listing(dir) == (std::vector<std::string>{"in.gdl", "lib.gdl", "link.glb", "model.obj"}));
}

TEST_CASE("batch mode converts past bad corpus files and its summary names each one",
          "[bad][output][cli]") {
    const auto want = manifest();
    const std::string dir = scratch_dir("bad/batch");
    const std::string in = dir + "/in";
    write_file(in + "/a_good.gdl", kGood);
    write_file(in + "/sub/z_good.gdl", kGood);
    for (const char* bad :
         {"binary_garbage.gdl", "huge_count.gdl", "truncated_in_vertices.gdl", "utf16.gdl"})
        fs::copy_file(kCorpus + "/" + bad, in + "/" + bad);
    for (const char* jobs : {"1", "2"}) {
        DYNAMIC_SECTION("--jobs " << jobs) {
            const std::string out = dir + "/out" + jobs;
            const RunResult r = run_in(dir, gdl2gltf("in -o " + quote(out) + "/ --jobs " + jobs));
            INFO(r.output);
            CHECK(r.exit_code == 2);
            CHECK_THAT(r.output, Catch::Contains("2 of 6 files converted"));
            CHECK_THAT(r.output, Catch::Contains(", 4 failed,"));
            for (const char* bad : {"binary_garbage.gdl", "huge_count.gdl",
                                    "truncated_in_vertices.gdl", "utf16.gdl"}) {
                CHECK_THAT(r.output, Catch::Contains("  failed: in/" + std::string(bad) + "\n"));
                CHECK_THAT("\n" + r.output, Catch::Contains("\nin/" + want.at(bad).text + "\n"));
            }
            CHECK(listing(out) ==
                  (std::vector<std::string>{"a_good.glb", "sub", "sub/z_good.glb"}));
        }
    }
}

TEST_CASE("batch mode: one output that cannot be written does not stop the others, exit 3",
          "[bad][output][cli]") {
    const std::string dir = scratch_dir("bad/batch-output");
    for (const char* f : {"a.gdl", "b.gdl", "c.gdl"}) write_file(dir + "/in/" + f, kGood);
    fs::create_directories(dir + "/out/b.glb");  // a directory where b's output goes
    const RunResult r = run_in(dir, gdl2gltf("in -o out/ --jobs 2"));
    INFO(r.output);
    CHECK(r.exit_code == 3);
    CHECK_THAT(r.output, Catch::Contains("cannot write 'out/b.glb'"));
    CHECK_THAT(r.output, Catch::Contains("2 of 3 files converted"));
    CHECK_THAT(r.output, Catch::Contains("  failed: in/b.gdl\n"));
    CHECK(listing(dir + "/out") == (std::vector<std::string>{"a.glb", "b.glb", "c.glb"}));
    CHECK(fs::is_directory(dir + "/out/b.glb"));
    CHECK(fs::is_empty(dir + "/out/b.glb"));
}

TEST_CASE(
    "a file name that is not UTF-8 (Latin-1): gdlinfo --json and glTF carry U+FFFD, "
    "a batch goes on",
    "[bad][output][cli]") {
    // Old archives hold Latin-1 names; JSON and glTF are UTF-8. Such a name
    // once threw out of the JSON writer: gdlinfo --json failed and a batch
    // ended at the file (fuzz_parse found it through a NUL in a file name).
    const std::string dir = scratch_dir("bad/latin1");
    write_file(dir + "/in/caf\xe9.unit", "polygon 3 0 0 0 1 0 0 0 1 0\n");
    write_file(dir + "/in/a.gdl", "loadunit \"caf\xe9.unit\"\n");
    write_file(dir + "/in/b.gdl", kGood);
    const RunResult info = run_in(dir, gdlinfo("--json in/a.gdl"));
    INFO(info.output);
    CHECK(info.exit_code == 0);
    CHECK_THAT(info.output, Catch::Contains("\"in/caf\xef\xbf\xbd.unit\""));
    for (const char* out : {"one.glb", "one.gltf"}) {
        const RunResult one = run_in(dir, gdl2gltf("in/a.gdl -o " + std::string(out)));
        INFO(one.output);
        CHECK(one.exit_code == 0);
    }
    CHECK_THAT(read_file(dir + "/one.gltf"), Catch::Contains("\"caf\xef\xbf\xbd\""));
    const RunResult batch = run_in(dir, gdl2gltf("in -o out/ --jobs 2"));
    INFO(batch.output);
    CHECK(batch.exit_code == 0);
    CHECK(listing(dir + "/out") == (std::vector<std::string>{"a.glb", "b.glb"}));
}
