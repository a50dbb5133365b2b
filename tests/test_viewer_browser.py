"""The Meshcat recording: written atomically, self-contained, and drawn by headless Chromium.

The browser test needs Debian's chromium (tools/install_chromium.sh installs it).  It is
skipped when /usr/bin/chromium is absent, except under CI (env CI set), where it must run.
"""

from __future__ import annotations

import os
import pathlib
import subprocess

import numpy as np
import pytest

import pydrake  # noqa: F401  (declared dependency: fail, never skip)

from kitchen_planner.errors import ExportError, SceneError  # noqa: E402
from kitchen_planner.planning import viewer  # noqa: E402
from kitchen_planner.planning.layout import load_layout  # noqa: E402
from kitchen_planner.planning.scene import build_scene  # noqa: E402
from kitchen_planner.types import Plan, PlanSegment  # noqa: E402

CHROMIUM = pathlib.Path("/usr/bin/chromium")
COOKWARE = ("hot_plate", "mixing_bowl", "plate", "whisk", "ladle", "turner",
            *(f"ingredient_bowl_{k}" for k in range(1, 7)))


def _straight(step, t0, t1, q0, q1, primitive, samples=8):
    times = np.linspace(t0, t1, samples)
    positions = np.array([q0 + (q1 - q0) * s for s in np.linspace(0.0, 1.0, samples)])
    return PlanSegment(step=step, task=0, operation="mix", primitive=primitive, times=times, positions=positions)


@pytest.fixture(scope="module")
def short_plan():
    """Home -> above the whisk -> grasp it -> lift it -> home, as a hand-made Plan."""
    from pydrake.math import RigidTransform

    layout = load_layout()
    scene = build_scene(layout)
    X_WG = scene.frame_pose("whisk", "grasp")
    q_grasp = scene.inverse_kinematics(X_WG)
    q_above = scene.inverse_kinematics(RigidTransform(X_WG.rotation(), X_WG.translation() + [0, 0, 0.15]))
    assert q_grasp is not None and q_above is not None
    home = scene.q_home
    segments = (
        _straight(1, 0.0, 1.5, home, q_above, "move"),
        _straight(1, 1.5, 2.5, q_above, q_grasp, "move"),
        PlanSegment(step=1, task=0, operation="mix", primitive="grab", times=np.array([2.5]),
                    positions=q_grasp[None, :], gripper="close", held_code="T0"),
        _straight(1, 2.5, 3.5, q_grasp, q_above, "move"),
        _straight(1, 3.5, 5.0, q_above, home, "move"),
    )
    plan = Plan(recipe="test", layout=layout.path, joint_names=scene.joint_names, segments=segments)
    return layout, scene, plan, q_above


def test_recording_is_self_contained_and_written_atomically(tmp_path, short_plan):
    layout, _, plan, _ = short_plan
    path = tmp_path / "plan.html"
    viewer.record_html(layout, plan, path)
    html = path.read_text(encoding="utf-8")
    assert html.lstrip().lower().startswith("<!doctype html") or "<html" in html[:500].lower()
    assert 'src="http' not in html and "src='http" not in html  # nothing fetched at open time
    assert "animation" in html.lower()
    assert [p.name for p in tmp_path.iterdir()] == ["plan.html"]  # no temporary file left behind
    with pytest.raises(ExportError, match=r"\[E702\]"):
        viewer.record_html(layout, plan, tmp_path / "missing_dir" / "plan.html")
    assert not (tmp_path / "missing_dir").exists()


def test_grabbed_object_follows_the_gripper(short_plan):
    layout, scene, plan, q_above = short_plan
    from pydrake.geometry import Meshcat

    meshcat = Meshcat(port=0)
    animator = viewer._Animator(layout, meshcat, 10.0, None, ())
    timeline = viewer._timeline(plan)
    intervals = animator.prepare(timeline)
    assert [name for _, _, name, _ in intervals] == ["whisk"]
    # At t = 3.5 s the arm is back above the grasp: the whisk went up with the gripper by 0.15 m.
    animator.set_frame(3.5, timeline.q(3.5), intervals)
    lifted = animator.bodies["whisk"].EvalPoseInWorld(animator.plant_context).translation()
    resting = layout.object("whisk").pose
    assert lifted[2] == pytest.approx(resting[2] + 0.15, abs=0.005)
    np.testing.assert_allclose(lifted[:2], resting[:2], atol=0.005)
    # Before the grab it lies where the layout put it.
    animator.set_frame(1.0, timeline.q(1.0), intervals)
    before = animator.bodies["whisk"].EvalPoseInWorld(animator.plant_context).translation()
    np.testing.assert_allclose(before, resting[:3], atol=1e-9)


def test_object_tracks_and_hidden_names_are_checked(tmp_path, short_plan):
    layout, _, plan, _ = short_plan
    with pytest.raises(SceneError, match="saucer"):
        viewer.record_html(layout, plan, tmp_path / "x.html", object_tracks={"saucer": [(0.0, np.eye(4))]})
    with pytest.raises(SceneError, match="saucer"):
        viewer.record_html(layout, plan, tmp_path / "x.html", hidden=("saucer",))
    track = [(0.0, np.eye(4)), (5.0, np.eye(4))]
    track[1][1][:3, 3] = (0.1, 0.1, 0.3)
    viewer.record_html(layout, plan, tmp_path / "x.html", object_tracks={"plate": track})
    assert (tmp_path / "x.html").stat().st_size > 100_000


