"""Session 14 coverage: a product word naming the mixture made earlier in its step, the hot plate's lid, the
colander shaken out over its bowl (procedure level here; planned with Drake and verified in the slow tests)."""

from __future__ import annotations

import pytest

from kitchen_planner.planning.objects import ObjectDatabase, resolve_recipe
from planning_cases import analysis


def _resolved(recipe):
    from kitchen_planner.planning.kitchen import compose_kitchen

    kitchen = compose_kitchen(recipe, validate=False)
    return resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)[0]


def test_a_product_word_names_the_mixture_made_earlier_in_its_step_after_a_serving():
    # 「ボウルに酢と油を入れて混ぜ、たれを作る。皿にきゅうりを盛り、たれをかける」: the sauce is the bowl's mixture,
    # not the cucumber already on the plate
    recipe = analysis("r", ["酢", "油", "きゅうり"], [
        [["add", "A:酢", "A:油", "U:ボウル"], ["mix"], ["transfer", "F:きゅうり", "U:皿"], ["pour", "F:たれ"]]])
    *_, serve, pour = _resolved(recipe)
    assert serve.executable and serve.target == "plate"
    assert pour.executable, pour.reason
    assert pour.sources == ("mixing_bowl",) and pour.target == "plate" and set(pour.foods) == {"酢", "油"}


def test_a_product_word_with_no_mixture_in_its_step_is_still_refused_with_the_reason():
    recipe = analysis("r", ["きゅうり"], [[["transfer", "F:きゅうり", "U:皿"], ["pour", "F:たれ"]]])
    pour = _resolved(recipe)[-1]
    assert not pour.executable and "already in plate" in pour.reason



def _with_verb_at(recipe, step: int, index: int, verb: str, start: int):
    import dataclasses

    recipe = _with_verb(recipe, step, index, verb)
    sentence = recipe.steps[step - 1].sentences[0]
    tasks = list(sentence.tasks)
    tasks[index] = dataclasses.replace(tasks[index], verb=dataclasses.replace(tasks[index].verb, start=start))
    steps = list(recipe.steps)
    steps[step - 1] = dataclasses.replace(steps[step - 1], sentences=(dataclasses.replace(sentence, tasks=tuple(tasks)),))
    return dataclasses.replace(recipe, steps=tuple(steps))


def test_a_product_word_after_the_mixing_verb_names_what_it_makes_not_a_food_it_takes():
    # 「ボウルに酢、しょうゆを合わせたたれを皿に添える」: たれ (start 6) follows 合わせる (start 5)
    recipe = analysis("r", ["酢", "しょうゆ"], [
        [["mix", "A:酢", "A:しょうゆ", "U:ボウル", "F:たれ"], ["serve", "F:たれ", "U:皿"]]])
    mix, serve = _resolved(_with_verb_at(recipe, 1, 0, "合わせる", 5))
    assert mix.executable and set(mix.foods) == {"酢", "しょうゆ"} and mix.target == "mixing_bowl", mix.reason
    assert serve.executable and serve.sources == ("mixing_bowl",) and serve.target == "plate", serve.reason
    # before the verb (「たれに酢としょうゆを混ぜる」) the word is a food the mix takes: here none was made, refused
    before = _resolved(_with_verb_at(recipe, 1, 0, "合わせる", 7))[0]
    assert not before.executable and "nothing has been prepared yet" in before.reason

# ---------------------------------------------------------------- the colander shaken dry over its bowl


def _with_verb(recipe, step: int, index: int, verb: str):
    """``recipe`` with the V code ``verb`` on task ``index`` of step ``step`` (the analysis sets it from the text)."""
    import dataclasses

    from kitchen_planner.types import Code, CodeType, Role

    steps = list(recipe.steps)
    sentence = steps[step - 1].sentences[0]
    tasks = list(sentence.tasks)
    tasks[index] = dataclasses.replace(tasks[index], verb=Code(CodeType.V, -1, verb, verb, Role.OPERATION))
    steps[step - 1] = dataclasses.replace(steps[step - 1], sentences=(dataclasses.replace(sentence, tasks=tuple(tasks)),))
    return dataclasses.replace(recipe, steps=tuple(steps))


def _boiled_then_shaken(verb: str):
    """鍋でブロッコリーを茹で、ザルにあげる。ボウルに砂糖としょうゆを混ぜ、ブロッコリーの<verb>、加えて和える。"""
    recipe = analysis("r", ["ブロッコリー", "水", "砂糖", "しょうゆ"], [
        [["add", "F:ブロッコリー", "A:水", "E:鍋"], ["parboil", "C:medium"], ["drain", "U:ザル"]],
        [["mix", "A:砂糖", "A:しょうゆ", "U:ボウル"], ["drain", "F:ブロッコリー"], ["add", "F:ブロッコリー"], ["mix"]],
    ])
    return _with_verb(recipe, 2, 1, verb)


