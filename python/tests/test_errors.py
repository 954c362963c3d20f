"""Errors a user meets: a bad world or assembly is aquasim.Error with the
command line's message, a bad number or name is ValueError, and none of them
takes the interpreter down."""
import math
import subprocess
import sys

import pytest

import aquasim
from conftest import REPO, cli_path


def cli_error(*args):
    p = subprocess.run([str(cli_path()), "--headless", "-q", "--duration", "1", *map(str, args)],
                       cwd=REPO, capture_output=True, text=True, timeout=60)
    return p.returncode, p.stderr


def test_a_bad_world_file_raises_aquasim_error_with_the_command_lines_diagnostic():
    bad = REPO / "tests" / "bad" / "count_fractional.gdl"
    with pytest.raises(aquasim.Error) as info:
        aquasim.Simulation(terrain=bad)
    e = info.value
    assert isinstance(e, Exception)
    message = str(e)
    assert message.startswith("%s:2:9: error: expected a vertex count" % bad)
    assert (e.file, e.line, e.column) == (str(bad), 2, 9)
    code, stderr = cli_error("--terrain", bad)
    assert code == 2 and stderr.rstrip("\n") == message


def test_a_missing_world_or_assembly_raises_aquasim_error_as_the_command_line_says_it(tmp_path):
    missing = tmp_path / "nowhere.gdl"
    with pytest.raises(aquasim.Error) as info:
        aquasim.Simulation(terrain=[missing])
    assert str(info.value).startswith("%s: error: cannot open" % missing)
    assert (info.value.file, info.value.line, info.value.column) == (str(missing), None, None)
    code, stderr = cli_error("--terrain", missing)
    assert code == 2 and stderr.rstrip("\n") == str(info.value)

    assembly = tmp_path / "broken.assembly"
    assembly.write_text("this is not an assembly\n")
    with pytest.raises(aquasim.Error) as info:
        aquasim.Simulation(assembly=assembly)
    assert str(assembly) in str(info.value)
    code, stderr = cli_error("--assembly", assembly)
    assert code == 2 and str(info.value) in stderr


def test_a_world_without_ground_under_the_start_raises_aquasim_error(tmp_path):
    far = tmp_path / "far.gdl"
    far.write_text("polygon 4\n 1000 0 -50\n 1000 0 50\n 1100 0 50\n 1100 0 -50\n")
    with pytest.raises(aquasim.Error, match=r"no ground under the robot's start \(x = 0, z = 0\)"
                       r".*\(the world spans x 1000\.\.1100, z -50\.\.50 cm\)"):
        aquasim.Simulation(terrain=far)


@pytest.mark.parametrize("kwargs, message", [
    (dict(speed=1.5), "speed must be a fraction of MAX_SPEED in 0..1"),
    (dict(speed=-0.1), "speed must be"),
    (dict(speed=math.nan), "speed must be"),
    (dict(dt=0.0), r"dt must be a number of seconds in \(0, 1\]"),
    (dict(dt=-1 / 30), "dt must be"),
    (dict(heading=math.inf), "heading must be a finite number"),
    (dict(turn=math.nan), "turn must be a finite number"),
    (dict(start=(0.0, math.inf)), "start must be finite numbers"),
    (dict(world_unit="furlong"), r"world_unit furlong: expected a length unit \(m, cm, mm"),
    (dict(world_up="x"), "world_up x: expected y or z"),
    (dict(start=(1.0,)), r"start must be \(x, z\) or \(x, z, heading\)"),
    (dict(start=(1.0, 2.0, 3.0, 4.0)), r"start must be \(x, z\) or \(x, z, heading\)"),
    (dict(gait="gallop"), r"unknown gait 'gallop' \(known: tripod, wave, ripple\)"),
    (dict(placement="2025"), "unknown placement '2025'"),
])
def test_a_bad_number_or_name_raises_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        aquasim.Simulation(**kwargs)


def test_set_command_checks_every_value_before_changing_any():
    sim = aquasim.Simulation()
    with pytest.raises(ValueError, match="speed must be"):
        sim.set_command(speed=2.0)
    with pytest.raises(ValueError, match="unknown gait"):
        sim.set_command(turn=10.0, gait="hop")
    sim.run(2)
    assert sim.summary()["settings"]["turn_deg_per_s"] == 0.0
    with pytest.raises(ValueError, match="unknown gait 'hop'"):
        aquasim.make_gait("hop")
    for seconds in (-1.0, math.nan, math.inf):
        with pytest.raises(ValueError, match="seconds"):
            sim.run(seconds)
    assert sim.run(0) == 0


def test_the_interpreter_survives_every_error():
    # Each in a fresh interpreter: an abort would show as a signal, not an exit code.
    script = """
import math, aquasim
for kwargs in (dict(speed=math.nan), dict(terrain='tests/bad/infinity.gdl'), dict(gait=object())):
    try:
        aquasim.Simulation(**kwargs)
    except (ValueError, TypeError, aquasim.Error) as e:
        print(type(e).__name__)
class G(aquasim.Gait):
    def name(self): return 'g'
    def plan(self, view): return 1 / 0
try:
    aquasim.Simulation(gait=G()).run(1)
except ZeroDivisionError:
    print('ZeroDivisionError')
"""
    p = subprocess.run([sys.executable, "-c", script], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert p.stdout.split() == ["ValueError", "Error", "TypeError", "ZeroDivisionError"]
