"""Adaptive keyframes of the Meshcat recording: the player's interpolated picture stays within the tolerance.

The recordings are decoded from the written HTML (msgpack commands in data URIs, as Meshcat's player reads
them) and played back here as Meshcat does (position linear, orientation slerp between keyframes); the
played picture is compared with the plan's (Drake's plant, not the viewer's own kinematics) at every plan
sample and half clock tick, finer than the viewer's own check (at the ticks).
"""

from __future__ import annotations

import base64
import logging
import math
import re

import msgpack  # test extra (distributed needs it): decodes the recording's commands
import numpy as np
import pytest

from kitchen_planner.planning import viewer
from kitchen_planner.planning.layout import GRIPPER_NAME, ROBOT_NAME, load_layout
from kitchen_planner.planning.scene import build_scene
from kitchen_planner.types import Plan, PlanSegment

PROBE_M = viewer.PROBE_M  # m: probe points this far from each body's origin along its axes
HELD_REACH_M = viewer.HELD_REACH_M  # m: a held utensil's far end from the TCP


# --------------------------------------------------------------------------
# The recording, decoded and played as Meshcat plays it


def _recording(path) -> tuple[float, dict]:
    """(fps, {meshcat path: (frames (n,), positions (n, 3), quaternions (n, 4) as x, y, z, w)})."""
    html = path.read_text(encoding="utf-8")
    for match in re.finditer(r"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)", html):
        data = base64.b64decode(match.group(1))
        if b"set_animation" not in data:
            continue
        command = msgpack.unpackb(data, raw=False)
        if command.get("type") != "set_animation":
            continue
        tracks, fps = {}, None
        for animation in command["animations"]:
            clip = animation["clip"]
            fps = clip["fps"]
            keys = {track["name"]: track["keys"] for track in clip["tracks"]}
            frames = np.array([key["time"] for key in keys[".position"]], float)
            assert frames.tolist() == [key["time"] for key in keys[".quaternion"]]
            tracks[animation["path"]] = (frames, np.array([key["value"] for key in keys[".position"]]),
                                         np.array([key["value"] for key in keys[".quaternion"]]))
        return fps, tracks
    raise AssertionError("the HTML has no set_animation command")


def _slerp(q0, q1, s):
    if np.dot(q0, q1) < 0.0:
        q1 = -q1
    dot = min(1.0, float(np.dot(q0, q1)))
    if dot > 1.0 - 1e-12:
        q = q0 + s * (q1 - q0)
    else:
        theta = math.acos(dot)
        q = (math.sin((1 - s) * theta) * q0 + math.sin(s * theta) * q1) / math.sin(theta)
    return q / np.linalg.norm(q)


def _played(track, frame: float):
    """(position, rotation matrix) the player shows at ``frame`` (clock ticks)."""
    from pydrake.common.eigen_geometry import Quaternion
    from pydrake.math import RotationMatrix

    frames, positions, quaternions = track
    k = int(np.clip(np.searchsorted(frames, frame, side="right") - 1, 0, len(frames) - 1))
    if k == len(frames) - 1 or frame <= frames[0]:
        p, q = positions[k], quaternions[k]
    else:
        s = (frame - frames[k]) / (frames[k + 1] - frames[k])
        p = positions[k] + s * (positions[k + 1] - positions[k])
        q = _slerp(quaternions[k], quaternions[k + 1], s)
    x, y, z, w = q
    return p, RotationMatrix(Quaternion(w, x, y, z)).matrix()


def _bodies(animator, paths):
    plant = animator.plant
    bodies = {}
    for path in paths:
        instance, body = path.split("/")[-2:]
        bodies[path] = plant.GetBodyByName(body, plant.GetModelInstanceByName(instance))
    return bodies


def _probes(animator, body) -> np.ndarray:
    """Points (m, body frame) whose played positions are checked: the origin and PROBE_M along each axis; on
    the gripper also the TCP and HELD_REACH_M beyond it along each axis (a held utensil's extent)."""
    points = [np.zeros(3)] + [sign * PROBE_M * axis for axis in np.eye(3) for sign in (1, -1)]
    if body.model_instance() == animator.plant.GetModelInstanceByName(GRIPPER_NAME) and body.name() == "body":
        tcp = animator.tcp.GetFixedPoseInBodyFrame().translation()
        points += [tcp] + [tcp + sign * HELD_REACH_M * axis for axis in np.eye(3) for sign in (1, -1)]
    return np.array(points)


