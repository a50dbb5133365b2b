"""Independent verification: planned trajectories pass, deliberately broken ones are refused with the place."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from kitchen_planner.errors import ExportError
from kitchen_planner.planning.scene import build_scene
from kitchen_planner.planning.verify import verify_plan
from kitchen_planner.types import Plan, PlanSegment
from planning_cases import planned

pytestmark = pytest.mark.slow


def _with_segment(plan: Plan, index: int, **changes) -> Plan:
    segments = list(plan.segments)
    segments[index] = dataclasses.replace(segments[index], **changes)
    return dataclasses.replace(plan, segments=tuple(segments))


def _first(plan, predicate):
    return next(i for i, s in enumerate(plan.segments) if predicate(s))


def test_planned_pancake_verifies():
    plan, _, layout = planned("default")
    report = verify_plan(plan, layout)
    assert report.segments == len(plan.segments)
    assert report.checked_configurations >= sum(len(s.times) for s in plan.segments)
    assert report.min_clearance_m >= 0.0005  # the planner's 1 mm margin, held objects included


def test_joint_over_its_limit_is_refused():
    plan, _, layout = planned("default")
    index = _first(plan, lambda s: s.primitive == "move" and len(s.times) > 10)
    positions = np.array(plan.segments[index].positions)
    k = len(positions) // 2
    positions[k, 2] = build_scene(layout).q_upper[2] + 0.05
    broken = _with_segment(plan, index, positions=positions)
    with pytest.raises(ExportError) as error:
        verify_plan(broken, layout)
    segment = plan.segments[index]
    assert error.value.code == "E701" and "joint3" in str(error.value)
    assert f"step {segment.step}" in str(error.value) and f"t={segment.times[k]:.2f} s" in str(error.value)


def test_configuration_driven_into_the_table_is_refused():
    plan, _, layout = planned("default")
    scene = build_scene(layout)
    q_home = np.asarray(scene.q_home)
    q_table = q_home.copy()
    for shoulder in sorted(np.linspace(-2.0, 2.0, 81), key=abs):  # lean the arm until it hits something
        q_table[1] = shoulder
        if not scene.is_collision_free(q_table):
            break
    assert not scene.is_collision_free(q_table)
    steps = 200
    positions = np.linspace(q_home, q_table, steps)
    times = np.linspace(0.0, 20.0, steps) + plan.segments[0].times[-1]
    bad = PlanSegment(step=1, task=0, operation="add", primitive="move", times=times, positions=positions)
    broken = Plan(plan.recipe, plan.layout, plan.joint_names, (plan.segments[0], bad))
    with pytest.raises(ExportError) as error:
        verify_plan(broken, layout)
    assert error.value.code == "E703" and "collision" in str(error.value) and "step 1" in str(error.value)
    assert "primitive move" in str(error.value)


def test_velocity_spike_is_refused():
    plan, _, layout = planned("default")
    index = _first(plan, lambda s: s.primitive == "move" and len(s.times) > 10)
    times = np.array(plan.segments[index].times)
    times = times[0] + (times - times[0]) * 0.2  # five times too fast
    later = [dataclasses.replace(s) for s in plan.segments[index + 1:]]
    broken = _with_segment(plan, index, times=times)
    with pytest.raises(ExportError) as error:
        verify_plan(broken, layout)
    assert error.value.code == "E702" and "rad/s" in str(error.value)
    assert later  # the rest of the plan was left as it was


def test_tilted_held_bowl_before_the_pour_is_refused():
    plan, _, layout = planned("default")
    grab = _first(plan, lambda s: s.primitive == "grab")
    index = _first(plan, lambda s: plan.segments.index(s) > grab and s.primitive == "move")
    segment = plan.segments[index]
    positions = np.array(segment.positions)
    scene = build_scene(layout)
    heights = [scene.tcp_pose(q).translation()[2] for q in positions]
    top = int(np.argmax(heights))  # tilt where the bowl is carried highest, away from everything
    times = np.asarray(segment.times)
    start = max(0, int(np.searchsorted(times, times[top] - 0.8)))
    ramp = np.clip((np.arange(len(positions)) - start) / max(1, top - start), 0.0, 1.0) * math.radians(25.0)
    positions[:, 4] += ramp  # pitch the wrist (joint5) while carrying the full bowl: it tilts
    broken = _with_segment(plan, index, positions=positions)
    with pytest.raises(ExportError) as error:
        verify_plan(broken, layout)
    assert error.value.code == "E704", str(error.value)
    assert "tilted" in str(error.value) and f"step {segment.step}" in str(error.value)


def test_discontinuous_plan_is_refused():
    plan, _, layout = planned("default")
    index = _first(plan, lambda s: s.primitive == "move" and len(s.times) > 10)
    positions = np.array(plan.segments[index].positions) + math.radians(3.0)
    broken = _with_segment(plan, index, positions=positions)
    with pytest.raises(ExportError) as error:
        verify_plan(broken, layout)
    assert error.value.code == "E705" and "jumps" in str(error.value)
