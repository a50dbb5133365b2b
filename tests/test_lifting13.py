"""Food lifted off a flat plate with the turner (planning/lifting.py, default_tools.tsv ``from:plate``): pieces set
aside on the plate go back into the pan on the turner's blade; a liquid, or eggs cracked and beaten in the 器, stay
refused with the reason; planned with Drake and verified in the composed kitchen."""

from __future__ import annotations

import pytest

from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.lifting import LiftedTask, is_lifted
from kitchen_planner.planning.preconditions import unmet
from planning_cases import analysis, composed_kitchen_resolution, planned_and_verified
from test_resolver11 import with_verb


def _set_aside_and_back(back_verb="戻し入れる", back_op="add"):
    """フライパンに油を熱して鶏肉を焼き、いったん取り出す。玉ねぎを炒め、鶏肉を戻し入れる。"""
    recipe = analysis("r", ["鶏肉", "玉ねぎ", "油"], [
        [["heat", "A:油", "E:フライパン", "C:medium"], ["add", "F:鶏肉"], ["bake"], ["transfer"]],
        [["add", "F:玉ねぎ"], ["stir_fry"], [back_op, "F:鶏肉"]],
    ])
    return with_verb(with_verb(recipe, 1, 3, "取り出す"), 2, 2, back_verb)


def _task(resolved, step, operation):
    return next(t for t in resolved if t.step == step and t.operation == operation)


def test_pieces_set_aside_on_the_plate_go_back_into_the_pan_on_the_turners_blade():
    _, resolved, snapshots = composed_kitchen_resolution(_set_aside_and_back())
    aside, back = _task(resolved, 1, "transfer"), resolved[-1]
    assert aside.executable and aside.target == "plate" and aside.foods == ("鶏肉",), aside
    assert isinstance(back, LiftedTask) and back.executable, back.reason
    assert back.sources == ("plate",) and back.target == "frying_pan" and back.tool == "turner"
    after = snapshots[-1]  # the state after the last task
    assert "鶏肉" in after.object("frying_pan").contents and "鶏肉" not in after.object("plate").contents


def test_a_transfer_out_of_the_plate_is_lifted_too():
    _, resolved, _ = composed_kitchen_resolution(_set_aside_and_back("並べ入れる", "transfer"))
    back = resolved[-1]
    assert is_lifted(back) and back.executable and back.tool == "turner", back.reason


def test_the_lift_is_the_turners_transfer_under_the_food_and_tilted_over_the_pan():
    _, resolved, _ = composed_kitchen_resolution(_set_aside_and_back())
    motion = library.task_motion(resolved[-1], None)
    names = [p.name for p in motion.primitives]
    assert [p.grasp_object for p in motion.primitives if p.name == "grab"] == ["turner"]
    assert "scoop" in names and "pour" in names and names.index("scoop") < names.index("pour")
    scoop = next(p for p in motion.primitives if p.name == "scoop")
    assert {k.reference for k in scoop.key_poses} == {"plate"}
    tilt = next(p for p in motion.primitives if p.name == "pour").key_poses[0]
    assert tilt.reference == "frying_pan" and tilt.orientation == "tool_tilt"


def test_eggs_cracked_and_beaten_in_the_dish_are_not_lifted_with_a_blade():
    """卵を器に割り入れて溶き、…残りの卵を加える: what the 器 holds was never put there as pieces."""
    recipe = analysis("r", ["卵", "玉ねぎ", "油"], [
        [["crack", "F:卵", "U:皿"]],
        [["heat", "A:油", "E:フライパン", "C:medium"], ["add", "F:玉ねぎ"], ["stir_fry"], ["add", "F:卵"]],
    ])
    _, resolved, _ = composed_kitchen_resolution(recipe)
    add = resolved[-1]
    assert not add.executable and "not put there as pieces" in add.reason, add


def test_only_a_liquid_on_the_plate_is_not_lifted():
    _, resolved, snapshots = composed_kitchen_resolution(_set_aside_and_back())
    back, before = resolved[-1], snapshots[-2]
    oil_only = LiftedTask(back.step, back.index, back.operation, sources=("plate",), foods=("油",),
                          target="frying_pan", tool="turner")
    plate = before.object("plate")
    before = before._replace_object("plate", contents=plate.contents + ("油",))
    assert "cannot be lifted with a blade" in unmet(before, oil_only)
    assert unmet(before, back) is None


def test_without_a_tool_made_for_moving_food_the_lift_is_refused():
    _, resolved, snapshots = composed_kitchen_resolution(_set_aside_and_back())
    back, before = resolved[-1], snapshots[-2]
    from dataclasses import replace

    assert "needs a turner" in unmet(before, replace(back, tool=None))
    as_whisk = replace(before, model_names=tuple((n, "whisk" if n == "turner" else m) for n, m in before.model_names))
    assert "cannot lift food off" in unmet(as_whisk, back)  # a whisk's wires do not go under food


@pytest.mark.slow
def test_pieces_lifted_back_off_the_plate_plan_and_verify_in_the_composed_kitchen():
    plan = planned_and_verified(_set_aside_and_back())
    back = [s.primitive for s in plan.segments if s.step == 2 and s.operation == "add"]
    assert "scoop" in back and "pour" in back
