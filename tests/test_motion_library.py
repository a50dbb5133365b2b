"""The motion library: every operation with a motion has one, key poses are relative to object frames."""

from __future__ import annotations

import math
import pathlib
import re

import pytest

from kitchen_planner.planning.objects import (OPERATIONS_WITHOUT_MOTION, TOOL_WORK_OPERATIONS, ObjectDatabase,
                                             resolve_recipe)
from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.layout import load_layout
from planning_cases import analysis, pancake_analysis

SPEC = pathlib.Path(__file__).resolve().parents[1].parent / "shared" / "spec" / "motion-codes.md"
WITH_MOTION = {"add", "pour", "sprinkle", "mix", "whisk", "stir_fry", "bake", "flip", "transfer", "boil", "simmer",
               "parboil", "heat", "heat_off", "steam", "rest", "marinate", "dissolve", "serve"}


class _Frames(library.FrameQuery):
    """Frames as the default models have them (rim -> spout 0.085 m for the mixing bowl)."""

    def has_frame(self, obj, frame):
        return frame != "tip" or obj in ("whisk", "ladle", "turner")

    def horizontal_distance(self, obj, a, b):
        return 0.085 if obj == "mixing_bowl" else None

    def vertical_distance(self, obj, a, b):
        return 0.090 if obj == "pot" and a == "centre" and b in ("spout", "rim") else None  # the model pot's depth


def motions(recipe):
    database = ObjectDatabase.from_layout(load_layout(), recipe)
    resolved, _ = resolve_recipe(database, recipe)
    return library.recipe_motions(resolved, _Frames())


def test_library_covers_every_operation_with_a_motion():
    for op in WITH_MOTION:
        assert op in library.library_operations() or op in ("serve", "dissolve")
    assert not (library.library_operations() & OPERATIONS_WITHOUT_MOTION)


@pytest.mark.skipif(not SPEC.exists(), reason="needs ../shared/spec")
def test_library_matches_the_spec_table():
    text = SPEC.read_text(encoding="utf-8")
    section = text[text.index("## 3. Canonical"):text.index("Heat levels")]
    rows = re.findall(r"^\| ([a-z_]+) \| .* \| ([^|]+) \|$", section, re.M)
    spec = {op: motion.strip() for op, motion in rows if op != "id"}
    assert spec, "no operation rows found in the spec"
    # issue 10 gives cover (spec: none) a motion where a lid exists: the lid on or off; season one where the task
    # names its seasonings (planning/seasoning.py: they are sprinkled into the food's container); skim one where the
    # kitchen has a ladle and a discard bowl (planning/skimming.py: the pot's surface ladled off into the bowl); drain
    # one where it has a colander standing in a bowl (planning/drain.py: the pot poured out into the colander); knead
    # and crush one where a tool works food in a container (planning/tool_work.py: the mixing circles, or presses)
    assert {op for op, motion in spec.items() if motion == "none"} == \
        set(OPERATIONS_WITHOUT_MOTION) | {"cover", "season", "skim", "drain"} | TOOL_WORK_OPERATIONS
    assert {op for op, motion in spec.items() if motion != "none"} == WITH_MOTION
    assert {"cover", "season", "skim", "drain"} <= library.library_operations()


