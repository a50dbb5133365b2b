"""Food rolled over where it cooks (巻く of a wrap task: vocab/planning/folds.tsv), done with the flip motion
(planning/folding.py); other wraps stay a person's; planned and verified in the composed kitchen."""

from __future__ import annotations


from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.folding import FoldTask
from kitchen_planner.planning.objects import is_prerequisite
from planning_cases import analysis, composed_kitchen_resolution, planned_and_verified
from test_resolver11 import with_verb


def _rolled(*wrap_codes, verb="巻く"):
    """フライパンに卵を流し入れて中火で焼き、(奥から手前に)巻く."""
    recipe = analysis("r", ["卵", "油"], [[["add", "A:油", "F:卵", "E:フライパン", "C:medium"], ["bake"],
                                          ["wrap", *wrap_codes]]])
    return with_verb(recipe, 1, 2, verb)


def test_an_omelette_rolled_in_the_pan_on_the_burner_is_the_robots_with_the_turner():
    kitchen, resolved, snapshots = composed_kitchen_resolution(_rolled())
    roll = resolved[-1]
    assert isinstance(roll, FoldTask) and roll.executable, roll.reason
    assert roll.target == "frying_pan" and roll.tool == "turner" and roll.heater is not None
    assert set(roll.foods) == {"卵", "油"}
    assert set(snapshots[-1].object("frying_pan").contents) == {"卵", "油"}  # rolled where it cooks


def test_the_roll_is_the_flip_motion_of_the_turner():
    _, resolved, _ = composed_kitchen_resolution(_rolled())
    roll = resolved[-1]
    primitives = library.task_motion(roll, None).primitives
    flip = library._flip_motion(roll, None)
    assert [p.name for p in primitives] == [p.name for p in flip]
    assert [p.grasp_object for p in primitives if p.name == "grab"] == ["turner"]


def test_a_wrap_in_film_or_with_another_verb_or_off_the_heater_stays_a_persons_task():
    for recipe in (_rolled("U:ラップ"), _rolled(verb="包む")):
        _, resolved, _ = composed_kitchen_resolution(recipe)
        assert not resolved[-1].executable and "no motion" in resolved[-1].reason, resolved[-1]
    cold = with_verb(analysis("r", ["卵"], [[["add", "F:卵", "U:ボウル"], ["wrap", "F:卵"]]]), 1, 1, "巻く")
    _, resolved, _ = composed_kitchen_resolution(cold)
    assert not resolved[-1].executable and not isinstance(resolved[-1], FoldTask)
    assert "no motion" in resolved[-1].reason and not is_prerequisite(resolved[-1])


def test_a_roll_on_a_switched_off_burner_is_refused_by_the_flip_preconditions():
    recipe = analysis("r", ["卵", "油"], [[["add", "A:油", "F:卵", "E:フライパン", "C:medium"], ["bake"],
                                          ["heat_off"], ["wrap"]]])
    _, resolved, _ = composed_kitchen_resolution(with_verb(recipe, 1, 3, "巻く"))
    roll = resolved[-1]
    assert not roll.executable and "not switched on" in roll.reason


def test_a_roll_plans_and_verifies_in_the_composed_kitchen():
    recipe = _rolled()
    plan = planned_and_verified(recipe)
    roll = [s.primitive for s in plan.segments if s.operation == "wrap"]
    assert "flip" in roll and "grab" in roll
