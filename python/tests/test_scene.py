"""Scenes: loading, their configurations, check() and batch clearance against `crplan check`."""
import numpy as np
import pytest

import crplan
from conftest import ENVIRONMENTS, PIPE, rows, run_cli


def test_scene_contents(pipe, robot):
    assert pipe.motion_mode == "spatial"
    assert len(pipe.robot) == len(robot)
    assert pipe.goal_tolerance == 15.0
    assert pipe.safety_margin == 0.0
    assert [o["type"] for o in pipe.obstacles] == ["cylinder"]
    assert pipe.obstacles[0]["name"] == "pipe"
    assert "bounds_min" not in pipe.obstacles[0]  # an infinite cylinder has no bounds
    np.testing.assert_allclose(pipe.start_xyz, [[0, 0, 30], [0, 0, 66], [0, 0, 107]], atol=1e-9)
    np.testing.assert_allclose(crplan.fk(pipe.robot, pipe.goal), pipe.goal_xyz, atol=1e-9)
    assert pipe.waypoints.shape == (1, 3, 3)
    np.testing.assert_allclose(crplan.fk(pipe.robot, pipe.waypoints), pipe.waypoints_xyz, atol=1e-9)
    low, high = pipe.bounds
    assert (low < high).all()


@pytest.mark.parametrize("which", ["start", "goal"])
def test_check_matches_the_command_line(pipe, which):
    skp = getattr(pipe, which)
    cli = run_cli("check", str(PIPE), "--skp", rows(skp))
    ours = pipe.check(skp)
    for key in ("valid", "within_limits", "collision", "safety_margin"):
        assert ours[key] == cli[key]
    assert ours["clearance"] == pytest.approx(cli["clearance"], abs=1e-9)
    for mine, theirs in zip(ours["sections"], cli["sections"]):
        assert mine["within_limits"] == theirs["within_limits"]
        assert mine["kappa_max"] == pytest.approx(theirs["kappa_max"], abs=1e-15)


def test_batch_clearance_and_collision(pipe):
    # From the start towards the pipe: bending section 3 towards -y brings the tip onto it.
    skp = np.stack([pipe.start] * 40)
    skp[:, 2, 1] = np.linspace(0.0, 0.08, 40)
    skp[:, 2, 2] = -np.pi / 2
    clearance = pipe.clearance(skp)
    collision = pipe.in_collision(skp)
    assert clearance.shape == (40,) and collision.shape == (40,)
    np.testing.assert_array_equal(collision, clearance == 0.0)
    assert not collision[0] and collision.any()
    for i in (0, 20, 39):
        assert clearance[i] == pytest.approx(pipe.check(skp[i])["clearance"], abs=0)
    assert pipe.clearance(skp[5]) == clearance[5]


def test_obstacle_free_scene_has_infinite_clearance(tmp_path, pipe):
    free = tmp_path / "free.yaml"
    free.write_text("robot: %s\nmotion: spatial\nobstacles: []\nstart: {xyz: [[0, 0, 30], [0, 0, 66], [0, 0, 107]]}\n"
                    "goal: {xyz: [[0, -3, 35], [0, -29, 58], [0, -65, 81]], tolerance: 15}\n"
                    % (ENVIRONMENTS / "robots" / "octarm6.yaml"))
    scene = crplan.Scene.load(str(free))
    assert scene.check(scene.start)["clearance"] == float("inf")
    assert scene.waypoints.shape == (0, 3, 3)


def test_safety_margin_turns_close_configurations_into_collisions(tmp_path, pipe):
    # The straight start clears the pipe by 17 cm.
    careful = tmp_path / "careful.yaml"
    careful.write_text(PIPE.read_text().replace("robot: robots/", "robot: %s/robots/" % ENVIRONMENTS) +
                       "safety_margin: 17.1\n")
    scene = crplan.Scene.load(str(careful))
    assert scene.safety_margin == 17.1
    report = scene.check(scene.start)
    assert not report["valid"] and report["collision"] and report["safety_margin"] == 17.1
    assert report["clearance"] == pytest.approx(17.0, abs=1e-9)
    assert scene.in_collision(scene.start) and not pipe.in_collision(pipe.start)


def test_scene_errors_are_value_errors_with_crplan_message(tmp_path, pipe):
    bad = tmp_path / "bad.yaml"
    text = PIPE.read_text().replace("robots/octarm6.yaml", str(ENVIRONMENTS / "robots" / "octarm6.yaml"))
    bad.write_text(text.replace("radius: 8.5", "radius: -8.5"))
    with pytest.raises(ValueError, match=r"bad.yaml.*radius"):
        crplan.Scene.load(str(bad))
    with pytest.raises(ValueError, match="check takes one configuration"):
        pipe.check(np.stack([pipe.start] * 2))
    with pytest.raises(ValueError, match=r"expected shape \(N, 3, 3\)"):
        pipe.clearance(np.zeros((4, 2, 3)))


