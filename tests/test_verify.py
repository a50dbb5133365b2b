"""The independent verifier: clean motions pass with the 10 mm margin stated, broken ones are refused with the place.

The plans here are built by hand in the default kitchen (joint configurations, inverse kinematics from the
planner's scene only to find grasp configurations), so each test breaks exactly one thing: a collision between
checked samples, a velocity or acceleration spike, a tilted bowl or ladle, a held pose 5 mm off, a joint limit.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydrake.math import RigidTransform, RotationMatrix

from kitchen_planner.errors import ExportError
from kitchen_planner.planning.verify import verify_plan
from kitchen_planner.types import Plan, PlanSegment
from kitchen_planner.planning.clearance import KITCHEN_MARGIN_M, KITCHEN_MARGIN_TARGET_M
from kitchen_planner.verification import VerifierSettings, plan_polyline

JOINTS = ("joint1", "joint2", "joint3", "joint4", "joint5", "joint6")
HOME = np.radians([0.0, 0.0, -90.0, 0.0, -90.0, 0.0])


def timed(q0, q1, t0: float, *, fraction: float = 0.5, period: float = 0.05):
    """A straight joint move q0 -> q1 (rad) from t0 (s), cosine profile within ``fraction`` of 1 rad/s, 2 rad/s^2."""
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    delta = float(np.max(np.abs(q1 - q0)))
    duration = max(0.2, delta * math.pi / (2 * fraction * 1.0), math.sqrt(delta * math.pi ** 2 / (2 * fraction * 2.0)))
    n = max(3, int(math.ceil(duration / period)) + 1)
    tau = np.linspace(0.0, 1.0, n)
    s = (1.0 - np.cos(math.pi * tau)) / 2.0
    return t0 + tau * duration, q0[None, :] + s[:, None] * (q1 - q0)[None, :]


def segment(primitive, times, positions, step=1, operation="add", **events) -> PlanSegment:
    return PlanSegment(step, 0, operation, primitive, np.asarray(times, float), np.asarray(positions, float), **events)


def plan_through(*moves, events=None) -> Plan:
    """Moves ``(primitive, q_to)`` from home, each a straight cosine move; ``events`` maps a move index to the
    event segment kwargs that follow it (grip close/open)."""
    events = events or {}
    segments = [segment("home", [0.0], [HOME], step=0, operation="home")]
    q, t = HOME, 0.0
    for k, (primitive, target) in enumerate(moves):
        times, positions = timed(q, target, t)
        segments.append(segment(primitive, times, positions))
        q, t = positions[-1], float(times[-1])
        if k in events:
            segments.append(segment("grab" if events[k]["gripper"] == "close" else "release", [t], [q], **events[k]))
            t += 0.5
    return Plan("test", "default", JOINTS, tuple(segments))


def grasp_configuration(scene, name: str, offset_W=(0.0, 0.0, 0.0), tilt_rad: float = 0.0) -> np.ndarray:
    """Joint positions putting the TCP on ``name``'s grasp frame (offset in world axes, m; tilted about the TCP x)."""
    X_WG = scene.frame_pose(name, "grasp")
    X = RigidTransform(X_WG.rotation() @ RotationMatrix.MakeXRotation(tilt_rad), X_WG.translation() + np.asarray(offset_W))
    q = scene.inverse_kinematics(X)
    assert q is not None, f"no IK for {name}"
    return q


# the sweep across the hot plate: both ends clear (29 and 14 mm), the arm 12 mm into the hot plate half way
LOW_LEFT = np.radians([-35.0, -62.0, -100.0, 0.0, -18.0, 0.0])
LOW_RIGHT = np.radians([30.0, -62.0, -100.0, 0.0, -18.0, 0.0])
HIGH_LEFT = np.radians([-35.0, -30.0, -100.0, 0.0, -50.0, 0.0])
HIGH_RIGHT = np.radians([30.0, -30.0, -100.0, 0.0, -50.0, 0.0])


