"""Shared pieces of the aquasim pytest suites: the repository, the aquasim
program (AQUASIM_CLI, as CTest sets it, else build/aquasim/aquasim) and one
headless run of it read back as a summary dict and CSV columns."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
SLOPE = REPO / "experiments" / "sweeps" / "worlds" / "slope.gdl"


def cli_path():
    path = pathlib.Path(os.environ.get("AQUASIM_CLI") or REPO / "build" / "aquasim" / "aquasim")
    if not os.access(path, os.X_OK):
        pytest.fail("the aquasim program %s is not built (cmake --build build --target aquasim), "
                    "or set AQUASIM_CLI" % path)
    return path


def read_csv(path):
    """Column name -> numpy array, as a user reads --csv with numpy."""
    with open(path, encoding="utf-8") as fh:
        names = fh.readline().strip().split(",")
    rows = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: rows[:, k] for k, name in enumerate(names)}


def run_cli(tmp_path, *args):
    """`aquasim --headless ARGS` in the repository: (summary dict, CSV columns, stderr)."""
    summary, csv = tmp_path / "run.json", tmp_path / "run.csv"
    p = subprocess.run([str(cli_path()), "--headless", "-q", "--summary", str(summary), "--csv", str(csv),
                        *map(str, args)], cwd=REPO, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    return json.loads(summary.read_text()), read_csv(csv), p.stderr


def comparable(summary):
    """A summary without what may differ between two equal walks."""
    return {k: v for k, v in summary.items() if k not in ("frames_per_second", "settings")}


@pytest.fixture(autouse=True)
def _in_repo(monkeypatch):
    # Relative paths mean what they mean to the aquasim program run from here.
    monkeypatch.chdir(REPO)
