"""A held carry whose last leg goes down near the wrist singularity (ik.cartesian_chain, planner._line_leg).

The cases are two upright carries that failed with session 14's start code (E602, CARRIES): webstyle/dev
a12-souffle-pancake's full ladle from the mixing bowl to over the frying pan, and ../shared/recipes puripuri-4's cup
from beside the base to over the pot.  Raised over the kitchen and turned round on joint1 each reaches the pose above
its target, but the straight joint line down onto the key pose swings joints 4 and 6 against each other (joint5 near
0): it collides, or tilts the ladle's cup 23-43 deg and the cup 66 deg, at every height the raised turn tries.  The
TCP's straight line down, solved step by step on the arm's branch, keeps them level.  Tolerance-based: the route's
checks are asserted, never its joint values.
"""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.math import RigidTransform

from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.ik import CHAIN_JUMP_RAD, CHAIN_STEP_M, CHAIN_TOLERANCE_M, cartesian_chain
from kitchen_planner.verification.timing import check_timed_samples
from test_planning_carry12 import Carry, assert_upright_route, carry_setup

pytestmark = pytest.mark.slow

CARRIES = {
    # a12-souffle-pancake step 5: the ladle out of the mixing bowl (joint1 -127 deg) to over the frying pan (-4 deg)
    "ladle to over the pan": Carry(
        "ladle_down_onto_the_pan.dmd.yaml", "ladle",
        [[0.9995979678864931, -0.0021115460464130333, -0.028274440232943558, 0.06775009892448897],
         [-0.0018345785716556721, -0.9999501189192831, 0.009818044345783579, 0.0006053527101625554],
         [-0.0282937611260299, -0.009762225494487825, -0.9995519806567029, 0.041108764798013724],
         [0.0, 0.0, 0.0, 1.0]],
        [-2.210064543775154, -0.10625209973313693, -2.666869583924088, -0.36114605231041164, -0.30785940297175646,
         2.7797288630154964],
        [-0.07288708467276268, -0.48484452541686773, -2.542624709992782, 1.9785859262624197, -0.18016017974202997,
         5.586821019262218]),
    # puripuri-4 step 3: ingredient_2's cup beside the base (joint1 122 deg) to over the pot (-32 deg), the key pose
    # with joint4 at its limit
    "cup to over the pot": Carry(
        "cup_down_onto_the_pot.dmd.yaml", "ingredient_2",
        [[0.0018427080543396007, 0.999995450818367, 0.0023880472352186526, -0.0003943721388766097],
         [0.9995529505457642, -0.0017706194600833336, -0.02984566906579221, 0.03213668577693084],
         [-0.029841304969516366, 0.0024419765147801645, -0.9995516661325806, 0.03305473689021658],
         [0.0, 0.0, 0.0, 1.0]],
        [2.1221857829235, -0.039907320122560014, -2.553685333897035, -0.0966140811404379, -0.3284337395752454,
         -4.588671538768873],
        [-0.5511982113643159, -0.6711629209172277, -1.5512537295810547, 2.7925, 0.8486686628044804,
         2.3793336096986812]),
}


@pytest.fixture(scope="module", params=sorted(CARRIES))
def carry(request):
    return carry_setup(CARRIES[request.param])


def test_the_carry_goes_down_onto_its_pour_upright_and_clear(carry):
    planner, scene, held, q0, q1 = carry
    limit = library.UPRIGHT_LIMIT_RAD
    assert scene.is_collision_free(q0) and scene.is_collision_free(q1)
    assert not planner._straight_legs_pass(scene, [q0, q1], held, limit)  # the joint line fails
    route = planner._raised_turn(scene, q0, q1, held, limit, "carry", None, free_end=True)
    assert route is not None
    assert_upright_route(planner, scene, held, q0, q1, route, limit)
    check_timed_samples(*route, scene.v_max, scene.a_max)  # the verifier's velocity, acceleration and jerk bounds


def test_a_way_down_that_must_end_at_the_given_configuration_keeps_it_or_gives_none(carry):
    """Without ``free_end`` (a fine move) the route, chain or not, ends exactly at ``q1`` or is not taken."""
    planner, scene, held, q0, q1 = carry
    route = planner._raised_turn(scene, q0, q1, held, library.UPRIGHT_LIMIT_RAD, "carry", None, free_end=False)
    assert route is None or np.array_equal(route[1][-1], q1)


def test_a_cartesian_chain_follows_the_tcp_line_on_one_branch(carry):
    _, scene, _, q0, _ = carry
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


def test_a_cartesian_chain_out_of_reach_gives_none(carry):
    _, scene, _, q0, _ = carry
    X0 = scene.tcp_pose(q0)
    far = RigidTransform(X0.rotation(), np.array([2.0, 0.0, 0.3]))  # 2 m from the base: beyond the arm
    assert cartesian_chain(scene, q0, far, "too far") is None
