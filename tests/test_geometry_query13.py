"""A distance query that fails inside a solve (FCL's narrow phase on a nearly touching capsule pair raises through
SNOPT as RuntimeError 'Error with configuration ...') fails that start, not the plan: solve_ik goes on to its next
start and, when none is left, reports the key pose with its code (E601); any other RuntimeError still surfaces.
Seen on webstyle/frozen b11 in session 13, where it ended a whole benchmark run with a traceback from Drake."""

from __future__ import annotations

import numpy as np
import pytest

from kitchen_planner.errors import PlanningError
from kitchen_planner.planning import ik
from kitchen_planner.planning.ik import IkOptions, IkTarget, geometry_query_failed, solve_ik
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.planner import PlannerOptions, RecipePlanner

_FCL_MESSAGE = ("Exception while evaluating SNOPT costs and constraints: 'Error with configuration\n  Original error "
                "message: fcl/narrowphase/detail/convexity_based_algorithm/gjk_libccd-inl.h:(1818): The origin is "
                "outside of the polytope.'")


@pytest.fixture(scope="module")
def scene():
    return RecipePlanner(load_layout(), PlannerOptions(seed=0, validate=False)).base


def _target(scene):
    q = np.radians([20.0, -5.0, -87.0, -28.0, -75.0, 2.0])  # the hand above the table
    X_WT = scene.tcp_pose(q)
    return IkTarget("pose above the table", X_WT.translation() + np.array([0.0, 0.01, -0.01]), np.zeros(3),
                    R_WT=X_WT.rotation())


def _collision_solves_raise(monkeypatch, scene, message):
    """Every solve with the clearance constraint raises ``message``; the free solves run; every free solution
    counts as colliding (-1 m), so each start goes on to the collision solve."""
    real_solve = ik.Solve
    calls = []

    def solve(prog, guess, options):
        if any("clearance" in b.evaluator().get_description() for b in prog.GetAllConstraints()):
            calls.append(prog)
            raise RuntimeError(message)
        return real_solve(prog, guess, options)

    monkeypatch.setattr(ik, "Solve", solve)
    monkeypatch.setattr(type(scene), "min_distance", lambda self, q, influence: -1.0)
    return calls


def test_the_message_is_recognised():
    assert geometry_query_failed(RuntimeError(_FCL_MESSAGE))
    assert not geometry_query_failed(RuntimeError("SNOPT: the solver ran out of memory"))


def test_a_failed_distance_query_fails_each_start_and_ends_in_a_coded_error(scene, monkeypatch):
    calls = _collision_solves_raise(monkeypatch, scene, _FCL_MESSAGE)
    rng = np.random.default_rng(5)
    with pytest.raises(PlanningError) as raised:
        solve_ik(scene, _target(scene), np.asarray(scene.q_home, float), rng,
                 IkOptions(extra_seeds=1, wide_seeds=1, retry_wide_seeds=1), collision=True)
    assert raised.value.code == "E601"
    assert len(calls) >= 2  # the first start's failure did not end the search


def test_another_runtime_error_still_surfaces(scene, monkeypatch):
    _collision_solves_raise(monkeypatch, scene, "SNOPT: the solver ran out of memory")
    with pytest.raises(RuntimeError, match="out of memory"):
        solve_ik(scene, _target(scene), np.asarray(scene.q_home, float), np.random.default_rng(5),
                 IkOptions(extra_seeds=1, wide_seeds=1, retry_wide_seeds=1), collision=True)
