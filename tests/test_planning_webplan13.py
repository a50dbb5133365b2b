"""A task the verifier refuses is skipped with its coded refusal and the rest planned again (planner.plan_verified);
planning budgets run on the planning thread's CPU time (ik.budget_clock), not the wall clock."""

from __future__ import annotations

import time

import numpy as np
import pytest

from planning_cases import pancake_analysis, planned, replay_cached_plan


def _refusing_once(refuse_step: int, refuse_task: int, calls: list):
    """A verify_plan that refuses, the first time, the first primitive of task (step, task) with E735, and then
    verifies for real."""
    from kitchen_planner.errors import ExportError
    from kitchen_planner.planning import verify as verify_module
    from kitchen_planner.verification.path import note_segment

    real = verify_module.verify_plan

    def verify_plan(plan, layout, **kwargs):
        calls.append(plan)
        if len(calls) == 1:
            index = next(i for i, s in enumerate(plan.segments) if (s.step, s.task) == (refuse_step, refuse_task))
            raise note_segment(ExportError(f"step {refuse_step}, primitive {plan.segments[index].primitive}: "
                                           "the cup tilts 20 deg (test refusal)", code="E735"), index)
        return real(plan, layout, **kwargs)

    return verify_plan


@pytest.mark.slow
def test_a_task_the_verifier_refuses_is_skipped_and_the_rest_planned_again(monkeypatch):
    """PLANNING (Drake, the pancake's last two tasks planned again, about 30 s): the refused task's status is skipped
    with the verifier's coded reason, the tasks before it keep their exact arrays, the one after it is planned
    again from where the refused one began, and the real verifier accepts the result."""
    from kitchen_planner.planning import verify as verify_module
    from kitchen_planner.planning.planner import PlannerOptions, plan_verified

    reference, reference_stats, layout = planned("default")
    robot_tasks = [(s.step, s.task) for s in reference_stats.statuses if s.status == "planned"]
    refused = robot_tasks[-2]  # the second bake: the transfer to the plate comes after it
    calls: list = []
    monkeypatch.setattr(verify_module, "verify_plan", _refusing_once(*refused, calls))
    plan, stats, report = plan_verified(pancake_analysis(), layout, PlannerOptions(seed=0, skip_unplannable=True))
    assert len(calls) == 2 and report.checked_configurations > 0
    status = {(s.step, s.task): s for s in stats.statuses}
    assert status[refused].status == "skipped"
    assert status[refused].reason.startswith("refused by the verifier: [E735]")
    assert [s.step for s in plan.skipped] == [refused[0]]
    assert all(status[key].status == "planned" for key in robot_tasks if key != refused)
    assert not any((s.step, s.task) == refused for s in plan.segments)
    first = next(i for i, s in enumerate(reference.segments) if (s.step, s.task) == refused)
    for kept, original in zip(plan.segments[:first], reference.segments[:first]):
        assert np.array_equal(kept.positions, original.positions) and np.array_equal(kept.times, original.times)
    last = robot_tasks[-1]
    assert any((s.step, s.task) == last and len(s.positions) > 1 for s in plan.segments)


def test_without_skip_unplannable_a_refusal_stops_the_plan(monkeypatch):
    """--strict: the verifier's refusal is raised, no task skipped for it (the pancake's plan is the cached one)."""
    from kitchen_planner.errors import ExportError
    from kitchen_planner.planning import planner as planner_module

    reference, stats, layout = planned("default")
    refused = next((s.step, s.task) for s in stats.statuses if s.status == "planned")
    replay_cached_plan(monkeypatch, reference, stats, verify=_refusing_once(*refused, []))
    with pytest.raises(ExportError, match=r"\[E735\]"):
        planner_module.plan_verified(pancake_analysis(), layout, planner_module.PlannerOptions(skip_unplannable=False))


def test_the_verifier_names_the_primitive_it_refuses():
    """A joint past its limit in one primitive: the refusal carries that primitive's index (refused_segment)."""
    import dataclasses

    from kitchen_planner.errors import ExportError
    from kitchen_planner.planning.scene import build_scene
    from kitchen_planner.planning.verify import verify_plan
    from kitchen_planner.verification.path import refused_segment

    plan, _, layout = planned("default")
    index = next(i for i, s in enumerate(plan.segments) if s.primitive == "move" and len(s.times) > 10 and s.step >= 2)
    positions = np.array(plan.segments[index].positions)
    positions[len(positions) // 2, 0] = build_scene(layout).q_upper[0] + 0.1
    segments = list(plan.segments)
    segments[index] = dataclasses.replace(segments[index], positions=positions)
    with pytest.raises(ExportError) as refusal:
        verify_plan(dataclasses.replace(plan, segments=tuple(segments)), layout)
    assert refusal.value.code.startswith("E73") and refused_segment(refusal.value) == index


def test_planning_budgets_do_not_run_while_the_planner_waits():
    """The budget clock counts the planning thread's work: time the thread spends waiting (as when other processes
    have the CPU) does not use a move's budget up."""
    from kitchen_planner.planning.ik import budget_clock, past

    start = budget_clock()
    deadline = start + 0.05
    time.sleep(0.2)  # 0.2 s of wall time, almost no CPU time
    assert not past(deadline)
    assert budget_clock() - start < 0.05
