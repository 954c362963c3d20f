"""What the figures were measured on: the machine, its load, the tree, the tools."""
import datetime
import os
import platform
import re
import subprocess


def _read(path):
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError:
        return ""


def load():
    return [float(x) for x in _read("/proc/loadavg").split()[:3]] or None


def _quiet(argv, cwd=None):
    try:
        p = subprocess.run(argv, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
        return p.stdout.strip() if p.returncode == 0 else None
    except (OSError, subprocess.TimeoutExpired):
        return None


def machine():
    cpu = re.search(r"^model name\s*:\s*(.*)$", _read("/proc/cpuinfo"), re.M)
    mem = re.search(r"^MemTotal:\s*(\d+)", _read("/proc/meminfo"), re.M)
    osrel = re.search(r'^PRETTY_NAME="?([^"\n]*)', _read("/etc/os-release"), re.M)
    return {
        "cpu_model": cpu.group(1).strip() if cpu else "unknown",
        "cores": os.cpu_count(),
        "memory_gib": round(int(mem.group(1)) / 1048576, 1) if mem else None,
        "os": osrel.group(1) if osrel else platform.system(),
        "kernel": platform.release(),
        "hostname": platform.node(),
        "load_at_start": load(),
    }


def tree(repo, build):
    head = _quiet(["git", "rev-parse", "--short", "HEAD"], cwd=repo)
    dirty = _quiet(["git", "status", "--porcelain", "--untracked-files=no"], cwd=repo)
    cache = _read(os.path.join(build, "CMakeCache.txt"))
    m = re.search(r"^CMAKE_BUILD_TYPE:STRING=(.*)$", cache, re.M)
    return {"head": head, "local_changes": bool(dirty), "build_dir": build,
            "build_type": m.group(1) if m else None,
            "sanitizers": bool(re.search(r"^GDL_SANITIZE:BOOL=ON", cache, re.M))}


def tool_versions(bench_dir):
    out = {}
    v = _quiet(["assimp", "version"])
    if v:
        m = re.search(r"Version (\S+)", v)
        out["assimp"] = m.group(1) if m else v.splitlines()[0]
    deb = _quiet(["dpkg-query", "-W", "-f=${Version}", "assimp-utils"])
    if deb:
        out["assimp-utils (Debian)"] = deb
    deb = _quiet(["dpkg-query", "-W", "-f=${Version}", "libtinyobjloader-dev"])
    if deb:
        out["tinyobjloader (Debian)"] = deb
    out["node"] = _quiet(["node", "--version"])
    for pkg, where in (("obj2gltf", bench_dir), ("gltf-validator", os.path.join(bench_dir, "..", "tools", "validator"))):
        m = re.search(r'"version"\s*:\s*"([^"]+)"', _read(os.path.join(where, "node_modules", pkg, "package.json")))
        if m:
            out[pkg] = m.group(1)
    return out


def now_utc():
    return datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")


def describe(info):
    """One paragraph for a person: date, machine, load, tree."""
    m, t = info["machine"], info["tree"]
    ld = lambda x: " ".join("%.2f" % v for v in x) if x else "?"  # noqa: E731
    return ("%s on %s: %s cores (%s), %s GiB RAM, %s. Tree %s%s, %s build in %s. "
            "Load (1/5/15 min) %s at the start, %s at the end."
            % (info["date"], m["hostname"], m["cores"], m["cpu_model"], m["memory_gib"], m["os"],
               t["head"] or "?", " with local changes" if t["local_changes"] else "",
               t["build_type"] or "unknown", t["build_dir"], ld(m["load_at_start"]), ld(info.get("load_at_end"))))
