// Helpers every test suite shares: scratch directories, files, running the
// programs. Linked as the static library gdl_test_support.
#pragma once

#include <string>
#include <vector>

namespace gdl::test {

// A fresh, empty directory GDL_BINARY_DIR/test-scratch/<name> for one test
// (`name` may hold a suite's subdirectory: "bad/full"; in part N of a suite
// CTest runs in parts, GDL_TEST_PART=N, under test-scratch-partN/ instead).
// Permissions a failed run took away inside it are given back first, so that
// it can be removed.
std::string scratch_dir(const std::string& name);

// The whole file; throws std::runtime_error when it cannot be opened.
std::string read_file(const std::string& path);
// Writes `text` to `path` (binary), making its directory first.
void write_file(const std::string& path, const std::string& text);
// Every entry below `dir`, relative to it, sorted; links are not followed.
std::vector<std::string> listing(const std::string& dir);
// The first line of `s`, without its newline.
std::string first_line(const std::string& s);

// A rolling square of terrain as GIS tools export a DEM: an OBJ in metres
// of (n + 1)^2 vertices 1 m apart from (x0, z0), 120 m up with `relief`
// metres of waves, two triangles a cell, no normals, no materials. Whole
// metres far out are still exact as the floats the readers store.
std::string dem_obj(double x0, double z0, int n = 60, double relief = 0.15);

// `s` as one word for /bin/sh.
std::string quote(const std::string& s);

struct RunResult {
    int exit_code = -1;  // -1: the command did not exit normally (a signal)
    std::string output;  // stdout and stderr together
};
// Runs a shell command line and waits for it.
RunResult run(const std::string& command);
// The same in the directory `dir`.
RunResult run_in(const std::string& dir, const std::string& command);

}  // namespace gdl::test
