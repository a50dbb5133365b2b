"""The oven as an appliance the robot loads (planning/appliances.py, models/sdf/oven.sdf), the baking tray that goes
in, and sheets (アルミ箔, クッキングシート) as the lining of the tray (planning/sheets.py, vocab/planning/sheets.tsv)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.appliances import LoadedTask, loaded_row
from kitchen_planner.planning.kitchen import TABLE_HALF_M, compose_kitchen
from kitchen_planner.planning.layout import footprint_circles_at, package_xml_path
from kitchen_planner.planning.objects import ObjectDatabase, is_prerequisite, resolve_recipe
from kitchen_planner.planning.sheets import SheetLaid, sheet_row
from planning_cases import analysis

#: 「天板にクッキングシートを敷く。食パンを並べる。オーブンを200度に予熱する。オーブンで10分焼く。」 as tasks.
TOAST = analysis("toast", ["食パン"], [
    [["transfer", "U:天板", "U:クッキングシート"]],
    [["transfer", "F:食パン"]],
    [["heat", "E:オーブン", "C:preheat", "S:200度"]],
    [["bake", "E:オーブン", "S:10分"]],
])


def _resolved(recipe, seed: int = 0):
    kitchen = compose_kitchen(recipe, seed=seed, validate=False)
    resolved, _ = resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)
    return kitchen, resolved


def _model(model: str):
    from pydrake.planning import RobotDiagramBuilder

    builder = RobotDiagramBuilder(time_step=0.0)
    builder.parser().package_map().AddPackageXml(str(package_xml_path()))
    (instance,) = builder.parser().AddModels(url=f"package://kitchen_planner/{model}.sdf")
    return builder.plant(), instance


def _pose(plant, instance, frame: str):
    return plant.GetFrameByName(frame, instance).GetFixedPoseInBodyFrame()


def test_the_oven_model_loads_with_a_rack_inside_its_opening_and_a_side_grasp_over_it():
    """oven.sdf loads in Drake; its load_grasp has the tray's side-grasp axes over the rack's centre (the tray stands
    as on the table), the opening is at -x with z into the cavity, and the ceiling is high enough above the rack for
    the gripper (the microwave's 0.27 m)."""
    plant, oven = _model("oven")
    load, centre, opening, rim = (_pose(plant, oven, f) for f in ("load_grasp", "centre", "opening", "rim"))
    np.testing.assert_allclose(load.translation(), centre.translation(), atol=1e-9)
    tray_plant, tray = _model("baking_tray")
    np.testing.assert_allclose(load.rotation().matrix(), _pose(tray_plant, tray, "grasp").rotation().matrix(),
                               atol=1e-9)
    np.testing.assert_allclose(opening.rotation().matrix()[:, 2], [1.0, 0.0, 0.0], atol=1e-9)
    assert opening.translation()[0] < centre.translation()[0] - 0.1
    assert rim.translation()[2] - centre.translation()[2] > 0.25


def test_the_tray_on_the_rack_fits_inside_the_oven_with_its_handle_inside_the_opening():
    """The tray's collision shapes, standing on the rack's centre, lie inside the cavity (behind the opening's plane,
    in front of the back wall, between the side walls), its grasp 0.02 m or more inside the opening."""
    from kitchen_planner.planning.layout import FOOTPRINTS

    plant, oven = _model("oven")
    centre = _pose(plant, oven, "centre").translation()
    opening_x = _pose(plant, oven, "opening").translation()[0]
    tray_plant, tray = _model("baking_tray")
    grasp = _pose(tray_plant, tray, "grasp").translation()
    assert grasp[0] + centre[0] > opening_x + 0.02
    # the tray's footprint circles (which enclose its shapes: test_models) inside the cavity's walls
    wall, width, depth = 0.02, 0.30, 0.30
    for cx, cy, r in FOOTPRINTS["baking_tray"]:
        x, y = cx + centre[0], cy
        if abs(cy) < 1e-9 and cx < -0.1:  # the handle tab: inside the opening's plane
            assert x - r > opening_x
            continue
        assert x + r < depth / 2 - wall and abs(y) + r < width / 2 - wall


def test_the_oven_and_the_toaster_are_loaded_with_the_tray_or_a_side_handled_dish():
    for word in ("オーブン", "トースター"):
        row = loaded_row(word)
        assert row is not None and row["model"] == "oven" and row["holds"] == "yes"
        assert {"bake", "heat"} <= set(row["operations"].split("|"))
        assert "baking_tray" in row["containers"].split("|") and "mixing_bowl" not in row["containers"].split("|")
    assert "baking_tray" not in loaded_row("電子レンジ")["containers"].split("|")  # a metal tray: not the microwave


def test_the_composed_oven_stands_on_the_table_turned_aside_and_its_loading_poses_are_reached():
    """The oven is placed on the square table, its opening turned 45 deg from the base, and validate_layout (IK and
    collision of every loading pose with the gripper, scene.reach_targets) passes for it."""
    from kitchen_planner.planning.scene import build_scene, reach_targets

    kitchen = compose_kitchen(TOAST)  # validated: raises E511/E514/E515 when a loading pose is not reached
    oven = kitchen.layout.object("oven")
    assert oven.role == "appliance" and "baking_tray" in kitchen.pieces
    for cx, cy, r in footprint_circles_at("oven", oven.pose):
        assert max(abs(cx), abs(cy)) + r <= TABLE_HALF_M
    x, y, _, yaw = oven.pose
    assert abs(math.remainder(yaw - math.atan2(y, x), 2 * math.pi)) == pytest.approx(math.radians(45.0), abs=1e-3)
    loading = [t.what for t in reach_targets(kitchen.layout, build_scene(kitchen.layout))
               if t.name == "oven" and t.exact]
    assert any("on the turntable" in what for what in loading) and any("in front of" in what for what in loading)


def test_a_preheat_sets_the_oven_and_the_bake_loads_the_tray_at_that_temperature():
    kitchen, (laid, put, preheat, bake) = _resolved(TOAST)
    assert isinstance(laid, SheetLaid) and is_prerequisite(laid) and laid.lined == "baking_tray"
    assert put.executable and put.target == "baking_tray" and put.foods == ("食パン",)  # onto the sheet: the tray
    assert preheat.executable and not isinstance(preheat, LoadedTask)
    assert (preheat.heater, preheat.heat, preheat.duration_s, preheat.target) == ("oven", "200C", 0.0, None)
    assert isinstance(bake, LoadedTask) and bake.executable
    assert (bake.target, bake.appliance, bake.heat, bake.duration_s) == ("baking_tray", "oven", "200C", 600.0)
    assert bake.set_before and bake.holds and bake.foods == ("食パン",)


def test_the_bake_primitive_sequence_carries_the_tray_in_waits_and_carries_it_out():
    """A bake in the preheated oven: the tray picked by its handle, carried upright into the oven onto the rack, let
    go; the oven is at 200C already (no change), the robot waits the task's 10 min empty-handed; the tray picked
    again, slid out and set down where it stood; the oven stays on (no change to off)."""
    from kitchen_planner.planning.planner import _FrameQuery
    from kitchen_planner.planning.scene import build_scene

    kitchen, resolved = _resolved(TOAST)
    frames = _FrameQuery(build_scene(kitchen.layout))
    assert [p.change for p in library.task_motion(resolved[2], frames).primitives if p.name == "change"] == \
        ["oven=200C"]
    motion = library.task_motion(resolved[3], frames)
    names = [p.name for p in motion.primitives]
    assert names == ["move", "approach", "grab", "lift", "move", "move", "move", "place", "release", "leave", "wait",
                     "move", "approach", "grab", "lift", "move", "move", "move", "place", "release", "leave"], names
    assert next(p for p in motion.primitives if p.name == "wait").wait_s == 600.0
    placed = motion.primitives[names.index("place")]
    assert placed.key_poses[0].reference == "oven" and placed.key_poses[0].frame == "load_grasp"
    assert motion.primitives[-3].key_poses[0].reference == "baking_tray"  # back where it stood
    carries = [p for p in motion.primitives if p.name in ("move", "lift") and p.held == "baking_tray"]
    assert len(carries) >= 6 and all(p.keep_upright for p in carries)


def test_a_bake_naming_another_temperature_sets_it_and_an_oven_not_preheated_is_set_by_the_bake():
    recipe = analysis("r", ["食パン"], [[["transfer", "F:食パン", "U:天板"]], [["bake", "E:オーブン", "S:180℃", "S:5分"]],
                                        [["bake", "E:トースター", "S:3分"]]])
    _, (_, first, second) = _resolved(recipe)
    assert isinstance(first, LoadedTask) and first.heat == "180C" and not first.set_before
    assert isinstance(second, LoadedTask) and second.heat == "180C" and second.set_before  # it holds its setting


def test_a_container_that_does_not_go_into_the_oven_is_refused_with_the_reason():
    """A mixing bowl (top grasp: the wrist 0.17 m over its rim) is refused by the loading precondition
    (appliances.loading_unmet), naming the bowl and what goes in; nothing is baked on other cookware instead."""
    recipe = analysis("r", ["卵", "砂糖"], [[["add", "F:卵", "A:砂糖", "U:ボウル"], ["mix", "T:泡立て器"]],
                                           [["bake", "E:オーブン", "S:15分"]]])
    _, resolved = _resolved(recipe)
    bake = resolved[-1]
    assert not bake.executable and "mixing_bowl" in bake.reason and "cannot go into oven" in bake.reason
    assert "baking_tray" in bake.reason


def test_loading_unmet_refuses_an_empty_tray_and_admits_it_with_food_on_it():
    from kitchen_planner.planning.appliances import loading_unmet

    kitchen = compose_kitchen(TOAST, validate=False)
    database = ObjectDatabase.from_layout(kitchen.layout, TOAST)
    empty = LoadedTask(4, 0, "bake", target="baking_tray", heater="oven", heat="200C", appliance="oven")
    assert "holds no food" in loading_unmet(database, empty)
    filled = database.move_contents(("ingredient_1",), "baking_tray", ("食パン",), "transfer")
    assert loading_unmet(filled, empty) is None


def test_a_sheet_word_resolves_to_the_tray_it_lines_and_oil_and_food_go_onto_it():
    """「アルミ箔を広げてサラダ油を引き、(生地を)おく」: laying the foil is a person's task before starting; the oil that
    names no container goes onto the lined tray (not into the pot in use), and the transfer naming no destination
    puts the pot's mixture on the foil (not onto the plate); the bake 「アルミ箔を被せてさらに焼く」 naming no oven
    bakes on in it."""
    assert sheet_row("アルミ箔")["lines"] == "baking_tray" and sheet_row("ラップ") is None
    recipe = analysis("r", ["ひき肉", "サラダ油"], [
        [["add", "F:ひき肉", "E:鍋"], ["mix"]],
        [["transfer", "U:アルミ箔"], ["add", "A:サラダ油"], ["transfer"], ["heat", "E:オーブン", "C:preheat", "S:200度"]],
        [["bake", "E:オーブン", "S:7分"], ["bake", "U:アルミ箔", "S:7分"]],
    ])
    kitchen, resolved = _resolved(recipe)
    laid, oil, put, _, bake, again = resolved[2:]
    assert isinstance(laid, SheetLaid) and laid.lined == "baking_tray"
    assert oil.executable and oil.target == "baking_tray" and oil.foods == ("サラダ油",)
    assert put.executable and put.sources == ("pot",) and put.target == "baking_tray"
    assert isinstance(bake, LoadedTask) and bake.target == "baking_tray" and bake.heat == "200C"
    assert isinstance(again, LoadedTask) and again.target == "baking_tray" and again.set_before


def test_a_sheet_with_no_tray_in_the_kitchen_is_refused():
    """Given a layout without the tray, laying the sheet in it (「天板にクッキングシートを敷く」) is refused naming the
    tray; a sheet laid with no container named is refused naming the model it lines."""
    from dataclasses import replace

    kitchen = compose_kitchen(TOAST, validate=False)
    layout = replace(kitchen.layout, objects=tuple(o for o in kitchen.layout.objects if o.name != "baking_tray"))
    resolved, _ = resolve_recipe(ObjectDatabase.from_layout(layout, TOAST), TOAST)
    assert not resolved[0].executable and not is_prerequisite(resolved[0])
    assert "laid in 天板, and the kitchen has none" in resolved[0].reason
    alone = analysis("r", ["食パン"], [[["transfer", "U:アルミ箔"]], [["transfer", "F:食パン"]]])
    resolved, _ = resolve_recipe(ObjectDatabase.from_layout(layout, alone), alone)
    assert not resolved[0].executable and "lines baking_tray" in resolved[0].reason


@pytest.mark.slow
def test_a_bake_in_the_oven_plans_and_verifies():
    """The toast: the bread onto the lined tray, the oven preheated, the tray into the oven and out, planned in a
    composed kitchen and checked by the independent verifier at 10 mm.  Kitchen seed 1 (the tray behind on the
    right, the oven in front on the right): with seed 0 (the tray in front) the carry back from the oven to the
    tray's place found no upright path (E602), a limit of the planner's search this test does not hide."""
    from kitchen_planner.planning.planner import PlannerOptions, plan_recipe_with_stats
    from kitchen_planner.planning.verify import verify_plan

    kitchen = compose_kitchen(TOAST, seed=1)
    plan, stats = plan_recipe_with_stats(TOAST, kitchen.layout, PlannerOptions(move_budget_s=None, task_budget_s=None))
    assert [s.status for s in stats.statuses] == ["prerequisite", "planned", "planned", "planned"]
    assert [seg.change for seg in plan.segments if getattr(seg, "change", None)] == ["oven=200C"]  # preheated once
    report = verify_plan(plan, kitchen.layout)
    assert report.min_margin_clearance_m >= 0.01


def test_a_sheet_laid_over_food_is_a_cover_with_no_model_and_brings_no_tray_into_the_kitchen():
    """「アルミ箔をかぶせる」 on food in a mug: a cover with something the kitchen has no model for (a person's task during
    cooking), not a lid on the tray the sheet would line; the sheet word alone puts no tray on the table."""
    recipe = analysis("r", ["卵", "牛乳"], [[["pour", "F:卵", "A:牛乳", "U:マグカップ"]], [["cover", "U:アルミ箔"]]])
    kitchen, resolved = _resolved(recipe)
    assert "baking_tray" not in kitchen.pieces
    cover = resolved[1]
    assert not cover.executable and "no model for" in cover.reason and "mug" in cover.reason


def test_a_bake_naming_no_oven_is_in_the_oven_only_for_what_was_baked_in_it_last():
    """After the oven is preheated, a bake naming no heater of a dish that was never in the oven is not put into it
    (the dish is on no heater: refused as before), while the tray baked just before bakes on in it."""
    recipe = analysis("r", ["食パン", "チーズ"], [
        [["heat", "E:オーブン", "C:preheat", "S:200度"]],
        [["transfer", "F:食パン", "U:天板"], ["bake", "E:オーブン", "S:5分"]],
        [["add", "F:チーズ", "U:耐熱容器"], ["bake", "S:3分"]],
        [["bake", "U:天板", "S:3分"]],
    ])
    _, resolved = _resolved(recipe)
    dish_bake, tray_bake = resolved[-2], resolved[-1]
    assert not isinstance(dish_bake, LoadedTask) and not dish_bake.executable
    assert isinstance(tray_bake, LoadedTask) and tray_bake.target == "baking_tray" and tray_bake.set_before


def test_a_sheet_laid_in_a_named_container_the_kitchen_lacks_is_refused_not_laid_on_the_tray():
    """「ダッチオーブンの底にアルミホイルを敷く」: the foil lines the Dutch oven (no model), not the baking tray."""
    recipe = analysis("r", ["チーズ"], [[["transfer", "E:ホーロー鍋", "U:アルミ箔"]], [["add", "F:チーズ"]]])
    kitchen, resolved = _resolved(recipe)
    assert not resolved[0].executable and not isinstance(resolved[0], SheetLaid)
    assert "ホーロー鍋" in resolved[0].reason and "baking_tray" not in kitchen.pieces


def test_a_neighbour_under_the_held_tray_in_front_of_the_oven_is_refused_before_planning_naming_the_oven():
    """The loading poses are checked with the container held (scene.ReachTarget.held, at the primitive's pair
    bounds), not with the gripper alone: a pot standing where the tray waits in front of the opening leaves the
    gripper's own pose reachable (the old check passed it, and the bake was skipped during planning, E601), but
    the held tray meets the pot, so validate_layout refuses the layout with E514 naming the oven and the pot."""
    from dataclasses import replace

    from kitchen_planner.errors import SceneError
    from kitchen_planner.planning.layout import PACKAGE_PREFIX, PlacedObject
    from kitchen_planner.planning.scene import _solve_reach, build_scene, reach_targets, validate_layout

    layout = compose_kitchen(TOAST).layout  # validated with the tray held: its loading poses are clear
    scene = build_scene(layout)
    front = next(t for t in reach_targets(layout, scene) if t.name == "oven" and "'baking_tray in front of" in t.what)
    assert front.held == "baking_tray"
    tray = scene.plant.GetBodyByName("body", scene.plant.GetModelInstanceByName("baking_tray"))
    X_WO = tray.EvalPoseInWorld(scene.plant_context())
    X_TO = scene.frame_pose("baking_tray", "grasp").inverse() @ X_WO
    x, y, _ = (front.X_WT @ X_TO).translation()  # the held tray's origin while it waits in front of the opening
    sideways = math.atan2(-y, -x) + math.pi / 2  # its handle (grasp at +x) across the way to the base: reachable
    pot = PlacedObject("pot", PACKAGE_PREFIX + "pot.sdf", "U", "鍋", (float(x), float(y), 0.0, sideways), "cookware")
    crowded = replace(layout, objects=layout.objects + (pot,))
    crowded_scene = build_scene(crowded)
    q, _ = _solve_reach(crowded_scene, front.X_WT, True, collision_free=True)
    assert q is not None  # the gripper alone reaches the pose: only the held tray finds the pot in its way
    with pytest.raises(SceneError, match=r"E514.*'oven'.*'baking_tray' held.*pot"):
        validate_layout(crowded)
