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
