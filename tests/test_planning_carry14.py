"""A held carry whose last leg goes down near the wrist singularity (ik.cartesian_chain, planner._way_down).

The case is webstyle/dev a12-souffle-pancake's step 5 with session 14's start code: the ladle, full, from the mixing
bowl to over the frying pan (E602).  Raised over the kitchen and turned round on joint1 it reaches the pose above
the pan, but the straight joint line down onto the key pose swings joints 4 and 6 against each other (joint5 near
0) and tilts the cup past its limit (23 deg and more), at every height the raised turn tries.  The TCP's straight
line down, solved step by step on the arm's branch, keeps the cup level.  Tolerance-based: the route's checks are
asserted, never its joint values.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from pydrake.math import RigidTransform

from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.clearance import apply_pair_bounds
from kitchen_planner.planning.ik import CHAIN_JUMP_RAD, CHAIN_STEP_M, CHAIN_TOLERANCE_M, cartesian_chain
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.planner import PlannerOptions, RecipePlanner
from kitchen_planner.planning.trajectory import collision_free, densify

pytestmark = pytest.mark.slow

FIXTURES = Path(__file__).parent / "data" / "fixtures"

#: The ladle as grasped (its model frame in the TCP frame, 4x4) and the carry's ends (rad), from the planner at the
#: failing move.
LADLE_X_TO = [[0.9995979678864931, -0.0021115460464130333, -0.028274440232943558, 0.06775009892448897],
              [-0.0018345785716556721, -0.9999501189192831, 0.009818044345783579, 0.0006053527101625554],
              [-0.0282937611260299, -0.009762225494487825, -0.9995519806567029, 0.041108764798013724],
              [0.0, 0.0, 0.0, 1.0]]
Q_OUT_OF_THE_BOWL = [-2.210064543775154, -0.10625209973313693, -2.666869583924088, -0.36114605231041164,
                     -0.30785940297175646, 2.7797288630154964]
Q_OVER_THE_PAN = [-0.07288708467276268, -0.48484452541686773, -2.542624709992782, 1.9785859262624197,
                  -0.18016017974202997, 5.586821019262218]


@pytest.fixture(scope="module")
def ladle_carry():
    layout = load_layout(FIXTURES / "ladle_down_onto_the_pan.dmd.yaml")
    planner = RecipePlanner(layout, PlannerOptions())
    body = planner.base.plant.GetBodyByName("body", planner.base.plant.GetModelInstanceByName("ladle"))
    X_WO = body.EvalPoseInWorld(planner.base.plant_context())
    planner._placements["ladle"] = planner._placement_from("ladle", X_WO @ RigidTransform(np.array(LADLE_X_TO)).inverse())
    scene = planner.scene_for("ladle")
    apply_pair_bounds(scene, "move")
    return planner, scene, np.array(Q_OUT_OF_THE_BOWL), np.array(Q_OVER_THE_PAN)


def test_the_full_ladle_goes_down_onto_its_pour_level_and_clear(ladle_carry):
    planner, scene, q0, q1 = ladle_carry
    limit = library.UPRIGHT_LIMIT_RAD
    assert scene.is_collision_free(q0) and scene.is_collision_free(q1)
    assert not planner._straight_legs_pass(scene, [q0, q1], "ladle", limit)  # the joint line hits the kitchen
    route = planner._raised_turn(scene, q0, q1, "ladle", limit, "carry", None, free_end=True)
    assert route is not None
    times, positions = route
    assert np.all(np.diff(times) >= 0.0) and np.allclose(positions[0], q0)
    dense = densify(positions, math.radians(1.0))
    assert collision_free(scene.collision_checker(), dense, planner.options.trajectory.check_step_rad)
    assert planner.tilt_along("ladle", dense) <= limit
    assert np.all(positions >= scene.q_lower - 1e-9) and np.all(positions <= scene.q_upper + 1e-9)
    X_end, X_goal = scene.tcp_pose(positions[-1]), scene.tcp_pose(q1)  # at the key pose's TCP pose
    assert np.linalg.norm(X_end.translation() - X_goal.translation()) < 0.001
    assert X_end.rotation().inverse().multiply(X_goal.rotation()).ToAngleAxis().angle() < 0.005
    again = planner._raised_turn(scene, q0, q1, "ladle", limit, "carry", None, free_end=True)
    np.testing.assert_array_equal(again[1], positions)  # counts, no clock: the same route every time


def test_a_cartesian_chain_follows_the_tcp_line_on_one_branch(ladle_carry):
    _, scene, q0, q1 = ladle_carry
    X0 = scene.tcp_pose(q0)
    X_goal = RigidTransform(X0.rotation(), X0.translation() + np.array([0.0, 0.0, 0.08]))  # straight up 8 cm
    chain = cartesian_chain(scene, q0, X_goal, "up")
    assert chain is not None and len(chain) >= round(0.08 / CHAIN_STEP_M) + 1
    np.testing.assert_array_equal(chain[0], q0)
    assert np.max(np.abs(np.diff(chain, axis=0))) <= CHAIN_JUMP_RAD
    for q in chain:  # every configuration on the vertical line through the start, the orientation kept
        X = scene.tcp_pose(q)
        assert np.linalg.norm(X.translation()[:2] - X0.translation()[:2]) < 2 * CHAIN_TOLERANCE_M
        assert X.rotation().inverse().multiply(X0.rotation()).ToAngleAxis().angle() < 0.005
    assert np.linalg.norm(scene.tcp_pose(chain[-1]).translation() - X_goal.translation()) < 2 * CHAIN_TOLERANCE_M


def test_a_cartesian_chain_out_of_reach_gives_none(ladle_carry):
    _, scene, q0, _ = ladle_carry
    X0 = scene.tcp_pose(q0)
    far = RigidTransform(X0.rotation(), np.array([2.0, 0.0, 0.3]))  # 2 m from the base: beyond the arm
    assert cartesian_chain(scene, q0, far, "too far") is None
