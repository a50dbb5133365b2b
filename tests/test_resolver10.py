"""Session 10: tasks the resolver skipped for a wrong reason (issue 10), each rule with the case it must still refuse."""

from __future__ import annotations

from dataclasses import replace

import pytest

from kitchen_planner.planning.kitchen import compose_kitchen
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.objects import DURING_COOKING, ObjectDatabase, is_prerequisite, resolve_recipe
from kitchen_planner.types import Role
from planning_cases import analysis


def resolve(recipe, layout=None):
    layout = layout if layout is not None else compose_kitchen(recipe, validate=False).layout
    resolved, snapshots = resolve_recipe(ObjectDatabase.from_layout(layout, recipe), recipe)
    return resolved, snapshots


def as_target(recipe, step: int, task: int, code: int):
    """``recipe`` with one code's role set to target (a に complement: 「ご飯の上にのせる」)."""
    steps = list(recipe.steps)
    sentence = steps[step - 1].sentences[0]
    tasks = list(sentence.tasks)
    codes = list(tasks[task].codes)
    codes[code] = replace(codes[code], role=Role.TARGET)
    tasks[task] = replace(tasks[task], codes=tuple(codes))
    steps[step - 1] = replace(steps[step - 1], sentences=(replace(sentence, tasks=tuple(tasks)),))
    return replace(recipe, steps=tuple(steps))


# ------------------------------------------------------------------ a dressing mixed in a bowl goes onto the dish


def test_a_dressing_just_mixed_in_a_bowl_is_poured_onto_the_dish_served_before():
    """「器に盛り、混ぜ合わせた☆をかける」: ☆ is mixed in the bowl (now the container in use), then poured, naming no
    container, onto the plate in use before it, not refused as already in the bowl."""
    recipe = analysis("r", ["ほうれん草", "めんつゆ", "水"], [
        [["parboil", "F:ほうれん草", "E:鍋"]],
        [["transfer", "U:皿"], ["mix", "A:めんつゆ", "A:水"], ["pour", "A:めんつゆ", "A:水"]]])
    resolved, snapshots = resolve(recipe)
    _, serve, mix, pour = resolved
    assert serve.executable and serve.target == "plate"
    assert mix.executable and mix.target == "mixing_bowl"
    assert pour.executable, pour.reason
    assert pour.sources == ("mixing_bowl",) and pour.target == "plate" and set(pour.foods) == {"めんつゆ", "水"}
    assert {"ほうれん草", "めんつゆ", "水"} <= set(snapshots[-1].object("plate").contents)


def test_a_mixture_with_no_dish_before_it_is_still_refused_as_already_there():
    """Nothing was in use before the bowl: the put-in restates the mix and stays refused."""
    recipe = analysis("r", ["めんつゆ", "水"], [[["mix", "A:めんつゆ", "A:水"], ["pour", "A:めんつゆ", "A:水"]]])
    (mix, pour), _ = resolve(recipe)
    assert mix.executable and mix.target == "mixing_bowl"
    assert not pour.executable and "already in mixing_bowl" in pour.reason


def test_food_already_in_the_pan_on_the_heater_is_not_sent_back_to_the_dish():
    """Only a mixture made on no heater goes to the container used before: a restated put-in in the pan is refused."""
    recipe = analysis("r", ["玉ねぎ", "ご飯"], [
        [["transfer", "F:ご飯", "U:皿"]],
        [["add", "F:玉ねぎ", "E:フライパン"], ["stir_fry"], ["add", "F:玉ねぎ"]]])
    resolved, _ = resolve(recipe)
    again = resolved[-1]
    assert not again.executable and "already in frying_pan" in again.reason


# ------------------------------------------------------------------ a food the task puts things on names the destination


