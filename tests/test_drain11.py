"""Drain (湯を切る, ザルにあげる): the pot poured out into a colander standing in a bowl (planning/drain.py,
vocab/planning/draining.tsv); a plate emptied by sliding its contents off, never over a spout it does not have
(planning/emptying.py, vocab/planning/emptying.tsv); the procedure's SET line for the bowl a task uses beyond its
target (a skim's discard bowl, the bowl under a drain's colander)."""

from __future__ import annotations

import dataclasses
import math
import re

import pytest

from kitchen_planner.paths import SDF_DIR
from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.drain import DrainTask
from kitchen_planner.planning.motion_library import POUR_TILT_RAD as DRAIN_TILT_RAD  # a pot drains as a bowl pours
from kitchen_planner.planning.emptying import SLIDE_TILT_RAD, emptying_way
from kitchen_planner.planning.objects import DURING_COOKING, ObjectDatabase, planning_table, resolve_recipe
from kitchen_planner.planning.preconditions import unmet
from kitchen_planner.planning.procedure import build_procedure
from planning_cases import analysis


class _Frames(library.FrameQuery):
    """Frames as the model files have them: a plate has no spout; the pot's spout is 0.09 m above its floor."""

    def __init__(self, layout):
        self.models = {o.name: o.model_name for o in layout.objects}

    def has_frame(self, obj, frame):
        return not (frame == "spout" and self.models.get(obj) == "plate") and frame != "tip"

    def horizontal_distance(self, obj, a, b):
        return 0.087 if self.models.get(obj) == "plate" and {a, b} == {"rim", "grasp"} else None

    def vertical_distance(self, obj, a, b):
        return 0.09 if self.models.get(obj) == "pot" and a == "centre" and b in ("rim", "spout") else None

    def model_name(self, obj):
        return self.models.get(obj)


def _boiled_and_drained():
    return analysis("r", ["ブロッコリー", "水"], [
        [["add", "F:ブロッコリー", "A:水", "E:鍋"], ["parboil", "C:medium"], ["drain", "U:ザル"]],
        [["add", "E:フライパン"]],
    ])


def _resolved(recipe, layout=None):
    from kitchen_planner.planning.kitchen import compose_kitchen

    if layout is None:
        layout = compose_kitchen(recipe, validate=False).layout
    database = ObjectDatabase.from_layout(layout, recipe)
    resolved, snapshots = resolve_recipe(database, recipe)
    return layout, resolved, snapshots


def _task(resolved, step, operation):
    return next(t for t in resolved if (t.step, t.operation) == (step, operation))


def test_the_pot_is_poured_out_into_the_colander_standing_in_its_bowl_and_the_food_stays_there():
    layout, resolved, snapshots = _resolved(_boiled_and_drained())
    names = {o.name: o for o in layout.objects}
    assert {"colander", "drain_bowl"} <= set(names)
    assert names["colander"].pose[:2] == names["drain_bowl"].pose[:2]  # it stands in the bowl
    drain = _task(resolved, 1, "drain")
    assert drain.executable, drain.reason
    assert isinstance(drain, DrainTask)
    assert (drain.sources, drain.target, drain.discard) == (("pot",), "colander", "drain_bowl")
    assert drain.foods == ("ブロッコリー",) and drain.drained == (("pot", "水"),)
    assert drain.heat == "off"  # the pot is not lifted off a burner left on
    after = snapshots[resolved.index(drain) + 1]
    assert after.object("colander").contents == ("ブロッコリー",)
    assert after.object("pot").contents == ()  # the water went down into the bowl: no tracked food
    assert after.object("drain_bowl").contents == ()
    # the next task takes the drained food from the colander, not the pot's water with it
    add = _task(resolved, 2, "add")
    assert add.executable and add.sources == ("colander",) and add.foods == ("ブロッコリー",), add


def test_the_drain_motion_carries_the_pot_by_its_handle_tilts_it_over_the_colander_and_puts_it_back():
    layout, resolved, _ = _resolved(_boiled_and_drained())
    motion = library.task_motion(_task(resolved, 1, "drain"), _Frames(layout))
    names = [p.name for p in motion.primitives]
    assert names == ["change", "move", "approach", "grab", "lift", "move", "pour", "move", "place", "release",
                     "leave"]
    assert motion.primitives[0].change.endswith("=off")
    assert motion.primitives[3].grasp_object == "pot"  # the pot's grasp frame is on its handle
    carry = motion.primitives[5]
    assert carry.keep_upright and carry.held == "pot"
    assert (carry.key_poses[-1].reference, carry.key_poses[-1].moving) == ("colander", "spout")
    tilt, right = motion.primitives[6].key_poses
    assert (tilt.reference, tilt.moving, tilt.orientation) == ("colander", "spout", "tilt")
    assert tilt.angle_rad == pytest.approx(DRAIN_TILT_RAD) and right.orientation == "upright"
    assert motion.primitives[9].grasp_object == "pot"