def _boiled_shaken_and_fried():
    """鍋でブロッコリーを茹で、ザルにあげる。水気を切り、フライパンに加えて炒める。"""
    recipe = analysis("r", ["ブロッコリー", "水"], [
        [["add", "F:ブロッコリー", "A:水", "E:鍋"], ["parboil", "C:medium"], ["drain", "U:ザル"]],
        [["drain", "F:ブロッコリー"], ["add", "F:ブロッコリー", "E:フライパン"]],
    ])
    return _with_verb(recipe, 2, 0, "水気を切る")


def test_food_already_in_the_colander_is_shaken_dry_over_its_bowl_and_stays_there():
    from kitchen_planner.planning.shaking import ShakeTask

    resolved = _resolved(_boiled_then_shaken("水気を切る"))
    _, _, _, mix, shake, add, _ = resolved
    assert isinstance(shake, ShakeTask) and shake.executable, shake.reason
    assert (shake.sources, shake.target, shake.discard) == (("colander",), "colander", "drain_bowl")
    assert shake.foods == ("ブロッコリー",)
    # the bowl mixed before stays the container in use: the broccoli goes from the colander into it
    assert add.executable and add.sources == ("colander",) and add.target == "mixing_bowl", add.reason


def test_squeezing_by_hand_in_the_colander_stays_a_persons():
    from kitchen_planner.planning.objects import DURING_COOKING

    shake = _resolved(_boiled_then_shaken("絞る"))[4]
    assert not shake.executable and shake.reason.endswith(DURING_COOKING) and "colander" in shake.reason


def test_the_shake_lifts_the_colander_upright_moves_it_to_and_fro_above_its_place_and_sets_it_back():
    from kitchen_planner.planning import motion_library as library
    from kitchen_planner.planning.shaking import SHAKE_AMPLITUDE_M, SHAKE_COUNT, SHAKE_LIFT_M

    shake = _resolved(_boiled_then_shaken("水気を切る"))[4]
    primitives = library.task_motion(shake, None).primitives
    assert [p.name for p in primitives] == ["move", "approach", "grab", "lift", "drain", "move", "place", "release",
                                            "leave"]
    assert primitives[2].grasp_object == "colander" and primitives[-2].grasp_object == "colander"
    drain = primitives[4]
    assert drain.held == "colander" and drain.keep_upright
    xs = [k.offset_m[0] for k in drain.key_poses]
    assert len(xs) == SHAKE_COUNT + 1 and max(xs) == pytest.approx(SHAKE_AMPLITUDE_M) and min(xs) < 0
    assert all(k.reference == "colander" and k.frame == "grasp" and k.orientation == "upright"
               and k.offset_m[2] == pytest.approx(SHAKE_LIFT_M) for k in drain.key_poses)


def test_the_shaking_verbs_are_data_with_examples():
    from kitchen_planner.planning.objects import planning_table

    rows = planning_table("shaking.tsv")
    assert {"水気を切る", "湯を切る"} <= {r["verb"] for r in rows} and "絞る" not in {r["verb"] for r in rows}
    assert all(r["example"] and r["source"] for r in rows)


# ---------------------------------------------------------------- the hot plate's lid


def _okonomiyaki():
    """ホットプレートを熱し、生地を流し入れる。蓋をして焼き、蓋を取って裏返す。"""
    recipe = analysis("r", ["薄力粉", "水"], [
        [["add", "F:薄力粉", "A:水", "U:ボウル"], ["mix"]],
        [["pour", "E:ホットプレート", "C:medium", "F:生地"], ["cover"], ["bake", "S:5分"], ["cover"], ["flip"]],
    ])
    recipe = _with_verb(recipe, 2, 1, "蓋をする")
    return _with_verb(recipe, 2, 3, "蓋を取る")


def test_the_hot_plate_is_covered_with_its_own_lid():
    from kitchen_planner.planning.kitchen import compose_kitchen

    recipe = _okonomiyaki()
    assert "hot_plate_lid" in compose_kitchen(recipe, validate=False).pieces
    _, _, _, on, bake, off, flip = _resolved(recipe)
    assert on.executable and on.lid_on == (("hot_plate_lid", "hot_plate"),), on.reason
    assert off.executable and off.lid_off == (("hot_plate_lid", "hot_plate"),), off.reason
    assert flip.executable and not getattr(flip, "lid_off", ())  # the lid is already off