def test_a_transfer_onto_a_served_food_takes_the_food_on_the_heater_there():
    """「丼に盛ったご飯の上にのせる」: ご飯 (a に complement) is where the food goes, the container holding it; what
    moves is the food cooking on the heater, not the rice onto its own plate."""
    recipe = analysis("r", ["鶏肉", "だし汁", "ご飯"], [
        [["add", "A:だし汁", "F:鶏肉", "E:フライパン"], ["simmer"]],
        [["transfer", "F:ご飯", "U:丼"], ["transfer", "F:ご飯"]]])
    recipe = as_target(recipe, 2, 1, 0)
    resolved, _ = resolve(recipe)
    serve, onto = resolved[2:]
    assert serve.executable and serve.target == "plate" and serve.foods == ("ご飯",)
    assert onto.executable, onto.reason
    assert onto.sources == ("frying_pan",) and onto.target == "plate" and set(onto.foods) == {"鶏肉", "だし汁"}


def test_a_food_still_in_its_ingredient_container_does_not_name_a_destination():
    """「大葉をむね肉の上に乗せる」 with the chicken still in its ingredient container (which accepts no food): the
    container holding it is not taken as the destination."""
    recipe = as_target(analysis("r", ["鶏肉", "大葉"], [[["transfer", "F:大葉", "F:鶏肉"]]]), 1, 0, 1)
    (onto,), _ = resolve(recipe)
    assert not (onto.executable and onto.target and onto.target.startswith("ingredient"))


# ------------------------------------------------------------------ 溶き卵: the eggs where they are


def test_beaten_egg_names_the_eggs_beaten_earlier_in_their_bowl():
    """「溶き卵を回し入れる」 with 卵 listed and beaten in the bowl earlier: the eggs from that bowl (food_wholes.tsv),
    not the pan's own contents (refused before as already in the pan)."""
    recipe = analysis("r", ["卵", "玉ねぎ"], [
        [["mix", "F:卵", "U:ボウル"]],
        [["add", "F:玉ねぎ", "E:フライパン"], ["stir_fry"], ["pour", "F:溶き卵"]]])
    resolved, _ = resolve(recipe)
    pour = resolved[-1]
    assert pour.executable, pour.reason
    assert pour.sources == ("mixing_bowl",) and pour.foods == ("卵",) and pour.target == "frying_pan"


def test_beaten_egg_with_no_egg_listed_is_still_an_unknown_intermediate_product():
    recipe = analysis("r", ["玉ねぎ"], [[["pour", "F:溶き卵", "E:フライパン"]]])
    (pour,), _ = resolve(recipe)
    assert not pour.executable and "溶き卵" in pour.reason


# ------------------------------------------------------------------ a preparation's food since put into cookware


def test_a_drain_after_the_robot_parboiled_the_prepared_food_is_not_mise_en_place():
    """「しらたきは切って、さっと下茹でし、ザルにあげる」: the drain names no food; it acts on the food the step prepared,
    which the robot has since put into the pot, so it is not done before starting on the now empty ingredient
    container: the robot pours the pot out into the colander (planning/drain.py), or without a colander in its bowl
    a person does it during cooking."""
    recipe = analysis("r", ["しらたき"], [[["cut", "F:しらたき"], ["parboil"], ["drain", "U:ザル"]]])
    (cut, parboil, drain), _ = resolve(recipe)
    assert is_prerequisite(cut)
    assert parboil.executable and parboil.target == "pot" and parboil.foods == ("しらたき",)
    assert not is_prerequisite(drain) and drain.executable and drain.sources == ("pot",), drain
    layout = compose_kitchen(recipe, validate=False).layout
    layout = replace(layout, objects=tuple(o for o in layout.objects if o.model_name != "drain_bowl"))
    (_, _, drain), _ = resolve(recipe, layout)
    assert not is_prerequisite(drain) and not drain.executable
    assert "pot" in drain.reason and drain.reason.endswith(DURING_COOKING)


def test_a_drain_of_a_prepared_food_still_in_its_container_stays_mise_en_place():
    recipe = analysis("r", ["米"], [[["wash", "F:米"], ["drain", "U:ザル"]]])
    (wash, drain), _ = resolve(recipe)
    assert is_prerequisite(wash) and is_prerequisite(drain) and "ingredient" in drain.reason


# ------------------------------------------------------------------ the issue's three nonsense cases stay refused


@pytest.fixture(scope="module")
def default_layout():
    return load_layout()


