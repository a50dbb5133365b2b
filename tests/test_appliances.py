"""Appliances the robot loads (planning/appliances.py): the microwave, the side-handled containers that go into it,
the tasks it makes executable or refuses with the reason, and its motion."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.appliances import LOAD_GRASP_DOWN_RAD, LoadedTask, loaded_row
from kitchen_planner.planning.kitchen import TABLE_HALF_M, compose_kitchen
from kitchen_planner.planning.layout import footprint_circles_at, package_xml_path
from kitchen_planner.planning.objects import ObjectDatabase, resolve_recipe
from planning_cases import analysis

SIDE_GRASPED = ("heatproof_dish", "mug", "ramekin")


def _resolved(recipe, seed: int = 0):
    kitchen = compose_kitchen(recipe, seed=seed, validate=False)
    resolved, _ = resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)
    return kitchen, resolved


def _frames(model: str):
    from pydrake.planning import RobotDiagramBuilder

    builder = RobotDiagramBuilder(time_step=0.0)
    builder.parser().package_map().AddPackageXml(str(package_xml_path()))
    (instance,) = builder.parser().AddModels(url=f"package://kitchen_planner/{model}.sdf")
    plant = builder.plant()
    return plant, instance


@pytest.mark.parametrize("model", SIDE_GRASPED)
def test_a_side_handled_container_is_grasped_from_the_side_on_its_handle(model):
    """The grasp approaches towards the container's centre (+x) at the side grasp's angle below horizontal, the
    fingers closing across the handle (body y); the tcp is on the handle's fin, outside the wall, below the rim."""
    plant, instance = _frames(model)
    grasp = plant.GetFrameByName("grasp", instance).GetFixedPoseInBodyFrame()
    R = grasp.rotation().matrix()
    np.testing.assert_allclose(R[:, 2], [math.cos(LOAD_GRASP_DOWN_RAD), 0.0, -math.sin(LOAD_GRASP_DOWN_RAD)],
                               atol=1e-6)
    np.testing.assert_allclose(R[:, 1], [0.0, 1.0, 0.0], atol=1e-6)
    p = grasp.translation()
    rim = plant.GetFrameByName("rim", instance).GetFixedPoseInBodyFrame().translation()
    spout = plant.GetFrameByName("spout", instance).GetFixedPoseInBodyFrame().translation()
    assert p[0] < -spout[0] and 0.03 < p[2] < rim[2], (model, p)  # outside the wall (-x), on the handle, not at the rim


def test_the_microwave_load_frame_holds_a_side_grasp_over_its_turntable():
    """load_grasp has a side grasp's axes over the turntable's centre, its approach into the cavity (+x), and the
    opening is at -x, the turntable inside it."""
    plant, instance = _frames("microwave")
    load = plant.GetFrameByName("load_grasp", instance).GetFixedPoseInBodyFrame()
    centre = plant.GetFrameByName("centre", instance).GetFixedPoseInBodyFrame()
    opening = plant.GetFrameByName("opening", instance).GetFixedPoseInBodyFrame()
    np.testing.assert_allclose(load.translation(), centre.translation(), atol=1e-9)
    dish_plant, dish = _frames("heatproof_dish")
    dish_grasp = dish_plant.GetFrameByName("grasp", dish).GetFixedPoseInBodyFrame().rotation().matrix()
    np.testing.assert_allclose(load.rotation().matrix(), dish_grasp, atol=1e-9)  # the dish stands as on the table
    assert opening.translation()[0] < centre.translation()[0] - 0.1
    np.testing.assert_allclose(opening.rotation().matrix()[:, 2], [1.0, 0.0, 0.0], atol=1e-9)


