"""A container lifted with a food body resting in it: the planner's food track says the body is carried from the
instant the gripper closes (planner.RecipePlanner.grasp records the pick-up at the grab's time), and the verifier
takes it on with that close instead of refusing it as carried while the gripper holds nothing (E730 at the approach
before: webstyle/frozen b03-shogayaki's step 7 transfer, the frying pan lifted with the body in it).  A carried
interval with no close at its instant, or a close on another object than the one the body rested on, is still
refused."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from kitchen_planner.errors import ExportError
from kitchen_planner.planning.food import rest_pose
from kitchen_planner.types import FoodTrack
from kitchen_planner.verification import Verifier, VerifierSettings, plan_polyline
from test_verify import pick_and_place_moves, plan_through

BOWL = "mixing_bowl"
PANCAKE = "package://kitchen_planner/pancake.sdf"
# the disc stands for food in the bowl: neither the rest checks nor the margin to the fingers
# on the rim are what is tested here
LOOSE_REST = dict(food_rest_float_m=0.2, food_rest_sink_m=0.2, margin_m=0.0)


@pytest.fixture(scope="module")
def lift(kitchen):
    """(plan, grab index, release index, the body's resting pose in the bowl): the bowl picked up, swung and set
    down (tests/test_verify.py), nothing about food yet."""
    _, _, scene = kitchen
    moves, events = pick_and_place_moves(scene, BOWL, swing_rad=0.3)
    plan = plan_through(*moves, events=events)
    grab = next(i for i, s in enumerate(plan.segments) if s.primitive == "grab")
    release = next(i for i, s in enumerate(plan.segments) if s.primitive == "release")
    X_WF = rest_pose(scene.frame_pose(BOWL, "centre")).GetAsMatrix4()
    away = X_WF[:3, 3] - scene.frame_pose(BOWL, "grasp").translation()
    away[2] = 0.0
    X_WF[:3, 3] += 0.02 * away / np.linalg.norm(away)  # away from the grasp: clear of the fingers on the rim
    return plan, grab, release, X_WF


def _with_body(verifier_model, plan, grab: int, release: int, X_WF, *, pickup_s=None, rested_on=BOWL):
    """The plan with a body resting in the bowl, carried with it from ``pickup_s`` (default: the grab's time) to the
    release, riding rigidly with the flange (the verifier's own kinematics), and resting where it is put down."""
    t_grab = float(plan.segments[grab].times[0]) if pickup_s is None else pickup_s
    q_grab = np.asarray(plan.segments[grab].positions[0])
    X_6F = verifier_model.flange_pose(q_grab).inverse().GetAsMatrix4() @ X_WF
    times, poses = [0.0, t_grab], [X_WF, X_WF]
    for segment in plan.segments[grab + 1:release]:
        for t, q in zip(segment.times, segment.positions):
            if t > t_grab:
                times.append(float(t))
                poses.append(verifier_model.flange_pose(np.asarray(q)).GetAsMatrix4() @ X_6F)
    t_release = float(plan.segments[release].times[0])
    q_release = np.asarray(plan.segments[release].positions[0])
    set_down = verifier_model.flange_pose(q_release).GetAsMatrix4() @ X_6F
    times += [t_release, t_release]
    poses += [set_down, set_down]
    surfaces = ((0.0, rested_on), (t_grab, ""), (t_release, BOWL))
    track = FoodTrack("food_in_bowl", PANCAKE, np.array(times), np.array(poses), surfaces)
    return dataclasses.replace(plan, foods=(track,))


def _verifier(layout, plan):
    return Verifier(layout, VerifierSettings(**LOOSE_REST), foods=plan.foods)


def test_a_body_carried_from_the_instant_the_gripper_closes_rides_with_the_container(kitchen, lift):
    layout, _, _ = kitchen
    plan, grab, release, X_WF = lift
    probe = _verifier(layout, plan)
    with_body = _with_body(probe.model, plan, grab, release, X_WF)
    report = _verifier(layout, with_body).verify_path(plan_polyline(with_body))
    assert report.checked_configurations > 0


def test_a_body_carried_before_the_gripper_closes_is_refused(kitchen, lift):
    layout, _, _ = kitchen
    plan, grab, release, X_WF = lift
    probe = _verifier(layout, plan)
    early = float(plan.segments[grab].times[0]) - 0.3  # during the approach
    with_body = _with_body(probe.model, plan, grab, release, X_WF, pickup_s=early)
    with pytest.raises(ExportError, match="carried.* while the gripper holds nothing") as refusal:
        _verifier(layout, with_body).verify_path(plan_polyline(with_body))
    assert refusal.value.code == "E730"


def test_a_body_taken_on_by_a_close_on_another_object_is_refused(kitchen, lift):
    layout, _, _ = kitchen
    plan, grab, release, X_WF = lift
    probe = _verifier(layout, plan)
    with_body = _with_body(probe.model, plan, grab, release, X_WF, rested_on="hot_plate")
    with pytest.raises(ExportError, match="resting on hot_plate, is taken on when the gripper closes on") as refusal:
        _verifier(layout, with_body).verify_path(plan_polyline(with_body))
    assert refusal.value.code == "E730"
