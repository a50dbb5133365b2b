"""The object database: initial state from a layout and recipe, pure updates, resolution of omissions."""

from __future__ import annotations

import dataclasses

import pytest

from kitchen_planner.analysis.measures import parse_duration_s
from kitchen_planner.planning.objects import ObjectDatabase, is_prerequisite, resolve_recipe
from kitchen_planner.planning.layout import load_layout
from planning_cases import analysis, pancake_analysis


@pytest.fixture(scope="module")
def layout():
    return load_layout()


def database_for(layout, recipe_analysis):
    return ObjectDatabase.from_layout(layout, recipe_analysis)


def test_ingredients_go_into_small_bowls_in_recipe_order(layout):
    db = database_for(layout, pancake_analysis())
    bowls = [o for o in db.objects if o.role == "ingredient_bowl"]
    assert [(b.name, b.contents, b.code) for b in bowls] == [
        ("ingredient_bowl_1", ("ホットケーキミックス",), "F0"),
        ("ingredient_bowl_2", ("水",), "A0"),
    ]
    assert db.object("mixing_bowl").code == "U0"
    assert db.object("whisk").code == "T0"
    assert db.object("hot_plate").role == "heater"
    assert not any(o.held for o in db.objects)


def test_updates_return_new_databases(layout):
    db = database_for(layout, pancake_analysis())
    held = db.grab("whisk")
    assert held.object("whisk").held and held.object("whisk").grasp == "grasp"
    assert not db.object("whisk").held  # the original is unchanged
    released = held.release("whisk", (0.1, 0.2, 0.0, 0.5))
    assert released.object("whisk").pose == (0.1, 0.2, 0.0, 0.5) and not released.object("whisk").held
    with pytest.raises(dataclasses.FrozenInstanceError):
        db.current_container = "x"


def test_pancake_resolution(layout):
    resolved, snapshots = resolve_recipe(database_for(layout, pancake_analysis()), pancake_analysis())
    add, mix, pour, bake1, flip, bake2, transfer = resolved
    assert all(r.executable for r in resolved)
    assert add.target == "mixing_bowl" and set(add.sources) == {"ingredient_bowl_1", "ingredient_bowl_2"}
    assert mix.target == "mixing_bowl" and mix.tool == "whisk"  # container filled in: the current one
    assert pour.sources == ("mixing_bowl",) and pour.target == "hot_plate" and pour.tool == "ladle"
    assert pour.heat == "medium"  # 熱した: the heater is switched on before pouring
    assert bake1.heater == "hot_plate" and bake1.duration_s == pytest.approx(180.0) and bake1.heat is None
    assert flip.target == "hot_plate" and flip.tool == "turner"  # food on the heater, default turner
    assert bake2.heat == "low" and bake2.duration_s == pytest.approx(120.0)
    assert transfer.sources == ("hot_plate",) and transfer.target == "plate" and transfer.tool == "turner"
    final = snapshots[-1]
    assert set(final.object("plate").contents) == {"水", "ホットケーキミックス"}
    assert final.object("mixing_bowl").contents == () and final.object("hot_plate").heat == "low"
    assert final.object("ingredient_bowl_1").contents == ()


def test_target_without_objects_takes_unused_ingredients(layout):
    recipe = analysis("r", ["小麦粉", "砂糖", "牛乳"], [[["add", "A:砂糖", "U:ボウル"]], [["add", "U:ボウル"]]])
    resolved, _ = resolve_recipe(database_for(layout, recipe), recipe)
    assert resolved[1].executable and set(resolved[1].foods) == {"小麦粉", "牛乳"}
    assert resolved[1].target == "mixing_bowl"
    assert any("not yet used" in note for note in resolved[1].filled)


def test_objects_without_target_use_the_current_container(layout):
    recipe = analysis("r", ["小麦粉", "卵"], [[["add", "F:小麦粉", "U:ボウル"]], [["add", "F:卵"]]])
    resolved, _ = resolve_recipe(database_for(layout, recipe), recipe)
    assert resolved[1].target == "mixing_bowl" and resolved[1].foods == ("卵",)