def test_a_microwave_task_on_food_in_a_heatproof_dish_loads_it():
    recipe = analysis("r", ["鶏肉"], [[["add", "F:鶏肉", "U:耐熱容器"]], [["microwave", "E:電子レンジ", "S:3分"]]])
    kitchen, resolved = _resolved(recipe)
    assert {"heatproof_dish", "microwave"} <= set(kitchen.pieces)
    task = resolved[1]
    assert isinstance(task, LoadedTask) and task.executable
    assert (task.target, task.appliance, task.heat, task.duration_s) == ("heatproof_dish", "microwave", "600W", 180.0)
    assert task.foods == ("鶏肉",)


def test_the_power_the_recipe_gives_is_the_microwaves_setting():
    recipe = analysis("r", ["鶏肉"], [[["add", "F:鶏肉", "U:耐熱容器"]],
                                      [["heat", "E:電子レンジ", "S:500W", "S:2分"]]])
    _, resolved = _resolved(recipe)
    assert isinstance(resolved[1], LoadedTask) and resolved[1].heat == "500W" and resolved[1].duration_s == 120.0


def test_a_bowl_held_from_above_does_not_go_into_the_microwave():
    """A mixing bowl's top grasp puts the wrist over its rim: refused with the reason, never loaded."""
    recipe = analysis("r", ["卵", "牛乳"], [[["add", "F:卵", "A:牛乳", "U:ボウル"], ["mix", "T:泡立て器"]],
                                            [["microwave", "E:電子レンジ", "S:1分"]]])
    _, resolved = _resolved(recipe)
    task = resolved[-1]
    assert not task.executable and "cannot go into microwave" in task.reason and "mixing_bowl" in task.reason


def test_raw_food_in_its_ingredient_container_stays_a_persons_task_before_starting():
    recipe = analysis("r", ["じゃがいも"], [[["microwave", "F:じゃがいも", "E:電子レンジ", "S:3分"]],
                                         [["add", "F:じゃがいも", "E:鍋"]]])
    _, resolved = _resolved(recipe)
    assert not isinstance(resolved[0], LoadedTask) and "before starting" in resolved[0].reason


def test_the_fridge_is_not_loaded():
    """Only the appliances loaded_appliances.tsv names are loaded (the microwave, the oven: tests/test_oven11.py);
    the fridge stays a person's."""
    assert loaded_row("電子レンジ") is not None and loaded_row("オーブン") is not None
    assert loaded_row("冷蔵庫") is None
    recipe = analysis("r", ["卵"], [[["add", "F:卵", "U:耐熱容器"]], [["rest", "E:冷蔵庫", "S:30分"]]])
    _, resolved = _resolved(recipe)
    assert not resolved[1].executable and "closed appliance the robot does not load" in resolved[1].reason


def test_the_microwave_stands_on_the_table_with_room_in_front_of_its_opening():
    recipe = analysis("r", ["鶏肉"], [[["add", "F:鶏肉", "U:耐熱容器"]], [["microwave", "E:電子レンジ", "S:3分"]]])
    for seed in (0, 1):
        kitchen = compose_kitchen(recipe, seed=seed, validate=False)
        microwave = kitchen.layout.object("microwave")
        assert microwave.role == "appliance"
        for cx, cy, r in footprint_circles_at("microwave", microwave.pose):
            assert max(abs(cx), abs(cy)) + r <= TABLE_HALF_M
        x, y, _, yaw = microwave.pose
        facing = abs(math.remainder(yaw - math.atan2(y, x), 2 * math.pi))  # the opening turned aside, not at the base
        assert facing == pytest.approx(math.radians(60.0), abs=1e-3)  # the layout keeps 0.01 deg


