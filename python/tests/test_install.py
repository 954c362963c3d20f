"""`pip install .` from the checkout (pyproject.toml, setup.py through CMake)
in a virtual environment with the system's packages, without the network:
the installed module imports from the environment and walks."""
import os
import subprocess
import sys

from conftest import REPO


def test_pip_install_from_the_checkout_into_a_venv(tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True, timeout=120)
    python = venv / "bin" / "python"
    env = dict(os.environ, PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1", PIP_NO_CACHE_DIR="1")
    env.pop("PYTHONPATH", None)  # the installed module, not build/python
    if "AQUASIM_BUILD_DIR" not in env and "AQUASIM_CLI" in env:  # CTest: the tree under test
        env["AQUASIM_BUILD_DIR"] = os.path.dirname(os.path.dirname(env["AQUASIM_CLI"]))
    p = subprocess.run([str(python), "-m", "pip", "install", "--no-build-isolation", "--no-index", str(REPO)],
                       cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "Successfully installed aquasim" in p.stdout
    check = ("import aquasim, sys\n"
             "assert aquasim.__file__.startswith(sys.prefix), aquasim.__file__\n"
             "sim = aquasim.Simulation()\n"
             "print(aquasim.__version__, sim.run(2), sim.summary()['frames'])\n")
    p = subprocess.run([str(python), "-c", check], cwd=tmp_path, env=env, capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 0, p.stderr
    version, ran, frames = p.stdout.split()
    assert (ran, frames) == ("60", "60")
    project = (REPO / "CMakeLists.txt").read_text()
    assert "VERSION %s " % version in project
