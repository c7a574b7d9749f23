"""Shared fixtures: the source tree's environments and the crplan command the bindings are compared with."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("CRPLAN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
ENVIRONMENTS = SOURCE_DIR / "environments"
ROBOT = ENVIRONMENTS / "robots" / "octarm6.yaml"
PIPE = ENVIRONMENTS / "octarm6_pipe.yaml"


def run_cli(*args):
    """The crplan command's JSON output for `args` (skips when the command was not given)."""
    exe = os.environ.get("CRPLAN_EXE")
    if not exe:
        pytest.skip("CRPLAN_EXE (the crplan command) not set")
    done = subprocess.run([exe, *args, "--json"], check=True, capture_output=True, text=True)
    return json.loads(done.stdout)


def rows(array):
    """A configuration (n, 3) as the command line's 'a b c; d e f' rows."""
    return "; ".join(" ".join(repr(float(v)) for v in row) for row in array)


@pytest.fixture(scope="session")
def robot():
    import crplan
    return crplan.Robot.load(str(ROBOT))


@pytest.fixture(scope="session")
def pipe():
    import crplan
    return crplan.Scene.load(str(PIPE))
