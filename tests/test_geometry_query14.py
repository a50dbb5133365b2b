"""A distance query that fails outside a solve (FCL's narrow phase on a nearly touching pair: 'Error with
configuration') ends neither a plan nor a verification in a traceback from Drake: the planner's clearance query is
asked again at a nudged configuration (its distances lowered by what the nudge can move), and fails the move with
E602 when every nudge fails too; the verifier measures the pairs one by one and refuses the pair it cannot measure
(E731, naming both bodies), which skips that task only (planner.plan_verified)."""

from __future__ import annotations

import numpy as np
import pytest

from kitchen_planner.errors import ExportError, PlanningError
from kitchen_planner.planning.scene import CLEARANCE_NUDGES_RAD, NUDGE_LEVER_M
from test_geometry_query13 import _FCL_MESSAGE
from test_verify import HIGH_LEFT, HOME, LOW_LEFT, plan_through


class _FailingChecker:
    """The scene's collision checker, except that CalcRobotClearance fails (FCL's message) at the configurations
    ``fails(q)`` says."""

    def __init__(self, checker, fails):
        self._checker, self._fails, self.asked = checker, fails, []

    def CalcRobotClearance(self, q, influence):
        self.asked.append(np.array(q))
        if self._fails(np.asarray(q)):
            raise RuntimeError(_FCL_MESSAGE)
        return self._checker.CalcRobotClearance(q, influence)

    def __getattr__(self, name):
        return getattr(self._checker, name)


def test_the_clearance_query_is_asked_again_at_a_nudge_and_stays_conservative(kitchen):
    _, _, scene = kitchen
    q = np.asarray(LOW_LEFT, float)
    true_distance = scene.min_distance(q, 0.5)
    true_pairs = scene.collisions(q, 0.2)
    real = scene.checker
    scene.checker = _FailingChecker(real, lambda x: np.array_equal(x, q))
    try:
        distance = scene.min_distance(q, 0.5)
        pairs = scene.collisions(q, 0.2)
    finally:
        scene.checker = real
    bound = NUDGE_LEVER_M * float(np.sum(np.abs(CLEARANCE_NUDGES_RAD[0])))
    assert distance <= true_distance + 1e-9 and true_distance - distance < 10 * bound + 1e-7
    assert [p[:2] for p in pairs] == [p[:2] for p in true_pairs]
    assert all(d <= t + 1e-9 for (_, _, d), (_, _, t) in zip(pairs, true_pairs))


def test_a_configuration_no_nudge_can_measure_fails_with_a_coded_error(kitchen):
    _, _, scene = kitchen
    real = scene.checker
    failing = _FailingChecker(real, lambda x: True)
    scene.checker = failing
    try:
        with pytest.raises(PlanningError) as raised:
            scene.min_distance(np.asarray(LOW_LEFT, float), 0.5)
    finally:
        scene.checker = real
    assert raised.value.code == "E602" and "distance query fails" in raised.value.message
    assert len(failing.asked) == 1 + len(CLEARANCE_NUDGES_RAD)


def test_another_runtime_error_of_the_query_still_surfaces(kitchen):
    _, _, scene = kitchen
    real = scene.checker

    class Broken(_FailingChecker):
        def CalcRobotClearance(self, q, influence):
            raise RuntimeError("some other failure")

    scene.checker = Broken(real, lambda x: True)
    try:
        with pytest.raises(RuntimeError, match="some other failure"):
            scene.min_distance(np.asarray(LOW_LEFT, float), 0.5)
    finally:
        scene.checker = real


class _FailingQuery:
    """A scene-graph query object whose all-pairs query fails (FCL's message), and whose one-pair query fails too
    for the pairs ``fails(id_A, id_B)`` says; everything else as the real one."""

    def __init__(self, query, fails):
        self._query, self._fails = query, fails

    def ComputeSignedDistancePairwiseClosestPoints(self, within):
        raise RuntimeError(_FCL_MESSAGE)

    def ComputeSignedDistancePairClosestPoints(self, id_A, id_B):
        if self._fails(id_A, id_B):
            raise RuntimeError(_FCL_MESSAGE)
        return self._query.ComputeSignedDistancePairClosestPoints(id_A, id_B)

    def __getattr__(self, name):
        return getattr(self._query, name)


class _Port:
    def __init__(self, port, fails):
        self._port, self._fails = port, fails

    def Eval(self, context):
        return _FailingQuery(self._port.Eval(context), self._fails)


def _contacts(model, q, fails=None):
    model.set_state(np.asarray(q, float), dict(model.rest_poses))
    if fails is None:
        found = model.contacts(None, 0.1)
    else:
        real = model._query_port
        model._query_port = _Port(real, fails)
        try:
            found = model.contacts(None, 0.1)
        finally:
            model._query_port = real
    return sorted((c.moving, c.other, round(c.distance_m, 12)) for c in found)


def test_the_verifier_measures_pair_by_pair_where_the_all_pairs_query_fails(kitchen):
    _, verifier, _ = kitchen
    model = verifier.model
    expected = _contacts(model, LOW_LEFT)
    assert expected  # the arm low over the counter is near something
    assert _contacts(model, LOW_LEFT, fails=lambda a, b: False) == expected


def test_the_verifier_refuses_a_pair_it_cannot_measure_naming_both_bodies(kitchen):
    _, verifier, _ = kitchen
    model = verifier.model
    model.set_state(np.asarray(LOW_LEFT, float), dict(model.rest_poses))
    query = model._query_port.Eval(model.sg_context)
    closest = min(query.ComputeSignedDistancePairwiseClosestPoints(0.1), key=lambda p: p.distance)
    pair = {closest.id_A, closest.id_B}
    with pytest.raises(ExportError) as refusal:
        _contacts(model, LOW_LEFT, fails=lambda a, b: {a, b} == pair)
    names = [model._geometry_info(g)[1] for g in pair]
    assert refusal.value.code == "E731" and all(name in refusal.value.message for name in names)


def test_a_plan_through_a_configuration_it_cannot_measure_is_refused_at_that_primitive(kitchen, monkeypatch):
    """verify_plan: the failure is a coded refusal naming the primitive (refused_segment), not a traceback."""
    from kitchen_planner.planning.verify import verify_plan
    from kitchen_planner.verification.path import refused_segment

    layout, verifier, _ = kitchen
    plan = plan_through(("move", HIGH_LEFT), ("move", LOW_LEFT), ("move", HIGH_LEFT), ("home", HOME))
    model = verifier.model
    real = model._query_port

    class LowOnly(_Port):
        def Eval(self, context):
            query = self._port.Eval(context)
            low = np.allclose(model.plant.GetPositions(model.plant_context, model.robot), LOW_LEFT, atol=1e-3)
            return _FailingQuery(query, lambda a, b: True) if low else query

    monkeypatch.setattr(model, "_query_port", LowOnly(real, None))
    with pytest.raises(ExportError) as refusal:
        verify_plan(plan, layout, verifier=verifier)
    assert refusal.value.code == "E731" and "cannot be measured" in refusal.value.message
    assert plan.segments[refused_segment(refusal.value)].primitive == "move"
    assert refused_segment(refusal.value) in (1, 2)  # the move to LOW_LEFT or the one away from it
