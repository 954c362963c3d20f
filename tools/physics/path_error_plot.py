#!/usr/bin/python3
"""The body path error of `aquasim --headless --physics mujoco --csv RUN.csv` over time.

    /usr/bin/python3 tools/physics/path_error_plot.py RUN.csv OUT.png

Plots MuJoCo's body origin minus the kinematic one (physics_body_* against
body_*, world cm: X forward, Y up, Z sideways) and its length, with each
pad's normal force below it: a drift that grows step by step, an offset that
stays (the body sinking) and the jolts at the steps' touchdowns each show.
Needs matplotlib (Debian python3-matplotlib).
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 1
    with open(argv[1], newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "physics_body_x" not in rows[0]:
        print(f"{argv[1]}: not a CSV of aquasim --physics mujoco", file=sys.stderr)
        return 2
    t = [float(r["t"]) for r in rows]
    d = {a: [float(r["physics_body_" + a]) - float(r["body_" + a]) for r in rows] for a in "xyz"}
    err = [math.sqrt(x * x + y * y + z * z) for x, y, z in zip(d["x"], d["y"], d["z"])]
    fig, ax = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    for a in "xyz":
        ax[0].plot(t, d[a], label=f"MuJoCo - kinematic, {a}")
    ax[0].set_ylabel("cm")
    ax[1].plot(t, err, color="k", label="body path error")
    ax[1].set_ylabel("cm")
    for n in range(1, 7):
        ax[2].plot(t, [float(r[f"foot{n}_normal_n"]) for r in rows], lw=0.8, label=f"foot {n}")
    ax[2].set_ylabel("normal force, N")
    ax[2].set_xlabel("t, s")
    for a in ax:
        a.grid(True)
        a.legend(fontsize=7, loc="upper left", ncol=3)
    fig.suptitle(argv[1])
    fig.tight_layout()
    fig.savefig(argv[2], dpi=80)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
