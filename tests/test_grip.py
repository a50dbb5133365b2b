"""A gripper that grips: the verifier's fingers on prismatic joints, set from the grip commands, and the widths the
job file commands checked against the object between the fingers (docs/clearance.md, "Fingers").

Hand-made plans in the default kitchen (test_verify's helpers): pick a small bowl (its wall, 5 mm thick, between
the fingers: tools/generate_models.py small_bowl ``wall = 0.005``) or the ladle (its handle, a capsule of radius
9 mm: ``handle_radius = 0.009``).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from pydrake.multibody.tree import PrismaticJoint

from kitchen_planner.errors import ExportError
from kitchen_planner.export import parse_job_file, write_job_file
from kitchen_planner.verification import plan_polyline
from kitchen_planner.verification.verifier import Walk
from test_verify import pick_and_place_moves, plan_through

SMALL_BOWL_WALL_M = 0.005
HANDLE_DIAMETER_M = 2 * 0.009
MIXING_BOWL_WALL_M = 0.006


@pytest.fixture(scope="module")
def bowl_plan(kitchen):
    """Pick ingredient_bowl_1 up, lift, swing, come back, set it down and back off."""
    _, _, scene = kitchen
    moves, events = pick_and_place_moves(scene, "ingredient_bowl_1", swing_rad=0.3)
    return plan_through(*moves, ("leave", moves[0][1]), events=events)


def with_widths(path, close_m=None, open_m=None, extra=()):
    """The executed path with every close commanded to ``close_m`` and every open to ``open_m`` (m)."""
    events = tuple(dataclasses.replace(e, width_m=close_m if e.action == "close" else open_m) for e in path.events)
    return dataclasses.replace(path, events=tuple(sorted(extra + events, key=lambda e: e.at_point)))


def test_the_verifier_model_has_prismatic_fingers_that_move(kitchen):
    _, verifier, _ = kitchen
    m = verifier.model
    assert all(isinstance(j, PrismaticJoint) for j in m.finger_joints)
    assert m.finger_opening_m == pytest.approx(0.05)
    m.set_arm(np.zeros(6))
    for opening in (0.05, 0.018, 0.005):
        m.set_opening(opening)
        left, right = (b.EvalPoseInWorld(m.plant_context).translation() for b in m.finger_bodies)
        assert np.linalg.norm(left - right) == pytest.approx(opening, abs=1e-12)  # the inner faces' distance
        assert m.opening_m == pytest.approx(opening)


def test_grasp_width_comes_from_the_object_model(kitchen):
    _, verifier, _ = kitchen
    m = verifier.model
    assert m.grasp_width_m("ingredient_bowl_1") == pytest.approx(SMALL_BOWL_WALL_M, abs=1e-6)
    assert m.grasp_width_m("mixing_bowl") == pytest.approx(MIXING_BOWL_WALL_M, abs=1e-6)
    assert m.grasp_width_m("ladle") == pytest.approx(HANDLE_DIAMETER_M, abs=1e-6)
    assert m.grasp_width_m("hot_plate") is None  # no grasp frame


def test_the_commanded_width_of_the_object_verifies(kitchen, bowl_plan):
    _, verifier, _ = kitchen
    path = plan_polyline(bowl_plan)
    verifier.verify_path(with_widths(path, SMALL_BOWL_WALL_M, 0.05))
    # the fingers touch the wall (tilted a little by the grasp's orientation error)
    assert verifier.last_grip_width_m == pytest.approx(SMALL_BOWL_WALL_M, abs=verifier.settings.grip_width_tolerance_m)


@pytest.mark.parametrize("error_m, words", [(+0.003, ("wider", "would not hold")),
                                            (-0.002, ("narrower", "press"))])
def test_a_close_width_that_does_not_match_the_object_is_refused(kitchen, bowl_plan, error_m, words):
    _, verifier, _ = kitchen
    with pytest.raises(ExportError) as error:
        verifier.verify_path(with_widths(plan_polyline(bowl_plan), SMALL_BOWL_WALL_M + error_m, 0.05))
    text = str(error.value)
    assert error.value.code == "E736" and "ingredient_bowl_1" in text and "primitive grab" in text
    assert all(w in text for w in words)


def test_the_fingers_are_checked_at_their_commanded_opening(kitchen, bowl_plan):
    """Opened to 3 mm before reaching the 5 mm wall, the fingers run into the bowl on the approach."""
    _, verifier, _ = kitchen
    path = plan_polyline(bowl_plan)
    first = path.events[0]
    narrow = dataclasses.replace(first, at_point=0, action="open", width_m=0.003, segment=0, time_s=0.0)
    with pytest.raises(ExportError) as error:
        verifier.verify_path(with_widths(path, SMALL_BOWL_WALL_M, 0.05, extra=(narrow,)))
    text = str(error.value)
    assert error.value.code == "E731" and "hand::finger_" in text and "ingredient_bowl_1" in text


def test_an_open_that_does_not_clear_the_held_object_is_refused(kitchen, bowl_plan):
    _, verifier, _ = kitchen
    with pytest.raises(ExportError) as error:
        verifier.verify_path(with_widths(plan_polyline(bowl_plan), SMALL_BOWL_WALL_M, SMALL_BOWL_WALL_M - 0.001))
    assert error.value.code == "E736" and "not clear of ingredient_bowl_1" in str(error.value)


def test_the_fingers_open_and_close_at_the_right_times(kitchen, bowl_plan, monkeypatch):
    _, verifier, _ = kitchen
    seen = []
    measure = Walk._measure

    def recording(self, q, label, t):
        result = measure(self, q, label, t)
        seen.append((t, self.model.opening_m, self.hold.name if self.hold else None))
        return result

    monkeypatch.setattr(Walk, "_measure", recording)
    verifier.verify_path(with_widths(plan_polyline(bowl_plan), SMALL_BOWL_WALL_M, 0.04))
    close = next(s for s in bowl_plan.segments if s.gripper == "close").times[0]
    release = next(s for s in bowl_plan.segments if s.gripper == "open").times[0]
    before = [o for t, o, held in seen if t < close]
    holding = [o for t, o, held in seen if close < t < release]
    after = [o for t, o, held in seen if t > release]
    assert before and holding and after
    assert all(o == pytest.approx(0.05) for o in before)  # fully open until the first command
    assert all(o == pytest.approx(SMALL_BOWL_WALL_M) for o in holding)
    assert all(o == pytest.approx(0.04) for o in after)  # the open command's width
    assert all(held == "ingredient_bowl_1" for t, o, held in seen if close < t < release)


def test_the_fingers_centre_an_object_grasped_off_centre(kitchen):
    layout, verifier, scene = kitchen
    closing_axis = scene.frame_pose("ingredient_bowl_1", "grasp").rotation().matrix()[:, 1]
    shifts = []
    for offset in (0.0, 0.002):
        moves, events = pick_and_place_moves(scene, "ingredient_bowl_1", grasp_offset=tuple(offset * closing_axis))
        verifier.verify_path(plan_polyline(plan_through(*moves, events=events)))
        shifts.append(verifier.last_grip_shift_m)
    # the inverse kinematics leaves the TCP a little off the grasp frame; 2 mm more off it, the fingers push the
    # bowl 2 mm more to centre it
    assert abs(shifts[1] - shifts[0]) == pytest.approx(0.002, abs=1e-3)  # (each IK solve lands a little apart)
    moves, events = pick_and_place_moves(scene, "ingredient_bowl_1", grasp_offset=tuple(0.008 * closing_axis))
    with pytest.raises(ExportError) as error:
        verifier.verify_path(plan_polyline(plan_through(*moves, events=events)))
    assert error.value.code == "E736" and "off the fingers' centre" in str(error.value)


def test_the_job_file_carries_the_widths_of_the_objects_grasped(tmp_path, kitchen, bowl_plan):
    _, verifier, scene = kitchen
    job = parse_job_file(write_job_file(bowl_plan, tmp_path / "bowl.job", verify=verifier))
    tolerance_mm = verifier.settings.grip_width_tolerance_m * 1000
    assert [(g.gripper, g.width_mm) for g in job.of_kind("grip")] == [
        ("close", pytest.approx(SMALL_BOWL_WALL_M * 1000, abs=tolerance_mm)), ("open", pytest.approx(50.0, abs=0.001))]
    moves, events = pick_and_place_moves(scene, "ladle", then_pour=True, swing_rad=-0.26)
    ladle = plan_through(*moves, events=events)
    job = parse_job_file(write_job_file(ladle, tmp_path / "ladle.job", verify=verifier))
    (close,) = job.of_kind("grip")
    # the handle (18 mm) is held at its axis near the fingertips, whose rounded ends meet it before their flat
    # faces would: the command is where the fingers stop on it in the verifier's model
    assert close.gripper == "close" and 10.0 < close.width_mm < HANDLE_DIAMETER_M * 1000
    assert close.width_mm == pytest.approx(verifier.last_grip_width_m * 1000, abs=0.01)  # re-verified as written
