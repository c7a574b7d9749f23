"""view(): the 3-D viewer page of a scene and paths, as `crplan view` writes it."""
import os

from ._crplan import _view_page, _write_file


def view(scene, out, paths=None):
    """Writes `out` (.html): one self-contained page (three.js inlined) showing the scene, its start,
    waypoints and goal, and each path as an animation with a time slider (docs/viewer.md).

    paths: a dict label -> states (M, n, 3) s kappa phi (e.g. {"RRTConnect": result.path}), or a
    list of such arrays (labelled "path 1", "path 2", ...). ValueError on a path for another robot,
    a non-finite value or an out extension other than .html; nothing is written then."""
    if not os.fspath(out).endswith(".html"):
        raise ValueError(f"{out}: the viewer page must be an .html file")
    if paths is None:
        paths = {}
    elif not isinstance(paths, dict):
        paths = {f"path {i + 1}": states for i, states in enumerate(paths)}
    _write_file(out, _view_page(scene, paths))