def test_the_hot_plate_lid_model_rests_on_the_griddle_lip_above_a_pancake_body():
    import importlib.util
    import math
    import sys

    from kitchen_planner.paths import SDF_DIR
    from kitchen_planner.planning.layout import FOOTPRINTS
    from kitchen_planner.planning.motion_library import LID_SEAT_M

    spec = importlib.util.spec_from_file_location("generate_models", SDF_DIR.parents[1] / "tools" / "generate_models.py")
    models = importlib.util.module_from_spec(spec)
    sys.modules.setdefault(spec.name, models)
    spec.loader.exec_module(models)
    lid, plate = models.hot_plate_lid(), models.hot_plate()
    assert set(lid.frames) == {"grasp", "handle", "rim"}
    boxes = [s for s in lid.links[0].shapes if s.kind == "box"]

    def corners(b):
        c, s_ = math.cos(b.pose[5]), math.sin(b.pose[5])
        for dx in (-b.dims[0] / 2, b.dims[0] / 2):
            for dy in (-b.dims[1] / 2, b.dims[1] / 2):
                yield math.hypot(b.pose[0] + c * dx - s_ * dy, b.pose[1] + s_ * dx + c * dy)

    reach = max(r for b in boxes for r in corners(b))
    lip_inner = min(abs(s.pose[1]) - s.dims[1] / 2 for s in plate.links[0].shapes if s.dims[0] > 0.2 and s.dims[1] < 0.01)
    assert reach > lip_inner + 0.01  # it rests on the lip's long sides, 1 cm over them
    assert reach <= FOOTPRINTS["hot_plate_lid"][0][2]
    underside = min(b.pose[2] - b.dims[2] / 2 for b in boxes)
    rim_z, surface_z = plate.frames["rim"][1][2], plate.frames["centre"][1][2]
    above_food = rim_z + LID_SEAT_M + underside - (surface_z + models.PANCAKE_THICKNESS)
    assert above_food > 0.0125  # let go clear of a pancake body by the margin and the planner's allowance


# ---------------------------------------------------------------- a food bag held open in its stand (ポリ袋)


def _bagged():
    """ポリ袋にきゅうりと塩を入れてもみ、5分おく。フライパンに移して炒める。"""
    return analysis("r", ["きゅうり", "塩"], [
        [["add", "F:きゅうり", "A:塩", "U:ポリ袋"], ["knead"], ["rest", "S:5分"]],
        [["transfer", "E:フライパン"], ["stir_fry", "C:medium"]],
    ])


def test_a_food_bag_is_a_container_in_its_stand_filled_worked_and_poured_out():
    from kitchen_planner.planning.kitchen import compose_kitchen

    recipe = _bagged()
    assert "bag_stand" in compose_kitchen(recipe, validate=False).pieces
    add, knead, rest, transfer, fry = _resolved(recipe)
    assert add.executable and add.target == "bag_stand" and set(add.foods) == {"きゅうり", "塩"}, add.reason
    assert knead.executable and knead.target == "bag_stand", knead.reason
    assert rest.executable and rest.target == "bag_stand", rest.reason
    assert transfer.executable and transfer.sources == ("bag_stand",) and transfer.target == "frying_pan", \
        transfer.reason


def test_the_bag_model_is_poured_out_over_its_spout_and_grasped_on_its_ring():
    from kitchen_planner.planning.emptying import emptying_way
    from kitchen_planner.planning.layout import MODEL_ROLES

    assert emptying_way("bag_stand") == "spout" and MODEL_ROLES["bag_stand"] == "cookware"
    text = (__import__("kitchen_planner.paths", fromlist=["SDF_DIR"]).SDF_DIR / "bag_stand.sdf").read_text()
    assert all(f'<frame name="{f}"' in text for f in ("grasp", "centre", "rim", "spout"))


# ---------------------------------------------------------------- planned with Drake and verified


@pytest.mark.slow
def test_the_shake_plans_and_verifies_in_the_composed_kitchen():
    from planning_cases import planned_and_verified

    plan = planned_and_verified(_boiled_shaken_and_fried())
    shake = [s.primitive for s in plan.segments if (s.step, s.task) == (2, 0)]
    assert "drain" in shake and shake.count("grab") == 1 and "pour" not in shake  # lifted and shaken, not tilted


@pytest.mark.slow
def test_the_hot_plate_lid_plans_and_verifies_in_the_composed_kitchen():
    from planning_cases import planned_and_verified

    plan = planned_and_verified(_okonomiyaki())
    covers = [s for s in plan.segments if s.operation == "cover" and s.primitive == "cover"]
    assert len(covers) == 2  # lowered onto the griddle's lip, lifted off before the flip


@pytest.mark.slow
def test_the_food_bag_plans_and_verifies_in_the_composed_kitchen():
    from planning_cases import planned_and_verified

    plan = planned_and_verified(_bagged())
    grabs = [s.held_code for s in plan.segments if s.primitive == "grab"]
    assert len(grabs) >= 4  # the ingredient containers, the tool kneading in the bag, the bag poured out
