// What every fuzz target asserts beyond "did not crash": the invariants the
// scene model's header promises its consumers, and the shape of a diagnostic.
// A broken invariant aborts, so libFuzzer keeps the input as a crash.
#pragma once

#include "gdl/diagnostics.hpp"
#include "gdl/scene.hpp"

#include <cstddef>
#include <string_view>

namespace gdl::fuzz {

// Aborts with a message on stderr when `ok` is false (also in Release builds).
void require(bool ok, const char* what);

// Node arrays as long as promised, every index and reference in range, every
// primitive inside its node's index list. Also runs the scene's own queries
// (groups, bounds, triangle counts, the gdlinfo summary) over it.
void check_scene(const Scene& scene);

// A diagnostic about `text` (named `name`): a message, and a line and column
// that lie inside the text, with the caret inside the quoted source line.
void check_diagnostic(const Diagnostic& d, std::string_view text, const std::string& name);

// Where the targets find the files a fuzz input may name (`loadunit
// "unit.gdl"`, `deftexture t "checker.rgb"`): $GDL_FUZZ_FIXTURES, or the
// fixtures directory of the source tree.
std::string fixtures_dir();

// A private directory on a RAM file system (/dev/shm) for files a target
// must write, made once per process and removed at exit.
const std::string& scratch_dir();

}  // namespace gdl::fuzz
