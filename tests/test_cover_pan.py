"""Cover verbs written without を (ふたする, ふた取る: vocab/planning/cover_senses.tsv) put the lid on or take it
off, the frying pan's (pan_lid) as the pot's; a cover verb the table does not hold stays a person's task."""

from __future__ import annotations

import dataclasses

import pytest

from kitchen_planner.planning.objects import ObjectDatabase, cover_sense, resolve_recipe
from kitchen_planner.types import Code, CodeType, Role
from planning_cases import analysis


def _verbs(recipe, verbs):
    """``recipe`` with the verb of task (step, index) set to ``verbs[(step, index)]`` (cover senses are read off it)."""
    steps = []
    for step in recipe.steps:
        sentences = []
        for sentence in step.sentences:
            tasks = tuple(dataclasses.replace(task, verb=Code(CodeType.V, 0, verbs[(step.n, k)], verbs[(step.n, k)],
                                                              Role.OBJECT))
                          if (step.n, k) in verbs else task for k, task in enumerate(sentence.tasks))
            sentences.append(dataclasses.replace(sentence, tasks=tasks))
        steps.append(dataclasses.replace(step, sentences=tuple(sentences)))
    return dataclasses.replace(recipe, steps=tuple(steps))


def _resolved(recipe):
    from kitchen_planner.planning.kitchen import compose_kitchen

    kitchen = compose_kitchen(recipe, validate=False)
    resolved, _ = resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)
    return resolved


def _steamed_in_the_pan(on_verb, off_verb):
    """「麺を置き、水をかけてふたして1分蒸し焼き。ふた取って…炒め合わせる」 in the frying pan."""
    recipe = analysis("r", ["麺", "水"], [
        [["add", "F:麺", "E:フライパン"], ["heat", "C:medium"], ["pour", "A:水"], ["cover"], ["steam", "S:1分"]],
        [["cover"], ["stir_fry"]],
    ])
    return _verbs(recipe, {(1, 3): on_verb, (2, 0): off_verb})


def test_cover_verbs_without_wo_have_their_senses():
    assert cover_sense("蓋する") == "on" and cover_sense("蓋取る") == "off"
    assert cover_sense("蓋をする") == "on" and cover_sense("ラップをする") == "none"


def test_the_pan_lid_goes_on_and_comes_off_the_frying_pan():
    resolved = _resolved(_steamed_in_the_pan("蓋する", "蓋取る"))
    on, off = (t for t in resolved if t.operation == "cover")
    assert on.executable and on.target == "frying_pan" and on.lid_on == (("pan_lid", "frying_pan"),), on.reason
    assert off.executable and off.lid_off == (("pan_lid", "frying_pan"),), off.reason


def test_a_cover_verb_the_table_does_not_hold_stays_a_persons_task():
    resolved = _resolved(_steamed_in_the_pan("重しを乗せる", "蓋取る"))
    on = next(t for t in resolved if t.operation == "cover")
    assert not on.executable and "no model" in on.reason


def _okonomiyaki(*cover_codes):
    """「ホットプレートに生地を流し入れ…蓋をして5分ほど焼き…ひっくり返します」 (webstyle/dev a15-okonomiyaki step 4)."""
    recipe = analysis("r", ["薄力粉", "水"], [
        [["add", "F:薄力粉", "A:水", "U:ボウル"], ["mix"]],
        [["heat", "E:ホットプレート", "C:medium"], ["pour", "F:生地", "T:お玉"]],
        [["cover", *cover_codes], ["bake", "S:5分"], ["flip"], ["cover"], ["bake", "S:5分"]],
    ])
    return _verbs(recipe, {(3, 0): "蓋をする", (3, 3): "蓋をする"})