def test_pancake_primitives():
    tasks, skipped = motions(pancake_analysis())
    assert skipped == ()
    add, mix, pour, bake1, flip, bake2, transfer = tasks
    names = [p.name for p in add.primitives]
    assert names.count("grab") == 2 and names.count("add") == 2 and names.count("release") == 2
    grabbed = [p.grasp_object for p in add.primitives if p.name == "grab"]
    assert grabbed == ["ingredient_bowl_1", "ingredient_bowl_2"]
    carry = [p for p in add.primitives if p.name == "move" and p.held and p.keep_upright]
    assert len(carry) == 2 and all(k.orientation == "upright" for p in carry for k in p.key_poses)
    tilt = [k for p in add.primitives if p.name == "add" for k in p.key_poses if k.orientation == "tilt"]
    assert tilt and all(k.moving == "spout" and k.reference == "mixing_bowl" and k.frame == "rim" for k in tilt)

    circle = [k for p in mix.primitives if p.name == "mix" for k in p.key_poses if k.label.startswith("mix ")]
    assert len(circle) >= library.MIX_CIRCLE_POINTS
    radii = {round(math.hypot(k.offset_m[0], k.offset_m[1]), 6) for k in circle}
    assert len(radii) == 1 and 0.0 < radii.pop() <= 0.6 * 0.085
    assert {p.held for p in mix.primitives if p.held} == {"whisk"}

    assert [p.grasp_object for p in pour.primitives if p.name == "grab"] == ["ladle"]
    assert any(p.name == "change" and p.change == "hot_plate=medium" for p in pour.primitives)
    assert [(p.name, p.wait_s) for p in bake1.primitives] == [("wait", 180.0)]
    assert [(p.name, p.change, p.wait_s) for p in bake2.primitives] == [("change", "hot_plate=low", 0.0),
                                                                         ("wait", None, 120.0)]
    assert any(k.orientation == "flipped" for p in flip.primitives if p.name == "flip" for k in p.key_poses)
    assert [p.grasp_object for p in transfer.primitives if p.name == "grab"] == ["turner"]
    assert any(k.reference == "plate" for p in transfer.primitives for k in p.key_poses)


def test_every_motion_key_pose_names_an_object_frame():
    tasks, _ = motions(pancake_analysis())
    frames = {"grasp", "rim", "spout", "centre", "handle", "tip"}
    for task in tasks:
        for primitive in task.primitives:
            for key in primitive.key_poses:
                assert key.frame in frames and key.moving in frames | {"tcp"}
                assert key.moving == "tcp" or primitive.held is not None


def test_not_executable_tasks_are_reported_and_the_rest_plans():
    recipe = analysis("r", ["玉ねぎ", "水"], [[["cut", "F:玉ねぎ"]], [["add", "A:水", "U:ボウル"], ["mix"], ["drain"]]])
    tasks, skipped = motions(recipe)  # cut is a prerequisite: neither planned nor skipped
    assert [(s.step, s.operation) for s in skipped] == [(2, "drain")] and "drains only pot" in skipped[0].reason
    assert [t.operation for t in tasks] == ["add", "mix"]


def test_bad_orientation_is_refused():
    with pytest.raises(ValueError):
        library.KeyPose("x", "plate", "centre", orientation="sideways")


def test_every_key_pose_orientation_has_one_rule_in_the_planner():
    from kitchen_planner.planning import planner

    assert set(planner._ORIENTATION_RULES) == set(library.ORIENTATIONS)


def _composed_motions(recipe):
    from kitchen_planner.planning.kitchen import compose_kitchen

    kitchen = compose_kitchen(recipe, validate=False)
    database = ObjectDatabase.from_layout(kitchen.layout, recipe)
    resolved, _ = resolve_recipe(database, recipe)
    tasks, skipped = library.recipe_motions(resolved, _Frames())
    return {(t.step, t.operation): t for t in tasks}, skipped


def _names(task):
    return [p.name for p in task.primitives]


