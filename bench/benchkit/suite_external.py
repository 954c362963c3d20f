"""Benchmark programs of other parts of the project, each following
/work/coord/BENCH_JSON.md: `PROGRAM [--quick] --json FILE` writes one object
{"benchmark", "results": [...], "targets": [...]} and exits 0 even when a
target fails. bench/run runs each one that is built, and merges its results
and targets; one that is absent is reported as "not built", not as a failure."""
import json
import os
import shutil

from . import query_scaling
from .context import table
from .measure import Failure

# suite name -> (program, where it may be, the targets its issue sets, shown while it is absent)
PROGRAMS = {
    "terrain_query": ("terrain_query_bench", ["bench/terrain_query_bench"],
                      ["terrain queries vs OSG LineSegmentIntersector+KdTree: >= 4x"]),
    "sim_fps": ("sim_fps_bench", ["bench/sim_fps_bench"],
                ["simulation frames per second on the 2M-triangle terrain: >= 10,000"]),
    "assembly_posture": ("assembly_posture_bench", ["bench/assembly_posture_bench"], []),
    "python_sim": ("python_sim_bench", ["@bench/python_sim_bench.py"],
                   ["Simulation.run() against aquasim --headless (collisions off, report): >= 0.5x",
                    "Python loop of Simulation.step() (collisions off): >= 2,000 frames/s"]),
    "viewer": ("viewer_bench", ["bench/viewer_bench", "@bench/viewer_bench.sh", "@bench/viewer_bench.py"],
               ["viewer frame rate and time to first frame (targets from its issue)"]),
}
# What a script in the source tree runs from the build: without them it is
# "not built", as a program that is absent (a build without the viewer).
SCRIPT_NEEDS = {"viewer": ["viewer/gdlview", "tools/gdl_terrain_gen", "aquasim/aquasim"]}
# What a program is given in a --dry-run instead of --quick: tiny inputs, one
# round, but every size of its curve, so that the fit and the plot run too.
DRY_ARGS = {"terrain_query": ["--triangles", "200,800,3200,12800,51200", "--feet", "100", "--rounds", "1"]}
# What bench/run makes of a program's JSON beyond its table and targets.
ANALYSES = {"terrain_query": query_scaling.run}


def find(b, suite):
    """The program's path (copied into the work directory if it is a build
    product; a script in the source tree runs in place), or None."""
    prog, places, _ = PROGRAMS[suite]
    for place in places:
        if place.startswith("@"):
            p = os.path.join(b.repo, place[1:])
            built = all(os.access(os.path.join(b.build, n), os.X_OK) for n in SCRIPT_NEEDS.get(suite, []))
            if os.access(p, os.X_OK) and built:
                return p
        else:
            p = os.path.join(b.build, place)
            if os.path.isfile(p) and os.access(p, os.X_OK):
                dest = b.path(os.path.join("bin", prog))
                shutil.copy2(p, dest)
                return dest
    return None


def run(b, suite):
    prog, _, expected = PROGRAMS[suite]
    path = find(b, suite)
    if path is None:
        b.log("== %s: %s not built; skipped" % (suite, prog))
        b.suites[suite] = {"status": "not built", "program": prog}
        placeholders(b, suite, "not built")
        shown = b.build if os.path.relpath(b.build, b.repo).startswith("..") else os.path.relpath(b.build, b.repo)
        b.section(suite, prog, ["Not built: %s absent." % " and ".join(
            "`%s`" % (p[1:] if p.startswith("@") else os.path.join(shown, p)) for p in PROGRAMS[suite][1])])
        return
    out = b.path("%s.json" % suite)
    argv = [path, "--json", out]
    argv += DRY_ARGS.get(suite, ["--quick"]) if b.dry else ["--quick"] if b.quick else []
    b.log("== %s: %s" % (suite, " ".join([prog] + argv[3:])))
    old_cwd, b.rec.cwd = b.rec.cwd, b.repo  # it reads the project's models from the tree
    try:
        b.rec.measure("%s.program" % suite, prog, argv)
    finally:
        b.rec.cwd = old_cwd
    try:
        with open(out, encoding="utf-8") as fh:
            doc = json.load(fh)
        results, targets = doc.get("results", []), doc.get("targets", [])
        if not isinstance(results, list) or not isinstance(targets, list):
            raise ValueError("'results' and 'targets' must be lists")
    except (OSError, ValueError) as e:
        raise Failure("%s wrote no usable JSON to %s (BENCH_JSON.md): %s" % (prog, out, e)) from None
    b.suites[suite] = {"status": "ran", "program": prog, "output": doc}
    rows = [[r.get("label", "?"), _num(r.get("value")), r.get("unit", ""),
             " ".join("%.3f" % w for w in r.get("wall_s", []) or []) or "-", _num(r.get("peak_rss_mb"))]
            for r in results]
    lines = ([doc["machine_note"], ""] if doc.get("machine_note") else [])
    lines += table(["result", "value", "unit", "wall s (each run)", "peak RSS MB"], rows, right=[1, 4])
    b.section(suite, "%s (%s)" % (doc.get("benchmark", suite), prog), lines)
    if suite in ANALYSES:
        ANALYSES[suite](b, doc)
    for t in targets:  # a value the program could not measure is null, with "status": "not measurable"
        ok = t.get("pass")
        b.targets.append({"suite": suite, "name": str(t.get("name", "?")), "value": t.get("value"), "unit": "",
                          "target": str(t.get("target", "?")), "pass": None if b.dry else bool(ok)})
        if t.get("status"):
            b.targets[-1]["status"] = str(t["status"])


def placeholders(b, suite, status):
    """The targets a program's issue sets, listed while they cannot be judged."""
    prog, _, expected = PROGRAMS[suite]
    for name in expected or ["(%s's own targets)" % prog]:
        b.targets.append({"suite": suite, "name": name, "value": None, "unit": "", "target": "-",
                          "pass": None, "status": status})


def _num(v):
    if isinstance(v, (int, float)):
        return "%.4g" % v if abs(v) < 1e4 else format(round(v), ",")
    return "-" if v is None else str(v)
