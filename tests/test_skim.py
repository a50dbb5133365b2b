"""Skim (アクを取る): the ladle dipped at the surface of the simmering pot, emptied into the discard bowl
(planning/skimming.py, vocab/planning/skimming.tsv)."""

from __future__ import annotations

import dataclasses

import pytest

from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.objects import ObjectDatabase, resolve_recipe
from kitchen_planner.planning.preconditions import unmet
from kitchen_planner.planning.skimming import SkimTask
from planning_cases import analysis

POT_DEPTH_M = 0.094  # the model pot's centre frame (inner floor) to its rim


class _Frames(library.FrameQuery):
    def has_frame(self, obj, frame):
        return frame != "tip" or obj in ("whisk", "ladle", "turner")

    def horizontal_distance(self, obj, a, b):
        return None

    def vertical_distance(self, obj, a, b):
        return POT_DEPTH_M if obj == "pot" and a == "centre" and b in ("rim", "spout") else None

    def model_name(self, obj):
        return "ladle" if obj == "ladle" else None


def _kitchen_db(recipe):
    from kitchen_planner.planning.kitchen import compose_kitchen

    kitchen = compose_kitchen(recipe, validate=False)
    return kitchen, ObjectDatabase.from_layout(kitchen.layout, recipe)


def _resolved(recipe):
    kitchen, database = _kitchen_db(recipe)
    resolved, snapshots = resolve_recipe(database, recipe)
    return kitchen, {(t.step, t.operation): t for t in resolved}, snapshots


def _simmering(*skim_codes):
    return analysis("r", ["玉ねぎ", "水"], [[["add", "F:玉ねぎ", "A:水", "E:鍋"], ["boil"], ["skim", *skim_codes]]])


def test_the_kitchen_of_a_recipe_that_skims_has_a_discard_bowl_and_the_ladle():
    kitchen, tasks, snapshots = _resolved(_simmering())
    names = {o.name for o in kitchen.layout.objects}
    assert {"discard_bowl", "ladle", "pot"} <= names
    skim = tasks[(1, "skim")]
    assert skim.executable, skim.reason
    assert isinstance(skim, SkimTask) and skim.target == "pot" and skim.tool == "ladle"
    assert skim.discard == "discard_bowl"
    # the scum is not tracked food: the pot keeps its contents and stays the container in use
    assert set(snapshots[-1].object("pot").contents) == {"玉ねぎ", "水"}
    assert snapshots[-1].current_container == "pot"
    assert not snapshots[-1].object("discard_bowl").contents


def test_a_recipe_that_never_skims_gets_no_discard_bowl():
    recipe = analysis("r", ["玉ねぎ", "水"], [[["add", "F:玉ねぎ", "A:水", "E:鍋"], ["boil"]]])
    kitchen, _ = _kitchen_db(recipe)
    assert "discard_bowl" not in {o.name for o in kitchen.layout.objects}


def test_skim_dips_the_ladle_at_the_surface_and_empties_it_over_the_discard_bowl():
    _, tasks, _ = _resolved(_simmering())
    motion = library.task_motion(tasks[(1, "skim")], _Frames())
    assert [p.grasp_object for p in motion.primitives if p.name == "grab"] == ["ladle"]
    scoop = next(p for p in motion.primitives if p.name == "scoop")
    dip = scoop.key_poses[1]
    assert dip.reference == "pot" and dip.frame == "centre" and dip.moving == "tip"
    # at the surface: below the rim, above the scooping dip at the pot's floor
    assert dip.offset_m[2] == pytest.approx(POT_DEPTH_M - library.SKIM_BELOW_RIM_M)
    assert library.LADLE_DIP_M <= dip.offset_m[2] < POT_DEPTH_M
    carry = next(p for p in motion.primitives if p.name == "move" and p.keep_upright and p.held == "ladle")
    assert carry.key_poses[-1].reference == "discard_bowl"
    pour = next(p for p in motion.primitives if p.name == "pour")
    assert pour.key_poses[0].reference == "discard_bowl" and pour.key_poses[0].orientation == "tool_tilt"
    assert [p.name for p in motion.primitives][-2:] == ["release", "leave"]


def test_skim_in_a_frying_pan_is_left_to_a_person_with_the_reason():
    recipe = analysis("r", ["玉ねぎ", "水"], [[["add", "F:玉ねぎ", "A:水", "E:フライパン"], ["heat", "C:medium"],
                                               ["skim"]]])
    _, tasks, _ = _resolved(recipe)
    skim = tasks[(1, "skim")]
    assert not skim.executable and "skims only pot" in skim.reason


def test_skim_of_a_pot_that_is_off_the_heat_covered_or_without_liquid_is_refused():
    _, tasks, snapshots = _resolved(_simmering())
    skim = tasks[(1, "skim")]
    before = snapshots[2]  # the pot boiling, before the skim
    assert unmet(before, skim) is None
    off = before.set_heat(before.heater_for("pot").name, "off")
    assert "not switched on" in unmet(off, dataclasses.replace(skim, heat=None))
    covered = dataclasses.replace(before, lids_on=(("pot_lid", "pot"),))
    assert "covered" in unmet(covered, skim)
    no_liquid = before._replace_object("pot", contents=("玉ねぎ",))
    assert "no liquid" in unmet(no_liquid, skim)
    assert "a bowl for the scum" in unmet(before, dataclasses.replace(skim, discard=None))
    assert "cannot skim" in unmet(before, dataclasses.replace(skim, tool="discard_bowl"))  # no ladle: no scoop


def test_skim_with_nothing_cooking_names_no_container():
    recipe = analysis("r", ["玉ねぎ"], [[["skim"]]])
    _, tasks, _ = _resolved(recipe)
    assert not tasks[(1, "skim")].executable


@pytest.mark.slow
def test_skim_and_season_plan_and_verify_in_the_composed_kitchen_of_a_simmering_pot():
    """The small scene: onion and water boiled in the pot, skimmed, seasoned with salt and pepper; planned with
    Drake in the composed kitchen and accepted by the independent verifier."""
    import logging

    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.planner import PlannerOptions, plan_recipe_with_stats
    from kitchen_planner.planning.verify import verify_plan

    logging.getLogger("drake").setLevel(logging.WARNING)
    recipe = analysis("r", ["玉ねぎ", "水", "塩", "こしょう"], [
        [["add", "F:玉ねぎ", "A:水", "E:鍋"], ["boil"], ["skim"]],
        [["season", "A:塩", "A:こしょう"]],
    ])
    kitchen = compose_kitchen(recipe)
    plan, _ = plan_recipe_with_stats(recipe, kitchen.layout, PlannerOptions())
    assert plan.skipped == ()
    verify_plan(plan, kitchen.layout)  # raises E731-E739 on any violation
    skim = [s.primitive for s in plan.segments if s.operation == "skim"]
    assert "scoop" in skim and "pour" in skim
    season = [s.primitive for s in plan.segments if s.operation == "season"]
    assert season.count("add") >= 1 and "grab" in season
