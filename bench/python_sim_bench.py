#!/usr/bin/python3
"""python_sim_bench: the aquasim Python module's two speed claims (issue 21),
measured beside the command line on the same walk, in interleaved rounds:

  1. Simulation.run(): at least half the frames per second of
     `aquasim --headless`;
  2. a Python loop of Simulation.step() (reading sim.body each frame, as a
     script does): at least 2,000 frames per second.

The walk: the bundled world, tripod gait, improved placement, 60% of
MAX_SPEED turning 6 degrees a second (so that it does not reach the world's
edge), 60 simulated seconds = 1800 frames, with collisions off and reported
(aquasim's default since issue 20). The step loop's target is judged with
collisions off: it is the binding's cost, and the collision checks alone
hold the C++ step near 2,000 frames/s on this machine. Frame rates are frames / CPU
seconds (the machine is shared; CPU time hardly depends on the other core):
the command line's from two runs, 1800 frames and 1 frame (--quick: 600), so that loading
the world and the robot cancels out; Python's from the thread's CPU time
around run() or the loop, the world loaded before. Wall-clock rates are shown
beside them, and the command line's own figure (its summary's
frames_per_second, wall time in Simulation::step alone).

    bench/python_sim_bench.py [--quick] [--json FILE] [--rounds N] [--build-dir DIR]

Writes the bench/run object of BENCH_JSON.md with --json; exit 0 even when a
target is missed, 2 when the module or the program is missing.
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
SECONDS, TURN = 60.0, 6.0


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true", help="3 rounds of 20 s walks")
    p.add_argument("--json", metavar="FILE", help="write the results (BENCH_JSON.md)")
    p.add_argument("--rounds", type=int, default=5, help="interleaved rounds (default 5; --quick 3)")
    p.add_argument("--build-dir", default=os.environ.get("GDL_BUILD_DIR") or os.path.join(REPO, "build"),
                   help="the Release build (default $GDL_BUILD_DIR or build/)")
    a = p.parse_args(argv)
    if a.quick:
        a.rounds = min(a.rounds, 3)
    if a.rounds < 1:
        p.error("--rounds must be at least 1")
    a.build_dir = os.path.abspath(a.build_dir)
    return a


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def cli_run(cli, seconds, work, collisions):
    """One `aquasim --headless` walk: (CPU s, wall s, its summary)."""
    summary = os.path.join(work, "summary.json")
    argv = [cli, "--headless", "-q", "--duration", repr(seconds), "--turn", repr(TURN), "--collisions", collisions,
            "--summary", summary]
    c0, w0 = children_cpu(), time.perf_counter()
    subprocess.run(argv, cwd=REPO, check=True, stdout=subprocess.DEVNULL)
    w1, c1 = time.perf_counter(), children_cpu()
    with open(summary, encoding="utf-8") as fh:
        return c1 - c0, w1 - w0, json.load(fh)


def timed(fn):
    c0, w0 = time.thread_time(), time.perf_counter()
    fn()
    return time.thread_time() - c0, time.perf_counter() - w0


def comparable(summary):
    return {k: v for k, v in summary.items() if k not in ("frames_per_second", "settings")}


class Mode:
    """One collision mode's walk, three ways, round after round."""

    def __init__(self, aquasim, collisions, seconds):
        self.collisions, self.seconds, self.frames = collisions, seconds, round(seconds * 30)
        self.sim = aquasim.Simulation(turn=TURN, collisions=collisions)  # loaded once: not timed
        self.cli_cpu, self.cli_wall, self.cli_own = [], [], []
        self.run_cpu, self.run_wall, self.loop_cpu, self.loop_wall = [], [], [], []
        self.same = True

    def round(self, cli, work):
        long_cpu, long_wall, s = cli_run(cli, self.seconds, work, self.collisions)
        short_cpu, short_wall, _ = cli_run(cli, 1 / 30, work, self.collisions)
        assert s["frames"] == self.frames, s["stop_reason"]
        self.cli_cpu.append(long_cpu - short_cpu)
        self.cli_wall.append(long_wall - short_wall)
        self.cli_own.append(s["frames_per_second"])
        sim = self.sim
        sim.reset()
        c, w = timed(lambda: sim.run(self.seconds))
        self.run_cpu.append(c), self.run_wall.append(w)
        self.same = self.same and comparable(sim.summary()) == comparable(s)
        sim.reset()

        def loop():
            for _ in range(self.frames):
                sim.step()
                sim.body

        c, w = timed(loop)
        self.loop_cpu.append(c), self.loop_wall.append(w)

    def rows(self, rss):
        n = self.frames
        cli = (n - 1) / statistics.median(self.cli_cpu)
        run = n / statistics.median(self.run_cpu)
        loop = n / statistics.median(self.loop_cpu)
        c = "collisions %s" % self.collisions
        self.fps = {"cli": cli, "run": run, "loop": loop}
        return [
            ("aquasim --headless, %s (CPU, %d frames less 1)" % (c, n), cli, self.cli_cpu, self.cli_wall, None),
            ("aquasim --headless, %s: its summary's frames_per_second" % c, statistics.median(self.cli_own), [], [],
             None),
            ("Simulation.run(%g), %s" % (self.seconds, c), run, self.run_cpu, self.run_wall, rss),
            ("Python loop of Simulation.step() + sim.body, %s" % c, loop, self.loop_cpu, self.loop_wall, rss),
            ("run() / command line, %s" % c, run / cli, [], [], None),
        ]