def test_step_reference_resolves_to_the_container_of_that_step(layout):
    recipe = analysis("r", ["卵", "牛乳"], [
        [["add", "F:卵", "F:牛乳", "U:ボウル"], ["mix"]],
        [["heat", "E:ホットプレート"]],
        [["pour", "F:@1", "E:ホットプレート", "T:お玉"]],
    ])
    resolved, _ = resolve_recipe(database_for(layout, recipe), recipe)
    pour = resolved[-1]
    assert pour.executable and pour.sources == ("mixing_bowl",) and set(pour.foods) == {"卵", "牛乳"}


def test_unrealisable_cookware_and_no_motion_operations_are_not_executable(layout):
    recipe = analysis("r", ["鶏肉"], [[["cut", "F:鶏肉"]], [["bake", "E:オーブン", "S:20分"]], [["add", "F:鶏肉", "E:鍋"]]])
    resolved, snapshots = resolve_recipe(database_for(layout, recipe), recipe)
    cut, oven, pot = resolved
    assert is_prerequisite(cut) and not cut.executable and cut.reason.startswith("before starting: cut 鶏肉")
    assert snapshots[-1].prerequisites == ((1, 0, cut.reason),)
    assert not oven.executable and "オーブン" in oven.reason and "no model" in oven.reason
    assert not pot.executable and "鍋" in pot.reason and "layout has no" in pot.reason


def test_an_operation_without_motion_on_food_being_cooked_is_skipped_not_a_prerequisite(layout):
    recipe = analysis("r", ["鶏肉"], [[["add", "F:鶏肉", "U:ボウル"]], [["knead", "F:鶏肉"]]])
    resolved, _ = resolve_recipe(database_for(layout, recipe), recipe)
    assert resolved[0].executable
    assert not is_prerequisite(resolved[1]) and "no motion" in resolved[1].reason and "mixing_bowl" in resolved[1].reason


def test_a_prerequisite_step_result_is_its_ingredient_containers(layout):
    recipe = analysis("r", ["玉ねぎ", "人参"], [[["cut", "F:玉ねぎ", "F:人参"]], [["add", "F:@1", "U:ボウル"]]])
    resolved, _ = resolve_recipe(database_for(layout, recipe), recipe)
    cut, add = resolved
    assert is_prerequisite(cut) and set(cut.sources) == {"ingredient_bowl_1", "ingredient_bowl_2"}
    assert add.executable and set(add.foods) == {"玉ねぎ", "人参"} and add.target == "mixing_bowl"


def test_more_ingredients_than_bowls_share_containers_by_the_task_that_moves_them(layout):
    names = [f"材料{k}" for k in range(8)]
    recipe = analysis("r", names, [[["add", "U:ボウル", "F:材料7"]]])
    db = database_for(layout, recipe)
    assert db.missing_ingredients == ()
    bowls = {o.name: o.contents for o in db.objects if o.role == "ingredient_bowl"}
    assert bowls == {"ingredient_bowl_1": ("材料7",), "ingredient_bowl_2": tuple(names[:7])}
    resolved, _ = resolve_recipe(db, recipe)
    assert resolved[0].executable and resolved[0].sources == ("ingredient_bowl_1",)


def test_more_ingredient_groups_than_bowls(layout):
    names = [f"材料{k}" for k in range(8)]
    recipe = analysis("r", names, [[["add", "U:ボウル", f"F:{name}"]] for name in names])
    db = database_for(layout, recipe)
    assert db.missing_ingredients == ("材料6", "材料7")
    resolved, _ = resolve_recipe(db, recipe)
    assert all(r.executable for r in resolved[:6])
    assert not resolved[6].executable and "no ingredient bowl" in resolved[6].reason


def test_seasoning_missing_from_the_ingredient_list_gets_a_container_and_stir_fry_off_the_heater(layout):
    recipe = analysis("r", ["人参"], [[["add", "A:油", "U:ボウル"]], [["add", "F:人参", "U:ボウル"], ["stir_fry"]]])
    db = database_for(layout, recipe)
    assert [o.contents for o in db.objects if o.role == "ingredient_bowl"] == [("人参",), ("油",)]
    resolved, _ = resolve_recipe(db, recipe)
    oil, carrot, stir = resolved
    assert oil.executable and oil.sources == ("ingredient_bowl_2",)
    assert carrot.executable
    assert not stir.executable and "heater" in stir.reason


@pytest.mark.parametrize("text, seconds", [("3分", 180.0), ("30秒", 30.0), ("1時間", 3600.0), ("2~3分", 120.0),
                                           ("よく", None)])
def test_durations(text, seconds):
    assert parse_duration_s(text) == seconds