def test_clean_motion_verifies_with_the_margin_stated(kitchen):
    layout, verifier, _ = kitchen
    plan = plan_through(("move", HIGH_LEFT), ("move", HIGH_RIGHT), ("home", HOME))
    report = verify_plan(plan, layout, verifier=verifier)
    assert report.margin_m == pytest.approx(0.010)
    assert report.min_clearance_m >= 0.010 and report.min_margin_clearance_m >= 0.010
    assert "10 mm margin" in report.describe() and f"{report.min_clearance_m * 1000:.2f} mm" in report.describe()
    assert "below" not in report.describe()  # at the target, nothing to disclose
    assert report.checked_configurations > 10 and report.peak_acceleration_fraction <= 0.5 + 1e-6


def test_the_default_margin_is_stated_against_the_target():
    """The default margin is what the planner meets; a margin below the 10 mm target says so in every report."""
    settings = VerifierSettings()
    assert settings.margin_m == KITCHEN_MARGIN_M <= KITCHEN_MARGIN_TARGET_M
    if KITCHEN_MARGIN_M < KITCHEN_MARGIN_TARGET_M:
        assert "below the kitchen's 10 mm target" in settings.describe()


def test_collision_between_checked_samples_is_refused(kitchen):
    layout, verifier, _ = kitchen
    # the same sweep, sampled only at its two ends: both samples are clear, the motion between them is not
    plan = plan_through(("move", HIGH_LEFT), ("move", LOW_LEFT))
    left = plan.segments[-1]
    sweep = segment("move", [left.times[-1], left.times[-1] + 2.0], [LOW_LEFT, LOW_RIGHT], step=2, operation="mix")
    broken = Plan("test", "default", JOINTS, (*plan.segments, sweep))
    for q in (LOW_LEFT, LOW_RIGHT):  # the samples themselves keep the margin
        verifier.model.set_state(q, verifier.model.rest_poses)
        assert min(c.distance_m for c in verifier.model.contacts(None, 0.08)) > 0.010
    with pytest.raises(ExportError) as error:
        verifier.verify_path(plan_polyline(broken))
    text = str(error.value)
    assert error.value.code == "E731" and "hot_plate" in text
    assert "step 2, mix, primitive move" in text
    t = float(text.split("t=")[1].split(" s")[0])
    assert left.times[-1] < t < left.times[-1] + 2.0


def test_acceleration_spike_is_refused(kitchen):
    layout, verifier, _ = kitchen
    plan = plan_through(("move", HIGH_LEFT), ("move", HIGH_RIGHT))
    seg = plan.segments[2]
    times = np.array(seg.times)
    k = len(times) // 2
    times[k:] -= 0.25 * (times[k] - times[k - 1])  # one interval a quarter shorter: the velocity steps up by a third
    broken = Plan("test", "default", JOINTS, (*plan.segments[:2], segment("move", times, seg.positions)))
    with pytest.raises(ExportError) as error:
        verify_plan(broken, layout, verifier=verifier)
    assert error.value.code == "E733" and "rad/s^2" in str(error.value)
    assert "step 1, add, primitive move" in str(error.value)


def test_jerk_spike_is_refused(kitchen):
    """Bang-bang acceleration (+-1.5 rad/s^2, inside the 2 rad/s^2 limit) sampled every millisecond: the switch
    is a 3000 rad/s^3 jerk, over the 1000 rad/s^3 limit."""
    layout, verifier, _ = kitchen
    plan = plan_through(("move", HIGH_LEFT))
    start = plan.segments[-1]
    t = np.arange(0.0, 0.6 + 1e-9, 0.001)
    s = np.where(t < 0.3, 0.75 * t ** 2, 0.0675 + 0.45 * (t - 0.3) - 0.75 * (t - 0.3) ** 2)
    positions = np.asarray(start.positions[-1])[None, :] + s[:, None] * np.array([1.0, 0, 0, 0, 0, 0])[None, :]
    bang = segment("move", start.times[-1] + t, positions, step=2, operation="mix")
    with pytest.raises(ExportError) as error:
        verify_plan(Plan("test", "default", JOINTS, (*plan.segments, bang)), layout, verifier=verifier)
    assert error.value.code == "E734" and "rad/s^3" in str(error.value) and "step 2, mix" in str(error.value)


