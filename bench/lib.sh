# shellcheck shell=bash
# Shell helpers for the benchmarks written in bash (bench/viewer_bench.sh; sourced, not run).
#
# measure NAME CMD...   runs CMD (stdout to /dev/null) under /usr/bin/time and
#                       appends "wall_s peak_rss_kib cpu_s" to $work/res/NAME
#                       (cpu = user + sys, shown beside wall time because it
#                       hardly depends on how busy the other core is).
#                       Wall time is taken with bash's $EPOCHREALTIME around the
#                       call (microseconds; %e has only 10 ms resolution, too
#                       coarse for `cat`), peak RSS is /usr/bin/time's %M.
# median_wall NAME, median_rss NAME, median_cpu NAME   medians over the runs.
export LC_ALL=C

bench_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$bench_dir/.." && pwd)"
build="${GDL_BUILD_DIR:-$repo/build}"
case "$build" in /*) ;; *) build="$repo/$build" ;; esac
runs="${BENCH_RUNS:-5}"
keep=0

die() { echo "error: $*" >&2; exit 2; }

parse_common_args() {
  while [ $# -gt 0 ]; do
    case "$1" in
      --runs) runs="$2"; shift 2 ;;
      --runs=*) runs="${1#--runs=}"; shift ;;
      --keep) keep=1; shift ;;
      -h|--help) usage; exit 0 ;;
      *) echo "unknown argument '$1'" >&2; usage >&2; exit 2 ;;
    esac
  done
  [[ "$runs" =~ ^[0-9]+$ ]] && [ "$runs" -ge 3 ] || die "--runs must be 3 or more (median of several runs)"
}

# System tools: /usr/bin/time (Debian package 'time') and assimp (assimp-utils,
# installed by tools/setup-deps.sh), npm if asked for.
ensure_system_tools() {
  local need_setup=0
  command -v assimp >/dev/null 2>&1 || need_setup=1
  for t in "$@"; do command -v "$t" >/dev/null 2>&1 || need_setup=1; done
  if [ $need_setup = 1 ]; then
    echo "bench: assimp or node/npm missing; running tools/setup-deps.sh"
    bash "$repo/tools/setup-deps.sh" || die "tools/setup-deps.sh failed"
  fi
  if [ ! -x /usr/bin/time ]; then
    echo "bench: /usr/bin/time missing; installing Debian package 'time'"
    local SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends time || die "could not install 'time'"
  fi
  command -v assimp >/dev/null 2>&1 || die "assimp (Debian assimp-utils) still missing"
}

# Copies the project's binaries into $work/bin, so that a rebuild of build/
# during the run neither breaks it nor mixes two versions in one table.
build_hint="Build the project first:
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2
(or set GDL_BUILD_DIR to another Release build)"
snapshot_binaries() {
  [ -f "$build/CMakeCache.txt" ] || die "no build in $build. $build_hint"
  mkdir -p "$work/bin"
  main_bin="$work/bin/$(basename "$1")"   # the tool under test, for the header
  local rel name tries
  for rel in "$@"; do
    name="$(basename "$rel")"
    tries=0
    until [ -x "$build/$rel" ] && cp -p "$build/$rel" "$work/bin/$name" && "$work/bin/$name" --help >/dev/null 2>&1; do
      tries=$((tries + 1))
      if [ $tries -ge 6 ]; then
        die "$build/$rel is missing or does not run. $build_hint"
      fi
      echo "bench: $build/$rel not ready (being rebuilt?); retrying in 10 s" >&2
      sleep 10
    done
  done
  # The modules the programs load on demand (gdl/runtime_module.hpp), beside them.
  local module
  for module in "$build"/modules/*.so; do
    [ ! -e "$module" ] || cp -p "$module" "$work/bin/"
  done
  local type
  type="$(sed -n 's/^CMAKE_BUILD_TYPE:STRING=//p' "$build/CMakeCache.txt" 2>/dev/null || true)"
  [ "$type" = Release ] || echo "warning: $build is a '${type:-unknown}' build, not Release; numbers will not be representative" >&2
  if grep -q '^GDL_SANITIZE:BOOL=ON' "$build/CMakeCache.txt" 2>/dev/null; then
    echo "warning: $build is built with sanitizers; numbers will not be representative" >&2
  fi
}

make_workdir() {
  load_start="$(cut -d' ' -f1-3 /proc/loadavg)"
  work="$(mktemp -d "${BENCH_TMPDIR:-${TMPDIR:-/tmp}}/gdl-bench.XXXXXX")"
  mkdir -p "$work/res"
  if [ $keep = 1 ]; then
    trap 'echo "bench: kept $work"' EXIT
  else
    trap 'rm -rf "$work"' EXIT
  fi
  trap 'exit 130' INT TERM
}

measure() {
  local name="$1"; shift
  local t0 t1 m u s
  t0=$EPOCHREALTIME
  if ! /usr/bin/time -o "$work/time.out" -f '%e %M %U %S' "$@" >/dev/null 2>"$work/stderr.out"; then
    echo "error: '$*' failed:" >&2
    tail -n 20 "$work/stderr.out" >&2
    exit 2
  fi
  t1=$EPOCHREALTIME
  read -r _ m u s < "$work/time.out"
  awk -v a="$t0" -v b="$t1" -v m="$m" -v u="$u" -v s="$s" 'BEGIN { printf "%.4f %d %.2f\n", b - a, m, u + s }' >> "$work/res/$name"
}

# median of column $2 of file $1
_median() {
  sort -g -k"$2,$2" "$1" | awk -v c="$2" '{ v[NR] = $c } END {
    if (NR == 0) { print "nan"; exit }
    if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
median_wall() { _median "$work/res/$1" 1; }
median_rss() { _median "$work/res/$1" 2; }   # KiB
median_cpu() { _median "$work/res/$1" 3; }
# all runs' wall times, for the log: "1.23 1.25 1.31"
all_walls() { awk '{ printf "%s%.2f", (NR > 1 ? " " : ""), $1 }' "$work/res/$1"; }

# calc EXPR: floating-point arithmetic through awk
calc() { awk "BEGIN { printf \"%s\", $1 }"; }
# ge A B: exit status 0 when A >= B
ge() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a >= b) }'; }

mib() { calc "$1 / 1024"; }   # KiB -> MiB as a number

# The step of what measure() records: wall time to 0.1 ms ("%.4f"), CPU time
# to 10 ms (GNU time's %U and %S).
WALL_RES=0.0001 CPU_RES=0.01
# ratio NUM DEN RES: NUM / DEN, or "not measurable" when DEN (or NUM) is below
# RES, the step of what measured it: benchkit/measure.py's ratio, the one rule.
ratio() {
  python3 - "$bench_dir" "$@" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from benchkit.measure import NOT_MEASURABLE, ratio
r = ratio(float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]))
print(NOT_MEASURABLE if r is None else "%.4f" % r)
PY
}

machine_header() {
  local cpu
  cpu="$(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1)"
  echo "date:    $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "machine: $(nproc) cores, ${cpu:-unknown CPU}, $(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo) RAM"
  echo "tree:    HEAD $(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo '?'); binaries from $build, $(basename "$main_bin") built $(date -u -r "$main_bin" '+%Y-%m-%d %H:%M UTC')"
  echo "load:    ${load_start:-?} (1/5/15 min) at start, $(cut -d' ' -f1-3 /proc/loadavg) at end; $runs runs, interleaved"
}
