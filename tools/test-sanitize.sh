#!/usr/bin/env bash
# CI's hardening half (issue 5): builds everything with clang under
# AddressSanitizer + UndefinedBehaviorSanitizer (the `sanitize` preset of
# CMakePresets.json, in build-sanitize/), runs the whole test suite there,
# then runs each libFuzzer target for a while (default 60 s each).
# Fails on a failed test, on any sanitizer report (UBSan does not recover,
# LSan reports leaks at exit) and on any crash, leak or hang the fuzzers find
# (tools/fuzz.sh exits non-zero and leaves the input in
# build-sanitize/artifacts/TARGET/). Installs what it needs first.
# Usage: tools/test-sanitize.sh [SECONDS_PER_FUZZ_TARGET] [extra ctest arguments]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
seconds="${1:-60}"
[ $# -gt 0 ] && shift
bash tools/setup-deps.sh
build="$here/build-sanitize"  # the preset's binaryDir
source "$here/tools/ccache-env.sh"

# halt_on_error: the first report fails the test. The LSan suppressions are
# third-party leaks only (OpenSceneGraph's PNG/JPEG plugins on corrupt files),
# each with its reproducer; the programs the CLI tests start inherit them.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$here/fuzz/lsan.supp:print_suppressions=0"

start=$(date +%s)
cmake --preset sanitize
cmake --build "$build" -j "$(nproc)"
echo "test-sanitize: built in $(( $(date +%s) - start )) s"
# bench/ is not built here (the preset's GDL_BUILD_BENCH OFF): its dry run times
# commands, and the release suite runs it.
(cd "$build" && ctest --output-on-failure -j "$(nproc)" -LE bench "$@")
echo "test-sanitize: tests done at $(( $(date +%s) - start )) s"

# One fuzz target at a time, one process each (tools/fuzz.sh). The full log
# goes to a file; on success only libFuzzer's final statistics are shown.
for target in fuzz_parse fuzz_image fuzz_convert fuzz_parallel; do
  log="$build/fuzz-$target.log"
  if ! bash tools/fuzz.sh "$target" "$seconds" "$build" >"$log" 2>&1; then
    cat "$log"
    echo "test-sanitize: $target FAILED; the input is in $build/artifacts/$target/" >&2
    exit 1
  fi
  grep -E '^fuzz.sh:|^#[0-9]+.*DONE|^Done|^stat::' "$log" || tail -n 5 "$log"
done
echo "test-sanitize: passed in $(( $(date +%s) - start )) s (tests under ASan+UBSan, each fuzz target ${seconds} s)"
