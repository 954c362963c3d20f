"""The Python examples run and say what they should: the Python free gait
walks as the C++ one does, and the speed sweep writes its plot."""
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import REPO

FREE_GAIT = REPO / "examples" / "custom_gait" / "free_gait.py"
SWEEP = REPO / "examples" / "speed_sweep" / "speed_sweep.py"


def run(*argv):
    p = subprocess.run([*map(str, argv)], cwd=REPO, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_the_python_free_gait_walks_as_the_cpp_example():
    ours = run(sys.executable, FREE_GAIT)
    assert ours.startswith("free gait: 20.0 s, body at (") and "0 IK failures" in ours
    cpp = os.environ.get("FREE_GAIT_WALK") or REPO / "build" / "examples" / "custom_gait" / "free_gait_walk"
    if not os.access(cpp, os.X_OK):
        pytest.fail("the C++ example %s is not built (or set FREE_GAIT_WALK)" % cpp)
    assert ours == run(cpp)


def test_the_speed_sweep_plots_both_worlds_to_a_png(tmp_path):
    png = tmp_path / "plots" / "sweep.png"
    out = run(sys.executable, SWEEP, "-o", png, "--speeds", "0.3,0.9", "--seconds", "6", "--jobs", "2")
    rows = []
    for line in out.splitlines()[1:-1]:  # world, placement (fixed widths), speed, distance, penetration
        speed, distance, penetration = line[25:].split()[:3]
        rows.append((line[:14].strip(), line[15:24].strip(), float(speed), float(distance), float(penetration)))
    assert {(r[0], r[1], r[2]) for r in rows} == {
        (w, p, s) for w in ("bundled world", "slope") for p in ("1994", "improved") for s in (0.3, 0.9)}
    for w, p, s, distance, penetration in rows:
        assert distance > 0.9 * s * 33.33 * 6 * 0.5 and penetration >= 0
        faster = next(r for r in rows if r[:3] == (w, p, 0.9))
        assert faster[3] >= distance  # faster walks go farther
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20000
    assert [f.name for f in png.parent.iterdir()] == ["sweep.png"]  # no temporary left
    umask = os.umask(0)
    os.umask(umask)
    assert png.stat().st_mode & 0o777 == 0o666 & ~umask  # as any new file, not mkstemp's 0600