def test_the_hot_plate_is_covered_with_its_own_lid_and_opened_for_the_flip():
    resolved = _resolved(_okonomiyaki())
    covers = [t for t in resolved if t.operation == "cover"]
    assert [t.lid_on for t in covers] == [(("hot_plate_lid", "hot_plate"),)] * 2, [t.reason for t in covers]
    flip = next(t for t in resolved if t.operation == "flip")
    assert flip.executable and flip.lid_off == (("hot_plate_lid", "hot_plate"),)  # the lid off before the turner


def test_a_kitchen_that_never_covers_the_hot_plate_has_no_lid_for_it():
    from kitchen_planner.planning.kitchen import compose_kitchen
    from planning_cases import pancake_analysis

    names = {o.name for o in compose_kitchen(pancake_analysis(), validate=False).layout.objects}
    assert "hot_plate" in names and "hot_plate_lid" not in names and "discard_bowl" not in names
    covered = {o.name for o in compose_kitchen(_okonomiyaki(), validate=False).layout.objects}
    assert "hot_plate_lid" in covered


def test_the_hot_plate_lid_seats_on_the_lip_and_clears_a_pancake_under_it():
    """The lid's walls stand on the hot plate's lip boxes; its top is far above a pancake's 0.01 m."""
    import math
    import re

    from kitchen_planner.paths import SDF_DIR

    text = (SDF_DIR / "hot_plate_lid.sdf").read_text(encoding="utf-8")
    frames = dict(re.findall(r'<frame name="(\w+)" attached_to="body">\s*<pose[^>]*>([^<]+)</pose>', text))
    plate = (SDF_DIR / "hot_plate.sdf").read_text(encoding="utf-8")
    lip_y = max(abs(float(pose.split()[1])) for pose, size in re.findall(
        r"<collision[^>]*>\s*<pose[^>]*>([^<]+)</pose>\s*<geometry><box><size>([^<]+)</size>", plate)
        if float(size.split()[1]) < 0.01)
    assert [float(v) for v in frames["rim"].split()][:3] == [0.0, 0.0, 0.0]
    grasp_z = float(frames["grasp"].split()[2])
    assert grasp_z > 0.05  # the knob, above the top
    walls = re.findall(r"<collision[^>]*>\s*<pose[^>]*>([^<]+)</pose>\s*<geometry><box><size>([^<]+)</size>", text)
    wall_y = max(abs(float(pose.split()[1])) for pose, size in walls if float(size.split()[1]) < 0.01)
    assert math.isclose(wall_y, lip_y)  # the long walls stand on the lip's long boxes
    top = [(pose, size) for pose, size in walls if float(size.split()[0]) > 0.25 and float(size.split()[1]) > 0.2]
    assert top and float(top[0][0].split()[2]) > 0.035  # the top spans the griddle, well above a 0.01 m pancake


@pytest.mark.slow
def test_the_hot_plate_lid_goes_on_and_off_in_a_plan_the_verifier_accepts():
    """The batter poured on the hot plate, covered, baked, the lid taken off for the flip: planned with Drake in the
    composed kitchen and accepted by the independent verifier."""
    import logging

    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.planner import PlannerOptions, plan_recipe_with_stats
    from kitchen_planner.planning.verify import verify_plan

    logging.getLogger("drake").setLevel(logging.WARNING)
    recipe = _verbs(analysis("r", ["薄力粉", "水"], [
        [["add", "F:薄力粉", "A:水", "U:ボウル"], ["mix"]],
        [["heat", "E:ホットプレート", "C:medium"], ["pour", "F:生地", "T:お玉"]],
        [["cover"], ["bake", "S:1分"], ["flip"]],
    ]), {(3, 0): "蓋をする"})
    kitchen = compose_kitchen(recipe)
    plan, _ = plan_recipe_with_stats(recipe, kitchen.layout, PlannerOptions())
    assert plan.skipped == ()
    verify_plan(plan, kitchen.layout)  # raises E731-E739 on any violation
    assert "cover" in [s.primitive for s in plan.segments if s.operation == "cover"]
    assert "cover" in [s.primitive for s in plan.segments if s.operation == "flip"]  # the lid lifted off first