def test_a_motion_for_every_cooking_operation_in_a_composed_kitchen():
    recipe = analysis("r", ["油", "玉ねぎ", "塩", "水", "人参", "卵", "砂糖", "パセリ"], [
        [["add", "A:油", "E:フライパン"], ["heat", "C:medium"]],
        [["stir_fry", "F:玉ねぎ"]],
        [["sprinkle", "A:塩"]],
        [["transfer", "U:皿"]],
        [["add", "A:水", "E:鍋"], ["boil"], ["add", "F:人参"], ["parboil", "S:3分"], ["simmer"], ["steam"],
         ["heat_off"]],
        [["whisk", "F:卵"]],
        [["dissolve", "A:砂糖"]],
        [["serve", "F:パセリ", "U:皿"]],
        [["rest", "S:10分"]],
    ])
    tasks, skipped = _composed_motions(recipe)
    assert skipped == ()
    assert [(p.name, p.change) for p in tasks[(1, "heat")].primitives] == [("change", "burner_1=medium"),
                                                                           ("wait", None)]
    stir = tasks[(2, "stir_fry")]  # the onion goes in from its container, then the turner stirs the pan
    assert [p.grasp_object for p in stir.primitives if p.name == "grab"] == ["ingredient_2", "turner"]
    assert "add" in _names(stir) and any(k.reference == "frying_pan" for p in stir.primitives if p.name == "mix"
                                        for k in p.key_poses)
    sprinkle = next(p for p in tasks[(3, "sprinkle")].primitives if p.name == "add")
    assert sum(k.label.startswith("shake") for k in sprinkle.key_poses) == library.SHAKE_COUNT
    transfer = tasks[(4, "transfer")]  # the pan itself, held by its handle, poured over the plate
    assert [p.grasp_object for p in transfer.primitives if p.name == "grab"] == ["frying_pan"]
    assert any(k.reference == "plate" and k.orientation == "tilt" for p in transfer.primitives for k in p.key_poses)
    for op in ("boil", "parboil", "simmer", "steam"):
        assert [p.name for p in tasks[(5, op)].primitives if p.name != "add" and not p.key_poses
                and p.name not in ("grab", "release")][-1] == "wait"
    assert tasks[(5, "parboil")].primitives[-1].wait_s == pytest.approx(180.0)
    assert [p.change for p in tasks[(5, "heat_off")].primitives if p.name == "change"] == ["burner_2=off"]
    whisk = next(p for p in tasks[(6, "whisk")].primitives if p.name == "mix")
    mix_points = [k for k in whisk.key_poses if k.label.startswith("mix ")]
    assert whisk.held == "whisk" and len(mix_points) == (1 + library.WHISK_EXTRA_TURNS) * (library.MIX_CIRCLE_POINTS + 1)
    assert "mix" in _names(tasks[(7, "dissolve")])
    serve = tasks[(8, "serve")]
    assert any(k.reference == "plate" for p in serve.primitives if p.name in ("add", "pour") for k in p.key_poses)
    assert [(p.name, p.wait_s) for p in tasks[(9, "rest")].primitives] == [("wait", 600.0)]


def _lid_task(**fields):
    from kitchen_planner.planning.objects import LiddedTask

    return LiddedTask(1, 0, fields.pop("operation", "cover"), **fields)


def test_cover_lowers_the_lid_onto_the_rim_and_lets_go():
    motion = library.task_motion(_lid_task(target="pot", tool="pot_lid", lid_on=(("pot_lid", "pot"),)), _Frames())
    names = _names(motion)
    assert names[:3] == ["move", "approach", "grab"] and names[-2:] == ["release", "leave"]
    assert motion.primitives[2].grasp_object == "pot_lid" and motion.primitives[-2].grasp_object == "pot_lid"
    seat = next(p for p in motion.primitives if p.name == "cover")
    (key,) = seat.key_poses
    assert seat.held == "pot_lid" and key.reference == "pot" and key.frame == "rim" and key.moving == "rim"
    assert key.orientation == "upright" and key.fine and 0.0 < key.offset_m[2] < 0.015  # set down over the rim
    carry = next(p for p in motion.primitives if p.name == "move" and p.held == "pot_lid")
    assert carry.key_poses[-1].offset_m[2] == pytest.approx(library.LID_ABOVE_RIM_M)  # carried over the rim first


def test_uncover_lifts_the_lid_off_the_rim_and_puts_it_back_in_its_place():
    motion = library.task_motion(_lid_task(target="pot", tool="pot_lid", lid_off=(("pot_lid", "pot"),)), _Frames())
    lift = next(p for p in motion.primitives if p.name == "cover")
    assert lift.key_poses[0].reference == "pot" and lift.key_poses[0].offset_m[2] == pytest.approx(library.LID_ABOVE_RIM_M)
    place = [k for p in motion.primitives for k in p.key_poses if k.label == "pot_lid place"]
    assert place and place[0].reference == "pot_lid" and place[0].frame == "grasp"  # where it stood
    assert _names(motion)[-2:] == ["release", "leave"]


def test_a_task_in_a_covered_pot_opens_it_first():
    motion = library.task_motion(_lid_task(operation="add", sources=("ingredient_1",), foods=("人参",), target="pot",
                                           lid_off=(("pot_lid", "pot"),)), _Frames())
    grabs = [p.grasp_object for p in motion.primitives if p.name == "grab"]
    assert grabs == ["pot_lid", "ingredient_1"]  # the lid off, then the carrot in