def _played_error(layout, plan, html, object_tracks=None) -> tuple[float, float]:
    """(largest distance m between the played and the planned picture of any probe point, at any plan sample
    or half tick; fps) of the recording ``html``."""
    from pydrake.geometry import Meshcat

    fps, tracks = _recording(html)
    animator = viewer._Animator(layout, Meshcat(port=0), fps, object_tracks, (), foods=plan.foods)
    timeline = viewer._timeline(plan)
    intervals = animator.prepare(timeline)
    bodies = _bodies(animator, tracks)
    probes = {path: _probes(animator, body) for path, body in bodies.items()}
    times = np.union1d(timeline.times, np.arange(0.5, math.ceil(timeline.duration * fps)) / fps)
    times = times[times <= timeline.duration]
    worst = 0.0
    for t in times:
        animator.set_frame(t, timeline.q(t), intervals)
        for path, body in bodies.items():
            X = body.EvalPoseInWorld(animator.plant_context)
            p, R = _played(tracks[path], t * fps)
            truth = X.rotation().matrix() @ probes[path].T + X.translation()[:, None]
            shown = R @ probes[path].T + p[:, None]
            worst = max(worst, float(np.linalg.norm(truth - shown, axis=0).max()))
    return worst, fps


# --------------------------------------------------------------------------
# Plans


@pytest.fixture(scope="module")
def layout():
    logging.getLogger("drake").setLevel(logging.WARNING)
    return load_layout()


def _fast_plan(layout) -> Plan:
    """Every joint swinging at 95 % of a 1 rad/s limit (the planner's retiming), 4 s, sampled every 10 ms."""
    scene = build_scene(layout)
    times = np.arange(0.0, 4.0 + 1e-9, 0.01)
    amplitude, omega = 0.5, 0.95 / 0.5
    phases = np.linspace(0.0, math.pi, 6)
    positions = scene.q_home + amplitude * (np.sin(omega * times[:, None] + phases) - np.sin(phases))
    segment = PlanSegment(step=1, task=0, operation="mix", primitive="move", times=times, positions=positions)
    return Plan(recipe="fast", layout=layout.path, joint_names=scene.joint_names, segments=(segment,))


@pytest.fixture(scope="module")
def short_plan(layout):
    """A real plan: add the mix to the bowl (the bowl picked up, poured, put back), with its held-object tracks."""
    from planning_cases import analysis

    from kitchen_planner.planning.planner import PlannerOptions, plan_recipe
    from kitchen_planner.planning.verify import held_object_tracks

    recipe = analysis("short", ["ホットケーキミックス"], [[["add", "F:ホットケーキミックス", "U:ボウル"]]])
    plan = plan_recipe(recipe, layout, PlannerOptions(seed=0))
    grippers = {segment.gripper for segment in plan.segments}
    assert {"close", "open"} <= grippers
    return plan, held_object_tracks(plan, layout)


# --------------------------------------------------------------------------
# Tests


def test_the_arm_model_matches_the_plant(layout):
    from pydrake.geometry import Meshcat

    animator = viewer._Animator(layout, Meshcat(port=0), 30.0, None, ())
    arm = viewer._ArmModel(animator)
    rng = np.random.default_rng(0)
    q = rng.uniform(-2.0, 2.0, size=(20, 6))
    rotations, origins = arm.poses(q)
    bodies = [joint.child_body() for joint in arm.joints] + [animator.tcp.body()]
    for n in range(len(q)):
        animator.plant.SetPositions(animator.plant_context, animator.robot, q[n])
        for b, body in enumerate(bodies):
            X = body.EvalPoseInWorld(animator.plant_context)
            np.testing.assert_allclose(rotations[n, b], X.rotation().matrix(), atol=1e-12)
            np.testing.assert_allclose(origins[n, b], X.translation(), atol=1e-12)


def test_a_fast_trajectory_plays_within_the_tolerance(layout, tmp_path, monkeypatch):
    plan = _fast_plan(layout)
    html = tmp_path / "fast.html"
    viewer.record_html(layout, plan, html)
    error, fps = _played_error(layout, plan, html)
    assert fps == viewer.DEFAULT_FPS
    assert error <= viewer.TOLERANCE_M, error
    # A tighter tolerance takes more keyframes and keeps to it.
    monkeypatch.setattr(viewer, "TOLERANCE_M", viewer.TOLERANCE_M / 6)
    tight = tmp_path / "tight.html"
    viewer.record_html(layout, plan, tight)
    tight_error, _ = _played_error(layout, plan, tight)
    assert tight_error <= viewer.TOLERANCE_M, tight_error
    link6 = f"/drake/{viewer.MESHCAT_PREFIX}/{ROBOT_NAME}/link6"
    assert len(_recording(tight)[1][link6][0]) > len(_recording(html)[1][link6][0])


def test_a_real_plan_plays_within_the_tolerance_and_its_grips_land_on_keyframes(layout, short_plan, tmp_path):
    plan, object_tracks = short_plan
    html = tmp_path / "short.html"
    viewer.record_html(layout, plan, html, object_tracks=object_tracks)
    error, fps = _played_error(layout, plan, html, object_tracks)
    assert error <= viewer.TOLERANCE_M, error
    _, tracks = _recording(html)
    frames = set(tracks[f"/drake/{viewer.MESHCAT_PREFIX}/{ROBOT_NAME}/link6"][0].tolist())
    events = viewer._timeline(plan).events
    assert {action for _, action in events} == {"open", "close"}
    for time, _ in events:  # the ticks on both sides of every grab and release
        assert {math.floor(time * fps + 1e-9), math.ceil(time * fps - 1e-9)} <= frames, time
    duration = viewer._timeline(plan).duration
    assert len(frames) < 0.7 * duration * fps  # fewer than the clock's ticks


