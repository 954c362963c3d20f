# Sourced by the build scripts (tools/test.sh, run.sh, test-sanitize.sh,
# test-tsan.sh), with $here the checkout's root: builds through ccache
# (installed by tools/setup-deps.sh) when it is there. CCACHE_BASEDIR makes
# the paths under the checkout relative in what ccache hashes, and
# CCACHE_NOHASHDIR leaves the build folder out of it with -g (the sanitizer
# builds), so that a fresh clone in another folder (CI's) reuses what an
# earlier build compiled. The files whose flags name an absolute path (the
# tests' GDL_SOURCE_DIR and *_EXE) are compiled again.
if command -v ccache >/dev/null 2>&1; then
  export CMAKE_CXX_COMPILER_LAUNCHER="${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}"
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"
  export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
fi