def test_a_cover_that_moves_no_lid_is_refused():
    with pytest.raises(ValueError):
        library.task_motion(_lid_task(target="pot", tool="pot_lid"), _Frames())


def test_stir_fry_works_the_tool_leaning_in_the_pan_and_a_bowl_is_mixed_upright():
    """Stirring a pan (stir_fry) leans the turner inside a window (its blade's end then clears the pan's bottom);
    mixing a bowl keeps the whisk near vertical."""
    recipe = analysis("r", ["油", "玉ねぎ", "卵"], [
        [["add", "A:油", "E:フライパン"], ["heat", "C:medium"]],
        [["stir_fry", "F:玉ねぎ"]],
        [["whisk", "F:卵", "U:ボウル"]],
    ])
    tasks, _ = _composed_motions(recipe)
    stir = next(p for p in tasks[(2, "stir_fry")].primitives if p.name == "mix")
    in_pan = [k for k in stir.key_poses if k.reference == "frying_pan"]
    assert stir.held == "turner" and len(in_pan) == len(stir.key_poses)
    assert {k.orientation for k in in_pan} == {"lean"}
    for key in in_pan:  # the lean window stays off vertical
        assert key.angle_rad - library.STIR_LEAN_TOLERANCE_RAD >= math.radians(45.0)
    carry = next(p for p in tasks[(2, "stir_fry")].primitives if p.name == "move" and p.held == "turner")
    assert carry.key_poses[-1].orientation == "lean"  # already leaning above the pan: the way in is short
    whisk = next(p for p in tasks[(3, "whisk")].primitives if p.name == "mix")
    assert {k.orientation for k in whisk.key_poses} == {"tip_down"}
    assert max(k.angle_rad for k in whisk.key_poses) <= library.TOOL_VERTICAL_LIMIT_RAD


def test_mixing_in_a_pan_on_the_heater_leans_the_tool_as_stirring_does():
    """混ぜる in a frying pan on a lit burner is worked like 炒める: the turner leans (upright, its blade cannot get
    down into the pan: IK found no pose, a01-yasai-itame step 4)."""
    recipe = analysis("r", ["油", "玉ねぎ", "しょうゆ"], [
        [["add", "A:油", "E:フライパン"], ["heat", "C:medium"]],
        [["stir_fry", "F:玉ねぎ"]],
        [["add", "A:しょうゆ"], ["mix"]],
    ])
    tasks, _ = _composed_motions(recipe)
    mix = next(p for p in tasks[(3, "mix")].primitives if p.name == "mix")
    in_pan = [k for k in mix.key_poses if k.reference == "frying_pan"]
    assert in_pan and {k.orientation for k in in_pan} == {"lean"}


def test_a_deep_container_is_carried_high_enough_over_its_target_for_its_bottom_to_clear_the_rim():
    from kitchen_planner.types import ResolvedTask

    recipe = analysis("r", ["水", "塩"], [[["add", "A:水", "E:鍋"]], [["add", "A:塩", "U:皿"]]])
    tasks, _ = _composed_motions(recipe)
    pour = library.task_motion(ResolvedTask(2, 0, "pour", sources=("pot",), foods=("水",), target="plate"), _Frames())
    pot_over = next(k for p in pour.primitives for k in p.key_poses if k.label == "pot spout above plate")
    assert pot_over.offset_m[2] == pytest.approx(0.090 + library.BOTTOM_ABOVE_RIM_M)
    bowl_over = next(k for p in tasks[(2, "add")].primitives for k in p.key_poses if "spout above plate" in k.label)
    assert bowl_over.offset_m[2] == pytest.approx(library.ABOVE_RIM_M)  # a shallow bowl: the usual height


