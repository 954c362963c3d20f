"""Least-squares fits of a cost y against the input size n: y = a + b·n
(linear), y = a + b·n·log2(n) (n log n) for a whole conversion, and
y = a + b·log2(n) (log n) for one query of a tree over n triangles.

The sizes span three orders of magnitude and the plots are log-log, so the
fits minimise the relative residuals, sum(((y - f(n)) / y)^2) (weights 1/y²):
a plain fit would follow the largest size alone and miss the small ones by
a factor. Each fit reports its weighted R², its RMS and largest relative
deviation."""
import math

MODELS = {"linear": lambda n: n, "n log n": lambda n: n * math.log2(n), "log n": lambda n: math.log2(n)}


def _weighted(xs, ys):
    w = [1 / (y * y) if y else 1.0 for y in ys]
    sw = sum(w)
    mx = sum(wi * x for wi, x in zip(w, xs)) / sw
    my = sum(wi * y for wi, y in zip(w, ys)) / sw
    sxx = sum(wi * (x - mx) ** 2 for wi, x in zip(w, xs))
    b = sum(wi * (x - mx) * (y - my) for wi, x, y in zip(w, xs, ys)) / sxx if sxx else 0.0
    a = my - b * mx
    ss_res = sum(wi * (y - a - b * x) ** 2 for wi, x, y in zip(w, xs, ys))
    ss_tot = sum(wi * (y - my) ** 2 for wi, y in zip(w, ys))
    rel = [(y - a - b * x) / y for x, y in zip(xs, ys) if y]
    return {"a": a, "b": b, "r2": (1 - ss_res / ss_tot) if ss_tot else 1.0,
            "rel_rms": math.sqrt(sum(r * r for r in rel) / len(rel)) if rel else 0.0,
            "max_rel_dev": max((abs(r) for r in rel), default=0.0)}


def fit(ns, ys, models=("linear", "n log n")):
    """{"linear": {...}, "n log n": {...}, "better": the one with the smaller
    relative RMS (each has two parameters)}; `models` picks the ones to try."""
    out = {name: _weighted([MODELS[name](n) for n in ns], ys) for name in models}
    out["better"] = min(models, key=lambda k: out[k]["rel_rms"])
    return out


def predict(model, params, n):
    return params["a"] + params["b"] * MODELS[model](n)