@pytest.mark.parametrize("path", sorted(ENVIRONMENTS.glob("*.yaml")), ids=lambda p: p.name)
def test_every_bundled_scene_loads_and_checks_as_the_command_line(path):
    scene = crplan.Scene.load(str(path))
    ours = scene.check(scene.start)
    cli = run_cli("check", str(path), "--skp", rows(scene.start))
    assert ours["valid"] and cli["valid"]
    expected = float("inf") if cli["clearance"] is None else cli["clearance"]
    assert ours["clearance"] == pytest.approx(expected, abs=1e-9)
    assert len(scene.obstacles) > 0


def pipe_builder():
    """The bundled pipe scene (environments/octarm6_pipe.yaml), built in code."""
    return (crplan.SceneBuilder("robots/octarm6.yaml")
            .add_cylinder([0, -30, 80], [1, 0, 0], 8.5, name="pipe")
            .start(xyz=[[0, 0, 30], [0, 0, 66], [0, 0, 107]])
            .waypoint(xyz=np.array([[0, 12, 30], [0, 15, 65], [0, -25, 65]], dtype=float))
            .goal(xyz=[[0, -3, 35], [0, -29, 58], [0, -65, 81]], tolerance=15))


def test_a_scene_built_in_code_is_the_scene_file(pipe):
    built = pipe_builder().build()
    assert built.path == "<scene built in code>"
    assert built.obstacles == pipe.obstacles and built.goal_tolerance == pipe.goal_tolerance
    for key in ("start", "goal", "waypoints", "start_xyz", "goal_xyz", "waypoints_xyz"):
        np.testing.assert_array_equal(getattr(built, key), getattr(pipe, key), err_msg=key)
    rng = np.random.default_rng(4)
    skp = np.stack([pipe.start] * 200)
    skp[:, :, 1] = rng.uniform(0, 0.03, (200, 3))
    skp[:, :, 2] = rng.uniform(-np.pi, np.pi, (200, 3))
    np.testing.assert_array_equal(built.clearance(skp), pipe.clearance(skp))


def test_built_scenes_take_every_obstacle_type_and_bundled_files():
    scene = (crplan.SceneBuilder(name="shelf")
             .base(position=[0, 0, 0], rpy=[0, 0, 0])
             .add_box([0, -62, 72], [70, 45, 3], rpy=[0.12, 0, 0.1])
             .add_sphere([-32, -38, 18], 12)
             .add_capsule([-40, 10, 50], [20, -25, 95], 2.5)
             .add_cylinder([-28, 25, 40], [0.3, 1, 0.2], 6, length=40)
             .add_mesh("meshes/rock.stl", position=[18, -52, 20], rpy=[0, 0, 0.7], scale=14)
             .add_octomap("maps/octarm6_pipe.bt", position=[0, 0, 200])
             .start(xyz=[[0, 0, 30], [0, 0, 66], [0, 0, 107]])
             .goal(skp=[[30, 0, 0], [30, 0, 0], [35, 0, 0]]))
    built = scene.build()
    assert [o["type"] for o in built.obstacles] == ["box", "sphere", "capsule", "cylinder", "mesh", "octomap"]
    again = crplan.Scene.parse(scene.description(), "again")  # the text round trip
    for mine, theirs in zip(again.obstacles, built.obstacles):
        assert mine.keys() == theirs.keys() and mine["name"] == theirs["name"]
        np.testing.assert_array_equal(mine["bounds_min"], theirs["bounds_min"])


def test_built_scenes_are_checked_as_files_are():
    def bad(builder, match):
        with pytest.raises(ValueError, match=match):
            builder.build()
    bad(pipe_builder().add_sphere([0, 0, float("nan")], 3), r"<scene built in code>: obstacles\[1\]\.center\[2\]")
    bad(pipe_builder().add_box([0, 0, 0], [1, -1, 1]), r"obstacles\[1\]\.size")
    bad(pipe_builder().add_mesh("no/such/file.stl"), "no/such/file.stl")
    bad(crplan.SceneBuilder().goal(xyz=[[0, -3, 35], [0, -29, 58], [0, -65, 81]]), "start")
    bad(pipe_builder().start(xyz=[[0, 0, 30], [0, 0, 66]]), "start")  # two rows for three sections
    with pytest.raises(ValueError, match="exactly one of xyz"):
        crplan.SceneBuilder().start()


