"""Preconditions against the tracked state: nonsense is refused with its reason, never executed elsewhere."""

from __future__ import annotations

from dataclasses import replace

import pytest

from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.objects import ObjectDatabase, resolve_recipe
from planning_cases import analysis


@pytest.fixture(scope="module")
def layout():
    return load_layout()


def resolve(layout, recipe):
    resolved, _ = resolve_recipe(ObjectDatabase.from_layout(layout, recipe), recipe)
    return resolved


def test_flip_without_a_hot_plate_is_refused_not_done_in_the_mixing_bowl(layout):
    no_heater = replace(layout, objects=tuple(o for o in layout.objects if o.role != "heater"))
    recipe = analysis("r", ["ホットケーキミックス", "水"], [
        [["add", "F:ホットケーキミックス", "A:水", "U:ボウル"], ["mix", "T:泡立て器"]], [["flip"]]])
    add, mix, flip = resolve(no_heater, recipe)
    assert add.executable and mix.executable and mix.target == "mixing_bowl"
    assert not flip.executable and "not on a heater" in flip.reason and flip.target is None


def test_flip_needs_a_turner(layout):
    recipe = analysis("r", ["ホットケーキミックス"], [
        [["pour", "F:ホットケーキミックス", "E:ホットプレート", "C:heated"]], [["flip", "T:お玉"]]])
    pour, flip = resolve(layout, recipe)
    assert pour.executable and pour.target == "hot_plate"
    assert not flip.executable and "ladle" in flip.reason and "not a turner" in flip.reason


def test_mixing_an_empty_plate_is_refused(layout):
    recipe = analysis("r", ["卵"], [[["mix", "U:皿", "T:泡立て器"]]])
    (mix,) = resolve(layout, recipe)
    assert not mix.executable and "plate" in mix.reason and "holds no food" in mix.reason


def test_a_plate_holding_food_is_not_a_mixing_container(layout):
    recipe = analysis("r", ["卵"], [[["add", "F:卵", "U:皿"]], [["mix", "U:皿", "T:泡立て器"]]])
    add, mix = resolve(layout, recipe)
    assert add.executable and add.target == "plate"
    assert not mix.executable and "not a container food can be mixed in" in mix.reason


def _without_mixing_bowl(layout):
    return replace(layout, objects=tuple(o for o in layout.objects if o.name != "mixing_bowl"))


def test_rice_is_not_added_into_the_eggs_container(layout):
    """The eggs beaten in the mixing bowl (put in first), the rice goes into that mixture; with no bowl to beat them
    in they are beaten in their own ingredient container, which accepts no other food: the add is refused."""
    recipe = analysis("r", ["卵", "ご飯"], [[["mix", "F:卵"]], [["add", "F:ご飯"]]])
    beat, add = resolve(layout, recipe)
    assert beat.executable and beat.target == "mixing_bowl" and beat.sources == ("ingredient_bowl_1",)
    assert add.executable and add.target == "mixing_bowl", add
    beat, add = resolve(_without_mixing_bowl(layout), recipe)
    assert beat.executable and beat.target == "ingredient_bowl_1"  # beaten in its own container
    assert not add.executable and "ingredient container of 卵 does not accept other food" in add.reason


def test_pour_needs_a_target_that_accepts_food(layout):
    recipe = analysis("r", ["牛乳", "卵"], [[["mix", "F:卵"]], [["pour", "F:牛乳"]]])
    _, pour = resolve(_without_mixing_bowl(layout), recipe)
    assert not pour.executable and "does not accept" in pour.reason


def test_stir_fry_needs_a_heated_pan(layout):
    recipe = analysis("r", ["玉ねぎ"], [[["add", "F:玉ねぎ", "U:ボウル"]], [["stir_fry", "U:ボウル"]]])
    _, stir = resolve(layout, recipe)
    assert not stir.executable and "heater" in stir.reason


def test_a_lid_is_not_put_on_a_covered_pot_nor_taken_off_an_open_one():
    from kitchen_planner.planning.objects import LiddedTask
    from kitchen_planner.planning.preconditions import unmet

    from test_objects import _stew

    _, _, (resolved, snapshots) = _stew()
    covered = snapshots[5]  # the pot covered, before the simmer
    again = LiddedTask(1, 5, "cover", target="pot", tool="pot_lid", lid_on=(("pot_lid", "pot"),))
    assert "already on pot" in unmet(covered, again)
    opened = snapshots[0]
    off = LiddedTask(1, 5, "cover", target="pot", tool="pot_lid", lid_off=(("pot_lid", "pot"),))
    assert "not covered" in unmet(opened, off)
    assert unmet(covered, off) is None


def test_cooking_needs_food_in_the_cookware_but_heating_an_empty_pan_is_fine(layout):
    """「焼く直前に…」 read as bake with nothing in the hot plate's reach: refused; 「ホットプレートを熱する」 is fine."""
    recipe = analysis("r", ["卵"], [[["heat", "E:ホットプレート", "C:medium"], ["bake", "E:ホットプレート", "S:2分"]]])
    heat, bake = resolve(layout, recipe)
    assert heat.executable
    assert not bake.executable and "holds no food to bake" in bake.reason


def test_seasonings_mixed_on_the_named_plate_are_mixed_in_their_own_container_and_food_on_a_plate_is_refused():
    """「Bは小さめの器に合わせておく」 with 器 read as the (empty, flat) plate: the seasonings named together, sharing one
    ingredient container, are mixed there, the plate left empty; food already on the plate still cannot be mixed."""
    from kitchen_planner.planning.kitchen import compose_kitchen

    recipe = analysis("r", ["醤油", "砂糖", "卵"], [[["mix", "A:醤油", "A:砂糖", "U:皿"]], [["add", "F:卵", "U:皿"]],
                                                  [["mix", "U:皿", "T:泡立て器"]]])
    layout = compose_kitchen(recipe, validate=False).layout
    resolved, snapshots = resolve_recipe(ObjectDatabase.from_layout(layout, recipe), recipe)
    mix, _, on_plate = resolved
    assert mix.executable and mix.target.startswith("ingredient") and mix.target != "plate", mix
    assert not snapshots[1].object("plate").contents
    assert not on_plate.executable and "not a container food can be mixed in" in on_plate.reason
