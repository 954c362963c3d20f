"""The scaling plots: time and peak memory against triangles, each converter a
line (its measured medians as points, its better least-squares fit dashed),
log-log, written as SVG (for the README) and PNG."""
import math
import os

from . import fit

COLOURS = {"gdl_poly": "#1f77b4", "gdl_tmesh": "#17becf", "assimp": "#d62728", "obj2gltf": "#ff7f0e"}


def scaling(curves, outdir, stamp):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    for what, key, fkey, ylabel in (("time", "wall_s", "time_fit", "wall time, s (median)"),
                                    ("memory", "peak_rss_mib", "memory_fit", "peak RSS, MiB (median)")):
        fig, ax = plt.subplots(figsize=(8, 5.2), dpi=110)
        for name, c in curves.items():
            ns, ys = c["triangles"], c[key]
            col = COLOURS.get(name)
            ax.plot(ns, ys, "o-", color=col, lw=1.6, ms=5, label=c["label"])
            better = c[fkey]["better"]
            lo, hi = math.log10(ns[0]), math.log10(ns[-1])
            xs = [10 ** (lo + (hi - lo) * i / 60) for i in range(61)]
            fy = [fit.predict(better, c[fkey][better], x) for x in xs]
            pts = [(x, y) for x, y in zip(xs, fy) if y > 0]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "--", color=col, lw=0.9, alpha=0.8,
                    label="  fit: %s, RMS error %.1f%%" % (better, 100 * c[fkey][better]["rel_rms"]))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("triangles in the terrain (log)")
        ax.set_ylabel(ylabel + " (log)")
        ax.set_title("Conversion to .glb: %s against size" % what)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
        fig.text(0.99, 0.01, stamp, ha="right", va="bottom", fontsize=7, color="#555")
        fig.tight_layout()
        for ext in ("svg", "png"):
            p = os.path.join(outdir, "scaling_%s.%s" % (what, ext))
            fig.savefig(p + ".tmp", format=ext, metadata={"Date": None} if ext == "svg" else None)
            os.replace(p + ".tmp", p)
            written.append(p)
        plt.close(fig)
    return written
