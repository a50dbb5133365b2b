"""Food moved within the container it is in (広げる, 寄せる: transfer_senses.tsv ``within``): worked where it is
with the turner's strokes from the centre outwards (planning/within.py), refused with the reason where no tool
works (the flat plate) or the food is a body (a batter on the hot plate); planned and verified in the composed
kitchen."""

from __future__ import annotations

import math

import pytest

from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.objects import is_prerequisite
from kitchen_planner.planning.within import STROKE_COUNT, WithinTask
from planning_cases import analysis, composed_kitchen_resolution, planned_and_verified
from test_resolver11 import with_verb


def _pushed_aside():
    """フライパンでキャベツを炒め、端に寄せる (the 寄せる a transfer naming no destination)."""
    recipe = analysis("r", ["キャベツ", "油"], [[["add", "A:油", "F:キャベツ", "E:フライパン"], ["stir_fry"],
                                              ["transfer", "F:キャベツ"]]])
    return with_verb(recipe, 1, 2, "寄せる")


def test_food_pushed_aside_in_the_pan_is_worked_there_by_the_turner_and_stays_in_it():
    _, resolved, snapshots = composed_kitchen_resolution(_pushed_aside())
    push = resolved[-1]
    assert isinstance(push, WithinTask) and push.executable, push.reason
    assert push.target == "frying_pan" and push.sources == () and push.tool == "turner"
    assert push.heater is not None
    assert set(snapshots[-1].object("frying_pan").contents) == {"キャベツ", "油"}
    assert [o.name for o in snapshots[-1].objects if "キャベツ" in o.contents] == ["frying_pan"]  # served nowhere


def test_the_strokes_run_from_the_centre_out_to_the_mixing_circle_and_lift_back():
    _, resolved, _ = composed_kitchen_resolution(_pushed_aside())
    primitives = library.task_motion(resolved[-1], None).primitives
    assert [p.grasp_object for p in primitives if p.name == "grab"] == ["turner"]
    work = next(p for p in primitives if p.name == "mix")
    outs = [k for k in work.key_poses if k.label.endswith(" out")]
    downs = [k for k in work.key_poses if k.label.endswith(" down")]
    assert len(outs) == len(downs) == STROKE_COUNT
    radius = library.mix_circle_radius_m(None, "frying_pan", True)
    directions = set()
    for out, down in zip(outs, downs):
        assert math.hypot(*out.offset_m[:2]) == pytest.approx(radius) and down.offset_m[:2] == (0.0, 0.0)
        assert out.offset_m[2] == pytest.approx(down.offset_m[2])  # drawn along the floor, not lifted
        directions.add(round(math.atan2(out.offset_m[1], out.offset_m[0]), 3))
        lift = work.key_poses[work.key_poses.index(out) + 1]
        assert lift.offset_m[2] == pytest.approx(out.offset_m[2] + library.PRESS_RISE_M)
    assert len(directions) == STROKE_COUNT


def test_food_moved_within_the_flat_plate_is_refused_with_the_reason():
    recipe = analysis("r", ["キャベツ"], [[["add", "F:キャベツ", "U:皿"], ["transfer", "F:キャベツ", "U:皿"]]])
    _, resolved, _ = composed_kitchen_resolution(with_verb(recipe, 1, 1, "広げる"))
    spread = resolved[-1]
    assert not spread.executable and not is_prerequisite(spread)
    assert "within plate" in spread.reason and "flat" in spread.reason


def test_a_batter_spread_on_the_hot_plate_is_a_food_body_and_is_refused():
    """「生地を流し入れ、丸く広げる」: the batter is a pancake body (food_bodies.tsv) the strokes would cut through."""
    recipe = analysis("r", ["お好み焼き粉", "水"], [
        [["add", "F:お好み焼き粉", "A:水", "U:ボウル"], ["mix"]],
        [["pour", "F:@1", "E:ホットプレート", "C:heated"], ["transfer", "F:@1"]],
    ])
    _, resolved, _ = composed_kitchen_resolution(with_verb(recipe, 2, 1, "広げる"))
    pour, spread = resolved[-2:]
    assert pour.executable, pour.reason
    assert not spread.executable and "food body" in spread.reason and "pancake" in spread.reason


def test_a_push_within_the_pan_plans_and_verifies_in_the_composed_kitchen():
    recipe = _pushed_aside()
    plan = planned_and_verified(recipe)
    push = [s.primitive for s in plan.segments if s.operation == "transfer"]
    assert "mix" in push and "grab" in push


def test_food_stacked_within_its_container_is_not_stroked_and_is_refused():
    """重ねる (transfer_senses.tsv within) is not in strokes.tsv: no motion of the library stacks food."""
    recipe = analysis("r", ["キャベツ", "油"], [[["add", "A:油", "F:キャベツ", "E:フライパン"], ["stir_fry"],
                                              ["transfer", "F:キャベツ"]]])
    _, resolved, _ = composed_kitchen_resolution(with_verb(recipe, 1, 2, "重ねる"))
    stack = resolved[-1]
    assert not stack.executable and "within frying_pan" in stack.reason and "strokes.tsv" in stack.reason
