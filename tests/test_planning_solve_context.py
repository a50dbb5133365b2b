"""IK solves of a scene share one diagram context (KitchenScene.solve_context, about 3 ms saved a solve): a solve
sets the arm's positions wherever it evaluates a constraint, so solving in the shared context, one target after
another and with and without collision constraints, gives the same configurations to the bit as solving each in a
fresh context."""

from __future__ import annotations

import numpy as np
import pytest

from kitchen_planner.planning.ik import IkOptions, IkTarget, solve_ik
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.planner import PlannerOptions, RecipePlanner

#: Arm configurations (rad) whose TCP poses (moved by 1 cm) are the targets: free, the hand above the table.
POSES = (np.radians([20.0, -5.0, -87.0, -28.0, -75.0, 2.0]), np.radians([-18.0, -14.0, -75.0, -13.0, -91.0, 29.0]),
         np.radians([6.0, -14.0, -70.0, 1.0, -89.0, 15.0]))


@pytest.fixture(scope="module")
def scene():
    return RecipePlanner(load_layout(), PlannerOptions(seed=0, validate=False)).base


def _targets(scene):
    targets = []
    for k, q in enumerate(POSES):
        X_WT = scene.tcp_pose(q)
        targets.append(IkTarget(f"pose {k}", X_WT.translation() + np.array([0.0, 0.01, -0.01]), np.zeros(3),
                                R_WT=X_WT.rotation()))
    return targets


def _solutions(scene):
    found = []
    rng = np.random.default_rng(5)
    options = IkOptions(extra_seeds=1, wide_seeds=1, retry_wide_seeds=2)
    for target in _targets(scene):
        for collision in (False, True):
            found.append(solve_ik(scene, target, np.asarray(scene.q_home, float), rng, options, collision=collision))
    return found


def test_the_solve_context_is_made_once_per_scene(scene):
    assert scene.solve_context() is scene.solve_context()
    assert scene.solve_context() is not scene._context  # not the context tcp_pose and frame_pose use


def test_solves_in_the_shared_context_equal_solves_in_fresh_ones(scene, monkeypatch):
    shared = _solutions(scene)
    monkeypatch.setattr(scene, "solve_context", lambda: scene.diagram.CreateDefaultContext())
    fresh = _solutions(scene)
    assert len(shared) == len(fresh) == 2 * len(POSES)
    for a, b in zip(shared, fresh):
        assert np.array_equal(a, b)
