"""Which moving bodies a task contact covers: the hand (the gripper model) and the held object, never the arm's links.

The planner's padding gave every robot body the hand's task contacts: during the ladle's scoop the arm's link3 was
allowed 3 mm (plus the allowance) from the mixing bowl it scoops from, and the verifier, for which the arm's links are
never in a task contact, refused the plan (E731 link3 9.98 mm from mixing_bowl, random layout 0 of bench_layouts.py).
"""

from __future__ import annotations

import math

import pytest
from pydrake.math import RigidTransform, RollPitchYaw

from kitchen_planner.planning.clearance import DEFAULT_CLEARANCE, PLANNER_MARGIN_M, pair_bounds
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.scene import build_scene


def _body(plant, instance: str, body: str = "body") -> int:
    return int(plant.GetBodyByName(body, plant.GetModelInstanceByName(instance)).index())


def test_the_arm_links_keep_the_margin_where_the_hand_has_a_task_contact():
    layout = load_layout()
    X_TO = RigidTransform(RollPitchYaw(math.pi, 0.0, 0.0), [0.0, 0.0, -0.022]).inverse()
    scene = build_scene(layout, held=("ladle", X_TO))
    plant = scene.plant
    scooping = pair_bounds(scene, "scoop", clearance=DEFAULT_CLEARANCE)
    bowl = _body(plant, "mixing_bowl")
    # the hand near the container it scoops from: its task contact (3 mm) plus the allowance
    assert scooping[_body(plant, "gripper"), bowl] == pytest.approx(0.003 + DEFAULT_CLEARANCE.allowance_m)
    # the held ladle in it: bound 0 plus the allowance
    assert scooping[_body(plant, "ladle"), bowl] == pytest.approx(DEFAULT_CLEARANCE.allowance_m)
    for link in ("link1", "link2", "link3", "link4", "link5", "link6"):  # the arm: the margin, as in a free move
        assert scooping[_body(plant, "vp6242", link), bowl] == pytest.approx(PLANNER_MARGIN_M), link


def test_the_fingers_round_a_grasped_bowl_are_a_contact_and_the_wrist_is_not():
    layout = load_layout()
    scene = build_scene(layout)
    plant = scene.plant
    approaching = pair_bounds(scene, "approach", grasped=frozenset({"ingredient_bowl_1"}), clearance=DEFAULT_CLEARANCE)
    bowl = _body(plant, "ingredient_bowl_1")
    assert approaching[_body(plant, "gripper"), bowl] == pytest.approx(DEFAULT_CLEARANCE.allowance_m)
    assert approaching[_body(plant, "vp6242", "link6"), bowl] == pytest.approx(PLANNER_MARGIN_M)