def test_a_long_slow_stretch_needs_few_frames_even_with_tracked_objects(layout, tmp_path):
    scene = build_scene(layout)
    q0 = scene.q_home
    q1 = q0 + np.array([0.6, 0.2, -0.2, 0.0, 0.1, 0.3])
    times = np.arange(0.0, 60.0 + 1e-9, 0.1)
    positions = q0 + (times / 60.0)[:, None] * (q1 - q0)
    plan = Plan(recipe="slow", layout=layout.path, joint_names=scene.joint_names,
                segments=(PlanSegment(step=1, task=0, operation="mix", primitive="move", times=times,
                                      positions=positions),))
    timeline = viewer._timeline(plan)
    arm = _arm(layout)
    still_plate = viewer._track("plate", [(0.0, np.eye(4)), (60.0, np.eye(4))])
    for tracks in ({}, {"plate": still_plate}):
        ticks = viewer._frame_times(timeline, 20.0, tracks, arm)
        assert ticks[0] == 0.0 and ticks[-1] == pytest.approx(60.0)
        assert len(ticks) < (60 * 20 + 1) / 50, len(ticks)  # the fixed 20 fps grid had 1201
    html = tmp_path / "slow.html"
    viewer.record_html(layout, plan, html)
    error, _ = _played_error(layout, plan, html)
    assert error <= viewer.TOLERANCE_M, error


def _arm(layout):
    from pydrake.geometry import Meshcat

    return viewer._ArmModel(viewer._Animator(layout, Meshcat(port=0), 30.0, None, ()))


def test_food_appearing_and_turning_over_lands_on_keyframes(layout):
    from kitchen_planner.types import FoodTrack

    scene = build_scene(layout)
    lying, over = np.eye(4), np.diag([1.0, -1.0, -1.0, 1.0])
    lying[:3, 3] = over[:3, 3] = (0.3, 0.0, 0.1)
    food = FoodTrack("pancake_2_1", "package://kitchen_planner/pancake.sdf", np.array([2.0, 3.0, 4.0]),
                     np.array([lying, lying, over]), ((2.0, "hot_plate"), (3.0, ""), (4.0, "hot_plate")))
    q = scene.q_home
    plan = Plan(recipe="food", layout=layout.path, joint_names=scene.joint_names, foods=(food,),
                segments=(PlanSegment(step=1, task=0, operation="flip", primitive="wait",
                                      times=np.array([0.0, 10.0]), positions=np.array([q, q])),))
    fps = 60.0
    tracks = {food.name: viewer._track(food.name, viewer._food_samples(food))}
    ticks = set(viewer._keyframe_ticks(viewer._timeline(plan), fps, tracks, _arm(layout)))
    for time in (2.0 - 1e-3, 2.0, 3.0, 4.0):  # appears (a jump from inside the table), starts and ends turning
        assert {math.floor(time * fps + 1e-9), math.ceil(time * fps - 1e-9)} <= ticks, time
    assert len(ticks) < 20  # the still arm and the still food need nothing else in 10 s (600 ticks)


def test_the_recording_animates_the_same_bodies_as_the_fixed_grid(layout, short_plan, tmp_path, monkeypatch):
    plan, object_tracks = short_plan
    adaptive = tmp_path / "adaptive.html"
    viewer.record_html(layout, plan, adaptive, object_tracks=object_tracks)
    monkeypatch.setattr(viewer, "_keyframe_ticks", lambda timeline, fps, tracks, arm: list(
        range(int(math.ceil(timeline.duration * fps)) + 1)))
    fixed = tmp_path / "fixed.html"
    viewer.record_html(layout, plan, fixed, object_tracks=object_tracks)
    _, new = _recording(adaptive)
    _, old = _recording(fixed)
    assert set(new) == set(old)
    assert {f"/drake/{viewer.MESHCAT_PREFIX}/{ROBOT_NAME}/link6", f"/drake/{viewer.MESHCAT_PREFIX}/{GRIPPER_NAME}/body",
            *(f"/drake/{viewer.MESHCAT_PREFIX}/{name}/body" for name in object_tracks)} <= set(new)
    for path in new:  # the same first and last pictures, fewer in between
        for k in (0, -1):
            assert new[path][0][k] == old[path][0][k]
            np.testing.assert_allclose(new[path][1][k], old[path][1][k], atol=1e-9)
        assert len(new[path][0]) < len(old[path][0])
    assert adaptive.stat().st_size < fixed.stat().st_size
