"""terrain_query's scaling: the time of one segment query against the
terrain's triangle count, for each method terrain_query_bench measures
(gdl::sim TerrainQuery, raw rtcIntersect1, OSG LineSegmentIntersector over a
KdTree), fitted as a + b·n and as a + b·log2 n and plotted, so the growth
shows rather than one point. A tree query should grow as log n; a linear
fit that beats it would mean a scan. The program measures (its JSON's
"method", "triangles", "per_query_cpu_us", "per_query_wall_us", "build_*_s"
and "sizes"); this only reads, fits and tabulates."""
from . import fit
from .context import f, table
from .measure import EXACT

MODELS = ("linear", "log n")


def curves_of(doc):
    """{method: {"label", "triangles", "per_query_cpu_us", ...}} in the order
    the program reports them; {} when its JSON predates these fields."""
    curves = {}
    for r in doc.get("results", []):
        if not all(k in r for k in ("method", "triangles", "per_query_cpu_us", "per_query_wall_us")):
            return {}
        c = curves.setdefault(r["method"], {"label": r["method"], "triangles": [], "per_query_cpu_us": [],
                                            "per_query_wall_us": [], "build_cpu_s": [], "build_wall_s": []})
        c["triangles"].append(r["triangles"])
        for k in ("per_query_cpu_us", "per_query_wall_us", "build_cpu_s", "build_wall_s"):
            c[k].append(r.get(k))
    for c in curves.values():  # by size, whatever order the program ran them in
        order = sorted(range(len(c["triangles"])), key=lambda i: c["triangles"][i])
        for k in ("triangles", "per_query_cpu_us", "per_query_wall_us", "build_cpu_s", "build_wall_s"):
            c[k] = [c[k][i] for i in order]
    return curves


def _fit_text(model, p):
    if model == "log n":
        return "%.3f + %.4f·log2 n" % (p["a"], p["b"])
    return "%.3f + %.4f·n/M" % (p["a"], p["b"] * 1e6)


def _rms_text(ft):
    return "%s (%s)" % (" / ".join("%.1f%%" % (100 * ft[m]["rel_rms"]) for m in MODELS), ft["better"])


def run(b, doc):
    """Fits each method's curve; adds the tables (b.section), the curves to
    the JSON (b.suites) and keeps them for the plot (b.query_curves)."""
    curves = curves_of(doc)
    if not curves or len(next(iter(curves.values()))["triangles"]) < 3:
        b.log("   terrain_query: fewer than 3 sizes with per-query times; no fit, no plot")
        return
    rows = []
    for c in curves.values():
        # The program's clocks step in nanoseconds; a time it found not
        # measurable is null in its JSON and left out of the fit.
        c["cpu_fit"] = fit.fit(c["triangles"], c["per_query_cpu_us"], EXACT, MODELS)
        c["wall_fit"] = fit.fit(c["triangles"], c["per_query_wall_us"], EXACT, MODELS)
        cf = c["cpu_fit"]
        rows.append([c["label"], " ".join(f(y, 3) for y in c["per_query_cpu_us"]),
                     " ".join(f(y, 3) for y in c["per_query_wall_us"]),
                     _fit_text("log n", cf["log n"]), _fit_text("linear", cf["linear"]),
                     _rms_text(cf), _rms_text(c["wall_fit"])])
    sizes = next(iter(curves.values()))["triangles"]
    lines = ["Time of one segment query (microseconds: median seconds of a round ÷ its segments) against the "
             "terrain's triangles: %s. Fits: least squares of the relative residuals (benchkit/fit.py), "
             "n = triangles, M = 10^6; in the log n fit, b is the cost of each doubling of the terrain; "
             "the better fit has the smaller RMS relative error. Plot: `scaling_query.svg`." % (
                 ", ".join(format(n, ",") for n in sizes)), ""]
    lines += table(["method", "CPU µs per query at each size", "wall µs per query", "CPU: log n fit (µs)",
                    "CPU: linear fit (µs)", "CPU fit's RMS error: linear / log n (better)",
                    "wall fit's RMS error: linear / log n (better)"], rows, right=[])
    builds = {}  # one column per acceleration structure: methods sharing one are named together
    for c in curves.values():
        key = tuple(c["build_cpu_s"])
        builds[key] = builds.get(key, []) + [c["label"]]
    build_rows = []
    by_size = {s.get("triangles"): s for s in doc.get("sizes", [])}
    for i, n in enumerate(sizes):
        s = by_size.get(n, {})
        build_rows.append([format(n, ","), format(s.get("segments", 0), ","), f(s.get("world_load_cpu_s"), 3)] +
                          [f(key[i], 3) for key in builds])
    lines += ["", "Building them (CPU seconds, one thread): `World::load` (parse, surfaces and the world's own "
              "BVH), and each method's acceleration structure alone (TerrainQuery and raw rtcIntersect1 share "
              "one Embree scene: its build timed again on its own; OSG: `KdTreeBuilder`).", ""]
    lines += table(["triangles", "segments", "World::load s"] + ["build s: %s" % ", ".join(v) for v in builds.values()],
                   build_rows)
    b.suites.setdefault("terrain_query", {})["curves"] = curves
    b.query_curves = curves
    b.section("terrain_query", "Query time against triangles", lines)
