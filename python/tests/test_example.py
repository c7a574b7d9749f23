"""The example script runs and draws its picture."""
import subprocess
import sys

from conftest import SOURCE_DIR


def test_workspace_example(tmp_path):
    out = tmp_path / "workspace.png"
    done = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "python_workspace.py"), str(out),
                           "--samples", "20000"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "within the limits" in done.stdout and "exact" in done.stdout
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 10000
