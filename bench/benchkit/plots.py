"""The scaling plots: conversion time and peak memory against triangles, each
converter a line, and the time of one terrain query against triangles, each
query method a line (measured medians as points, the better least-squares
fit dashed), log-log, written as SVG (for the README) and PNG."""
import math
import os

from . import fit

COLOURS = {"gdl_poly": "#1f77b4", "gdl_tmesh": "#17becf", "assimp": "#d62728", "obj2gltf": "#ff7f0e",
           "gdl::sim": "#1f77b4", "raw": "#2ca02c", "OSG": "#d62728"}  # query methods by their name's start


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _fit_line(ax, ns, ft, col):
    """The better of the fits `ft` over the measured range, dashed."""
    better = ft["better"]
    lo, hi = math.log10(ns[0]), math.log10(ns[-1])
    xs = [10 ** (lo + (hi - lo) * i / 60) for i in range(61)]
    pts = [(x, y) for x in xs for y in [fit.predict(better, ft[better], x)] if y > 0]
    ax.plot([p[0] for p in pts], [p[1] for p in pts], "--", color=col, lw=0.9, alpha=0.8,
            label="  fit: %s, RMS error %.1f%%" % (better, 100 * ft[better]["rel_rms"]))


def _short(n):
    return "%gM" % round(n / 1e6, 1) if n >= 1e6 else "%gk" % round(n / 1e3) if n >= 1e3 else "%d" % n


def _log_log(ax):
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.grid(True, which="both", alpha=0.3)


def _save(fig, outdir, name, stamp):
    fig.text(0.99, 0.01, stamp, ha="right", va="bottom", fontsize=7, color="#555")
    fig.tight_layout()
    written = []
    for ext in ("svg", "png"):
        p = os.path.join(outdir, "%s.%s" % (name, ext))
        fig.savefig(p + ".tmp", format=ext, metadata={"Date": None} if ext == "svg" else None)
        os.replace(p + ".tmp", p)
        written.append(p)
    return written


def scaling(curves, outdir, stamp):
    plt = _pyplot()
    written = []
    for what, key, fkey, ylabel in (("time", "wall_s", "time_fit", "wall time, s (median)"),
                                    ("memory", "peak_rss_mib", "memory_fit", "peak RSS, MiB (median)")):
        fig, ax = plt.subplots(figsize=(8, 5.2), dpi=110)
        for name, c in curves.items():
            col = COLOURS.get(name)
            ax.plot(c["triangles"], c[key], "o-", color=col, lw=1.6, ms=5, label=c["label"])
            _fit_line(ax, c["triangles"], c[fkey], col)
        ax.set_xlabel("triangles in the terrain (log)")
        ax.set_ylabel(ylabel + " (log)")
        ax.set_title("Conversion to .glb: %s against size" % what)
        ax.legend(fontsize=8, loc="upper left")
        _log_log(ax)
        written += _save(fig, outdir, "scaling_%s" % what, stamp)
        plt.close(fig)
    return written


def queries(curves, outdir, stamp):
    """scaling_query.svg/.png: CPU microseconds per segment query against
    triangles, each method a line, its wall time as open markers; the
    legend below the axes, one column per method (its line over its fit)."""
    from matplotlib.ticker import FuncFormatter, LogLocator
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 5.8), dpi=110)
    for name, c in curves.items():
        col = next((v for k, v in COLOURS.items() if name.startswith(k)), None)
        ax.plot(c["triangles"], c["per_query_cpu_us"], "o-", color=col, lw=1.6, ms=5, label=c["label"])
        ax.plot(c["triangles"], c["per_query_wall_us"], "o", mfc="none", color=col, ms=8, alpha=0.6)
        _fit_line(ax, c["triangles"], c["cpu_fit"], col)
    ax.set_xlabel("triangles in the terrain (log)")
    ax.set_ylabel("µs per segment query (median; log)\nfilled: CPU time, open: wall time")
    ax.set_title("Terrain segment queries: time per query against size")
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=len(curves), frameon=False)
    _log_log(ax)
    # The span is about one decade: label 1-2-5 steps, not only the powers of ten.
    ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: "%g" % v))
    ax.yaxis.set_minor_formatter(FuncFormatter(lambda v, _: ""))
    # The measured sizes named on the x axis (20k, 500k, 8M), not only 10^5, 10^6.
    sizes = sorted({n for c in curves.values() for n in c["triangles"]})
    ax.set_xticks(sizes)
    ax.set_xticklabels([_short(n) for n in sizes], fontsize=8)
    ax.xaxis.set_minor_formatter(FuncFormatter(lambda v, _: ""))
    written = _save(fig, outdir, "scaling_query", stamp)
    plt.close(fig)
    return written
