"""view(): the viewer page of `crplan view`, from Python."""
import re

import numpy as np
import pytest

import crplan


def test_the_page_holds_every_path_and_is_self_contained(pipe, tmp_path):
    out = tmp_path / "pipe.html"
    result = crplan.plan(pipe, "RRTConnect", time=2, seed=1)
    crplan.view(pipe, str(out), paths={"RRTConnect": result.path, "straight": np.stack([pipe.start] * 2)})
    page = out.read_text()
    assert page.startswith("<!DOCTYPE html>") or page.lstrip().lower().startswith("<!doctype html>")
    assert '"RRTConnect"' in page and '"straight"' in page
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", page)  # nothing fetched from the network
    crplan.view(pipe, str(tmp_path / "listed.html"), paths=[result.path])
    assert '"path 1"' in (tmp_path / "listed.html").read_text()


def test_bad_paths_write_nothing(pipe, tmp_path):
    out = tmp_path / "bad.html"
    two_sections = np.zeros((3, 2, 3))
    with pytest.raises(ValueError):
        crplan.view(pipe, str(out), paths={"short": two_sections})
    nan = np.stack([pipe.start] * 2)
    nan[1, 0, 1] = np.nan
    with pytest.raises(ValueError, match="nan|NaN|finite"):
        crplan.view(pipe, str(out), paths={"nan": nan})
    with pytest.raises(ValueError, match="html"):
        crplan.view(pipe, str(tmp_path / "page.png"))
    assert list(tmp_path.iterdir()) == []