def test_velocity_spike_is_refused(kitchen):
    layout, verifier, _ = kitchen
    plan = plan_through(("move", HIGH_LEFT))
    seg = plan.segments[1]
    fast = seg.times[0] + (np.asarray(seg.times) - seg.times[0]) * 0.2  # five times too fast
    broken = Plan("test", "default", JOINTS, (plan.segments[0], segment("move", fast, seg.positions)))
    with pytest.raises(ExportError) as error:
        verify_plan(broken, layout, verifier=verifier)
    assert error.value.code == "E732" and "rad/s" in str(error.value)


def test_joint_over_its_limit_is_refused(kitchen):
    layout, verifier, _ = kitchen
    beyond = HIGH_LEFT.copy()
    beyond[0] = verifier.model.q_upper[0] + 0.05
    with pytest.raises(ExportError) as error:
        verify_plan(plan_through(("move", beyond)), layout, verifier=verifier)
    assert error.value.code == "E737" and "joint1" in str(error.value)


def test_discontinuous_plan_is_refused(kitchen):
    layout, verifier, _ = kitchen
    plan = plan_through(("move", HIGH_LEFT), ("move", HIGH_RIGHT))
    moved = segment("move", plan.segments[2].times, np.asarray(plan.segments[2].positions) + math.radians(3.0))
    with pytest.raises(ExportError) as error:
        verify_plan(Plan("test", "default", JOINTS, (*plan.segments[:2], moved)), layout, verifier=verifier)
    assert error.value.code == "E705" and "jumps" in str(error.value)


def _pick_and_place(scene, name, **options) -> Plan:
    moves, events = pick_and_place_moves(scene, name, **options)
    return plan_through(*moves, events=events)


def pick_and_place_moves(scene, name, *, grasp_offset=(0.0, 0.0, 0.0), place_offset=(0.0, 0.0, 0.003), tilt=0.0,
                         then_pour=False, swing_rad=0.0):
    """Pick ``name`` up (closing ``grasp_offset`` m from its grasp frame), lift it 8 cm, swing joint1 by
    ``swing_rad`` and pitch the wrist (joint5) by ``tilt`` (rad), then pour, or come back and set it down:
    (moves, events) for :func:`plan_through`."""
    above = grasp_configuration(scene, name, (0.0, 0.0, 0.08))
    at = grasp_configuration(scene, name, grasp_offset)
    carried = above + np.array([swing_rad, 0.0, 0.0, 0.0, tilt, 0.0])
    moves = [("move", above), ("approach", at), ("lift", above), ("move", carried)]  # the library's primitive kinds
    events = {1: {"gripper": "close", "held_code": "X"}}
    if then_pour:
        moves.append(("pour", carried + np.array([0.0, 0.0, 0.0, 0.0, math.radians(2.0), 0.0])))
    else:
        moves += [("move", above), ("place", grasp_configuration(scene, name, place_offset))]
        events[len(moves) - 1] = {"gripper": "open", "held_code": "X"}
    return moves, events


def test_bowl_picked_and_set_down_verifies_with_its_grip_width(kitchen):
    layout, verifier, scene = kitchen
    plan = _pick_and_place(scene, "ingredient_bowl_1")
    report = verifier.verify_path(plan_polyline(plan))
    assert report.min_clearance_m > 0.0  # the set-down is a task contact: above the table, not 10 mm above it
    assert report.closest_margin_pair is None or report.closest_margin_pair.distance_m >= 0.010
    assert 0.002 < verifier.last_grip_width_m < verifier.model.finger_opening_m


