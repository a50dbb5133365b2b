"""A generated kitchen must not lose a whole recipe to its last move: the return home is planned with its own move
budget even when the plan's budget is spent (a plan past its budget keeps what it planned, and must end at home),
and when no way home is found from where the last planned task left the arm, that task is skipped with the reason
and the rest planned again (planner._RecipeRun.finish); before, either ended the whole plan with E607 / E602."""

from __future__ import annotations

import logging

import numpy as np
import pytest

WHISK = "卵液\n\n[材料]\n卵 1個\n牛乳 50ml\n\n[作り方]\n① ボウルに卵と牛乳を入れ、泡立て器で混ぜる。\n"


def _run(tmp_path, **options):
    from kitchen_planner.analysis.pipeline import analyze_file
    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.planner import PlannerOptions, _RecipeRun

    logging.getLogger("drake").setLevel(logging.WARNING)
    recipe = tmp_path / "whisk.txt"
    recipe.write_text(WHISK, encoding="utf-8")
    analysis = analyze_file(recipe)
    layout = compose_kitchen(analysis).layout
    run = _RecipeRun(analysis, layout, PlannerOptions(seed=0, skip_unplannable=True, **options), None)
    run.plan_from(0)
    return run, layout


@pytest.mark.slow
def test_the_way_home_is_planned_when_the_plans_budget_is_spent(tmp_path):
    """PLANNING (a two-task recipe, about 30 s)."""
    from kitchen_planner.planning.ik import budget_clock

    run, _ = _run(tmp_path)
    assert not np.allclose(run.planner.q, run.planner.base.q_home)  # the last task left the arm away from home
    run.planner.plan_deadline = budget_clock() - 1.0  # the plan's budget spent by the last task
    plan, stats = run.finish()
    assert plan.segments[-1].primitive == "home"
    assert np.allclose(plan.segments[-1].positions[-1], run.planner.base.q_home)
    assert all(s.status != "skipped" for s in stats.statuses)


@pytest.mark.slow
def test_no_way_home_skips_the_last_planned_task_not_the_plan(tmp_path, monkeypatch):
    """PLANNING (a two-task recipe, its last task planned twice, about a minute): the first way home fails (as
    from a pose a generated kitchen strands the arm in); the last planned task is skipped with the reason, the one
    before it kept, and the verifier accepts the plan."""
    from kitchen_planner.errors import PlanningError
    from kitchen_planner.planning.planner import RecipePlanner
    from kitchen_planner.planning.verify import verify_plan

    run, layout = _run(tmp_path)
    planned = [s for s in run.finish()[1].statuses if s.status == "planned"]
    assert len(planned) == 2
    run, layout = _run(tmp_path)
    real_home = RecipePlanner.home
    calls = []

    def home(self, step, task, label):
        calls.append(self.q.copy())
        if len(calls) == 1:
            raise PlanningError(f"{label}: no collision-free path (test)", code="E602")
        return real_home(self, step, task, label)

    monkeypatch.setattr(RecipePlanner, "home", home)
    plan, stats = run.finish()
    status = {(s.step, s.task): s for s in stats.statuses}
    last, first = (planned[-1].step, planned[-1].task), (planned[0].step, planned[0].task)
    assert status[last].status == "skipped"
    assert status[last].reason.startswith("planned, but then no way home was found from where it left the arm: [E602]")
    assert status[first].status == "planned"
    assert len(calls) == 2 and not np.allclose(calls[0], calls[1])  # sought again from where the first task ended
    assert plan.segments[-1].primitive == "home"
    verify_plan(plan, layout)


@pytest.mark.slow
def test_a_refused_way_home_skips_the_last_planned_task_not_the_plan(tmp_path, monkeypatch):
    """PLANNING (a two-task recipe, about a minute): the verifier refuses the return home once; the last planned
    task is skipped with that refusal and the plan verified without it (before, the refusal ended the plan)."""
    from kitchen_planner.analysis.pipeline import analyze_file
    from kitchen_planner.errors import ExportError
    from kitchen_planner.planning import verify as verify_module
    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.planner import PlannerOptions, plan_verified
    from kitchen_planner.verification.path import note_segment

    recipe = tmp_path / "whisk.txt"
    recipe.write_text(WHISK, encoding="utf-8")
    analysis = analyze_file(recipe)
    layout = compose_kitchen(analysis).layout
    real = verify_module.verify_plan
    calls = []

    def verify_plan(plan, layout, **kwargs):
        calls.append(plan)
        if len(calls) == 1:
            index = len(plan.segments) - 1
            assert plan.segments[index].operation == "home"
            raise note_segment(ExportError("step 0, home, primitive home: link3 is 9.9 mm from the pot (test)",
                                           code="E731"), index)
        return real(plan, layout, **kwargs)

    monkeypatch.setattr(verify_module, "verify_plan", verify_plan)
    plan, stats, report = plan_verified(analysis, layout, PlannerOptions(seed=0, skip_unplannable=True))
    planned = [s for s in stats.statuses if s.status == "planned"]
    skipped = [s for s in stats.statuses if s.status == "skipped"]
    assert len(calls) == 2 and len(planned) == 1 and len(skipped) == 1
    assert skipped[0].reason.startswith("planned, but the way home from where it left the arm was refused by the "
                                        "verifier: [E731]")
    assert (skipped[0].step, skipped[0].task) > (planned[0].step, planned[0].task)
    assert plan.segments[-1].operation == "home" and report.checked_configurations > 0