def test_the_loading_motion_puts_the_container_in_runs_the_appliance_and_takes_it_out():
    recipe = analysis("r", ["鶏肉"], [[["add", "F:鶏肉", "U:耐熱容器"]], [["microwave", "E:電子レンジ", "S:3分"]]])
    from kitchen_planner.planning.planner import _FrameQuery
    from kitchen_planner.planning.scene import build_scene

    kitchen, resolved = _resolved(recipe)
    motion = library.task_motion(resolved[1], _FrameQuery(build_scene(kitchen.layout)))
    names = [p.name for p in motion.primitives]
    changes = [p.change for p in motion.primitives if p.name == "change"]
    assert changes == ["microwave=600W", "microwave=off"]
    wait = next(p for p in motion.primitives if p.name == "wait")
    assert wait.wait_s == 180.0
    first_release, second_grab = names.index("release"), names.index("grab", names.index("release"))
    assert names.index("change") > first_release and second_grab > names.index("wait")  # it runs closed, empty-handed
    placed_in = motion.primitives[first_release - 1]
    assert placed_in.name == "place" and placed_in.key_poses[0].reference == "microwave"
    assert placed_in.key_poses[0].frame == "load_grasp"
    put_back = motion.primitives[-3]
    assert put_back.name == "place" and put_back.key_poses[0].reference == "heatproof_dish"  # where it stood
    carries = [p for p in motion.primitives if p.name in ("move", "lift") and p.held == "heatproof_dish"]
    assert len(carries) >= 6 and all(p.keep_upright for p in carries)  # full the whole way, back to the table too


@pytest.mark.slow
def test_a_microwave_task_plans_and_verifies(tmp_path):
    """The whole loading task planned in a composed kitchen and checked by the independent verifier at 10 mm."""
    from kitchen_planner.planning.planner import PlannerOptions, plan_recipe_with_stats
    from kitchen_planner.planning.verify import verify_plan

    recipe = analysis("r", ["鶏肉"], [[["add", "F:鶏肉", "U:耐熱容器"]], [["microwave", "E:電子レンジ", "S:3分"]]])
    kitchen = compose_kitchen(recipe)
    # the count budgets only: the wall-clock safety stops (E607) depend on the machine's load, not on the motion
    plan, stats = plan_recipe_with_stats(recipe, kitchen.layout, PlannerOptions(move_budget_s=None, task_budget_s=None))
    assert [s.status for s in stats.statuses] == ["planned", "planned"]
    assert any(seg.change == "microwave=600W" for seg in plan.segments)
    verify_plan(plan, kitchen.layout)


def test_a_crowded_kitchen_places_the_microwave_first_with_the_heaters():
    """Past six ingredient containers (prep cups on trays) the microwave is placed among the first pieces."""
    names = [f"材料{k}" for k in range(8)]
    recipe = analysis("crowded", names, [[["add", f"F:{name}", "U:耐熱容器"]] for name in names]
                      + [[["microwave", "E:電子レンジ", "S:2分"]]])
    kitchen = compose_kitchen(recipe, validate=False)
    assert "microwave" in kitchen.pieces and not kitchen.left_out
    assert any(o.model_name == "prep_cup" for o in kitchen.layout.objects)


def test_a_microwave_whose_inside_the_arm_cannot_reach_is_refused_before_planning_naming_it():
    """validate_layout checks the poses of the loading motion in and in front of the appliance (the container on
    the turntable, at the opening), not only the outside: the composed kitchen passes, the same microwave turned
    round (its opening away from the robot) is refused with a coded error naming it and the pose."""
    from kitchen_planner.errors import SceneError
    from kitchen_planner.planning.scene import build_scene, reach_targets, validate_layout

    recipe = analysis("r", ["鶏肉"], [[["add", "F:鶏肉", "U:耐熱容器"]], [["microwave", "E:電子レンジ", "S:3分"]]])
    kitchen = compose_kitchen(recipe)  # validated, the loading poses among the targets
    layout = kitchen.layout
    loading = [t.what for t in reach_targets(layout, build_scene(layout)) if t.name == "microwave" and t.exact]
    assert any("on the turntable" in what for what in loading) and any("in front of" in what for what in loading)
    x, y, z, yaw = layout.object("microwave").pose
    turned = layout.with_poses({"microwave": (x, y, z, yaw + math.pi)})
    with pytest.raises(SceneError, match=r"E51[14].*'microwave'.*loading pose"):
        validate_layout(turned)