def test_held_pose_5_mm_off_into_the_table_is_refused(kitchen):
    layout, verifier, scene = kitchen
    # the gripper closes 5 mm above the grasp frame, so the bowl hangs 5 mm lower than the nominal grasp says;
    # setting it down where the nominal grasp would leave 3 mm puts it 2 mm into the table
    plan = _pick_and_place(scene, "ingredient_bowl_1", grasp_offset=(0.0, 0.0, 0.005))
    with pytest.raises(ExportError) as error:
        verifier.verify_path(plan_polyline(plan))
    assert error.value.code == "E731" and "ingredient_bowl_1" in str(error.value) and "table" in str(error.value)


def test_tilted_bowl_before_its_pour_is_refused(kitchen):
    layout, verifier, scene = kitchen
    plan = _pick_and_place(scene, "ingredient_bowl_1", tilt=math.radians(25.0), then_pour=True, swing_rad=-0.2)
    with pytest.raises(ExportError) as error:
        verifier.verify_path(plan_polyline(plan))
    assert error.value.code == "E735" and "ingredient_bowl_1" in str(error.value) and "tilted" in str(error.value)


def test_tilted_ladle_carried_into_its_pour_is_refused(kitchen):
    layout, verifier, scene = kitchen
    swing = math.radians(-15.0)
    level = _pick_and_place(scene, "ladle", then_pour=True, swing_rad=swing)
    verifier.verify_path(plan_polyline(level))  # carried level: accepted
    tilted = _pick_and_place(scene, "ladle", tilt=math.radians(30.0), then_pour=True, swing_rad=swing)
    with pytest.raises(ExportError) as error:
        verifier.verify_path(plan_polyline(tilted))
    assert error.value.code == "E735" and "cup of the held ladle" in str(error.value)
    assert "primitive move" in str(error.value)


def test_gripper_closing_on_nothing_is_refused(kitchen):
    layout, verifier, _ = kitchen
    plan = plan_through(("move", HIGH_LEFT), events={0: {"gripper": "close", "held_code": "X"}})
    with pytest.raises(ExportError) as error:
        verifier.verify_path(plan_polyline(plan))
    assert error.value.code == "E736"


def test_swept_motion_bound_holds(kitchen):
    """Between two configurations no point of the hand moves farther than sum |dq_j| R_j (the lever radii)."""
    _, verifier, _ = kitchen
    model = verifier.model
    rng = np.random.default_rng(3)
    radii = model.lever_radii(None, None)
    for _ in range(200):
        qa = rng.uniform(model.q_lower, model.q_upper) * 0.8
        qb = qa + rng.uniform(-0.2, 0.2, 6)
        corners = [RigidTransform([x, y, z]) for x in (-0.03, 0.03) for y in (-0.05, 0.05) for z in (0.0, 0.1)]
        Xa, Xb = model.flange_pose(qa), model.flange_pose(qb)
        moved = max(np.linalg.norm((Xa @ c).translation() - (Xb @ c).translation()) for c in corners)
        assert moved <= float(np.abs(qb - qa) @ radii) + 1e-9


def test_settings_are_configurable_and_stated():
    settings = VerifierSettings(margin_m=0.015)
    assert "margin 15.0 mm" in settings.describe()


def test_a_configuration_measured_once_reports_what_measuring_it_twice_reports(kitchen, monkeypatch):
    """Every chord's start is the previous chord's end: remembered, it is not measured again, and the report (closest
    pairs and where, blend budgets, tilt, the swept bound's shortfall) is the same as measuring every time."""
    from kitchen_planner.verification import verifier as verifier_module

    layout, verifier, scene = kitchen
    plan = _pick_and_place(scene, "ingredient_bowl_1")
    path = plan_polyline(plan)
    once = verifier.verify_path(path, measure_blends=True)
    monkeypatch.setattr(verifier_module, "MEASURED_KEPT", 0)
    every = verifier.verify_path(path, measure_blends=True)
    for field in ("min_clearance_m", "closest_margin_pair", "closest_contact_pair", "closest_self_pair",
                  "swept_shortfall_m", "max_tilt_rad", "blend_budgets"):
        assert getattr(once, field) == getattr(every, field), field
    events = {e.at_point for e in path.events}
    repeated = sum(1 for k in range(len(path.points) - 1)
                   if k not in events and path.points[k].segment == path.points[k + 1].segment)
    assert repeated > 10
    # a chord's end is its start plus the whole difference: where float rounding leaves it a bit off the next
    # chord's start, that one is measured (it is another configuration); most are not
    assert 0.5 * repeated <= every.checked_configurations - once.checked_configurations <= repeated


