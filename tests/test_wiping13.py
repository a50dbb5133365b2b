"""A pan wiped with folded kitchen paper held by the gripper (planning/wiping.py, models/sdf/paper_towel.sdf): the
oiled pan's excess oil wiped before the batter goes in; patting food dry, or a pan holding food pieces, stays a
person's with the reason; planned with Drake and verified in the composed kitchen."""

from __future__ import annotations

from dataclasses import replace

import pytest

from kitchen_planner.paths import SDF_DIR
from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.objects import DURING_COOKING, is_prerequisite
from kitchen_planner.planning.preconditions import unmet
from kitchen_planner.planning.wiping import WIPE_HEIGHT_M, WipeTask
from planning_cases import analysis, composed_kitchen_resolution, planned_and_verified


def _oiled_and_wiped(*wipe_codes):
    """フライパンを中火で熱し、油をひいて(キッチンペーパーで)余分な油を拭き取る。卵を流し入れる。"""
    return analysis("r", ["卵", "油"], [
        [["heat", "E:フライパン", "C:medium"], ["add", "A:油"], ["wipe", *wipe_codes]],
        [["pour", "F:卵"]],
    ])


def test_the_oiled_pan_is_wiped_with_the_kitchen_paper_the_recipe_names():
    kitchen, resolved, snapshots = composed_kitchen_resolution(_oiled_and_wiped("T:キッチンペーパー"))
    wipe = resolved[2]
    assert isinstance(wipe, WipeTask) and wipe.executable, wipe.reason
    assert wipe.target == "frying_pan" and wipe.tool == "paper_towel"
    assert "paper_towel" in kitchen.pieces
    assert snapshots[3].object("frying_pan").contents == ("油",)  # a film of oil stays
    assert resolved[3].executable and resolved[3].target == "frying_pan"  # the eggs still go into the pan


def test_a_wipe_naming_no_tool_uses_the_kitchen_paper():
    _, resolved, _ = composed_kitchen_resolution(_oiled_and_wiped())
    assert isinstance(resolved[2], WipeTask) and resolved[2].tool == "paper_towel", resolved[2].reason


def test_the_wipe_holds_the_pad_level_on_the_floor_and_draws_it_out_in_strokes():
    _, resolved, _ = composed_kitchen_resolution(_oiled_and_wiped("T:キッチンペーパー"))
    primitives = library.task_motion(resolved[2], None).primitives
    assert [p.grasp_object for p in primitives if p.name == "grab"] == ["paper_towel"]
    wipe = next(p for p in primitives if p.name == "wipe")
    on_floor = [k for k in wipe.key_poses if k.frame == "centre" and k.offset_m[2] == pytest.approx(WIPE_HEIGHT_M)]
    assert len({k.offset_m[:2] for k in on_floor}) >= 5  # the centre and four stroke ends
    assert all(k.orientation == "flat" and k.moving == "tip" for k in wipe.key_poses)
    assert primitives[-2].name == "release" and primitives[-2].grasp_object == "paper_towel"  # laid back


def test_patting_food_dry_stays_a_persons():
    recipe = analysis("r", ["えび"], [[["wipe", "F:えび", "T:キッチンペーパー"]]])
    _, resolved, _ = composed_kitchen_resolution(recipe)
    assert is_prerequisite(resolved[0]) and "えび" in resolved[0].reason


def test_a_pan_holding_food_pieces_is_not_wiped_by_the_robot():
    recipe = analysis("r", ["豚肉", "油"], [
        [["heat", "A:油", "E:フライパン", "C:medium"], ["add", "F:豚肉"], ["bake"], ["wipe", "T:キッチンペーパー"]],
    ])
    _, resolved, _ = composed_kitchen_resolution(recipe)
    wipe = resolved[-1]
    assert not wipe.executable and "holding 豚肉" in wipe.reason and wipe.reason.endswith(DURING_COOKING)


def test_the_preconditions_refuse_a_covered_pan_and_a_tool_not_made_for_wiping():
    _, resolved, snapshots = composed_kitchen_resolution(_oiled_and_wiped("T:キッチンペーパー"))
    wipe, before = resolved[2], snapshots[2]
    assert unmet(before, wipe) is None
    assert "is not made for wiping" in unmet(before, replace(wipe, tool="turner"))
    assert "needs kitchen paper" in unmet(before, replace(wipe, tool=None))
    with_pork = before._replace_object("frying_pan", contents=("油", "豚肉"))
    assert "wipes up only oil and fat" in unmet(with_pork, wipe)
    with_water = before._replace_object("frying_pan", contents=("油", "水"))
    assert "wipes up only oil and fat" in unmet(with_water, wipe)  # water is poured out, not wiped


def test_the_paper_model_is_grasped_on_a_ridge_narrower_than_the_open_fingers_above_its_pad():
    import importlib.util
    import sys

    spec = importlib.util.spec_from_file_location("generate_models", SDF_DIR.parents[1] / "tools" / "generate_models.py")
    models = importlib.util.module_from_spec(spec)
    sys.modules.setdefault(spec.name, models)  # its dataclasses look their module up
    spec.loader.exec_module(models)
    paper = models.paper_towel()
    assert set(paper.frames) == {"grasp", "tip"}
    assert 2 * models.PAPER_RIDGE_RADIUS < models.GRIPPER_OPEN_GAP
    grasp_z, tip_z = paper.frames["grasp"][1][2], paper.frames["tip"][1][2]
    pad_top = models.CLEARANCE + models.PAPER_PAD[2]
    # the closed fingers' ends (3 mm past the tcp) stay clear of the pad
    assert grasp_z - models.GRIPPER_FINGER_RADIUS + (models.GRIPPER_TCP_Z - models.GRIPPER_FINGER_Z[1]) > pad_top
    assert tip_z == pytest.approx(models.CLEARANCE)  # the pad's underside


@pytest.mark.slow
def test_the_wipe_plans_and_verifies_in_the_composed_kitchen():
    plan = planned_and_verified(_oiled_and_wiped("T:キッチンペーパー"))
    wipe = [s.primitive for s in plan.segments if s.operation == "wipe"]
    assert "wipe" in wipe and wipe.count("grab") == 1
