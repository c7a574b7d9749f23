"""The example scripts run; the typed one passes mypy --strict against the module's stub."""
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR


def test_workspace_example(tmp_path):
    out = tmp_path / "workspace.png"
    done = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "python_workspace.py"), str(out),
                           "--samples", "20000"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "within the limits" in done.stdout and "exact" in done.stdout
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 10000


TYPED = SOURCE_DIR / "examples" / "python_typed.py"


def test_typed_example_uses_every_public_name():
    import ast

    import crplan
    used = {node.attr for node in ast.walk(ast.parse(TYPED.read_text()))
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id == "crplan"}
    assert set(crplan.__all__) <= used


def test_typed_example_runs(tmp_path):
    done = subprocess.run([sys.executable, str(TYPED), str(tmp_path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "repeated: True" in done.stdout and "status <PlannerStatus.EXACT_SOLUTION: 6>" in done.stdout
    assert (tmp_path / "pipe.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_typed_example_passes_mypy_strict(tmp_path):
    pytest.importorskip("mypy")
    import crplan
    package_dir = pathlib.Path(crplan.__file__).resolve().parents[1]  # the stub (crplan/__init__.pyi) with it
    done = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--cache-dir", str(tmp_path), str(TYPED)],
                          capture_output=True, text=True, env={**os.environ, "MYPYPATH": str(package_dir)})
    assert done.returncode == 0, done.stdout + done.stderr
