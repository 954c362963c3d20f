#!/usr/bin/env bash
# Runs one libFuzzer target for a fixed time. Usage:
#   tools/fuzz.sh TARGET SECONDS [BUILD_DIR]
# TARGET: fuzz_parse, fuzz_image, fuzz_convert or fuzz_parallel. BUILD_DIR (default
# build-fuzz) must be configured with clang and -DGDL_BUILD_FUZZERS=ON (see
# fuzz/README.md); the target is built if needed. The working corpus lives in
# BUILD_DIR/corpus/TARGET and grows from run to run; each run starts it from
# the committed seeds and regressions plus every model and test input in the
# tree (models/, tests/). Crashes, leaks and hangs are written to
# BUILD_DIR/artifacts/TARGET/ and make the script exit non-zero.
# One process, one core (libFuzzer's default; -jobs is not used).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
target="${1:?usage: tools/fuzz.sh TARGET SECONDS [BUILD_DIR]}"
seconds="${2:?usage: tools/fuzz.sh TARGET SECONDS [BUILD_DIR]}"
build="${3:-$here/build-fuzz}"
case "$target" in
  fuzz_parse|fuzz_convert) dict=gdl.dict; max_len=16384; seeds=parse
    pattern='.*\.gdl$' ;;
  # A chunk every 1 to 64 bytes: shorter inputs keep the runs quick.
  fuzz_parallel) dict=gdl.dict; max_len=4096; seeds=parse
    pattern='.*\.gdl$' ;;
  fuzz_image) dict=image.dict; max_len=65536; seeds=image
    pattern='.*\.(rgb|rgba|bw|sgi|int|inta|png|jpg|jpeg)$' ;;
  *) echo "fuzz.sh: unknown target '$target'" >&2; exit 1 ;;
esac
cmake --build "$build" -j 2 --target "$target" >/dev/null
corpus="$build/corpus/$target"
artifacts="$build/artifacts/$target/"
mkdir -p "$corpus" "$artifacts"
cp -n "$here/fuzz/seeds/$seeds/"* "$corpus/" 2>/dev/null || true
find "$here/fuzz/regressions/${target#fuzz_}" -type f ! -name .gitkeep -exec cp -n {} "$corpus/" \; 2>/dev/null || true
# Models and test inputs, by content hash so the same file is not copied twice.
for dir in "$here/models" "$here/tests"; do
  [ -d "$dir" ] || continue
  find "$dir" -type f -regextype posix-extended -iregex "$pattern" -size -1048576c -print0 |
    while IFS= read -r -d '' f; do
      h=$(sha1sum "$f" | cut -c1-40)
      [ -e "$corpus/$h" ] || cp "$f" "$corpus/$h"
    done
done
export LSAN_OPTIONS="suppressions=$here/fuzz/lsan.supp:print_suppressions=0"
export GDL_FUZZ_FIXTURES="$here/fuzz/fixtures"
echo "fuzz.sh: $target for ${seconds}s over $(ls "$corpus" | wc -l) corpus files"
exec "$build/fuzz/$target" "$corpus" \
  -dict="$here/fuzz/$dict" -max_total_time="$seconds" -max_len="$max_len" \
  -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$artifacts"