def test_a_deep_pot_is_stirred_with_the_tool_more_upright_and_its_tip_higher_than_a_pan():
    class Pan(_Frames):
        def vertical_distance(self, obj, a, b):
            return 0.035 - 0.005  # the model pan: rim 0.035 m above its floor

        def horizontal_distance(self, obj, a, b):
            return 0.1

    pan_lean, pan_height = library.stir_lean_and_height(Pan(), "frying_pan")
    pot_lean, pot_height = library.stir_lean_and_height(_Frames(), "pot")
    assert pan_lean == pytest.approx(library.STIR_TOOL_TILT_RAD) and pan_height == pytest.approx(library.STIR_HEIGHT_M, abs=1e-4)
    assert library.STIR_LEAN_MIN_RAD <= pot_lean < pan_lean and pot_height > pan_height
    for lean, height in ((pan_lean, pan_height), (pot_lean, pot_height)):  # the blade's end clears the bottom
        low = lean - library.STIR_LEAN_TOLERANCE_RAD
        assert height >= library.STIR_BLADE_HALF_LENGTH_M * math.cos(low) + library.STIR_BLADE_OFFSET_M - 1e-12


def _stew_planner_at_the_dissolve():
    """A planner in the composed kitchen of a stew that dissolves in the pot on the burner, the turner picked up and
    held above the pot; and the dissolve's mix primitive."""
    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.planner import PlannerOptions, RecipePlanner

    recipe = analysis("stew", ["水", "固形コンソメ"], [
        [["add", "A:水", "F:固形コンソメ", "E:鍋"], ["heat", "C:medium"]], [["dissolve", "F:固形コンソメ"]]])
    kitchen = compose_kitchen(recipe)
    database = ObjectDatabase.from_layout(kitchen.layout, recipe)
    resolved, _ = resolve_recipe(database, recipe)
    task = next(r for r in resolved if r.operation == "dissolve")
    assert task.executable and task.target == "pot" and task.tool == "turner", task
    planner = RecipePlanner(kitchen.layout, PlannerOptions())
    motion = library.task_motion(task, planner.frames)
    mix = next(p for p in motion.primitives if p.name == "mix")
    for primitive in motion.primitives[:motion.primitives.index(mix)]:
        if primitive.name == "grab":
            planner.grasp(primitive.grasp_object, planner.q)
        elif primitive.key_poses:
            assert primitive.held in (None, "turner"), primitive
            planner.motion(2, 0, "dissolve", primitive, None, "dissolve")
    return planner, mix


def test_every_point_of_a_stirring_circle_in_the_deep_pot_is_reachable():
    """The turner dissolving in the pot (leaning less than in a pan, the pot being deep) turns on a smaller circle:
    each of its points has a collision-free joint configuration at the mix's contact bounds (at 0.4 x the rim radius
    two points had none: b10-pot-au-feu's E601)."""
    from kitchen_planner.planning.clearance import apply_pair_bounds
    from kitchen_planner.planning.ik import solve_ik

    planner, mix = _stew_planner_at_the_dissolve()
    lean, _ = library.stir_lean_and_height(planner.frames, "pot")
    assert lean < library.STIR_TOOL_TILT_RAD  # deep: the smaller circle applies
    radius = library.mix_circle_radius_m(planner.frames, "pot", stirring=True)
    assert radius == pytest.approx(library.DEEP_STIR_RADIUS_FRACTION * library.rim_radius_m(planner.frames, "pot"))
    scene = planner.scene_for("turner")
    apply_pair_bounds(scene, mix, planner.options.trajectory.clearance)
    q = planner.q
    points = [k for k in mix.key_poses if k.label.startswith("mix pot")]
    assert len(points) == library.MIX_CIRCLE_POINTS + 1
    for key in points:
        assert math.hypot(*key.offset_m[:2]) == pytest.approx(radius)
        q = solve_ik(scene, planner.ik_target(key, "turner", q), q, planner.rng, planner._ik_options(mix, key))
        assert scene.min_distance(q) >= -1e-6


class _PotFrames(_Frames):
    """_Frames with model stems (the ladle's cup scoops)."""

    def model_name(self, obj):
        return {"ladle": "ladle", "turner": "turner", "pot": "pot", "plate": "plate"}.get(obj)