def _both_ways(verifier, path, monkeypatch):
    """(report with the swept bound's skips, report measuring every point)."""
    from kitchen_planner.verification import verifier as verifier_module

    skipping = verifier.verify_path(path, measure_blends=True)
    monkeypatch.setattr(verifier_module, "BOUND_SKIPS", False)
    every = verifier.verify_path(path, measure_blends=True)
    monkeypatch.setattr(verifier_module, "BOUND_SKIPS", True)
    return skipping, every


def test_points_the_swept_bound_covers_report_what_measuring_them_reports(kitchen, monkeypatch):
    """Points within the swept bound of a measured configuration are not measured: the verdict, the minimum of each
    kind (where it is, too) and the largest tilt are those of measuring every point, with fewer measurements; the
    budgets kept for the points not measured are lower bounds of their measured ones."""
    layout, verifier, scene = kitchen
    # far from everything (nothing within 60 mm, no minimum noted yet): every point is measured
    for plan, skips in ((_pick_and_place(scene, "ingredient_bowl_1"), True),
                        (_pick_and_place(scene, "ladle", then_pour=True, swing_rad=math.radians(-15.0)), True),
                        (plan_through(("move", HIGH_LEFT), ("move", HIGH_RIGHT), ("home", HOME)), False)):
        skipping, every = _both_ways(verifier, plan_polyline(plan), monkeypatch)
        for field in ("min_clearance_m", "closest_margin_pair", "closest_contact_pair", "closest_self_pair",
                      "closest_food_pair", "max_tilt_rad", "swept_shortfall_m"):
            assert getattr(skipping, field) == getattr(every, field), field
        assert every.bounded_configurations == 0
        assert (skipping.bounded_configurations > 0) == skips
        assert (skipping.checked_configurations < every.checked_configurations) == skips
        assert all(a <= b + 1e-12 for a, b in zip(skipping.blend_budgets, every.blend_budgets))


def test_the_swept_bound_skips_no_refusal(kitchen, monkeypatch):
    """A path refused when every point is measured is refused with the same message when the bound skips points."""
    from kitchen_planner.verification import verifier as verifier_module

    layout, verifier, scene = kitchen
    plan = plan_through(("move", HIGH_LEFT), ("move", LOW_LEFT))
    left = plan.segments[-1]
    sweep = segment("move", [left.times[-1], left.times[-1] + 2.0], [LOW_LEFT, LOW_RIGHT], step=2, operation="mix")
    broken = (Plan("test", "default", JOINTS, (*plan.segments, sweep)),
              _pick_and_place(scene, "ingredient_bowl_1", grasp_offset=(0.0, 0.0, 0.005)),
              _pick_and_place(scene, "ladle", tilt=math.radians(30.0), then_pour=True, swing_rad=math.radians(-15.0)))
    for plan in broken:
        messages = []
        for skips in (True, False):
            monkeypatch.setattr(verifier_module, "BOUND_SKIPS", skips)
            with pytest.raises(ExportError) as error:
                verifier.verify_path(plan_polyline(plan))
            messages.append(str(error.value))
        assert messages[0] == messages[1]