def test_drain_is_refused_with_the_reason_when_the_pot_holds_no_solid_food():
    layout, resolved, snapshots = _resolved(_boiled_and_drained())
    drain = _task(resolved, 1, "drain")
    before = snapshots[resolved.index(drain)]
    assert unmet(before, drain) is None
    water_only = before._replace_object("pot", contents=("水",))
    assert "holds no solid food to drain" in unmet(water_only, dataclasses.replace(drain, foods=()))
    empty = before._replace_object("pot", contents=())
    assert "it is empty" in unmet(empty, dataclasses.replace(drain, foods=()))
    assert "a bowl under the colander" in unmet(before, dataclasses.replace(drain, discard=None))
    # resolved on an empty pot, the robot has nothing to pour: not executable
    recipe = analysis("r", ["水"], [[["add", "A:水", "E:鍋"], ["boil"], ["drain", "U:ザル"]]])
    _, resolved, _ = _resolved(recipe)
    assert not _task(resolved, 1, "drain").executable


def test_without_a_colander_in_its_bowl_the_drain_stays_a_persons_and_the_liquid_is_still_poured_away():
    layout, _, _ = _resolved(_boiled_and_drained())
    without = dataclasses.replace(layout, objects=tuple(o for o in layout.objects if o.name != "drain_bowl"))
    _, resolved, snapshots = _resolved(_boiled_and_drained(), without)
    drain = _task(resolved, 1, "drain")
    assert not drain.executable
    assert "needs a colander (colander) standing in a bowl (drain_bowl)" in drain.reason
    assert drain.reason.endswith(DURING_COOKING)
    assert "水" not in snapshots[resolved.index(drain) + 1].object("pot").contents
    assert drain.target != "colander"  # the empty colander is not the container in use after it


def test_raw_food_drained_in_its_ingredient_container_stays_a_mise_en_place_step():
    recipe = analysis("r", ["米"], [[["wash", "F:米"], ["drain", "U:ザル"]]])
    _, resolved, _ = _resolved(recipe)
    drain = _task(resolved, 1, "drain")
    assert not drain.executable and drain.reason.startswith("before starting"), drain
    # the person leaves it drained in its own container, not in the colander (which stays free for the robot)
    assert drain.target is None and "colander" not in drain.reason


def test_a_recipe_that_drains_nothing_gets_no_drain_bowl():
    from kitchen_planner.planning.kitchen import compose_kitchen

    recipe = analysis("r", ["ブロッコリー", "水"], [[["add", "F:ブロッコリー", "A:水", "E:鍋"], ["parboil"]]])
    assert not {"drain_bowl", "colander"} & {o.name for o in compose_kitchen(recipe, validate=False).layout.objects}


def _eggs_beaten_in_a_dish():
    """「卵は器に割り入れて溶いておく」, then 「溶き卵を回し入れる」 into the pan (webstyle/dev a20-oyakodon steps 2, 4)."""
    return analysis("r", ["卵", "玉ねぎ"], [
        [["crack", "F:卵", "U:器"], ["mix"]],
        [["add", "F:玉ねぎ", "E:フライパン"], ["heat", "C:medium"], ["pour", "F:卵"]],
    ])


def test_a_plate_is_never_poured_over_a_spout_it_does_not_have():
    """The eggs beaten in the 器 (the plate): the plate's emptying.tsv way is ``none`` (its grasp is refused by the
    verifier, E736), so the pour is refused with the reason at resolution, not planned to fail with E605."""
    _, resolved, _ = _resolved(_eggs_beaten_in_a_dish())
    pour = _task(resolved, 2, "pour")
    assert not pour.executable and "plate (皿) cannot be poured out" in pour.reason, pour
    assert "no spout" in pour.reason


