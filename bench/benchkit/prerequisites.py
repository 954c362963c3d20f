"""What the benchmarks need besides the project's build: system tools (from
tools/setup-deps.sh), obj2gltf and the Khronos validator (npm, pinned), and
copies of the project's binaries taken before the first run."""
import os
import shutil
import subprocess
import time

from .measure import Failure, run_checked

BUILD_HINT = ("Build the project first:\n"
              "  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2\n"
              "(or give --build-dir / GDL_BUILD_DIR for another Release build)")


def ensure_system_tools(repo, need, log):
    """need: commands that must be on PATH. Runs tools/setup-deps.sh once if
    one is missing (it installs Debian's packages), and says so."""
    missing = [t for t in need if shutil.which(t) is None]
    if not missing:
        return
    log("bench: %s missing; running tools/setup-deps.sh" % ", ".join(missing))
    if subprocess.run(["bash", os.path.join(repo, "tools", "setup-deps.sh")]).returncode != 0:
        raise Failure("tools/setup-deps.sh failed (it installs %s)" % ", ".join(missing))
    still = [t for t in need if shutil.which(t) is None]
    if still:
        raise Failure("still missing after tools/setup-deps.sh: %s" % ", ".join(still))


def _pinned_installed(where, pkg):
    return os.path.isfile(os.path.join(where, "node_modules", pkg, "package.json"))


def ensure_npm_package(repo, where, pkg, log):
    """Installs `where`'s pinned npm dependencies (npm ci on its package-lock.json)
    when `pkg` is not there yet. On a fresh clone this is the first thing that
    runs for obj2gltf and the validator."""
    if _pinned_installed(where, pkg):
        return
    ensure_system_tools(repo, ["node", "npm"], log)
    rel = os.path.relpath(where, repo)
    log("bench: installing %s into %s/node_modules (npm ci, from %s/package-lock.json)" % (pkg, rel, rel))
    run_checked(["npm", "ci", "--no-audit", "--no-fund", "--loglevel=error"], cwd=where,
                what="npm ci in %s" % rel, timeout=600)
    if not _pinned_installed(where, pkg):
        raise Failure("npm ci in %s did not install %s" % (rel, pkg))


def snapshot_binaries(build, rels, dest, log, optional=()):
    """Copies build/REL for each REL into dest, so that a rebuild of the build
    directory during the run neither breaks it nor mixes two versions in one
    table; the build's runtime modules are copied beside them. Waits up to a
    minute for a binary being rebuilt. Returns
    {stem: path}; an optional binary that is absent is left out."""
    if not os.path.isfile(os.path.join(build, "CMakeCache.txt")):
        raise Failure("no build in %s. %s" % (build, BUILD_HINT))
    os.makedirs(dest, exist_ok=True)
    out = {}
    for rel in list(rels) + list(optional):
        src, name = os.path.join(build, rel), os.path.basename(rel)
        if rel in optional and not os.path.exists(src):
            continue
        for attempt in range(7):
            if os.access(src, os.X_OK):
                shutil.copy2(src, os.path.join(dest, name))
                probe = subprocess.run([os.path.join(dest, name), "--help"], stdout=subprocess.DEVNULL,
                                       stderr=subprocess.DEVNULL)
                if probe.returncode == 0:
                    break
            if attempt == 6:
                raise Failure("%s is missing or does not run. %s" % (src, BUILD_HINT))
            log("bench: %s not ready (being rebuilt?); retrying in 10 s" % src)
            time.sleep(10)
        out[name] = os.path.join(dest, name)
    # The modules the programs load on demand (gdl/runtime_module.hpp) are
    # looked for beside them first: copied too, of the same build.
    modules = os.path.join(build, "modules")
    if os.path.isdir(modules):
        for f in sorted(os.listdir(modules)):
            shutil.copy2(os.path.join(modules, f), os.path.join(dest, f))
    return out