def test_food_served_out_of_a_pot_is_scooped_with_the_ladle_not_the_pot_carried_full_over_the_plate():
    """「器に盛る」 from the pot naming no tool: default_tools.tsv's ``from:pot`` row gives the ladle; its cup dips into
    the pot (a task contact), is carried level over the plate and tilted there; the pot stays on its burner."""
    recipe = analysis("r", ["水", "じゃがいも"], [[["add", "A:水", "F:じゃがいも", "E:鍋"], ["simmer"]],
                                               [["transfer", "U:皿"]]])
    from kitchen_planner.planning.kitchen import compose_kitchen

    kitchen = compose_kitchen(recipe, validate=False)
    assert "ladle" in {o.name for o in kitchen.layout.objects}  # the kitchen composed for it has one
    database = ObjectDatabase.from_layout(kitchen.layout, recipe)
    resolved, _ = resolve_recipe(database, recipe)
    serve = resolved[-1]
    assert serve.executable and serve.sources == ("pot",) and serve.target == "plate" and serve.tool == "ladle", serve
    motion = library.task_motion(serve, _PotFrames())
    assert [p.grasp_object for p in motion.primitives if p.name == "grab"] == ["ladle"]  # never the pot
    scoop = next(p for p in motion.primitives if p.name == "scoop")
    assert {k.reference for k in scoop.key_poses} == {"pot"}
    carry = next(p for p in motion.primitives if p.name == "move" and p.keep_upright)
    assert carry.held == "ladle" and carry.key_poses[-1].reference == "plate"
    assert any(k.orientation == "tool_tilt" and k.reference == "plate" for p in motion.primitives if p.name == "pour"
               for k in p.key_poses)


def test_a_transfer_with_a_named_ladle_scoops_and_one_with_a_turner_slides_under():
    from kitchen_planner.types import ResolvedTask

    ladle = library.task_motion(ResolvedTask(1, 0, "transfer", sources=("pot",), foods=("x",), target="plate",
                                             tool="ladle"), _PotFrames())
    turner = library.task_motion(ResolvedTask(1, 0, "transfer", sources=("hot_plate",), foods=("x",),
                                              target="plate", tool="turner"), _PotFrames())
    assert "scoop" in _names(ladle) and any(k.label.startswith("ladle dip in pot") for p in ladle.primitives
                                            for k in p.key_poses)
    assert not any("under food" in k.label for p in ladle.primitives for k in p.key_poses)
    assert any("under food" in k.label for p in turner.primitives for k in p.key_poses)


def test_a_serving_tool_row_names_its_source_model_and_a_missing_tool_is_a_stated_refusal():
    from kitchen_planner.planning.objects import serving_tool_word

    assert serving_tool_word("transfer", "pot") == "お玉" and serving_tool_word("serve", "pot") == "お玉"
    assert serving_tool_word("transfer", "frying_pan") is None  # a pan is poured out by its handle
    import dataclasses

    from kitchen_planner.planning.kitchen import compose_kitchen

    recipe = analysis("r", ["水", "じゃがいも"], [[["add", "A:水", "F:じゃがいも", "E:鍋"], ["simmer"]],
                                               [["transfer", "U:皿"]]])
    layout = compose_kitchen(recipe, validate=False).layout
    without = dataclasses.replace(layout, objects=tuple(o for o in layout.objects if o.name != "ladle"))
    resolved, _ = resolve_recipe(ObjectDatabase.from_layout(without, recipe), recipe)
    assert not resolved[-1].executable and "お玉" in resolved[-1].reason and "pot" in resolved[-1].reason


class _HeightFrames(_PotFrames):
    """World heights of the frames (m): a bowl's spout at 0.05 on the table, the pot's rim on its burner at 0.135,
    the frying pan's spout at 0.075, the plate's rim at 0.016, the mixing bowl's rim at 0.08."""

    HEIGHTS = {("ingredient_1", "spout"): 0.05, ("pot", "rim"): 0.135, ("frying_pan", "spout"): 0.075,
               ("plate", "rim"): 0.016, ("mixing_bowl", "rim"): 0.08, ("pot", "spout"): 0.135}

    def height(self, obj, frame):
        return self.HEIGHTS.get((obj, frame))


