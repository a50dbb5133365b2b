"""Season with the seasonings the task names: sprinkled from their containers into the food's (planning/seasoning.py)."""

from __future__ import annotations

import pytest

from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.objects import ObjectDatabase, resolve_recipe
from kitchen_planner.planning.seasoning import NAMES_NO_SEASONING, SEASONED_AS_PREPARATION
from planning_cases import analysis


class _Frames(library.FrameQuery):
    def has_frame(self, obj, frame):
        return frame != "tip" or obj in ("whisk", "ladle", "turner")

    def horizontal_distance(self, obj, a, b):
        return None


def _resolved(recipe):
    from kitchen_planner.planning.kitchen import compose_kitchen

    kitchen = compose_kitchen(recipe, validate=False)
    database = ObjectDatabase.from_layout(kitchen.layout, recipe)
    resolved, _ = resolve_recipe(database, recipe)
    return {(t.step, t.operation): t for t in resolved}


def _stew(*season_codes):
    """Onion and water boiled in the pot, then seasoned (「塩、こしょうで味を調える」)."""
    return analysis("r", ["玉ねぎ", "水", "塩", "こしょう"], [
        [["add", "F:玉ねぎ", "A:水", "E:鍋"], ["boil"]],
        [["season", *season_codes]],
    ])


def test_named_seasonings_are_shaken_from_their_containers_into_the_pot_cooking():
    tasks = _resolved(_stew("A:塩", "A:こしょう"))
    season = tasks[(2, "season")]
    assert season.executable, season.reason
    assert season.target == "pot" and set(season.foods) == {"塩", "こしょう"}
    assert season.sources and "pot" not in season.sources
    motion = library.task_motion(season, _Frames())
    grabbed = [p.grasp_object for p in motion.primitives if p.name == "grab"]
    assert grabbed == list(season.sources)  # each seasoning's own container, then put back
    for poured in (p for p in motion.primitives if p.name == "add"):
        shakes = [k for k in poured.key_poses if k.label.startswith("shake")]
        assert len(shakes) == library.SHAKE_COUNT
        assert all(k.reference == "pot" and k.frame == "rim" and k.moving == "spout" for k in shakes)


def test_a_season_naming_no_seasoning_stays_a_persons_task_with_its_reason():
    season = _resolved(_stew())[(2, "season")]
    assert not season.executable
    assert season.reason.startswith(NAMES_NO_SEASONING) and "pot" in season.reason


def test_seasoning_food_still_in_its_ingredient_container_is_its_preparation():
    recipe = analysis("r", ["鶏肉", "塩", "こしょう"], [
        [["season", "F:鶏肉", "A:塩", "A:こしょう"]],
    ])
    season = _resolved(recipe)[(1, "season")]
    assert not season.executable and season.reason.startswith("before starting: season")


def test_seasoning_with_nothing_cooking_is_not_done_on_whatever_container_is_at_hand():
    recipe = analysis("r", ["塩", "こしょう"], [[["season", "A:塩", "A:こしょう"]]])
    season = _resolved(recipe)[(1, "season")]
    assert not season.executable  # no food in cookware: not shaken into an empty pan
    assert "before starting" in season.reason or SEASONED_AS_PREPARATION in season.reason


def test_a_seasoning_already_all_in_the_pot_is_refused():
    recipe = analysis("r", ["玉ねぎ", "水", "塩"], [
        [["add", "F:玉ねぎ", "A:水", "A:塩", "E:鍋"], ["boil"]],
        [["season", "A:水"]],
    ])
    season = _resolved(recipe)[(2, "season")]
    assert not season.executable and "already in pot" in season.reason


def test_the_season_precondition_refuses_an_empty_target_and_a_food_that_is_no_seasoning():
    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.preconditions import unmet
    from kitchen_planner.types import ResolvedTask

    recipe = _stew("A:塩")
    kitchen = compose_kitchen(recipe, validate=False)
    database = ObjectDatabase.from_layout(kitchen.layout, recipe)
    salt = database.holding("塩").name
    onion = database.holding("玉ねぎ").name
    empty = ResolvedTask(2, 0, "season", sources=(salt,), foods=("塩",), target="pot")
    assert "holds no food" in unmet(database, empty)
    full = database.move_contents((onion,), "pot", ("玉ねぎ",), "add")
    assert unmet(full, empty) is None
    not_seasoning = ResolvedTask(2, 0, "season", sources=(onion,), foods=("玉ねぎ",), target="pot")
    assert "not a seasoning" in unmet(full, not_seasoning)


@pytest.mark.parametrize("codes", [("A:塩",), ("A:塩", "A:こしょう")])
def test_the_seasoned_pot_holds_the_seasonings_after_the_task(codes):
    recipe = _stew(*codes)
    from kitchen_planner.planning.kitchen import compose_kitchen

    kitchen = compose_kitchen(recipe, validate=False)
    database = ObjectDatabase.from_layout(kitchen.layout, recipe)
    resolved, snapshots = resolve_recipe(database, recipe)
    assert all(t.executable for t in resolved if t.operation == "season")
    assert not any(code.split(":")[1] in snapshots[-2].object("pot").contents for code in codes)
    pot = snapshots[-1].object("pot").contents
    assert all(code.split(":")[1] in pot for code in codes)