def _near_and_whole(run, monkeypatch, *, near_m: float | None = None, attempt_m: float | None = None):
    """(what ``run()`` returns with near-first measurements, and asking every pair within measure_within_m at once;
    how many measurements asked near, and how many of them the near query decided).  ``near_m``,
    ``attempt_m``: verifier.NEAR_WITHIN_M and NEAR_ATTEMPT_SLACK_M for the first run (None: as they are)."""
    from kitchen_planner.verification import verifier as verifier_module

    decided = []
    near_measurement = verifier_module.Walk._near_measurement

    def counted(self, *arguments):
        result = near_measurement(self, *arguments)
        decided.append(result is not None)
        return result

    monkeypatch.setattr(verifier_module.Walk, "_near_measurement", counted)
    if attempt_m is not None:
        monkeypatch.setattr(verifier_module, "NEAR_ATTEMPT_SLACK_M", attempt_m)
    if near_m is not None:
        monkeypatch.setattr(verifier_module, "NEAR_WITHIN_M", near_m)
    near = run()
    monkeypatch.setattr(verifier_module, "NEAR_WITHIN_M", 0.0)
    whole = run()
    return near, whole, (len(decided), sum(decided))


#: Near-first settings for the short paths here: asked near wherever the minima allow, within 55 mm (these paths
#: keep the robot's own bodies 53.6 mm apart at the closest).
SHORT_PATHS_NEAR = {"near_m": 0.055, "attempt_m": 1.0}


def test_near_first_measurements_report_what_asking_every_pair_reports(kitchen, monkeypatch):
    """A measurement first asks SceneGraph for the pairs within a nearer distance, and within 60 mm only when those may
    not decide it: the report (every minimum and where it is, configurations measured and covered, budgets, tilt) is the same,
    and some measurements were decided by the near query alone."""
    layout, verifier, scene = kitchen
    for plan in (_pick_and_place(scene, "ingredient_bowl_1"),
                 _pick_and_place(scene, "ladle", then_pour=True, swing_rad=math.radians(-15.0))):
        path = plan_polyline(plan)
        near, whole, (_, decided) = _near_and_whole(lambda: verifier.verify_path(path, measure_blends=True),
                                                    monkeypatch, **SHORT_PATHS_NEAR)
        assert near == whole
        assert decided > 0


def test_near_first_measurements_refuse_as_asking_every_pair(kitchen, monkeypatch):
    """A path refused asking every pair within 60 mm is refused with the same message when measurements ask near."""
    layout, verifier, scene = kitchen
    for plan in (_pick_and_place(scene, "ingredient_bowl_1", grasp_offset=(0.0, 0.0, 0.005)),
                 _pick_and_place(scene, "ladle", tilt=math.radians(30.0), then_pour=True,
                                 swing_rad=math.radians(-15.0))):
        def refusal():
            with pytest.raises(ExportError) as error:
                verifier.verify_path(plan_polyline(plan))
            return str(error.value)

        near, whole, (asked, _) = _near_and_whole(refusal, monkeypatch, **SHORT_PATHS_NEAR)
        assert near == whole
        assert asked > 0


def test_pairs_within_a_nearer_distance_are_the_same_pairs_at_the_same_distances(kitchen):
    """What the near-first measurement rests on: SceneGraph's pairs within 30 mm are exactly those of its answer
    within 60 mm closer than 30 mm, with the same distances to the bit (each pair is computed alone)."""
    layout, verifier, scene = kitchen
    model = verifier.model
    rng = np.random.default_rng(12)
    compared = 0
    bowl = grasp_configuration(scene, "ingredient_bowl_1")
    for k in range(40):
        q = bowl + rng.normal(0.0, 0.05, 6) if k % 2 else rng.uniform(model.q_lower * 0.6, model.q_upper * 0.6)
        model.set_state(q, dict(model.rest_poses))
        query = model.scene_graph.get_query_output_port().Eval(model.sg_context)
        whole = {(p.id_A, p.id_B): p.distance for p in query.ComputeSignedDistancePairwiseClosestPoints(0.06)}
        near = {(p.id_A, p.id_B): p.distance for p in query.ComputeSignedDistancePairwiseClosestPoints(0.03)}
        assert near == {ids: d for ids, d in whole.items() if d <= 0.03}
        compared += len(near)
    assert compared > 20
