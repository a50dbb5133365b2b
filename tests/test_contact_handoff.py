"""A task contact ends with its primitive: the transit after a working primitive starts outside the margin.

Random layouts where the pour's last pose (the bowl righted over the mixing bowl, solved at the pour's contact bound)
left the held bowl 7 mm from the mixing bowl: the move putting it back had no valid start (E602 'above
ingredient_bowl_1 place', random layouts 3, 7 and 10 of bench_layouts.py).
"""

from __future__ import annotations

import logging

import numpy as np
import pytest

from kitchen_planner.planning.clearance import apply_pair_bounds
from kitchen_planner.planning.layout import random_layout
from kitchen_planner.planning.planner import PlannerOptions, RecipePlanner, plan_recipe_with_stats
from kitchen_planner.planning.verify import verify_plan
from planning_cases import analysis

pytestmark = pytest.mark.slow


def _first_add():
    return analysis("r", ["ホットケーキミックス", "水"], [[["add", "F:ホットケーキミックス", "A:水", "U:ボウル"]]])


class _Recorder(RecipePlanner):
    """A planner that records, for each working primitive followed by a transit of the object it holds, whether its
    last configuration is free at that transit's bounds (margin, no task contacts)."""

    handoffs: list

    def _clear_for(self, scene, primitive, then, target, q_next, hints, where, deadline):
        q = super()._clear_for(scene, primitive, then, target, q_next, hints, where, deadline)
        if then is not None and then.name == "move" and primitive.held and then.held == primitive.held:
            apply_pair_bounds(scene, then, self.options.trajectory.clearance)
            self.handoffs.append((primitive.name, bool(scene.checker.CheckConfigCollisionFree(np.asarray(q)))))
            apply_pair_bounds(scene, primitive, self.options.trajectory.clearance)
        return q


@pytest.mark.parametrize("layout_seed", [3, 7])
def test_bowls_poured_into_the_mixing_bowl_go_back_where_the_pour_ended_close(layout_seed, monkeypatch):
    from kitchen_planner.planning import planner as planner_module

    logging.getLogger("drake").setLevel(logging.WARNING)
    recorders = []

    def make(*args, **kwargs):
        recorder = _Recorder(*args, **kwargs)
        recorder.handoffs = []
        recorders.append(recorder)
        return recorder

    monkeypatch.setattr(planner_module, "RecipePlanner", make)
    layout = random_layout(layout_seed)
    plan, _ = plan_recipe_with_stats(_first_add(), layout, PlannerOptions(seed=0))
    assert plan.skipped == ()
    primitives = [s.primitive for s in plan.segments]
    assert primitives.count("add") == 2 and primitives.count("place") == 2  # both bowls poured and set down again
    handoffs = [h for r in recorders for h in r.handoffs]
    assert [name for name, _ in handoffs].count("add") == 2
    assert all(free for _, free in handoffs), handoffs  # each move back starts outside the margin
    verify_plan(plan, layout)  # the independent verifier measures those moves at the 10 mm margin
