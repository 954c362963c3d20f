"""setuptools' half of `pip install .` (pyproject.toml): the extension module
aquasim is the CMake target aquasim_python (python/CMakeLists.txt), built in
the CMake build tree and copied to where setuptools installs it.

The build tree: $AQUASIM_BUILD_DIR, else build/ (the README's, so that after
tools/test.sh the install only copies). A tree without a CMakeCache.txt is
configured first (Release, Ninja when installed, for this interpreter). The
module keeps reading the bundled world and robot from this checkout
(models/): install from a checkout you keep.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = pathlib.Path(__file__).resolve().parent
BUILD = pathlib.Path(os.environ.get("AQUASIM_BUILD_DIR") or HERE / "build").resolve()


def version():
    text = (HERE / "CMakeLists.txt").read_text(encoding="utf-8")
    return re.search(r"project\(\s*\S+\s+VERSION\s+([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = BUILD
        if not (build / "CMakeCache.txt").exists():
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            self.spawn(["cmake", "-S", str(HERE), "-B", str(build), *generator, "-DCMAKE_BUILD_TYPE=Release",
                        "-DPython_EXECUTABLE=" + sys.executable, "-DGDL_BUILD_VIEWER=OFF", "-DGDL_BUILD_TESTS=OFF"])
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        self.spawn(["cmake", "--build", str(build), "--target", "aquasim_python", "-j", jobs])
        built = build / "python" / ("aquasim" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not built.exists():
            found = sorted(p.name for p in (build / "python").glob("aquasim*.so"))
            raise RuntimeError("%s was not built for this Python (%s; found %s): set AQUASIM_BUILD_DIR to a "
                               "new directory, or configure %s with -DPython_EXECUTABLE=%s"
                               % (built, sys.version.split()[0], ", ".join(found) or "none", build, sys.executable))
        dest = pathlib.Path(self.get_ext_fullpath(ext.name))
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built, dest)


setup(
    version=version(),
    ext_modules=[Extension("aquasim", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own build directory, inside CMake's and apart from its files.
    options={"build": {"build_base": str(BUILD / "setuptools")}},
)
