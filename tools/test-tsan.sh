#!/usr/bin/env bash
# CI's check of the parser's threads: large files are read by one reader
# thread per core while the calling thread lowers (gdl_parser/src/
# parse_parallel.cpp). Builds the parser and its tests with clang under
# ThreadSanitizer (the `tsan` preset of CMakePresets.json, in build-tsan/)
# and runs the tests that go through those threads: the large-file tests
# (a 5 MB text through gdl::Session, errors in order, cancellation by an
# error in lowering) and the parallel reader's own error and empty-text
# cases. Fails on any data race TSan reports. The randomized comparison of
# the two readers (hundreds of chunks of a few bytes per text) is slow under
# TSan, and left to `tools/test-tsan.sh '[parallel]'`.
# Usage: tools/test-tsan.sh [Catch2 test spec]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
bash tools/setup-deps.sh
build="$here/build-tsan"  # the preset's binaryDir
source "$here/tools/ccache-env.sh"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
start=$(date +%s)
cmake --preset tsan
cmake --build "$build" -j "$(nproc)" --target parser_tests
echo "test-tsan: built in $(( $(date +%s) - start )) s"
spec="${1:-[large],an error in lowering stops the parallel readers*,an empty text and a text of comments*}"
"$build/tests/parser/parser_tests" "$spec"
echo "test-tsan: passed in $(( $(date +%s) - start )) s"
