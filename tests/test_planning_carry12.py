"""An upright carry round the base by way of open space (planner.RecipePlanner._raised_turn).

The cases are two carries of composed kitchens that ran out of the move's 90 s safety stop with session 12's start
code (E607): puripuri-3's miso cup to over the pot, and puripuri-6's baking tray round to the oven (CARRIES).  Their
straight joint lines tilt the held container past the upright limit or hit the oven.  Tolerance-based: the route's
checks are asserted, never its joint values.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.clearance import apply_pair_bounds
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.planner import PlannerOptions, RecipePlanner
from kitchen_planner.planning.trajectory import collision_free, densify, straight_segment
from pydrake.math import RigidTransform

pytestmark = pytest.mark.slow

FIXTURES = Path(__file__).parent / "data" / "fixtures"


@dataclass(frozen=True)
class Carry:
    """A carry the planner met: the layout at that moment, the held object, where it sits in the TCP frame as
    grasped (4x4), the carry's ends (rad), from the planner at the failing move."""

    layout: str
    held: str
    X_TO: list
    q_from: list
    q_to: list


CARRIES = {
    # puripuri-3 step 7: the miso's cup from behind the robot (joint1 -150 deg) to over the pot (-11 deg), the key
    # pose on the other wrist branch (joint4 turned 2.8 rad): trajectory optimisation ran out of the 90 s stop
    "cup to over the pot": Carry(
        "carry_round_the_base.dmd.yaml", "ingredient_5",
        [[0.0061314548974542, 0.9995941928401723, 0.02781824762713942, -0.0011188471475857761],
         [0.9999378332656129, -0.005869730697096692, -0.009480288266444816, 0.036464408811634735],
         [-0.00931315547555261, 0.027874646217448656, -0.9995680413225206, 0.03363771262975712],
         [0.0, 0.0, 0.0, 1.0]],
        [-2.626210385655273, 0.23844377476366846, -2.7925, -0.08628276803502655, -0.3866689107683795,
         1.6071527010746385],
        [-0.19328171503619096, -0.458656236734611, -1.9989155950095412, 2.744137906372829, 0.5320600823491435,
         0.610713819225052]),
    # puripuri-6 step 4: the baking tray held by its handle from behind the robot (joint1 131 deg) to over the front
    # of the oven (-116 deg): the short way crosses joint1's +-160 deg, the long way passes over the oven (0.38 m)
    "tray round to the oven": Carry(
        "tray_round_to_the_oven.dmd.yaml", "baking_tray",
        [[-0.880169591966521, 0.0022827727306675904, -0.47465385106006264, -0.07782318199909125],
         [-0.0014374370909837075, 0.9999710308995746, 0.007474699743233996, -0.0003468687174850713],
         [0.4746571638057277, 0.007261288473966524, -0.8801408129030266, 0.08514146736488203],
         [0.0, 0.0, 0.0, 1.0]],
        [2.281099224400249, -0.39824571697436895, -2.7925, -0.019915696646650712, 0.7751206110927825,
         0.006394578117671683],
        [-2.2580020285569615, -0.748731719036223, -1.703538932951679, 0.46099293787613566, -1.0467342642136679,
         -2.4853648244401194]),
}


@pytest.fixture(scope="module", params=sorted(CARRIES))
def carry(request):
    return carry_setup(CARRIES[request.param])


def carry_setup(case: Carry):
    """(planner, the held object's scene at its move's bounds, held, q_from, q_to) of ``case``: the planner in the
    case's layout holding the object where it was grasped."""
    layout = load_layout(FIXTURES / case.layout)
    planner = RecipePlanner(layout, PlannerOptions())
    body = planner.base.plant.GetBodyByName("body", planner.base.plant.GetModelInstanceByName(case.held))
    X_WO = body.EvalPoseInWorld(planner.base.plant_context())
    planner._placements[case.held] = planner._placement_from(case.held,
                                                             X_WO @ RigidTransform(np.array(case.X_TO)).inverse())
    scene = planner.scene_for(case.held)
    apply_pair_bounds(scene, "move")
    return planner, scene, case.held, np.array(case.q_from), np.array(case.q_to)


def test_the_cup_carried_round_the_base_goes_by_way_of_open_space_upright_and_clear(carry):
    planner, scene, held, q0, q1 = carry
    limit = library.UPRIGHT_LIMIT_RAD
    assert scene.is_collision_free(q0) and scene.is_collision_free(q1)
    _, straight = straight_segment(q0, q1, scene.v_max, scene.a_max, planner.options.trajectory)
    assert planner.tilt_along(held, densify(straight, math.radians(1.0))) > limit  # the joint line spills it
    route = planner._raised_turn(scene, q0, q1, held, limit, "carry", None, free_end=True)
    assert route is not None
    assert_upright_route(planner, scene, held, q0, q1, route, limit)
    positions = route[1]
    top = max(scene.tcp_pose(q0).translation()[2], scene.tcp_pose(q1).translation()[2])
    assert max(scene.tcp_pose(q).translation()[2] for q in positions[::10]) > top + 0.05  # up in open space


def assert_upright_route(planner, scene, held: str, q0, q1, route, limit: float) -> None:
    """``route`` (times, positions) of a raised turn from ``q0``: timed forwards, collision-free at the dense check
    step, ``held`` within ``limit`` (rad), within the joint ranges, ending at ``q1``'s TCP pose (on the branch it
    turned on), and the same route when planned again (counts, no clock)."""
    times, positions = route
    assert np.all(np.diff(times) >= 0.0) and np.allclose(positions[0], q0)
    dense = densify(positions, math.radians(1.0))
    assert collision_free(scene.collision_checker(), dense, planner.options.trajectory.check_step_rad)
    assert planner.tilt_along(held, dense) <= limit
    assert np.all(positions >= scene.q_lower - 1e-9) and np.all(positions <= scene.q_upper + 1e-9)
    X_end, X_goal = scene.tcp_pose(positions[-1]), scene.tcp_pose(q1)
    assert np.linalg.norm(X_end.translation() - X_goal.translation()) < 0.001
    assert X_end.rotation().inverse().multiply(X_goal.rotation()).ToAngleAxis().angle() < 0.005
    again = planner._raised_turn(scene, q0, q1, held, limit, "carry", None, free_end=True)
    np.testing.assert_array_equal(again[1], positions)


def test_a_raised_turn_that_must_end_at_the_given_configuration_keeps_it_or_gives_none(carry):
    """Without ``free_end`` (a fine move: its end is a contact) the route ends exactly at ``q1`` or is not taken."""
    planner, scene, held, q0, q1 = carry
    route = planner._raised_turn(scene, q0, q1, held, library.UPRIGHT_LIMIT_RAD, "carry", None, free_end=False)
    assert route is None or np.array_equal(route[1][-1], q1)