def test_a_held_container_is_carried_level_rising_first_onto_a_tall_pot_and_lowered_last_onto_the_plate():
    """A diagonal carry passes through a tall pot's wall or the bowls beside the plate: onto the pot the bowl first
    rises above its own place to the pour's height, then goes across level; a pan poured onto the plate goes across
    at its lifted height, then down; a level carry (a bowl into the mixing bowl) has no extra waypoint."""
    from kitchen_planner.types import ResolvedTask

    def carry(source, target):
        motion = library.task_motion(ResolvedTask(1, 0, "add", sources=(source,), foods=("x",), target=target),
                                     _HeightFrames())
        return next(p for p in motion.primitives if p.name == "move" and p.held == source and p.keep_upright)

    onto_pot = carry("ingredient_1", "pot")
    raised, final = onto_pot.key_poses
    assert raised.reference == "ingredient_1" and raised.moving == "spout" and raised.orientation == "upright"
    assert 0.05 + raised.offset_m[2] == pytest.approx(0.135 + final.offset_m[2])  # level with the pour
    assert final.label == "ingredient_1 spout above pot"
    onto_plate = carry("frying_pan", "plate")
    level, final = onto_plate.key_poses
    assert level.reference == "plate" and level.orientation == "upright"
    assert 0.016 + level.offset_m[2] == pytest.approx(0.075 + library.LIFT_M)  # at the lifted height
    assert final.offset_m[2] < level.offset_m[2]
    assert [k.label for k in carry("ingredient_1", "mixing_bowl").key_poses] == ["ingredient_1 spout above mixing_bowl"]
    assert onto_plate.keep_upright and onto_pot.keep_upright

    def way_back(source, target):
        motion = library.task_motion(ResolvedTask(1, 0, "add", sources=(source,), foods=("x",), target=target),
                                     _HeightFrames())
        names = [p.name for p in motion.primitives]
        after_pour = motion.primitives[names.index("add") + 1:]
        return [k for p in after_pour if p.name == "move" and p.held == source for k in p.key_poses]

    back_from_pot = way_back("ingredient_1", "pot")  # across at the pour's height, then down above its place
    assert [k.reference for k in back_from_pot] == ["ingredient_1", "ingredient_1"]
    assert back_from_pot[0].offset_m == raised.offset_m and back_from_pot[0].label.endswith("back level above its place")
    back_from_plate = way_back("frying_pan", "plate")  # up over the plate first, then across to above its place
    assert back_from_plate[0].reference == "plate" and back_from_plate[0].offset_m == level.offset_m
    assert [k.label for k in way_back("ingredient_1", "mixing_bowl")] == ["above ingredient_1 place"]


def test_a_full_ladle_out_of_a_tall_pot_is_carried_across_at_its_height_then_lowered_over_the_plate():
    from kitchen_planner.types import ResolvedTask

    motion = library.task_motion(ResolvedTask(1, 0, "transfer", sources=("pot",), foods=("x",), target="plate",
                                              tool="ladle"), _LadleHeights())
    carry = next(p for p in motion.primitives if p.name == "move" and p.held == "ladle" and p.keep_upright)
    level, over = carry.key_poses
    assert level.reference == "plate" and level.orientation == over.orientation == "flat"
    assert 0.012 + level.offset_m[2] == pytest.approx(0.135 + library.ABOVE_RIM_M)  # the height it left the pot at
    assert over.offset_m[2] == pytest.approx(library.ABOVE_RIM_M)
    pancake = library.task_motion(ResolvedTask(1, 0, "pour", sources=("mixing_bowl",), foods=("x",),
                                               target="hot_plate", tool="ladle"), _LadleHeights())
    carry = next(p for p in pancake.primitives if p.name == "move" and p.held == "ladle" and p.keep_upright)
    assert len(carry.key_poses) == 1  # out of a low bowl onto the hot plate: level already


class _LadleHeights(_HeightFrames):
    HEIGHTS = {**_HeightFrames.HEIGHTS, ("plate", "centre"): 0.012, ("mixing_bowl", "rim"): 0.08,
               ("hot_plate", "centre"): 0.035}


def test_the_planners_frame_query_gives_world_heights_of_frames():
    """The carry waypoints read frame heights from the scene: the default kitchen's mixing bowl rim stands above the
    table, the hot plate's surface below it; an object with no such frame gives None."""
    from kitchen_planner.planning.planner import PlannerOptions, RecipePlanner

    frames = RecipePlanner(load_layout(), PlannerOptions()).frames
    rim, surface = frames.height("mixing_bowl", "rim"), frames.height("hot_plate", "centre")
    assert 0.03 < rim < 0.15 and 0.0 < surface < rim
    assert frames.height("whisk", "spout") is None