def test_frames_skip_the_inside_of_waits(short_plan):
    layout, scene, plan, _ = short_plan
    q = plan.segments[-1].positions[-1]
    wait = PlanSegment(step=2, task=0, operation="bake", primitive="wait", times=np.array([5.0, 65.0]),
                       positions=np.array([q, q]), wait_s=60.0)
    longer = Plan(recipe=plan.recipe, layout=plan.layout, joint_names=plan.joint_names,
                  segments=plan.segments + (wait,))
    from pydrake.geometry import Meshcat

    arm = viewer._ArmModel(viewer._Animator(layout, Meshcat(port=0), 20.0, None, ()))
    times = viewer._frame_times(viewer._timeline(longer), 20.0, {}, arm)
    assert times[0] == 0.0 and times[-1] == pytest.approx(65.0)
    assert len(times) < 5.0 * 20 + 5  # the 60 s wait adds only its end frames
    assert all(b > a for a, b in zip(times, times[1:]))


def test_live_view_serves_the_scene_and_returns_its_url(short_plan, capsys):
    import urllib.request

    layout, _, plan, _ = short_plan
    url = viewer.view(layout, plan, open_browser=False)
    assert url.startswith("http://")
    with urllib.request.urlopen(url, timeout=10) as response:  # the local Meshcat server
        assert b"<html" in response.read(4096).lower()
    captured = capsys.readouterr()
    assert captured.out == ""  # library code prints nothing


# --------------------------------------------------------------------------
# Headless Chromium


def _require_chromium():
    if CHROMIUM.exists():
        return
    if os.environ.get("CI"):
        pytest.fail(f"{CHROMIUM} is missing under CI: run tools/install_chromium.sh first")
    pytest.skip(f"{CHROMIUM} is not installed (tools/install_chromium.sh installs it); CI is not set")


def _screenshot(html: pathlib.Path, png: pathlib.Path, profile: pathlib.Path) -> np.ndarray:
    from PIL import Image

    command = [str(CHROMIUM), "--headless", "--no-sandbox", "--disable-gpu", "--use-gl=swiftshader",
               "--enable-unsafe-swiftshader", "--disable-background-networking", "--disable-component-update",
               "--disable-sync", "--no-first-run", f"--user-data-dir={profile}", f"--screenshot={png}",
               "--window-size=640,480", "--hide-scrollbars", "--timeout=20000", html.as_uri()]
    # --timeout (real time, the page's load then the screenshot) rather than --virtual-time-budget: with a
    # WebGL page that keeps requesting frames, Chromium 156's virtual time sometimes never runs out (the
    # screenshot hung past 180 s in 4 of 5 runs here); a screenshot taken before the scene is drawn fails the
    # colour checks below, it cannot pass them.
    completed = subprocess.run(command, capture_output=True, text=True, timeout=180)
    assert png.exists(), f"chromium wrote no screenshot (exit {completed.returncode}):\n{completed.stderr[-2000:]}"
    return np.asarray(Image.open(png).convert("RGB")).astype(int)


def _red(image):  # the hot plate's dark red (0.55, 0.10, 0.08), lit
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    return (r > 60) & (r > 2.2 * g) & (r > 2.2 * b)


def _blue(image):  # the mixing bowl's blue (0.20, 0.55, 0.95), lit
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    return (b > 80) & (b > 1.8 * r) & (b > 1.15 * g)


@pytest.mark.browser
def test_headless_chromium_draws_robot_and_cookware(tmp_path, short_plan):
    _require_chromium()
    layout, _, plan, _ = short_plan
    images = {}
    for label, hidden in (("all", ()), ("no_cookware", COOKWARE), ("no_robot", ("vp6242", "gripper"))):
        html = tmp_path / f"{label}.html"
        viewer.record_html(layout, plan, html, hidden=hidden)
        images[label] = _screenshot(html, tmp_path / f"{label}.png", tmp_path / f"profile_{label}")
    full = images["all"]
    # Not blank: a real picture has many colours and contrast.
    assert full.std() > 20
    assert len(np.unique(full.reshape(-1, 3) // 8, axis=0)) > 200
    # The cookware's own colours are drawn, and vanish when the cookware is hidden.
    assert _red(full).sum() > 1500, _red(full).sum()
    assert _blue(full).sum() > 200, _blue(full).sum()
    assert _red(images["no_cookware"]).sum() < 50
    assert _blue(images["no_cookware"]).sum() < 50
    # The robot is drawn: hiding it changes a sizeable region of the picture.
    changed = (np.abs(full - images["no_robot"]).max(axis=2) > 40).sum()
    assert changed > 3000, changed
    # ... and hiding the robot leaves the cookware in place.
    assert _red(images["no_robot"]).sum() > 1500
