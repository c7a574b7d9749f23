"""Pictures: the same file as `crplan render` for the same scene, path and options."""
import json
import os
import subprocess

import numpy as np
import pytest

import crplan
from conftest import PIPE


def test_render_matches_the_command_line(tmp_path, pipe):
    exe = os.environ.get("CRPLAN_EXE")
    if not exe:
        pytest.skip("CRPLAN_EXE (the crplan command) not set")
    path_file = tmp_path / "path.json"
    subprocess.run([exe, "plan", str(PIPE), "--planner", "greedy_potential", "--out", str(path_file)], check=True,
                   capture_output=True)
    skp = np.array([state["skp"] for state in json.loads(path_file.read_text())["states"]])
    theirs, ours = tmp_path / "cli.png", tmp_path / "python.png"
    subprocess.run([exe, "render", str(PIPE), "--path", str(path_file), "--view", "iso", "--frames", "5",
                    "--size", "400x300", "-o", str(theirs)], check=True, capture_output=True)
    crplan.render(pipe, str(ours), path=skp, view="iso", frames=5, width=400, height=300)
    assert ours.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert ours.read_bytes() == theirs.read_bytes()


def test_render_scene_alone_and_as_svg(tmp_path, pipe):
    out = tmp_path / "scene.svg"
    crplan.render(pipe, str(out), title="the pipe")
    assert "<svg" in out.read_text() and out.stat().st_size > 1000


def test_render_errors_are_value_errors(tmp_path, pipe):
    with pytest.raises(ValueError, match="gif"):
        crplan.render(pipe, str(tmp_path / "scene.gif"))
    with pytest.raises(ValueError, match="view"):
        crplan.render(pipe, str(tmp_path / "scene.png"), view="top")
    with pytest.raises(ValueError, match=r"path: expected shape \(N, 3, 3\)"):
        crplan.render(pipe, str(tmp_path / "scene.png"), path=np.zeros((2, 2, 3)))
    with pytest.raises(ValueError, match=r"path\[1\], section 1: s, kappa and phi must be finite"):
        crplan.render(pipe, str(tmp_path / "scene.png"), path=np.stack([pipe.start, np.full((3, 3), np.nan)]))
    with pytest.raises(ValueError):
        crplan.render(pipe, str(tmp_path / "scene.png"), width=0)


@pytest.mark.parametrize("frames", [0, -1, 1001, 10 ** 6])
def test_frames_in_the_command_lines_range(tmp_path, pipe, frames):
    # Issue #26 row 18: 1 … 1000, as `crplan render --frames`.
    out = tmp_path / "scene.png"
    with pytest.raises(ValueError, match=f"frames {frames}: expected a whole number 1 … 1000"):
        crplan.render(pipe, out, path=np.stack([pipe.start, pipe.goal]), frames=frames)
    assert not out.exists()


def test_frames_at_the_ends_of_the_range(tmp_path, pipe):
    for frames in (1, 1000):
        crplan.render(pipe, tmp_path / f"{frames}.png", path=np.stack([pipe.start, pipe.goal]), frames=frames,
                      width=200, height=150)
        assert (tmp_path / f"{frames}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_an_empty_scene_name_is_refused_by_the_command_line(tmp_path):
    # Issue #26 row 16: "internal error: filesystem error" (exit 1) before.
    exe = os.environ.get("CRPLAN_EXE")
    if not exe:
        pytest.skip("CRPLAN_EXE (the crplan command) not set")
    done = subprocess.run([exe, "render", "", "-o", str(tmp_path / "e.png")], capture_output=True, text=True)
    assert done.returncode == 2, done
    assert "empty file name" in done.stderr and "internal error" not in done.stderr
    assert not list(tmp_path.iterdir())