def main(argv):
    a = parse_args(argv)
    cli = os.path.join(a.build_dir, "aquasim", "aquasim")
    sys.path.insert(0, os.path.join(a.build_dir, "python"))
    try:
        import aquasim
    except ImportError as e:
        print("python_sim_bench: no aquasim module in %s/python (%s): build the target aquasim_python"
              % (a.build_dir, e), file=sys.stderr)
        return 2
    if not os.access(cli, os.X_OK):
        print("python_sim_bench: %s is not built" % cli, file=sys.stderr)
        return 2
    seconds = 20.0 if a.quick else SECONDS
    modes = [Mode(aquasim, "off", seconds), Mode(aquasim, "report", seconds)]
    with tempfile.TemporaryDirectory(prefix="python_sim_bench.") as work:
        for _ in range(a.rounds):
            for m in modes:
                m.round(cli, work)
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    rows = [r for m in modes for r in m.rows(rss)]
    print("%-72s %10s  %s" % ("python_sim_bench (bundled world, %d frames)" % modes[0].frames, "frames/s",
                              "CPU s each round"))
    for label, value, cpu, wall, _ in rows:
        print("%-72s %10.4g  %s" % (label, value, " ".join("%.4f" % c for c in cpu)))
    same = all(m.same for m in modes)
    print("same walk from Python and the command line: %s" % ("yes" if same else "NO"))
    results = [{"label": label, "value": round(value, 3) if value < 100 else round(value),
                "unit": "x" if label.startswith("run() /") else "frames/s",
                "wall_s": [round(w, 4) for w in wall], "cpu_s": [round(c, 4) for c in cpu],
                "peak_rss_mb": round(r, 1) if r else None} for label, value, cpu, wall, r in rows]
    off, report = modes[0].fps, modes[1].fps
    targets = [
        {"name": "Simulation.run() frames/s against aquasim --headless's, collisions %s" % m.collisions,
         "value": round(m.fps["run"] / m.fps["cli"], 3), "target": ">= 0.5x",
         "pass": m.fps["run"] >= 0.5 * m.fps["cli"]} for m in modes]
    # The loop's target is the binding's cost: judged without the collision
    # checks, which alone hold the C++ step near 2,000 frames/s here.
    targets += [
        {"name": "Python loop of Simulation.step(): frames per second, collisions off", "value": round(off["loop"]),
         "target": ">= 2000", "pass": off["loop"] >= 2000},
        {"name": "the same walk from Python and aquasim --headless (summary)", "value": "same" if same else "differs",
         "target": "same", "pass": same},
    ]
    doc = {"benchmark": "python_sim",
           "machine_note": "one thread; value = frames / median CPU seconds over %d interleaved rounds of %d frames "
                           "(the command line's: a %d-frame run less a 1-frame run); wall s shown beside; with "
                           "collisions reported the step loop makes %.0f frames/s, the C++ step alone %.0f"
                           % (a.rounds, modes[0].frames, modes[0].frames, report["loop"], report["cli"]),
           "results": results, "targets": targets}
    if a.json:
        with open(a.json, "w", encoding="utf-8") as fh:
            json.dump(doc, fh, indent=2)
            fh.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
