#!/usr/bin/env python3
"""Leg 1's steps in aquasim CSVs, beside walk.C's (docs: sim/README.md, "The
tripod against walk.C").

    python3 tools/sim/walkc_table.py [--after S] [--speed FRACTION] RUN.csv...

For each CSV: how often leg 1 lifts off, how long a swing lasts, how high the
sole rises over where it stood, how far it is carried, and how far the sole
falls in its last frame in the air; means over the swings that start after
--after seconds (the start-up, default 4.5). With --speed, walk.C's own
figures for that speed are printed first: a period of 2 x STRIDE_TIME, a
swing of STRIDE_TIME, a lift of min(MAX_FOOT_LIFT, D), a carry of 2 D, and a
last-frame fall of D sin(pi v dt / D), where D = STRIDE_TIME x v.
"""
import argparse
import csv
import math
import sys

MAX_SPEED, STRIDE_TIME, MAX_FOOT_LIFT = 33.33, 1.5, 20.0


def swings(path, after):
    rows = list(csv.DictReader(open(path)))
    out, cur, last = [], None, None
    for r in rows:
        t, c = float(r["t"]), r["foot1_contact"] == "1"
        x, y, z = (float(r["foot1_" + k]) for k in "xyz")
        if last is not None:
            lc, lx, ly, lz = last
            if lc and not c:
                cur = {"off": t, "from": (lx, ly, lz), "lift": 0.0}
            if cur is not None and not c:
                cur["lift"] = max(cur["lift"], y - cur["from"][1])
            if cur is not None and c:
                cur.update(on=t, drop=ly - y, carried=math.hypot(x - cur["from"][0], z - cur["from"][2]))
                if cur["off"] > after:
                    out.append(cur)
                cur = None
        last = (c, x, y, z)
    return out


def row(name, period, swing, lift, carried, drop):
    return "| %s | %s | %s | %s | %s | %s |" % (name, period, swing, lift, carried, drop)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--after", type=float, default=4.5)
    ap.add_argument("--speed", type=float)
    ap.add_argument("--dt", type=float, default=1 / 30)
    a = ap.parse_args()
    print(row("run", "leg 1 swings every (s)", "a swing lasts (s)", "lift (cm)", "foot carried (cm)",
              "sole drop at touchdown (cm)"))
    print("|---|---|---|---|---|---|")
    if a.speed is not None:
        v = a.speed * MAX_SPEED
        d = STRIDE_TIME * v
        print(row("walk.C", "%.2f" % (2 * STRIDE_TIME), "%.2f" % STRIDE_TIME, "%.1f" % min(MAX_FOOT_LIFT, d),
                  "%.1f" % (2 * d), "%.2f" % (d * math.sin(math.pi * v * a.dt / d))))
    for p in a.csv:
        s = swings(p, a.after)
        if len(s) < 2:
            print(row(p, "-", "-", "-", "-", "-") + " (fewer than two swings)")
            continue
        mean = lambda k: sum(x[k] for x in s) / len(s)  # noqa: E731
        period = (s[-1]["off"] - s[0]["off"]) / (len(s) - 1)
        print(row(p, "%.2f" % period, "%.2f" % (sum(x["on"] - x["off"] for x in s) / len(s)),
                  "%.1f" % mean("lift"), "%.1f" % mean("carried"), "%.2f" % mean("drop")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