def _cube_stl(path, faces):
    """An ASCII STL of the cube [-0.5, 0.5]^3, outward-oriented, with the faces named in `faces`
    ("-x", "+x", ...)."""
    corner = lambda i: [0.5 if i & bit else -0.5 for bit in (1, 2, 4)]
    quads = {"-z": (0, 2, 3, 1), "+z": (4, 5, 7, 6), "-y": (0, 1, 5, 4), "+y": (2, 6, 7, 3),
             "-x": (0, 4, 6, 2), "+x": (1, 3, 7, 5)}
    lines = ["solid cube"]
    for face in faces:
        a, b, c, d = quads[face]
        for tri in ((a, b, c), (a, c, d)):
            lines += ["facet normal 0 0 0", "outer loop"] + ["vertex %g %g %g" % tuple(corner(v)) for v in tri]
            lines += ["endloop", "endfacet"]
    path.write_text("\n".join(lines + ["endsolid cube", ""]))
    return str(path)


def test_closed_meshes_are_solids_and_open_ones_surfaces(tmp_path):
    closed = _cube_stl(tmp_path / "cube.stl", ["-x", "+x", "-y", "+y", "-z", "+z"])
    lidless = _cube_stl(tmp_path / "open.stl", ["-x", "+x", "-y", "+y", "-z"])
    straight = np.array([[30, 0, 0], [30, 0, 0], [35, 0, 0]], dtype=float)

    def around_arm(file, **solid):
        return (crplan.SceneBuilder().add_mesh(file, position=[0, 0, 50], scale=300, name="cube", **solid)
                .start(skp=straight).goal(skp=straight).build())

    solid = around_arm(closed)
    assert solid.obstacles[0]["solid"] is True
    assert solid.check(straight)["collision"] and solid.clearance(straight) == 0.0
    for surface in (around_arm(closed, solid=False), around_arm(lidless), around_arm(lidless, solid="auto")):
        assert surface.obstacles[0]["solid"] is False
        assert not surface.check(straight)["collision"]
    with pytest.raises(ValueError, match=r"obstacles\[0\]\.solid.*'cube'.*not closed"):
        around_arm(lidless, solid=True)


def test_aliases_that_expand_far_beyond_the_text_are_refused_at_once():
    # Nine levels of ten aliases under an unknown key took 90 s of CPU before "unknown key".
    text = "robot: robots/octarm6.yaml\nlaughs:\n  a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n"
    for level in range(1, 10):
        text += f"  a{level}: &a{level} [" + ", ".join([f"*a{level - 1}"] * 10) + "]\n"
    with pytest.raises(ValueError, match="aliases expand it to more than"):
        crplan.Scene.parse(text, "laughs.yaml", str(ENVIRONMENTS))


def test_file_names_are_str_or_path_like(robot):
    assert crplan.Scene.load(PIPE).obstacles == crplan.Scene.load(str(PIPE)).obstacles
    assert len(crplan.Robot.load(ENVIRONMENTS / "robots" / "octarm6.yaml")) == len(robot)
    with pytest.raises(TypeError):
        crplan.Scene.load(3)


def test_empty_file_names_are_value_errors(tmp_path, pipe):
    # Issue #26 row 16: an empty name was a RuntimeError ("filesystem error").
    for load in (crplan.Scene.load, crplan.Robot.load):
        with pytest.raises(ValueError, match="file name '': empty"):
            load("")
    with pytest.raises(ValueError, match="file name '': empty"):
        crplan.Scene.parse(PIPE.read_text(), base_dir="")
    with pytest.raises(ValueError, match="file name '': empty"):
        crplan.render(pipe, "")


def test_file_names_with_a_nul_are_value_errors(tmp_path, pipe):
    # Issue #26 row 17: the system's calls read a name up to its NUL, so this loaded the pipe scene.
    for load in (crplan.Scene.load, crplan.Robot.load):
        with pytest.raises(ValueError, match=r"octarm6_pipe.yaml\\x00junk': holds a NUL character"):
            load(str(PIPE) + "\x00junk")
    out = tmp_path / "scene.png"
    with pytest.raises(ValueError, match="NUL"):
        crplan.render(pipe, str(out) + "\x00.svg")
    with pytest.raises(ValueError, match="NUL"):
        crplan.view(pipe, str(tmp_path / "page\x00.html"))
    with pytest.raises(ValueError, match="NUL"):
        crplan.write_path(str(tmp_path / "p\x00.json"), pipe.robot, pipe.waypoints)
    assert not list(tmp_path.iterdir())


def test_file_names_inside_scene_files_are_checked_as_well(tmp_path):
    # YAML's "\0" escape puts a NUL into a file name the scene names.
    text = PIPE.read_text().replace("robot: robots/octarm6.yaml", 'robot: "robots/octarm6.yaml\\0junk"')
    with pytest.raises(ValueError, match="NUL"):
        crplan.Scene.parse(text, "nul.yaml")