def test_the_three_nonsense_cases_of_issue_10_stay_refused(default_layout):
    """「flip food on ボウル」 (no hot plate), 「mix 皿」 (an empty plate), 「add ご飯 -> 卵」 (rice into the eggs' own
    container) are refused with their reasons after this session's rules."""
    no_heater = replace(default_layout, objects=tuple(o for o in default_layout.objects if o.role != "heater"))
    recipe = analysis("r", ["ホットケーキミックス", "水"], [
        [["add", "F:ホットケーキミックス", "A:水", "U:ボウル"], ["mix", "T:泡立て器"]], [["flip"]]])
    (_, _, flip), _ = resolve(recipe, no_heater)
    assert not flip.executable and "not on a heater" in flip.reason

    (mix,), _ = resolve(analysis("r", ["卵"], [[["mix", "U:皿", "T:泡立て器"]]]), default_layout)
    assert not mix.executable and "holds no food" in mix.reason

    no_bowl = replace(default_layout, objects=tuple(o for o in default_layout.objects if o.name != "mixing_bowl"))
    (beat, add), _ = resolve(analysis("r", ["卵", "ご飯"], [[["mix", "F:卵"]], [["add", "F:ご飯"]]]), no_bowl)
    assert beat.executable and beat.target == "ingredient_bowl_1"
    assert not add.executable and "does not accept other food" in add.reason


# ------------------------------------------------------------------ a kind of food (野菜, きのこ): its listed members


def test_a_kind_of_food_names_the_listed_ingredients_of_that_kind():
    """「きのこを全部加える」: the listed しめじ, エリンギ and しいたけ (MEXT group 08 in their F rows:
    food_categories.tsv), not the pan's own contents (refused before as already in the pan); the butter is not one."""
    recipe = analysis("r", ["しめじ", "エリンギ", "生しいたけ", "バター"], [
        [["add", "A:バター", "E:フライパン"], ["heat"], ["add", "F:きのこ"], ["stir_fry"]]])
    resolved, _ = resolve(recipe)
    add = resolved[2]
    assert add.executable, add.reason
    assert set(add.foods) == {"しめじ", "エリンギ", "生しいたけ"} and add.target == "frying_pan"


def test_vegetables_named_with_a_step_reference_are_that_step_s_vegetables_not_a_sauce_in_the_bowl():
    """「(1)の野菜とシーフードミックスを加える」 into the batter: the listed vegetables (MEXT 06), not the sauce mixed in
    step 1, and no starch (片栗粉, MEXT 02) with them."""
    recipe = analysis("r", ["にら", "玉ねぎ", "えび", "片栗粉", "しょうゆ", "酢"], [
        [["cut", "F:にら"], ["cut", "F:玉ねぎ"], ["mix", "A:しょうゆ", "A:酢"]],
        [["add", "A:片栗粉", "U:ボウル"], ["add", "F:@1|野菜", "F:えび"]]])
    resolved, _ = resolve(recipe)
    add = resolved[-1]
    assert add.executable, add.reason
    assert set(add.foods) == {"にら", "玉ねぎ", "えび"}


def test_a_kind_with_no_listed_member_is_not_guessed():
    recipe = analysis("r", ["豚肉", "しょうゆ"], [[["add", "F:豚肉", "E:フライパン"], ["add", "F:きのこ"]]])
    resolved, _ = resolve(recipe)
    assert not resolved[-1].executable


def test_beaten_eggs_mixed_with_seasonings_are_poured_as_that_mixture():
    """「卵液を流し入れる」 with the eggs beaten with ☆ in the bowl: the bowl's mixture, not the eggs alone."""
    recipe = analysis("r", ["卵", "砂糖", "しょうゆ"], [
        [["add", "F:卵", "A:砂糖", "A:しょうゆ", "U:ボウル"], ["mix"]],
        [["heat", "E:フライパン"], ["pour", "F:溶き卵"]]])
    resolved, _ = resolve(recipe)
    pour = resolved[-1]
    assert pour.executable and pour.sources == ("mixing_bowl",) and set(pour.foods) == {"卵", "砂糖", "しょうゆ"}


