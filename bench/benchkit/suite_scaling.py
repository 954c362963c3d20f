"""scaling: conversion time and peak memory against the input size, from 20
thousand to 8 million triangles, for each converter; fitted (least squares,
linear and n log n) and plotted, so the growth shows rather than one point."""
import os

from . import fit
from .context import f, table
from .measure import RSS_MIB, WALL_S, warm_cache
from .suite_convert import CONVERTERS

# 2M and 0.5M are the sizes of the convert benchmark: their inputs are made once.
SIZES = {"full": [20000, 100000, 500000, 2000000, 8000000],
         "quick": [20000, 60000, 180000, 500000, 1280000],
         "dry": [200, 800, 2000, 4000, 8000]}


def run(b):
    sizes = b.pick(SIZES["full"], SIZES["quick"], SIZES["dry"])
    runs = b.runs(3, 1)
    ins, asked = {}, sizes
    sizes = []
    for n in asked:
        poly, obj = b.terrain(n, "polygons", obj=True)
        tmesh, _ = b.terrain(n, "tmesh")
        n = b.triangles[poly]  # the nearest square grid's count
        ins[n] = {"poly": poly, "tmesh": tmesh, "obj": obj}
        sizes.append(n)
    warm_cache([p for d in ins.values() for p in d.values()])
    b.log("== scaling: %d passes over %s triangles" % (runs, ", ".join(format(n, ",") for n in sizes)))
    out = b.path("out.glb")
    for r in range(runs):
        for n in sizes:
            warm_cache(ins[n].values())  # the largest inputs may have left the cache since
            for key, label, which, argv in CONVERTERS:
                b.rec.measure("scaling.%s.%d" % (key, n), label, argv(b, ins[n][which], out), output=out,
                              triangles=n, input=os.path.basename(ins[n][which]),
                              input_bytes=os.path.getsize(ins[n][which]))
                os.remove(out)
        b.log("   pass %d/%d done" % (r + 1, runs))
    curves, rows = {}, []
    for key, label, *_ in CONVERTERS:
        ser = [b.rec.series["scaling.%s.%d" % (key, n)] for n in sizes]
        ts, ms = [s.wall for s in ser], [s.rss for s in ser]
        curves[key] = {"label": label.replace("**", ""), "triangles": sizes, "wall_s": ts, "peak_rss_mib": ms,
                       "time_fit": fit.fit(sizes, ts, WALL_S), "memory_fit": fit.fit(sizes, ms, RSS_MIB)}
        c = curves[key]
        tf, mf = c["time_fit"], c["memory_fit"]
        rows.append([label, " ".join(f(t, 3) for t in ts), " ".join("%.0f" % m for m in ms),
                     "%.3f + %.3f·n/M" % (tf["linear"]["a"], tf["linear"]["b"] * 1e6),
                     "%.1f%% / %.1f%% (%s)" % (100 * tf["linear"]["rel_rms"], 100 * tf["n log n"]["rel_rms"], tf["better"]),
                     "%.0f MiB + %.0f B·n" % (mf["linear"]["a"], mf["linear"]["b"] * 1048576),
                     "%.1f%%" % (100 * mf["linear"]["max_rel_dev"])])
    b.suites.setdefault("scaling", {})["curves"] = curves
    lines = ["Triangles: %s. Median of %d pass%s; the plain terrain to .glb. Fits: least squares of the relative "
             "residuals (see benchkit/fit.py); n = triangles, M = 10^6." % (
                 ", ".join(format(n, ",") for n in sizes), runs, "" if runs == 1 else "es"), ""]
    lines += table(["converter", "wall s at each size", "peak RSS MiB at each size", "time, linear fit (s)",
                    "time fit's RMS error: linear / n log n (better)", "memory, linear fit",
                    "memory fit's largest error"], rows, right=[])
    b.scaling_curves = curves
    b.section("scaling", "Scaling: time and memory against size", lines)
    for key, form in (("gdl_poly", "polygons"), ("gdl_tmesh", "tmesh")):
        rms = curves[key]["memory_fit"]["linear"]["rel_rms"]
        b.target("scaling", "memory proportional to the model: gdl2gltf (%s) peak RSS against triangles, RMS "
                 "relative error of one line a + b·n" % form, None if rms != rms else 100 * rms, "<=", 15, "%")
