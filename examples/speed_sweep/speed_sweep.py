#!/usr/bin/python3
"""Speed sweep over two worlds, from Python: the Aquarobot walks each world at
each speed with both foot placements, and the distance walked and the pads'
penetration into the true terrain (p95 over the touchdowns) are plotted
against the speed, into one PNG.

    PYTHONPATH=build/python python3 examples/speed_sweep/speed_sweep.py -o out/speed_sweep.png

Worlds: the bundled one (models/terrain: floor and pond) and the 8-degree
slope of experiments/sweeps/worlds/slope.gdl, unless --terrain names others.
The walks run on as many threads as --jobs (Simulation.run releases the GIL).
"""
import argparse
import concurrent.futures
import os
import pathlib
import sys
import tempfile

import aquasim

REPO = pathlib.Path(__file__).resolve().parents[2]
PLACEMENTS = ("1994", "improved")


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-o", "--output", default="out/speed_sweep.png", help="the PNG (default %(default)s)")
    p.add_argument("--speeds", default="0.2,0.4,0.6,0.8,1.0",
                   help="fractions of MAX_SPEED, comma-separated (default %(default)s)")
    p.add_argument("--seconds", type=float, default=20.0, help="simulated seconds a walk (default %(default)s)")
    p.add_argument("--terrain", action="append", metavar="FILE",
                   help="a world's terrain file (repeatable; default: the bundled world and the slope)")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="threads (default: the cores)")
    a = p.parse_args(argv)
    try:
        a.speeds = [float(s) for s in a.speeds.split(",")]
    except ValueError:
        p.error("--speeds wants numbers separated by commas, not %r" % a.speeds)
    return a


def walk(terrain, placement, speed, seconds):
    sim = aquasim.Simulation(terrain=terrain, placement=placement, speed=speed)
    sim.run(seconds)
    return sim.summary()


def plot(results, worlds, speeds, output, seconds):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (dist, pen) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for w, (label, _) in enumerate(worlds):
        # Markers of two sizes, so that lines lying on each other still show.
        for placement, style, marker in zip(PLACEMENTS, ("--", "-"), (("o", 9), ("x", 6))):
            runs = [results[(label, placement, s)] for s in speeds]
            kw = dict(marker=marker[0], markersize=marker[1] - 2 * w, color=colours[w], mfc="none",
                      label="%s, %s placement" % (label, placement))
            dist.plot(speeds, [r["distance_cm"] for r in runs], style, **kw)
            # None: no touchdown was measured.
            pen.plot(speeds, [r["penetration_cm"]["p95"] for r in runs], style, **kw)
    dist.set(title="distance walked in %g s (on the ground plane)" % seconds,
             xlabel="speed (fraction of MAX_SPEED)", ylabel="distance (cm)", ylim=(0, None))
    pen.set(title="pad penetration into the true terrain (p95 of touchdowns)",
            xlabel="speed (fraction of MAX_SPEED)", ylabel="penetration (cm, log above 0.01)")
    # The improved pads sink hundredths of a centimetre, the 1994 ones
    # centimetres: linear near zero, logarithmic above.
    pen.set_yscale("symlog", linthresh=0.01)
    pen.set_ylim(bottom=0)
    for ax in (dist, pen):
        ax.grid(True, alpha=0.3)
    dist.legend(fontsize="small")
    fig.suptitle("Aquarobot speed sweep (aquasim %s)" % aquasim.__version__)
    # Whole or not at all: a temporary beside the PNG, renamed when written.
    output = pathlib.Path(output)
    output.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=output.name + ".", suffix=".png", dir=output.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fig.savefig(fh, format="png", dpi=110)
        # mkstemp makes the file private (0600); the picture gets the mode
        # any other new file would (0666 less the umask).
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, output)
    except BaseException:
        os.unlink(tmp)
        raise
    plt.close(fig)


def main(argv):
    a = parse_args(argv)
    if a.terrain:
        worlds = [(pathlib.Path(t).stem, t) for t in a.terrain]
    else:
        worlds = [("bundled world", None), ("slope", str(REPO / "experiments/sweeps/worlds/slope.gdl"))]
    keys = [(label, placement, s) for label, _ in worlds for placement in PLACEMENTS for s in a.speeds]
    terrain = dict(worlds)
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
            futures = {k: pool.submit(walk, terrain[k[0]], k[1], k[2], a.seconds) for k in keys}
            results = {k: f.result() for k, f in futures.items()}
    except (aquasim.Error, ValueError) as e:
        print("speed_sweep: error: %s" % e, file=sys.stderr)
        return 2
    print("%-14s %-9s %6s %12s %16s  %s" % ("world", "placement", "speed", "distance cm", "penetration p95",
                                            "stop"))
    for k in keys:
        r = results[k]
        print("%-14s %-9s %6.2f %12.1f %16.3f  %s" % (k[0], k[1], k[2], r["distance_cm"],
                                                     r["penetration_cm"]["p95"] or 0.0,
                                                     r["stop_reason"] if r["stopped"] else "-"))
    plot(results, worlds, a.speeds, a.output, a.seconds)
    print("speed_sweep: wrote %s" % a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
