"""A heatproof dish out of the microwave poured into the colander the task names (ザルにあげる: draining.tsv row
``heatproof_dish``, where ``any``); 水気を切る in the dish naming no colander stays a person's; the pot is still
drained only on its heater; planned with Drake and verified in the composed kitchen."""

from __future__ import annotations

import pytest

from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.drain import DrainTask, draining_row
from kitchen_planner.planning.objects import DURING_COOKING
from planning_cases import analysis, composed_kitchen_resolution, planned_and_verified


def _microwaved(*drain_codes):
    """もやしを耐熱容器に入れ、電子レンジで2分加熱する。(ザルにあげる | 水気を切る)。"""
    return analysis("r", ["もやし"], [
        [["add", "F:もやし", "U:耐熱容器"], ["microwave", "E:電子レンジ", "S:2分"]],
        [["drain", *drain_codes]],
    ])


def test_the_dish_out_of_the_microwave_is_poured_into_the_colander_the_task_names():
    kitchen, resolved, snapshots = composed_kitchen_resolution(_microwaved("U:ザル"))
    heated, drain = resolved[-2], resolved[-1]
    assert heated.executable, heated.reason  # the robot loaded the microwave
    assert isinstance(drain, DrainTask) and drain.executable, drain.reason
    assert drain.sources == ("heatproof_dish",) and drain.target == "colander" and drain.foods == ("もやし",)
    assert drain.heater is None and drain.heat is None  # no heater to switch off under the dish
    assert "colander" in kitchen.pieces and "drain_bowl" in kitchen.pieces
    assert snapshots[-1].object("colander").contents == ("もやし",)
    assert snapshots[-1].object("heatproof_dish").contents == ()


def test_the_dish_is_carried_by_its_handle_and_tilted_over_the_colander():
    _, resolved, _ = composed_kitchen_resolution(_microwaved("U:ザル"))
    primitives = library.task_motion(resolved[-1], None).primitives
    assert [p.grasp_object for p in primitives if p.name == "grab"] == ["heatproof_dish"]
    tilt = next(k for p in primitives if p.name == "pour" for k in p.key_poses if k.orientation == "tilt")
    assert tilt.reference == "colander" and tilt.moving == "spout"
    assert not [p for p in primitives if p.name == "change"]


def test_water_pressed_out_of_the_dish_naming_no_colander_stays_a_persons():
    _, resolved, _ = composed_kitchen_resolution(_microwaved())
    drain = resolved[-1]
    assert not drain.executable and drain.reason.endswith(DURING_COOKING)
    assert "only into the colander the task names" in drain.reason


def test_the_pot_row_still_needs_its_heater_and_the_dish_row_does_not():
    assert draining_row("pot")["where"] == "heater" and draining_row("heatproof_dish")["where"] == "any"
    assert draining_row("plate") is None


@pytest.mark.slow
def test_the_dish_drain_plans_and_verifies_in_the_composed_kitchen():
    """The drain's own motion (the microwave's loading has its own tests): the dish with the food in it, carried by
    its side handle over the colander in its bowl and tilted there."""
    recipe = analysis("r", ["もやし"], [[["add", "F:もやし", "U:耐熱容器"]], [["drain", "U:ザル"]]])
    plan = planned_and_verified(recipe)
    drain = [s.primitive for s in plan.segments if s.operation == "drain"]
    assert "pour" in drain and drain.count("grab") == 1
