"""physics= and medium=: the walk followed by MuJoCo, as `aquasim --headless
--physics mujoco --medium ...` follows it: the same summary (its physics
object included) and the same per-frame columns (its force and slip ones
included)."""
import pytest

import aquasim
from conftest import comparable, run_cli
from test_cli_equality import assert_same_columns

FLAT = "tests/sim/data/flat.gdl"


def without_timing(summary):
    """comparable(), and the physics' real-time factor (wall time) left out."""
    out = comparable(summary)
    out["physics"] = {k: v for k, v in out["physics"].items() if k != "real_time_factor"}
    return out


@pytest.mark.parametrize("medium", ["air", "water"])
def test_physics_walks_as_the_command_line(medium, tmp_path):
    summary, columns, _ = run_cli(tmp_path, "--duration", 4, "--terrain", FLAT,
                                  "--physics", "mujoco", "--medium", medium)
    sim = aquasim.Simulation(terrain=FLAT, physics="mujoco", medium=medium)
    sim.run(4)
    ours = sim.summary()
    assert ours["physics"]["medium"] == medium
    assert without_timing(ours) == without_timing(summary)
    assert_same_columns(sim.frames(), columns)


def test_reset_follows_the_walk_afresh(tmp_path):
    summary, columns, _ = run_cli(tmp_path, "--duration", 2, "--terrain", FLAT,
                                  "--physics", "mujoco", "--medium", "air")
    sim = aquasim.Simulation(terrain=FLAT, physics="mujoco", medium="air")
    sim.run(3)
    sim.reset()
    sim.run(2)
    assert without_timing(sim.summary()) == without_timing(summary)
    assert_same_columns(sim.frames(), columns)


def test_bad_physics_names_are_errors():
    with pytest.raises(ValueError, match="physics"):
        aquasim.Simulation(terrain=FLAT, physics="bullet")
    with pytest.raises(ValueError, match="medium"):
        aquasim.Simulation(terrain=FLAT, physics="mujoco", medium="oil")


def test_a_slope_goes_into_mujoco_as_a_height_field():
    sim = aquasim.Simulation(terrain="tests/sim/data/slope_10.gdl", physics="mujoco")
    sim.run(1)
    physics = sim.summary()["physics"]
    assert physics["terrain"]["kind"] == "height_field"
    assert physics["terrain"]["rows"] > 2
    assert physics["terrain"]["cell_cm"] == 10
    assert physics["tipped"] is False
