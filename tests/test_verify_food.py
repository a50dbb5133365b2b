"""The independent verifier sees the plan's food bodies: resting ones as obstacles, carried ones as part of the held
turner, and each come to rest on its surface (verification/food.py, verifier.py E730)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from kitchen_planner.errors import ExportError
from kitchen_planner.types import FoodTrack
from kitchen_planner.verification import Verifier, VerifierSettings, plan_polyline
from kitchen_planner.verification.food import food_intervals
from planning_cases import planned


@pytest.fixture(scope="module")
def pancake():
    """(plan, its disc's track, a verifier) of the README pancake in the default layout, planned once a session."""
    plan, _, layout = planned("default")
    (track,) = plan.foods
    return plan, track, Verifier(layout, foods=plan.foods)


def _with_poses(plan, track: FoodTrack, edit) -> object:
    """The plan with the disc's poses edited by ``edit(times, poses, intervals)`` (in place on copies)."""
    times, poses = np.array(track.times), np.array(track.poses)
    edit(times, poses, food_intervals(track).intervals)
    return dataclasses.replace(plan, foods=(dataclasses.replace(track, times=times, poses=poses),))


def _verify(verifier, plan, **settings):
    if settings:
        verifier = Verifier(verifier.layout, VerifierSettings(**settings), foods=plan.foods)
    return verifier.verify_path(plan_polyline(plan), measure_blends=True)


def test_boundary_samples_split_the_instant_a_blade_takes_the_body_on():
    eye = np.eye(4)
    lifted = eye.copy()
    lifted[2, 3] = 0.02
    poses = np.array([eye, eye, lifted, lifted, lifted, eye])
    track = FoodTrack("disc", "package://kitchen_planner/pancake.sdf", np.array([1.0, 2.0, 2.0, 3.0, 4.0, 4.0]), poses,
                      ((1.0, "hot_plate"), (2.0, ""), (4.0, "hot_plate")))
    resting, carried, landed = food_intervals(track).intervals
    assert resting.samples == (0, 1) and not resting.carried  # rests until the first sample at the pick-up
    assert carried.samples == (2, 3, 4) and carried.carried  # from the last sample at the pick-up
    assert landed.samples == (5,) and landed.end_s == math.inf


def test_a_malformed_track_is_refused_naming_the_body():
    track = FoodTrack("disc", "package://kitchen_planner/pancake.sdf", np.array([1.0, 0.5]),
                      np.array([np.eye(4)] * 2), ((1.0, "hot_plate"),))
    with pytest.raises(ExportError, match="disc.*must not decrease") as error:
        food_intervals(track)
    assert error.value.code == "E730"


def test_the_planned_pancake_passes_with_its_disc_measured(pancake):
    plan, _, verifier = pancake
    report = _verify(verifier, plan)
    food = report.closest_food_pair
    assert food is not None and "pancake" in food.moving + food.other
    assert food.distance_m >= 0.0
    assert "a food body" in report.describe_pairs()


def test_without_the_food_table_the_blade_sliding_under_the_disc_is_refused(pancake):
    plan, _, verifier = pancake
    with pytest.raises(ExportError, match=r"primitive flip.*turner.*pancake|primitive flip.*pancake.*turner") as error:
        _verify(verifier, plan, food_contacts=())
    assert error.value.code == "E731"


def test_a_disc_lying_where_the_gripper_reaches_between_its_samples_is_refused(pancake):
    """The disc left lying on the turner's handle at its grasp: the fingers come down on it at 272 s, when the track
    has no sample (it has one at 91 s and the next at 280 s)."""
    plan, track, verifier = pancake
    verifier.use_foods(plan.foods)
    m = verifier.model
    grasp = (m.rest_poses["turner"] @ m.object_frame_in_body("turner", "grasp")).translation()
    first = food_intervals(track).intervals[0]

    def onto_handle(times, poses, intervals):
        from pydrake.math import RigidTransform
        X = RigidTransform(poses[first.samples[0]])
        X.set_translation([grasp[0], grasp[1], grasp[2] + 0.05])
        m.set_state(np.zeros(6), {**m.rest_poses, track.name: X})
        X.set_translation(X.translation() - [0.0, 0.0, m.distance_between(track.name, "turner") - 0.001])
        for i in first.samples:
            poses[i] = X.GetAsMatrix4()

    moved = _with_poses(plan, track, onto_handle)
    moved = dataclasses.replace(moved, foods=(dataclasses.replace(
        moved.foods[0], surfaces=((first.start_s, "turner"),) + track.surfaces[1:]),))
    with pytest.raises(ExportError, match=r"hand::.*pancake_2_1") as error:
        _verify(verifier, moved)
    assert error.value.code == "E731"
    assert "step 3, flip" in error.value.message


def test_a_carried_disc_riding_through_the_hot_plate_is_refused(pancake):
    """Every carried pose of the flip 3 cm lower (consistently, so it rides on the turner): it passes through the hot
    plate it was lifted from."""
    plan, track, verifier = pancake

    def lower(times, poses, intervals):
        for i in intervals[1].samples:
            poses[i, 2, 3] -= 0.03

    with pytest.raises(ExportError, match="pancake_2_1.*hot_plate") as error:
        _verify(verifier, _with_poses(plan, track, lower))
    assert error.value.code == "E731"


@pytest.mark.parametrize("interval, dz, what", [(2, 0.02, "floats"), (4, -0.01, "sinks in")])  # hot plate, plate
def test_a_disc_let_go_off_its_surface_is_refused(pancake, interval, dz, what):
    plan, track, verifier = pancake

    def shift(times, poses, intervals):
        for i in intervals[interval].samples:
            poses[i, 2, 3] += dz

    surface = food_intervals(track).intervals[interval].surface
    with pytest.raises(ExportError, match=f"pancake_2_1 is let go .* {surface} .*{what}") as error:
        _verify(verifier, _with_poses(plan, track, shift))
    assert error.value.code == "E730"
    assert "primitive" in error.value.message and "t=" in error.value.message


def test_a_disc_let_go_on_its_edge_is_refused(pancake):
    plan, track, verifier = pancake

    def stand_up(times, poses, intervals):
        from pydrake.math import RigidTransform, RotationMatrix
        for i in intervals[2].samples:
            X = RigidTransform(poses[i])
            poses[i] = RigidTransform(X.rotation() @ RotationMatrix.MakeXRotation(math.radians(60.0)),
                                      X.translation()).GetAsMatrix4()

    with pytest.raises(ExportError, match="pancake_2_1 is let go on hot_plate tilted 60 deg") as error:
        _verify(verifier, _with_poses(plan, track, stand_up))
    assert error.value.code == "E730"


def test_a_carried_disc_that_jumps_away_from_the_turner_is_refused(pancake):
    plan, track, verifier = pancake

    def jump(times, poses, intervals):
        carried = intervals[1].samples
        poses[carried[len(carried) // 2], 0, 3] += 0.01

    with pytest.raises(ExportError, match="pancake_2_1 is 10.* mm away from where it rides on turner") as error:
        _verify(verifier, _with_poses(plan, track, jump))
    assert error.value.code == "E730"
    assert "step 3, flip" in error.value.message


def test_a_resting_disc_that_moves_is_refused(pancake):
    plan, track, verifier = pancake

    def slide(times, poses, intervals):
        poses[intervals[0].samples[-1], 1, 3] += 0.01

    with pytest.raises(ExportError, match="pancake_2_1 moves .* while it rests on hot_plate") as error:
        _verify(verifier, _with_poses(plan, track, slide))
    assert error.value.code == "E730"


def test_near_first_measurements_leave_the_pancakes_report_and_job_file_as_they_were(pancake, monkeypatch):
    """The planned pancake, its food body and all: with near-first measurements (verifier.NEAR_WITHIN_M) the report of
    the plan's samples (every minimum and where, configurations measured and covered, blend budgets) and the job file
    (its text, and the report of the path written) are those of asking every pair within 60 mm, and the near query
    decided many of the measurements."""
    from kitchen_planner.export import program
    from kitchen_planner.export.job_file import job_file_text
    from test_verify import _near_and_whole

    plan, _, verifier = pancake

    def run():
        program._CACHE.pop(plan, None)  # select the job file's points again
        return _verify(verifier, plan), job_file_text(plan, verify=verifier)

    near, whole, (_, decided) = _near_and_whole(run, monkeypatch)
    assert near == whole
    assert decided > 100