def test_the_food_categories_table_refuses_a_group_that_is_not_a_mext_number(tmp_path):
    from kitchen_planner.errors import VocabularyError
    from kitchen_planner.planning.objects import PLANNING_TABLES, _read_planning_table

    bad = tmp_path / "food_categories.tsv"
    bad.write_text("word\tgroups\texample\tsource\n野菜\tvegetables\t野菜を炒める\twritten\n", encoding="utf-8")
    with pytest.raises(VocabularyError) as error:
        _read_planning_table(str(bad), PLANNING_TABLES["food_categories.tsv"])
    assert error.value.code == "E225"


# ------------------------------------------------------------------ drained into a colander: out of the pot


def test_food_drained_into_a_colander_leaves_the_pot_and_is_put_in_again_later():
    """「しらたきは切って下茹でし、ザルにあげる」 then 「鍋に油を熱し…しらたきを加える」: the drain (the robot's: the pot
    poured out into the colander, planning/drain.py) empties the pot, the しらたき waiting in the colander, so the
    later add is done, not refused as already in the pot, and the oil is not heated with the boiled food in it."""
    recipe = analysis("r", ["しらたき", "牛肉", "油"], [
        [["cut", "F:しらたき"], ["parboil"], ["drain", "U:ザル"]],
        [["heat", "A:油", "E:鍋"], ["add", "F:牛肉"], ["add", "F:しらたき"]]])
    resolved, snapshots = resolve(recipe)
    drain = resolved[2]
    assert drain.executable and drain.foods == ("しらたき",) and drain.target == "colander"
    assert "しらたき" not in snapshots[3].object("pot").contents
    add = resolved[-1]
    assert add.executable and add.target == "pot" and add.foods == ("しらたき",) and add.sources == ("colander",)


def test_food_drained_into_a_colander_is_what_the_next_task_naming_no_food_puts_in():
    """「スパゲッティはザルで湯を切り、フライパンに加える」: the add names no food: the pasta just drained."""
    recipe = analysis("r", ["スパゲッティ", "塩", "ベーコン"], [
        [["parboil", "F:スパゲッティ", "A:塩", "E:鍋"]],
        [["add", "F:ベーコン", "E:フライパン"], ["stir_fry"]],
        [["drain", "F:スパゲッティ", "U:ザル"], ["add", "E:フライパン"]]])
    resolved, _ = resolve(recipe)
    drain, add = resolved[-2:]
    assert drain.executable and ("pot", "塩") in drain.drained  # poured away with the water
    assert add.executable and add.foods == ("スパゲッティ",) and add.target == "frying_pan"


def test_a_drain_with_no_colander_named_keeps_the_food_in_the_pot():
    """「湯を切る」 with no vessel named: the water is poured away, the food stays (drained_liquids.tsv): in the pot
    when a person drains it (no colander in its bowl), in the colander the robot poured the pot out into."""
    recipe = analysis("r", ["ほうれん草", "湯"], [[["parboil", "F:ほうれん草", "A:湯", "E:鍋"], ["drain"]]])
    resolved, snapshots = resolve(recipe)
    assert snapshots[-1].object("colander").contents == ("ほうれん草",) and not snapshots[-1].object("pot").contents
    layout = compose_kitchen(recipe, validate=False).layout
    layout = replace(layout, objects=tuple(o for o in layout.objects if o.model_name not in ("drain_bowl", "colander")))
    resolved, snapshots = resolve(recipe, layout)
    assert snapshots[-1].object("pot").contents == ("ほうれん草",)


# ------------------------------------------------------------------ a name listed as an の-phrase


def test_a_food_listed_as_the_first_part_of_a_no_phrase_names_that_line():
    """「ぶりを入れる」 with 「ぶりのあら」 listed: that ingredient, not an unknown intermediate product."""
    recipe = analysis("r", ["ぶりのあら", "大根"], [[["add", "F:大根", "E:鍋"], ["add", "F:ぶり"]]])
    resolved, _ = resolve(recipe)
    assert resolved[-1].executable and resolved[-1].foods == ("ぶりのあら",)


def test_a_no_phrase_matching_two_listed_lines_is_not_guessed():
    recipe = analysis("r", ["鶏の胸肉", "鶏のもも肉"], [[["add", "F:鶏", "E:鍋"]]])
    (add,), _ = resolve(recipe)
    assert not add.executable


# ------------------------------------------------------------------ the food a step reference names, where it is