def test_a_ladle_dips_into_a_deep_pot_within_a_wider_tolerance_than_into_the_mixing_bowl():
    """The pot's rim stands above the dipping cup, the handle passing close over it: the dip's position tolerance is
    LADLE_DEEP_DIP_TOLERANCE_M there (b10-pot-au-feu's E601 at 4 mm), the default in the shallower mixing bowl."""
    from kitchen_planner.types import ResolvedTask

    def dip(source):
        motion = library.task_motion(ResolvedTask(1, 0, "transfer", sources=(source,), foods=("x",), target="plate",
                                                  tool="ladle"), _PotFrames())
        return next(k for p in motion.primitives if p.name == "scoop" for k in p.key_poses if "dip" in k.label)

    assert dip("pot").position_tolerance_m == pytest.approx(library.LADLE_DEEP_DIP_TOLERANCE_M)
    assert dip("mixing_bowl").position_tolerance_m == pytest.approx(0.004)
    assert library.LADLE_DEEP_DIP_TOLERANCE_M < library.LADLE_DIP_M - 0.035  # the cup (35 mm) stays off the floor


@pytest.mark.slow
def test_a_ladle_dips_into_the_pot_beside_the_robot_from_the_pose_above_it():
    """Boiled food ladled out of the pot into a bowl (「ゆでたブロッコリーを容器に入れる」, shared puripuri-7): the pot
    stands on the burner 0.27 m from the robot's base, so the configuration nearest the one above the pot puts the
    arm through the pot's wall, and every seed pulled towards it converged on it (E601 'ladle dip in pot').  The
    second IK round solves each wide seed staying near that seed, another branch of the arm: the dip is reached,
    the cup inside the pot within the key pose's tolerance, level within the dip's angle, clear at the scoop's
    bounds."""
    import numpy as np

    from kitchen_planner.planning.clearance import apply_pair_bounds
    from kitchen_planner.planning.ik import solve_ik
    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.planner import PlannerOptions, RecipePlanner

    recipe = analysis("r", ["水", "ブロッコリー"], [
        [["add", "A:水", "F:ブロッコリー", "E:鍋"], ["parboil", "S:3分"]],
        [["add", "F:ブロッコリー", "U:容器"]]])
    kitchen = compose_kitchen(recipe)
    resolved, _ = resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)
    task = resolved[-1]
    assert task.executable and task.sources == ("pot",) and task.tool == "ladle", task
    planner = RecipePlanner(kitchen.layout, PlannerOptions())
    motion = library.task_motion(task, planner.frames)
    scoop = next(p for p in motion.primitives if p.name == "scoop")
    for primitive in motion.primitives[:motion.primitives.index(scoop)]:
        if primitive.name == "grab":
            planner.grasp(primitive.grasp_object, planner.q)
        elif primitive.key_poses:
            planner.motion(2, 0, "add", primitive, None, "add")
    above, dip = scoop.key_poses[:2]
    assert dip.reference == "pot" and dip.frame == "centre" and dip.moving == "tip"
    scene = planner.scene_for("ladle")
    apply_pair_bounds(scene, scoop, planner.options.trajectory.clearance)
    options = planner._ik_options(scoop, dip)
    q_above = solve_ik(scene, planner.ik_target(above, "ladle", planner.q), planner.q, planner.rng, options)
    target = planner.ik_target(dip, "ladle", q_above)
    q = solve_ik(scene, target, q_above, planner.rng, options)
    X_WT = scene.tcp_pose(q)
    cup = X_WT.multiply(np.asarray(target.p_TQ))
    assert np.max(np.abs(cup - target.p_WQ)) <= dip.position_tolerance_m + 1e-6
    rim = scene.frame_pose("pot", "rim").translation()
    assert math.hypot(*(cup - rim)[:2]) < 0.04 and cup[2] < rim[2]  # inside the pot, below its rim
    cup_z = X_WT.rotation().matrix() @ planner.placement("ladle").frames_T["tip"].rotation().matrix()[:, 2]
    assert math.degrees(math.acos(min(1.0, cup_z[2]))) <= math.degrees(dip.angle_rad) + 0.1
    assert scene.min_distance(q) >= -1e-6
