"""A planner checkpoint restored twice returns the same state both times: a task's first motion and its
contents-only fallback both restore the task's checkpoint (planner._RecipeRun.plan_from), and the food tracker
planned on after the first restore must not be the checkpoint's own, or the second restore keeps what the fallback
did to the food bodies (their tracks, read by the verifier's food check, E730)."""

from __future__ import annotations

import numpy as np

from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.planner import PlannerOptions, RecipePlanner


def test_a_checkpoint_restored_twice_gives_its_state_back_both_times():
    planner = RecipePlanner(load_layout(), PlannerOptions(seed=0, validate=False))
    checkpoint = planner.checkpoint()
    planner.restore(checkpoint)
    X_WS = planner.base.frame_pose("hot_plate", "centre")
    planner.food.appear("pancake_test", "pancake", "hot_plate", X_WS, 3.0)  # planned on after the first restore
    planner.q = planner.q + 0.1
    planner.restore(checkpoint)
    assert planner.food.names() == ()
    assert np.array_equal(planner.q, checkpoint[0])
    planner.food.appear("pancake_test", "pancake", "hot_plate", X_WS, 3.0)
    assert checkpoint[-1].names() == ()  # the checkpoint itself never changes
