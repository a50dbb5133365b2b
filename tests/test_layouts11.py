"""Session 11, layouts: reproducible planning budgets (a count of work, not a time), the planner and the verifier
agreeing on which pairs a primitive may bring close, and containers placed beside the cookware they go into."""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import pytest

from kitchen_planner.errors import PlanningError
from kitchen_planner.planning.ik import RRT_ITERATION_UNITS, WorkBudget, past, stop_at
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.planner import PlannerOptions, plan_recipe_with_stats


class _SlowClock:
    """``time.perf_counter`` of a machine ``factor`` times slower: every reading advances ``factor`` times the real
    time passed since the last one (a loaded machine, as the planner's clocks would see it)."""

    def __init__(self, factor: float):
        self.factor = factor
        self.real = time.perf_counter
        self.last_real = self.real()
        self.now = self.last_real

    def __call__(self) -> float:
        real = self.real()
        self.now += self.factor * (real - self.last_real)
        self.last_real = real
        return self.now


def _rosenbrock():
    from pydrake.solvers import MathematicalProgram

    prog = MathematicalProgram()
    x = prog.NewContinuousVariables(60)
    prog.AddCost(sum(100.0 * (x[i + 1] - x[i] ** 2) ** 2 + (1.0 - x[i]) ** 2 for i in range(59)))
    prog.SetInitialGuess(x, np.full(60, -1.2))
    return prog


# --------------------------------------------------------------------------
# The work budget: counted, the same at any load


def test_a_work_budget_charges_its_parents_and_is_spent_by_the_first_limit_reached():
    plan = WorkBudget(100, name="plan")
    task = WorkBudget(60, plan, name="task")
    move = WorkBudget(None, task)
    move.charge(59)
    assert (move.used, task.used, plan.used) == (59, 59, 59) and not past(move)
    move.charge(1)
    assert past(move) and "task's work budget (60 units)" in move.spent_by()
    other = WorkBudget(None, plan)  # the next task's move: the plan still has 40 units
    assert not past(other)
    other.charge(40)
    assert past(other) and "plan's work budget (100 units)" in other.spent_by()


def test_a_solve_stops_after_the_same_number_of_evaluations_on_a_slow_machine(monkeypatch):
    """SNOPT stops once the budget's units are spent: the same evaluation count with the real clock and with a clock
    a thousand times slower, and the same point reached."""
    from pydrake.solvers import Solve

    from kitchen_planner.planning import ik

    outcomes = []
    for factor in (1.0, 1000.0):
        monkeypatch.setattr(ik.time, "perf_counter", _SlowClock(factor))
        prog = _rosenbrock()
        budget = WorkBudget(40)
        stop_at(prog, budget)
        with pytest.raises(RuntimeError):
            Solve(prog)
        outcomes.append(budget.used)
    assert outcomes == [40, 40]


def test_a_safety_wall_clock_is_only_a_safety_stop():
    """A budget with no count limit and a wall clock in the past is spent and says it was the time budget."""
    budget = WorkBudget(None, wall_deadline=time.perf_counter() - 1.0)
    assert past(budget) and "time budget" in budget.spent_by()
    assert not past(WorkBudget(10))


def test_rrt_connect_stops_at_the_same_iteration_on_a_slow_machine(monkeypatch):
    """An RRT-Connect search that cannot succeed ends when its move's work budget is spent: at the same iteration
    (and with the same E607) whatever the clock says."""
    from kitchen_planner.planning import ik, trajectory
    from kitchen_planner.planning.scene import build_scene

    scene = build_scene(load_layout())
    q0 = np.asarray(scene.q_home, float)
    q1 = q0.copy()
    q1[0] += 0.6
    wall = q0[0] + 0.3
    messages = []
    for factor in (1.0, 1000.0):
        clock = _SlowClock(factor)
        monkeypatch.setattr(ik.time, "perf_counter", clock)
        monkeypatch.setattr(trajectory.time, "perf_counter", clock)
        budget = WorkBudget(200 * RRT_ITERATION_UNITS, wall_deadline=None)
        with pytest.raises(PlanningError) as failure:
            trajectory.rrt_connect_path(scene.collision_checker(), q0, q1, scene.q_lower, scene.q_upper, seed=3,
                                        max_iterations=10**9, extra_valid=lambda q: abs(q[0] - wall) > 0.05,
                                        deadline=budget)
        assert failure.value.code == "E607" and "work budget" in failure.value.message
        messages.append((failure.value.message, budget.used))
    assert messages[0] == messages[1]


def _short_case():
    from planning_cases import analysis

    return analysis("r", ["水"], [[["add", "A:水", "U:ボウル"]]])


def _arrays(plan):
    return [(s.primitive, s.step, s.times.tobytes(), s.positions.tobytes()) for s in plan.segments]


def test_a_plan_is_the_same_with_a_clock_a_hundred_times_slower(monkeypatch):
    """The count budgets decide every move: with a clock a hundred times slower the same plan comes out, move for
    move; with the old 90 s wall-clock budget per move that clock stopped moves (E607).  The safety wall clocks are
    the one check that depends on the load; they are off here as on a machine slow enough to need them."""
    from kitchen_planner.planning import ik, planner, trajectory

    options = PlannerOptions(seed=0, move_budget_s=None, task_budget_s=None, plan_budget_s=None)
    plan, stats = plan_recipe_with_stats(_short_case(), load_layout(), options)
    clock = _SlowClock(100.0)
    for module in (ik, trajectory, planner):
        monkeypatch.setattr(module.time, "perf_counter", clock)
    slow, slow_stats = plan_recipe_with_stats(_short_case(), load_layout(), options)
    assert _arrays(slow) == _arrays(plan) and slow_stats.statuses == stats.statuses
    assert [s.status for s in stats.statuses] == ["planned"]


def test_a_move_out_of_its_work_budget_fails_at_the_same_point_at_any_load(monkeypatch):
    """A move budget too small for the short case's search fails it with E607 naming the work budget, with the same
    message (step, primitive, key pose, attempts) on a quiet and on a slowed clock; skipped with that reason."""
    from kitchen_planner.planning import ik, planner, trajectory

    options = PlannerOptions(seed=0, move_budget_units=30, skip_unplannable=True)
    reasons = []
    for factor in (1.0, 100.0):
        clock = _SlowClock(factor)
        for module in (ik, trajectory, planner):
            monkeypatch.setattr(module.time, "perf_counter", clock)
        plan, stats = plan_recipe_with_stats(_short_case(), load_layout(),
                                             dataclasses.replace(options, move_budget_s=None, task_budget_s=None,
                                                                 plan_budget_s=None))
        assert [s.status for s in stats.statuses] == ["skipped"]
        reasons.append(plan.skipped[0].reason)
    assert reasons[0] == reasons[1] and "E607" in reasons[0] and "move's work budget (30 units)" in reasons[0]
