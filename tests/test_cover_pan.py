"""Cover verbs written without を (ふたする, ふた取る: vocab/planning/cover_senses.tsv) put the lid on or take it
off, the frying pan's (pan_lid) as the pot's; a cover verb the table does not hold stays a person's task."""

from __future__ import annotations

import dataclasses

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