def test_a_container_without_a_spout_is_emptied_by_sliding_its_contents_off(monkeypatch):
    """A container whose way is ``slide``: tilted SLIDE_TILT_RAD with its rim centre over the target, its low edge
    above the target's rim; no key pose moves a spout (the plate taken as slid, its grasp aside)."""
    from kitchen_planner.planning import emptying

    layout, resolved, snapshots = _resolved(_eggs_beaten_in_a_dish())
    pour = dataclasses.replace(_task(resolved, 2, "add"), operation="pour", sources=("plate",), foods=("卵",),
                               target="frying_pan")
    real = emptying.emptying_way
    monkeypatch.setattr(library, "emptying_way", lambda model: "slide" if model == "plate" else real(model))
    motion = library.task_motion(pour, _Frames(layout))
    poses = [k for p in motion.primitives for k in p.key_poses if p.held == "plate"]
    assert poses and not [k for k in poses if k.moving == "spout"]
    tilt = next(k for p in motion.primitives if p.name == "pour" for k in p.key_poses if k.orientation == "tilt")
    assert (tilt.moving, tilt.reference) == ("rim", "frying_pan")
    assert tilt.angle_rad == pytest.approx(SLIDE_TILT_RAD)
    # its low edge (the plate's 0.087 m grasp radius down the slope) stays above the pan's rim
    assert tilt.offset_m[2] - 0.087 * math.sin(SLIDE_TILT_RAD) > 0.02


def test_a_bowl_is_still_poured_over_its_spout():
    layout, resolved, _ = _resolved(_boiled_and_drained())
    add = _task(resolved, 1, "add")
    motion = library.task_motion(add, _Frames(layout))
    tilt = next(k for p in motion.primitives if p.name == "add" for k in p.key_poses if k.orientation == "tilt")
    assert tilt.moving == "spout" and tilt.angle_rad == pytest.approx(library.POUR_TILT_RAD)


def test_a_container_with_no_way_to_empty_it_is_not_poured_from():
    layout, resolved, snapshots = _resolved(_boiled_and_drained())
    add = _task(resolved, 1, "add")
    before = snapshots[resolved.index(add)]
    assert unmet(before, add) is None
    source = add.sources[0]
    models = tuple((n, "hot_plate" if n == source else m) for n, m in before.model_names)
    assert "cannot be poured out: no way to empty it" in unmet(dataclasses.replace(before, model_names=models), add)


def test_the_emptying_table_agrees_with_the_models_frames():
    """A container emptied over its spout has a spout frame; one slid off or not poured from has none."""
    rows = planning_table("emptying.tsv")
    assert {r["way"] for r in rows} <= {"spout", "slide", "none"}
    for row in rows:
        text = (SDF_DIR / f"{row['model']}.sdf").read_text(encoding="utf-8")
        has_spout = re.search(r'<frame name="spout"', text) is not None
        assert has_spout == (row["way"] == "spout"), row["model"]
    assert emptying_way("pot") == "spout" and emptying_way("plate") is None and emptying_way("hot_plate") is None


def test_the_procedure_sets_the_bowl_a_skim_or_a_drain_uses_beyond_its_target():
    skim = analysis("r", ["玉ねぎ", "水"], [[["add", "F:玉ねぎ", "A:水", "E:鍋"], ["boil"], ["skim"]]])
    for recipe, bowl in ((skim, "discard_bowl"), (_boiled_and_drained(), "drain_bowl")):
        layout, _, _ = _resolved(recipe)
        text = build_procedure(recipe, ObjectDatabase.from_layout(layout, recipe)).text()
        block = text.split("EXECUTE skim" if bowl == "discard_bowl" else "EXECUTE drain")[0].splitlines()
        assert f"SET {bowl} ({bowl})" in block[-3:], text


@pytest.mark.slow
def test_a_drain_plans_and_verifies_in_the_composed_kitchen():
    """The small scene: broccoli boiled in the pot and drained into the colander in its bowl; planned with Drake in
    the composed kitchen and accepted by the independent verifier."""
    import logging

    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.planner import PlannerOptions, plan_recipe_with_stats
    from kitchen_planner.planning.verify import verify_plan

    logging.getLogger("drake").setLevel(logging.WARNING)
    recipe = analysis("r", ["ブロッコリー", "水"], [
        [["add", "F:ブロッコリー", "A:水", "E:鍋"], ["parboil", "C:medium"], ["drain", "U:ザル"]],
    ])
    kitchen = compose_kitchen(recipe)
    plan, _ = plan_recipe_with_stats(recipe, kitchen.layout, PlannerOptions())
    assert plan.skipped == ()
    verify_plan(plan, kitchen.layout)  # raises E731-E739 on any violation
    drain = [s.primitive for s in plan.segments if s.operation == "drain"]
    assert "pour" in drain and drain.count("grab") == 1
