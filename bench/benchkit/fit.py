"""Least-squares fits of a cost y against the input size n: y = a + b·n
(linear), y = a + b·n·log2(n) (n log n) for a whole conversion, and
y = a + b·log2(n) (log n) for one query of a tree over n triangles.

The sizes span three orders of magnitude and the plots are log-log, so the
fits minimise the relative residuals, sum(((y - f(n)) / y)^2) (weights 1/y²):
a plain fit would follow the largest size alone and miss the small ones by
a factor. Each fit reports its weighted R², its RMS and largest relative
deviation. A point whose cost is below its meter's resolution (or not
measurable at all, None) has no relative residual: it is left out, and the
fit says how many points it used."""
import math

from .measure import EXACT, ratio

MODELS = {"linear": lambda n: n, "n log n": lambda n: n * math.log2(n), "log n": lambda n: math.log2(n)}


def _weighted(xs, ys):
    if len(xs) < 2:  # no line through fewer points: every figure nan, shown as such
        nan = float("nan")
        return {"a": nan, "b": nan, "r2": nan, "rel_rms": nan, "max_rel_dev": nan, "points": len(xs)}
    w = [ratio(1, y * y, 0, EXACT) for y in ys]  # every y here is measurable (fit() kept those)
    sw = sum(w)
    mx = sum(wi * x for wi, x in zip(w, xs)) / sw
    my = sum(wi * y for wi, y in zip(w, ys)) / sw
    sxx = sum(wi * (x - mx) ** 2 for wi, x in zip(w, xs))
    b = sum(wi * (x - mx) * (y - my) for wi, x, y in zip(w, xs, ys)) / sxx if sxx else 0.0
    a = my - b * mx
    ss_res = sum(wi * (y - a - b * x) ** 2 for wi, x, y in zip(w, xs, ys))
    ss_tot = sum(wi * (y - my) ** 2 for wi, y in zip(w, ys))
    rel = [ratio(y - a - b * x, y, 0, EXACT) for x, y in zip(xs, ys)]
    return {"a": a, "b": b, "r2": (1 - ss_res / ss_tot) if ss_tot else 1.0,
            "rel_rms": math.sqrt(sum(r * r for r in rel) / len(rel)),
            "max_rel_dev": max(abs(r) for r in rel), "points": len(xs)}


def fit(ns, ys, resolution, models=("linear", "n log n")):
    """{"linear": {...}, "n log n": {...}, "better": the one with the smaller
    relative RMS (each has two parameters)}; `models` picks the ones to try;
    `resolution` is the step of the meter that measured ys (measure.WALL_S...)."""
    kept = [(n, y) for n, y in zip(ns, ys) if ratio(1, y, resolution, EXACT) is not None]
    ns, ys = [n for n, _ in kept], [y for _, y in kept]
    out = {name: _weighted([MODELS[name](n) for n in ns], ys) for name in models}
    out["better"] = min(models, key=lambda k: out[k]["rel_rms"])
    return out


def predict(model, params, n):
    return params["a"] + params["b"] * MODELS[model](n)
