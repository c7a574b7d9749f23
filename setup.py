"""The compiled part of `pip install .` (pyproject.toml): crplan._crplan built by CMake.

CMake configures a private build tree in setuptools' build_temp (no tests, no benchmarks) for the
interpreter that runs pip, and builds the module's target only. CRPLAN_BUILD_DIR names an already
configured build tree instead (e.g. build/release): then only that target is brought up to date
there, nothing is reconfigured."""
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE_DIR = pathlib.Path(__file__).resolve().parent


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        given = os.environ.get("CRPLAN_BUILD_DIR")
        build_dir = pathlib.Path(given) if given else pathlib.Path(self.build_temp).resolve() / "cmake"
        if not given:
            subprocess.run(["cmake", "-S", str(SOURCE_DIR), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                            "-DCRPLAN_BUILD_TESTS=OFF", "-DCRPLAN_BUILD_BENCHMARKS=OFF", "-DCRPLAN_BUILD_PYTHON=ON",
                            f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "_crplan", "-j", jobs], check=True)
        (built,) = (build_dir / "python" / "crplan").glob("_crplan.*")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


# setuptools' own files (crplan.egg-info, build/lib.*) under build/ too, beside the CMake trees.
(SOURCE_DIR / "build").mkdir(exist_ok=True)
setup(ext_modules=[Extension("crplan._crplan", sources=[])], cmdclass={"build_ext": CMakeBuild},
      options={"egg_info": {"egg_base": "build"}})