def test_a_step_reference_finds_its_food_where_the_robot_put_it_in_that_step():
    """「牛肉は切り、ボウルに入れて下味を加え…ピーマンは切る」 then 「1の牛肉を入れる」: the beef is in the bowl, though the
    step's later preparations left their results in other containers (was: names no food)."""
    recipe = analysis("r", ["牛肉", "酒", "ピーマン", "油"], [
        [["cut", "F:牛肉"], ["add", "U:ボウル"], ["add", "A:酒"], ["cut", "F:ピーマン"]],
        [["heat", "A:油", "E:フライパン"], ["add", "F:@1|牛肉"]]])
    resolved, _ = resolve(recipe)
    add = resolved[-1]
    assert add.executable, add.reason
    assert add.foods == ("牛肉",) and add.sources == ("mixing_bowl",) and add.target == "frying_pan"


# ------------------------------------------------------------------ stirred again in its bowl, then poured into the pan


def test_a_sauce_stirred_again_in_its_bowl_is_poured_into_the_pan_cooking_on():
    """「合わせ調味料をもう一度混ぜてから回し入れる」 with the sauce in the bowl and the pan cooking: the pour takes the
    bowl's sauce into the pan (was: names no food, the bowl taken as the target), and the stir-fry after it is
    in the pan."""
    recipe = analysis("r", ["豚肉", "しょうゆ", "砂糖"], [
        [["mix", "A:しょうゆ", "A:砂糖", "U:ボウル"]],
        [["add", "F:豚肉", "E:フライパン"], ["stir_fry"]],
        [["mix", "A:しょうゆ", "A:砂糖"], ["pour"], ["stir_fry"]]])
    resolved, _ = resolve(recipe)
    mix, pour, stir = resolved[-3:]
    assert mix.executable and mix.target == "mixing_bowl"
    assert pour.executable and pour.sources == ("mixing_bowl",) and pour.target == "frying_pan", pour
    assert stir.executable and stir.target == "frying_pan"


# ------------------------------------------------------------------ a sauce warmed again and poured over the dish


def test_a_pour_naming_no_food_after_warming_the_sauce_goes_over_the_dish_served_before():
    """「器に盛り、(3)のあんを温め直してかける」: the pour names no food: the pot's sauce, over the plate."""
    recipe = analysis("r", ["卵", "水", "片栗粉"], [
        [["add", "A:水", "A:片栗粉", "E:鍋"], ["simmer"]],
        [["add", "F:卵", "E:フライパン"], ["bake"]],
        [["transfer", "U:皿"], ["heat", "E:鍋"], ["pour"]]])
    resolved, snapshots = resolve(recipe)
    pour = resolved[-1]
    assert pour.executable, pour.reason
    assert pour.sources == ("pot",) and pour.target == "plate" and set(pour.foods) == {"水", "片栗粉"}


def test_an_add_naming_no_food_is_not_sent_over_the_dish():
    """Only a pour is poured over the dish; an add naming no food with nothing else worked on stays refused."""
    recipe = analysis("r", ["卵", "水"], [
        [["add", "A:水", "E:鍋"], ["simmer"]],
        [["add", "F:卵", "E:フライパン"], ["bake"]],
        [["transfer", "U:皿"], ["heat", "E:鍋"], ["add"]]])
    resolved, _ = resolve(recipe)
    assert not resolved[-1].executable and "names no food" in resolved[-1].reason


def test_vegetables_drained_together_are_moved_together_by_the_next_transfer():
    """「ザルで湯を切り、ボウルに移す」 after boiling じゃがいも and にんじん: the transfer names no food: both, drained just
    before and waiting in one container (was: no food is on a heater)."""
    recipe = analysis("r", ["じゃがいも", "にんじん", "水"], [
        [["parboil", "F:じゃがいも", "F:にんじん", "A:水", "E:鍋"]],
        [["drain", "U:ザル"], ["transfer", "U:ボウル"]]])
    resolved, _ = resolve(recipe)
    drain, move = resolved[-2:]
    assert drain.executable and drain.drained == (("pot", "水"),)
    assert move.executable, move.reason
    assert set(move.foods) == {"じゃがいも", "にんじん"} and move.target == "mixing_bowl" and len(move.sources) == 1
