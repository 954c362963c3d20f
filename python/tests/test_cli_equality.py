"""The same settings give the same walk from Python and from `aquasim
--headless`: equal summaries (frames_per_second and settings aside) and equal
per-frame columns, against the real program."""
import numpy as np
import pytest

import aquasim
from conftest import SLOPE, comparable, run_cli

CASES = {
    # The README's walk: to the bundled world's east edge, where it stops.
    "bundled world, defaults, 40 s": (dict(), 40, []),
    "bundled world, 1994 placement, ripple, turning": (
        dict(placement="1994", gait="ripple", speed=0.8, turn=6.0), 20,
        ["--placement", "1994", "--gait", "ripple", "--speed", 0.8, "--turn", 6]),
    "slope, wave gait, heading 30": (
        dict(terrain=str(SLOPE), gait="wave", heading=30.0, speed=0.5), 25,
        ["--terrain", SLOPE, "--gait", "wave", "--heading", 30, "--speed", 0.5]),
    "bundled world, collisions avoided": (dict(collisions="avoid", turn=-4.0), 20,
                                          ["--collisions", "avoid", "--turn", -4]),
    "slope, collisions off": (dict(terrain=SLOPE, collisions="off"), 20,
                              ["--terrain", SLOPE, "--collisions", "off"]),
    "slope, a coarser dt": (dict(terrain=SLOPE, dt=0.05, seed=7), 15,
                            ["--terrain", SLOPE, "--dt", 0.05, "--seed", 7]),
}


def assert_same_columns(ours, theirs):
    assert list(ours) == list(theirs)
    for name in theirs:
        assert ours[name].shape == theirs[name].shape, name
        assert np.array_equal(ours[name], theirs[name], equal_nan=True), name


@pytest.mark.parametrize("case", CASES)
def test_python_run_walks_as_the_command_line(case, tmp_path):
    kwargs, seconds, args = CASES[case]
    summary, columns, _ = run_cli(tmp_path, "--duration", seconds, *args)
    sim = aquasim.Simulation(**kwargs)
    frames = sim.run(seconds)
    assert frames == summary["frames"] > 0
    assert comparable(sim.summary()) == comparable(summary)
    assert_same_columns(sim.frames(), columns)


def test_a_step_loop_walks_as_run_and_as_the_command_line(tmp_path):
    summary, columns, _ = run_cli(tmp_path, "--duration", 10, "--speed", 0.9)
    sim = aquasim.Simulation(speed=0.9)
    for _ in range(300):
        sim.step()
    assert sim.t == pytest.approx(10.0)
    assert comparable(sim.summary()) == comparable(summary)
    assert_same_columns(sim.frames(), columns)


def test_the_summary_keys_are_the_command_lines(tmp_path):
    summary, _, _ = run_cli(tmp_path, "--duration", 2)
    sim = aquasim.Simulation()
    sim.run(2)
    ours = sim.summary()
    assert list(ours) == list(summary)
    assert list(ours["settings"]) == list(summary["settings"])
    assert ours["settings"]["duration_s"] == pytest.approx(2.0)
    assert ours["frames_per_second"] > 0


def test_make_gait_objects_walk_as_their_names(tmp_path):
    summary, columns, _ = run_cli(tmp_path, "--duration", 12, "--gait", "wave")
    sim = aquasim.Simulation(gait=aquasim.make_gait("wave"))
    sim.run(12)
    assert comparable(sim.summary()) == comparable(summary)
    assert_same_columns(sim.frames(), columns)


def test_a_python_gait_calling_a_built_in_walks_as_it(tmp_path):
    class Delegating(aquasim.Gait):
        def __init__(self):
            aquasim.Gait.__init__(self)
            self.inner = aquasim.make_gait("tripod")
            self.calls = 0

        def name(self):
            return "delegating"

        def plan(self, view):
            self.calls += 1
            return self.inner.plan(view)

        def reset(self):
            self.inner.reset()

    summary, columns, _ = run_cli(tmp_path, "--duration", 15)
    gait = Delegating()
    sim = aquasim.Simulation(gait=gait)
    sim.run(15)
    assert gait.calls >= summary["steps"] > 0  # a step is counted when it is done
    assert sim.summary()["settings"]["gait"] == "delegating"
    assert comparable(sim.summary()) == comparable(summary)
    assert_same_columns(sim.frames(), columns)
