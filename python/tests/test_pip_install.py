"""`pip install --no-build-isolation .` (pyproject.toml, setup.py) in a venv with the system's packages,
offline: the package installs and FK runs from it. The test hands setup.py the suite's own build
tree (CRPLAN_BUILD_DIR), so that the install reuses the module built there instead of building the
libraries again; without it setup.py configures and builds a tree of its own, the same way."""
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import ROBOT, SOURCE_DIR


def test_pip_install_into_a_venv(tmp_path):
    build_dir = os.environ.get("CRPLAN_BUILD_DIR")
    if not build_dir:
        pytest.skip("CRPLAN_BUILD_DIR (the build tree) not set")
    venv = tmp_path / "venv"
    # Debian's pip, setuptools and wheel come from the system's packages.
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", "--without-pip", str(venv)], check=True)
    python = str(venv / "bin" / "python")
    environment = {**os.environ, "CRPLAN_BUILD_DIR": build_dir}
    environment.pop("PYTHONPATH", None)  # the installed package, not the build tree's
    done = subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index", str(SOURCE_DIR)],
                          cwd=tmp_path, env=environment, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    check = ("import crplan, numpy; print(crplan.__file__); "
             f"print(repr(float(crplan.fk(crplan.Robot.load({str(ROBOT)!r}), numpy.arange(9).reshape(3, 3) + 30)[2, 2])))")
    ran = subprocess.run([python, "-c", check], cwd=tmp_path, env=environment, capture_output=True, text=True)
    assert ran.returncode == 0, ran.stderr
    installed, z = ran.stdout.split()
    assert pathlib.Path(installed).is_relative_to(venv)
    for name in ("__init__.pyi", "py.typed", "_status.py"):
        assert (pathlib.Path(installed).parent / name).exists(), name
    import crplan
    import numpy as np
    assert float(z) == crplan.fk(crplan.Robot.load(ROBOT), np.arange(9).reshape(3, 3) + 30.0)[2, 2]
