"""The object database: initial state from a layout and recipe, pure updates, resolution of omissions."""

from __future__ import annotations

import dataclasses

import pytest

from kitchen_planner.analysis.measures import parse_duration_s
from kitchen_planner.planning.objects import ObjectDatabase, is_prerequisite, parts_of, resolve_recipe
from kitchen_planner.planning.layout import load_layout
from planning_cases import analysis, pancake_analysis


@pytest.fixture(scope="module")
def layout():
    return load_layout()


def database_for(layout, recipe_analysis):
    return ObjectDatabase.from_layout(layout, recipe_analysis)


def test_ingredients_go_into_small_bowls_in_recipe_order(layout):
    db = database_for(layout, pancake_analysis())
    bowls = [o for o in db.objects if o.role == "ingredient_bowl"]
    assert [(b.name, b.contents, b.code) for b in bowls] == [
        ("ingredient_bowl_1", ("ホットケーキミックス",), "F0"),
        ("ingredient_bowl_2", ("水",), "A0"),
    ]
    assert db.object("mixing_bowl").code == "U0"
    assert db.object("whisk").code == "T0"
    assert db.object("hot_plate").role == "heater"
    assert not any(o.held for o in db.objects)


def test_updates_return_new_databases(layout):
    db = database_for(layout, pancake_analysis())
    held = db.grab("whisk")
    assert held.object("whisk").held and held.object("whisk").grasp == "grasp"
    assert not db.object("whisk").held  # the original is unchanged
    released = held.release("whisk", (0.1, 0.2, 0.0, 0.5))
    assert released.object("whisk").pose == (0.1, 0.2, 0.0, 0.5) and not released.object("whisk").held
    with pytest.raises(dataclasses.FrozenInstanceError):
        db.current_container = "x"


def test_pancake_resolution(layout):
    resolved, snapshots = resolve_recipe(database_for(layout, pancake_analysis()), pancake_analysis())
    add, mix, pour, bake1, flip, bake2, transfer = resolved
    assert all(r.executable for r in resolved)
    assert add.target == "mixing_bowl" and set(add.sources) == {"ingredient_bowl_1", "ingredient_bowl_2"}
    assert mix.target == "mixing_bowl" and mix.tool == "whisk"  # container filled in: the current one
    assert pour.sources == ("mixing_bowl",) and pour.target == "hot_plate" and pour.tool == "ladle"
    assert pour.heat == "medium"  # 熱した: the heater is switched on before pouring
    assert bake1.heater == "hot_plate" and bake1.duration_s == pytest.approx(180.0) and bake1.heat is None
    assert flip.target == "hot_plate" and flip.tool == "turner"  # food on the heater, default turner
    assert bake2.heat == "low" and bake2.duration_s == pytest.approx(120.0)
    assert transfer.sources == ("hot_plate",) and transfer.target == "plate" and transfer.tool == "turner"
    final = snapshots[-1]
    assert set(final.object("plate").contents) == {"水", "ホットケーキミックス"}
    assert final.object("mixing_bowl").contents == () and final.object("hot_plate").heat == "low"
    assert final.object("ingredient_bowl_1").contents == ()


def with_texts(recipe, texts: dict[int, str]):
    """``recipe`` with the sentence of each step in ``texts`` worded as given (the tasks stay as they are)."""
    steps = tuple(dataclasses.replace(step, sentences=tuple(dataclasses.replace(sentence, text=texts[step.n])
                                                            for sentence in step.sentences))
                  if step.n in texts else step for step in recipe.steps)
    return dataclasses.replace(recipe, steps=steps)


def test_a_target_without_objects_takes_the_unused_ingredients_only_when_its_sentence_names_them_together(layout):
    """「規定量入れる」 names every ingredient (collective_words.tsv): the ones not yet used go in."""
    recipe = analysis("r", ["小麦粉", "砂糖", "牛乳"], [[["add", "A:砂糖", "U:ボウル"]], [["add", "U:ボウル"]]])
    recipe = with_texts(recipe, {2: "規定量入れる。"})
    resolved, _ = resolve_recipe(database_for(layout, recipe), recipe)
    assert resolved[1].executable and set(resolved[1].foods) == {"小麦粉", "牛乳"}
    assert resolved[1].target == "mixing_bowl"
    assert any("not yet used" in note for note in resolved[1].filled)


def test_a_moving_task_naming_no_food_never_takes_everything_left(layout):
    """「ここは時間をかけて」 read as pour names no food: it pours nothing rather than the whole ingredient list."""
    recipe = analysis("r", ["小麦粉", "砂糖", "牛乳"], [[["add", "A:砂糖", "U:ボウル"]], [["pour", "U:ボウル"]]])
    recipe = with_texts(recipe, {2: "ここは時間をかけて。"})
    resolved, _ = resolve_recipe(database_for(layout, recipe), recipe)
    pour = resolved[1]
    assert not pour.executable and pour.foods == ()
    assert "names no food" in pour.reason


def test_a_moving_task_naming_no_food_moves_the_mixture_just_made_into_another_container():
    """「Aを混ぜ、フライパンに加える」: the mixture in the bowl, not the unused ingredients."""
    recipe = analysis("r", ["小麦粉", "砂糖", "牛乳"], [[["add", "A:砂糖", "F:牛乳", "U:ボウル"], ["mix"],
                                                      ["add", "E:フライパン"]]])
    resolved, _ = composed_resolution(recipe)
    add = resolved[2]
    assert add.executable and add.sources == ("mixing_bowl",) and set(add.foods) == {"砂糖", "牛乳"}
    assert "小麦粉" not in add.foods


def test_objects_without_target_use_the_current_container(layout):
    recipe = analysis("r", ["小麦粉", "卵"], [[["add", "F:小麦粉", "U:ボウル"]], [["add", "F:卵"]]])
    resolved, _ = resolve_recipe(database_for(layout, recipe), recipe)
    assert resolved[1].target == "mixing_bowl" and resolved[1].foods == ("卵",)


def test_step_reference_resolves_to_the_container_of_that_step(layout):
    recipe = analysis("r", ["卵", "牛乳"], [
        [["add", "F:卵", "F:牛乳", "U:ボウル"], ["mix"]],
        [["heat", "E:ホットプレート"]],
        [["pour", "F:@1", "E:ホットプレート", "T:お玉"]],
    ])
    resolved, _ = resolve_recipe(database_for(layout, recipe), recipe)
    pour = resolved[-1]
    assert pour.executable and pour.sources == ("mixing_bowl",) and set(pour.foods) == {"卵", "牛乳"}


def test_unrealisable_cookware_and_no_motion_operations_are_not_executable(layout):
    recipe = analysis("r", ["鶏肉"], [[["cut", "F:鶏肉"]], [["bake", "E:オーブン", "S:20分"]], [["add", "F:鶏肉", "E:鍋"]],
                                      [["steam", "E:蒸し器", "S:20分"]]])
    resolved, snapshots = resolve_recipe(database_for(layout, recipe), recipe)
    cut, oven, pot, steamer = resolved
    assert is_prerequisite(cut) and not cut.executable and cut.reason.startswith("before starting: cut 鶏肉")
    assert snapshots[-1].prerequisites == ((1, 0, cut.reason),)
    assert not oven.executable and "オーブン" in oven.reason and "closed appliance" in oven.reason  # appliances.tsv
    assert not steamer.executable and "蒸し器" in steamer.reason and "no model" in steamer.reason
    assert not pot.executable and "鍋" in pot.reason and "layout has no" in pot.reason


def test_an_operation_without_motion_on_food_being_cooked_is_skipped_not_a_prerequisite(layout):
    recipe = analysis("r", ["鶏肉"], [[["add", "F:鶏肉", "U:ボウル"]], [["shape", "F:鶏肉"]]])
    resolved, _ = resolve_recipe(database_for(layout, recipe), recipe)
    assert resolved[0].executable
    assert not is_prerequisite(resolved[1]) and "no motion" in resolved[1].reason and "mixing_bowl" in resolved[1].reason


def test_a_prerequisite_step_result_is_its_ingredient_containers(layout):
    recipe = analysis("r", ["玉ねぎ", "人参"], [[["cut", "F:玉ねぎ", "F:人参"]], [["add", "F:@1", "U:ボウル"]]])
    resolved, _ = resolve_recipe(database_for(layout, recipe), recipe)
    cut, add = resolved
    assert is_prerequisite(cut) and set(cut.sources) == {"ingredient_bowl_1", "ingredient_bowl_2"}
    assert add.executable and set(add.foods) == {"玉ねぎ", "人参"} and add.target == "mixing_bowl"


def test_more_ingredients_than_bowls_share_containers_by_the_task_that_moves_them(layout):
    names = [f"材料{k}" for k in range(8)]
    recipe = analysis("r", names, [[["add", "U:ボウル", "F:材料7"]]])
    db = database_for(layout, recipe)
    assert db.missing_ingredients == ()
    bowls = {o.name: o.contents for o in db.objects if o.role == "ingredient_bowl"}
    assert bowls == {"ingredient_bowl_1": ("材料7",), "ingredient_bowl_2": tuple(names[:7])}
    resolved, _ = resolve_recipe(db, recipe)
    assert resolved[0].executable and resolved[0].sources == ("ingredient_bowl_1",)


def test_more_ingredient_groups_than_bowls(layout):
    names = [f"材料{k}" for k in range(8)]
    recipe = analysis("r", names, [[["add", "U:ボウル", f"F:{name}"]] for name in names])
    db = database_for(layout, recipe)
    assert db.missing_ingredients == ("材料6", "材料7")
    resolved, _ = resolve_recipe(db, recipe)
    assert all(r.executable for r in resolved[:6])
    assert not resolved[6].executable and "no ingredient bowl" in resolved[6].reason


def test_seasoning_missing_from_the_ingredient_list_gets_a_container_and_stir_fry_off_the_heater(layout):
    recipe = analysis("r", ["人参"], [[["add", "A:油", "U:ボウル"]], [["add", "F:人参", "U:ボウル"], ["stir_fry"]]])
    db = database_for(layout, recipe)
    assert [o.contents for o in db.objects if o.role == "ingredient_bowl"] == [("人参",), ("油",)]
    resolved, _ = resolve_recipe(db, recipe)
    oil, carrot, stir = resolved
    assert oil.executable and oil.sources == ("ingredient_bowl_2",)
    assert carrot.executable
    assert not stir.executable and "heater" in stir.reason


@pytest.mark.parametrize("text, seconds", [("3分", 180.0), ("30秒", 30.0), ("1時間", 3600.0), ("2~3分", 120.0),
                                           ("1分30秒", 90.0), ("1時間30分", 5400.0), ("1時間20分30秒", 4830.0),
                                           ("30秒1分", None), ("よく", None)])
def test_durations(text, seconds):
    assert parse_duration_s(text) == seconds


# ---------------------------------------------------------------- lids, names, preparations (issue 10)


def _with_verbs(recipe, verbs):
    """``recipe`` with the V headword of task (step, index) set: verbs maps (step, index) -> headword."""
    from kitchen_planner.types import Code, CodeType

    steps = []
    for step in recipe.steps:
        sentences = []
        for sentence in step.sentences:
            tasks = tuple(dataclasses.replace(task, verb=Code(CodeType.V, 0, verbs[(step.n, k)], verbs[(step.n, k)]))
                          if (step.n, k) in verbs else task for k, task in enumerate(sentence.tasks))
            sentences.append(dataclasses.replace(sentence, tasks=tasks))
        steps.append(dataclasses.replace(step, sentences=tuple(sentences)))
    return dataclasses.replace(recipe, steps=tuple(steps))


def _stew():
    from kitchen_planner.planning.kitchen import compose_kitchen

    recipe = _with_verbs(analysis("stew", ["水", "人参", "キャベツ"], [
        [["add", "A:水", "E:鍋"], ["boil"], ["add", "F:人参"], ["cover"], ["simmer", "C:low", "S:20分"]],
        [["add", "F:キャベツ"], ["simmer", "S:10分"], ["cover"], ["transfer", "U:皿"]],
    ]), {(1, 3): "蓋をする", (2, 2): "蓋を取る"})
    kitchen = compose_kitchen(recipe, validate=False)
    return recipe, kitchen, resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)


def test_a_lid_goes_on_the_pot_and_comes_off_before_food_goes_in():
    recipe, kitchen, (resolved, snapshots) = _stew()
    assert "pot_lid" in kitchen.pieces
    by_step = {(r.step, r.index): r for r in resolved}
    cover = by_step[(1, 3)]
    assert cover.executable and cover.tool == "pot_lid" and cover.lid_on == (("pot_lid", "pot"),)
    assert snapshots[5].lids_on == (("pot_lid", "pot"),)  # after the cover, before the simmer
    simmer = by_step[(1, 4)]
    assert simmer.executable and not getattr(simmer, "lid_off", ())  # the lid stays on while it simmers
    cabbage = by_step[(2, 0)]
    assert cabbage.executable and cabbage.lid_off == (("pot_lid", "pot"),)  # opened first
    assert "first takes pot_lid off pot" in cabbage.filled
    # the pot simmers on covered: the lid goes back on after the cabbage, so 蓋を取る later takes it off
    assert cabbage.lid_on == (("pot_lid", "pot"),)
    uncover = by_step[(2, 2)]
    assert uncover.executable and uncover.lid_off == (("pot_lid", "pot"),), uncover.reason
    assert snapshots[-1].lids_on == ()


def test_a_lid_taken_off_that_is_not_on_is_refused_with_the_reason():
    recipe = _with_verbs(analysis("r", ["水", "人参"], [
        [["add", "A:水", "F:人参", "E:鍋"], ["cover"], ["simmer", "S:10分"]],
        [["cover"], ["cover"]],
    ]), {(1, 1): "蓋をする", (2, 0): "蓋を取る", (2, 1): "蓋を取る"})
    resolved, _ = composed_resolution(recipe)
    assert resolved[-2].executable
    assert not resolved[-1].executable and "not covered" in resolved[-1].reason


def test_a_task_taking_food_out_of_a_covered_pot_leaves_the_lid_off():
    """「蓋をして煮る。器に盛る」: the lid comes off and stays off; nothing cooks on in the pot."""
    recipe = _with_verbs(analysis("r", ["水", "人参"], [
        [["add", "A:水", "F:人参", "E:鍋"], ["cover"], ["simmer", "S:10分"]],
        [["transfer", "U:皿"]],
    ]), {(1, 1): "蓋をする"})
    resolved, snapshots = composed_resolution(recipe)
    serve = resolved[-1]
    assert serve.executable and serve.lid_off == (("pot_lid", "pot"),) and serve.lid_on == ()
    assert snapshots[-1].lids_on == ()


def test_cover_with_film_is_not_a_lid_motion(layout):
    recipe = _with_verbs(analysis("r", ["卵"], [[["add", "F:卵", "U:ボウル"], ["cover"]]]), {(1, 1): "ラップをかける"})
    add, film = resolve_recipe(database_for(layout, recipe), recipe)[0]
    assert add.executable and not film.executable and "no model" in film.reason


def test_a_short_name_finds_its_listed_ingredient_but_not_another_food(layout):
    recipe = analysis("r", ["豚こま切れ肉", "餃子の皮"], [[["add", "F:豚肉", "E:フライパン"]], [["add", "F:餃子"]]])
    db = database_for(layout, recipe)
    assert db.ingredient_named("豚肉") == "豚こま切れ肉"
    assert db.ingredient_named("ひき肉") == "ひき肉"  # no listed name ends so
    assert db.ingredient_named("餃子") == "餃子"  # the wrapper is not the dumpling


def test_every_preparation_of_a_step_is_its_result():
    from kitchen_planner.planning.kitchen import compose_kitchen

    recipe = analysis("r", ["じゃがいも", "水", "玉ねぎ"], [
        [["peel", "F:じゃがいも"], ["cut"], ["cut", "F:玉ねぎ"]],
        [["add", "A:水", "E:鍋"], ["boil"]],
        [["add", "F:@1"]],
    ])
    kitchen = compose_kitchen(recipe, validate=False)
    resolved, _ = resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)
    add = resolved[-1]
    assert add.executable and set(add.foods) == {"じゃがいも", "玉ねぎ"}  # both, not the last one prepared


def test_oil_named_with_heat_goes_into_the_pan_first(layout):
    from kitchen_planner.planning.kitchen import compose_kitchen

    recipe = analysis("r", ["サラダ油", "玉ねぎ"], [[["heat", "E:フライパン", "A:サラダ油"], ["stir_fry", "F:玉ねぎ"]]])
    kitchen = compose_kitchen(recipe, validate=False)
    heat, stir = resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)[0]
    assert heat.executable and heat.foods == ("サラダ油",) and heat.target == "frying_pan"
    assert stir.executable and stir.foods == ("玉ねぎ",)


def test_implied_cookware_and_cover_senses_are_data_with_examples():
    from kitchen_planner.planning.objects import cover_sense, implied_cookware, lid_models_for, planning_table

    assert implied_cookware("stir_fry") == ("E", "フライパン") and implied_cookware("cut") is None
    assert cover_sense("蓋をする") == "on" and cover_sense("蓋を外す") == "off" and cover_sense("重しをする") == "none"
    assert lid_models_for("pot") == ("pot_lid",)
    for name in ("implied_cookware.tsv", "cover_senses.tsv", "lids.tsv", "transfer_senses.tsv", "appliances.tsv"):
        assert all(row["example"] and row["source"] for row in planning_table(name))


def test_a_malformed_planning_table_is_refused_with_file_and_line(tmp_path):
    from kitchen_planner.errors import VocabularyError
    from kitchen_planner.planning.objects import planning_table

    (tmp_path / "planning").mkdir()
    (tmp_path / "planning" / "lids.tsv").write_text("container\tlid\texample\tsource\npot\tpot_lid\t\tx\n",
                                                    encoding="utf-8")
    with pytest.raises(VocabularyError) as error:
        planning_table("lids.tsv", tmp_path)
    assert error.value.code == "E225" and error.value.line == 2


def test_default_tools_are_data_and_cookware_on_a_heater_takes_its_own_row(tmp_path):
    """default_tools.tsv: mixing in a bowl takes the whisk, in cookware on a heater the turner; an operation with no
    heater row keeps its own tool there; a bad `where` is refused with file and line."""
    from kitchen_planner.errors import VocabularyError
    from kitchen_planner.planning.objects import default_tool_word, planning_table

    assert default_tool_word("mix") == "泡立て器" and default_tool_word("mix", on_heater=True) == "フライ返し"
    assert default_tool_word("flip", on_heater=True) == "フライ返し" and default_tool_word("cut") is None
    assert all(row["example"] and row["source"] for row in planning_table("default_tools.tsv"))
    (tmp_path / "planning").mkdir()
    (tmp_path / "planning" / "default_tools.tsv").write_text(
        "operation\twhere\tword\texample\tsource\nmix\toven\t泡立て器\tx\ty\n", encoding="utf-8")
    with pytest.raises(VocabularyError) as error:
        planning_table("default_tools.tsv", tmp_path)
    assert error.value.code == "E225" and error.value.line == 2


def test_a_food_things_are_put_on_names_the_target(layout):
    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.types import Role

    recipe = analysis("r", ["ご飯", "卵"], [[["transfer", "F:ご飯", "U:皿"]], [["pour", "F:ご飯", "F:卵"]]])
    pour = recipe.steps[1].sentences[0].tasks[0]
    rice = dataclasses.replace(pour.codes[0], role=Role.TARGET)  # ご飯に卵をかける
    recipe = dataclasses.replace(recipe, steps=(recipe.steps[0], dataclasses.replace(recipe.steps[1], sentences=(
        dataclasses.replace(recipe.steps[1].sentences[0], tasks=(dataclasses.replace(pour, codes=(rice, pour.codes[1])),)),))))
    kitchen = compose_kitchen(recipe, validate=False)
    serve, egg = resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)[0]
    assert serve.executable and serve.target == "plate"
    assert egg.executable and egg.target == "plate" and egg.foods == ("卵",)  # onto the rice, not the rice moved


def test_put_in_with_no_object_takes_what_the_step_just_prepared_not_every_ingredient():
    from kitchen_planner.planning.kitchen import compose_kitchen

    recipe = analysis("r", ["えび", "塩", "片栗粉", "長ねぎ"], [
        [["trim", "F:えび"], ["add", "U:ボウル"], ["sprinkle", "A:塩", "A:片栗粉"]], [["cut", "F:長ねぎ"]]])
    kitchen = compose_kitchen(recipe, validate=False)
    _, add, sprinkle, _ = resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)[0]
    assert add.executable and add.foods == ("えび",) and add.target == "mixing_bowl"  # not 長ねぎ too
    assert sprinkle.executable and set(sprinkle.foods) == {"塩", "片栗粉"}


def test_an_intermediate_poured_into_the_pan_in_use_is_the_other_mixture():
    from kitchen_planner.planning.kitchen import compose_kitchen

    recipe = analysis("r", ["卵", "玉ねぎ", "油"], [
        [["add", "F:卵", "U:ボウル"], ["mix"]],
        [["add", "A:油", "E:フライパン"], ["heat"], ["stir_fry", "F:玉ねぎ"]],
        [["pour", "F:生地"]],
    ])
    kitchen = compose_kitchen(recipe, validate=False)
    pour = resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)[0][-1]
    assert pour.executable and pour.sources == ("mixing_bowl",) and pour.target == "frying_pan"
    assert pour.foods == ("卵",) and "生地 = contents of mixing_bowl" in pour.filled
    assert not any(line.endswith("= contents of frying_pan") for line in pour.filled)


# ---------------------------------------------------------------- portions: part of a food, the rest of it


def worded_analysis(ingredients, steps):
    """An analysis whose sentences carry real text: ``steps`` is a list of (sentence, tasks), each task
    ``[operation, "TYPE:word", ...]`` whose words are found in the sentence (their offsets are the codes' starts)."""
    from kitchen_planner.types import Ingredient, Recipe, RecipeAnalysis, SentenceAnalysis, Step, StepAnalysis, Task
    from planning_cases import code

    step_values = []
    for n, (text, tasks) in enumerate(steps, start=1):
        values, searched = [], 0
        for task in tasks:
            codes = []
            for item in task[1:]:
                kind, word = item.split(":", 1)
                if kind == "C":  # a heat id, not the text's word
                    codes.append(code(item, 0))
                    continue
                start = text.find(word, searched)
                assert start >= 0, (word, text)
                searched = start + len(word)
                codes.append(code(item, start))
            values.append(Task(operation=task[0], codes=tuple(codes)))
        step_values.append(StepAnalysis(n=n, sentences=(SentenceAnalysis(text, (), (), tuple(values)),)))
    recipe = Recipe(name="portions", description="", ingredients=tuple(Ingredient(i, None) for i in ingredients),
                    steps=tuple(Step(n, text) for n, (text, _) in enumerate(steps, start=1)))
    return RecipeAnalysis(recipe=recipe, steps=tuple(step_values))


def composed_resolution(recipe):
    from kitchen_planner.planning.kitchen import compose_kitchen

    kitchen = compose_kitchen(recipe, validate=False)
    return resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)


def test_portion_words_beside_a_food_say_part_or_rest_and_are_data_with_examples():
    from kitchen_planner.planning.objects import food_portion, planning_table

    def portion(sentence, word):
        return food_portion(sentence, sentence.find(word), word)

    assert portion("卵の2/3を回し入れる。", "卵") == "part"
    assert portion("溶き卵の１／３量を流し入れる。", "溶き卵") == "part"
    assert portion("バターの半量とにんにくを入れる。", "バター") == "part"
    assert portion("お玉1杯分の生地を流し入れる。", "生地") == "part"
    assert portion("残りの卵も入れて火を止める。", "卵") == "rest"
    assert portion("残りの卵液の半量を流し入れる。", "卵液") == "part"  # half of the rest: some still stays
    assert portion("卵を割り入れる。", "卵") is None
    assert portion("食パンを半分に切る。", "食パン") is None  # cut in half: not a portion of the food
    rows = planning_table("portions.tsv")
    assert rows and all(row["example"] and row["source"] for row in rows)
    for row in rows:  # every example sentence is read by its own row
        assert any(food_portion(row["example"], k, row["example"][k:k + 1]) == row["portion"]
                   for k in range(len(row["example"])))


def test_a_portion_row_with_a_bad_pattern_or_portion_is_refused_with_file_and_line(tmp_path):
    from kitchen_planner.errors import VocabularyError
    from kitchen_planner.planning.objects import planning_table

    (tmp_path / "planning").mkdir()
    header = "side\tpattern\tportion\texample\tsource\n"
    for bad in ("after\t^の(半量\tpart\tx\ty\n", "after\t^の半量\tmost\tx\ty\n", "inside\t^の半量\tpart\tx\ty\n"):
        (tmp_path / "planning" / "portions.tsv").write_text(header + bad, encoding="utf-8")
        with pytest.raises(VocabularyError) as error:
            planning_table("portions.tsv", tmp_path)
        assert error.value.code == "E225" and error.value.line == 2


def test_two_thirds_then_the_rest_of_a_food_are_two_executable_adds():
    recipe = worded_analysis(["鶏肉", "卵"], [
        ("フライパンに鶏肉を入れる。", [["add", "E:フライパン", "F:鶏肉"]]),
        ("卵の2/3を回し入れ、残りの卵も入れる。", [["pour", "F:卵"], ["add", "F:卵"]]),
    ])
    resolved, snapshots = composed_resolution(recipe)
    first, part, rest = resolved
    assert all(task.executable for task in resolved), [task.reason for task in resolved]
    bowl = part.sources[0]
    assert part.target == rest.target == first.target and rest.sources == (bowl,)
    after_part, after_rest = snapshots[2], snapshots[3]
    assert "卵" in after_part.object(bowl).contents and "卵" in after_part.object(part.target).contents
    assert after_part.remainder_of("卵") == bowl
    assert "卵" not in after_rest.object(bowl).contents and after_rest.remainder_of("卵") is None


def test_the_whole_food_added_twice_is_still_refused_without_a_portion_word():
    recipe = worded_analysis(["鶏肉", "卵"], [
        ("フライパンに鶏肉を入れる。", [["add", "E:フライパン", "F:鶏肉"]]),
        ("卵を回し入れ、卵も入れる。", [["pour", "F:卵"], ["add", "F:卵"]]),
    ])
    resolved, _ = composed_resolution(recipe)
    assert resolved[1].executable and not resolved[2].executable
    assert "already in" in resolved[2].reason


def test_a_food_later_called_the_rest_was_used_in_part_before():
    """「サラダ油を熱し…残りのサラダ油を足す」: the first use took only part of the oil."""
    recipe = worded_analysis(["サラダ油", "豚肉"], [
        ("フライパンにサラダ油を入れ、中火で豚肉を炒める。",
         [["add", "E:フライパン", "A:サラダ油"], ["stir_fry", "C:medium", "F:豚肉"]]),
        ("残りのサラダ油を足す。", [["add", "A:サラダ油"]]),
    ])
    resolved, snapshots = composed_resolution(recipe)
    assert all(task.executable for task in resolved), [task.reason for task in resolved]
    oil_bowl = resolved[0].sources[0]
    assert "サラダ油" in snapshots[1].object(oil_bowl).contents
    assert "サラダ油" not in snapshots[-1].object(oil_bowl).contents


def test_the_rest_left_in_its_container_is_not_an_unused_ingredient():
    """An add naming no food takes the ingredients not yet used: the rest of a food used in part is not one."""
    recipe = worded_analysis(["バター", "きのこ"], [
        ("フライパンにバターの半量を入れる。", [["add", "E:フライパン", "A:バター"]]),
        ("残りの材料を加える。", [["add"]]),
    ])
    resolved, _ = composed_resolution(recipe)
    assert resolved[1].executable and resolved[1].foods == ("きのこ",)


def test_a_food_part_named_alone_is_of_the_food_the_step_just_prepared():
    """「鶏肉は皮を取り除き、身を2cm角に切る」: 身 is the chicken's, still in its container: mise-en-place."""
    recipe = analysis("r", ["鶏肉", "玉ねぎ"], [
        [["add", "F:玉ねぎ", "E:フライパン"], ["stir_fry", "C:medium"]],
        [["trim", "F:鶏肉"], ["cut", "F:身"]],
    ])
    resolved, _ = composed_resolution(recipe)
    trim, cut = resolved[2:]
    assert is_prerequisite(trim) and is_prerequisite(cut), cut.reason
    assert cut.foods == ("鶏肉",) and cut.sources == trim.sources  # not the onion cooking in the pan


def test_an_operation_without_motion_on_food_cooking_is_skipped_as_a_persons_task_during_cooking():
    """「煮えたら皮をむく」 names no food: it is the pot's; a person peels it during cooking, never before (skim, the
    example here before session 10, and crush, before session 12, are robot motions now: tests/test_skim.py,
    tests/test_tool_work12.py)."""
    recipe = analysis("r", ["水", "人参"], [[["add", "A:水", "F:人参", "E:鍋"], ["boil"], ["peel"]]])
    resolved, _ = composed_resolution(recipe)
    peel = resolved[-1]
    assert not peel.executable and not is_prerequisite(peel)
    assert "already in pot" in peel.reason and "during cooking" in peel.reason


def test_a_mix_naming_no_container_after_something_was_plated_works_the_pot_not_the_plate():
    """「ローリエを取り出す」 puts the bay leaf on the plate; the next step's 「混ぜる」 is still the pot's."""
    recipe = analysis("r", ["水", "ローリエ"], [
        [["add", "A:水", "F:ローリエ", "E:鍋"], ["boil"]],
        [["transfer", "F:ローリエ", "U:皿"]],
        [["mix"]],
    ])
    resolved, _ = composed_resolution(recipe)
    mix = resolved[-1]
    assert mix.executable and mix.target == "pot", mix.reason
    assert any("the latest mixture" in line for line in mix.filled)


def test_seasonings_mixed_after_serving_are_mixed_in_an_empty_bowl_never_on_the_plate():
    """「器に盛り、混ぜ合わせた☆をかける」: the ☆ seasonings, each in its container, are mixed in a bowl."""
    recipe = analysis("r", ["ほうれん草", "めんつゆ", "水"], [
        [["add", "F:ほうれん草", "E:鍋"], ["boil"], ["transfer", "U:皿"]],
        [["mix", "A:めんつゆ", "A:水"], ["pour", "E:皿"]],
    ])
    from kitchen_planner.planning.kitchen import compose_kitchen

    kitchen = compose_kitchen(recipe, validate=False)
    database = ObjectDatabase.from_layout(kitchen.layout, recipe)
    resolved, snapshots = resolve_recipe(database, recipe)
    mix = resolved[3]
    assert mix.executable and mix.target != "plate", mix.reason
    bowl = snapshots[3].object(mix.target)  # the ☆ container when they share one, else an empty bowl
    assert bowl.role in ("ingredient_bowl", "cookware") and snapshots[3].heater_for(mix.target) is None
    assert {"めんつゆ", "水"} <= set(snapshots[4].object(mix.target).contents)


# ---------------------------------------------------------------- issue 10: tracked food, no nonsense


def test_a_short_food_word_names_the_listed_ingredient_without_its_bracketed_note_and_with_rendaku(layout):
    recipe = analysis("r", ["牛すね肉（カレー・シチュー用）", "パセリ（みじん切り）", "合いびき肉"], [[["add", "F:牛肉", "U:ボウル"]]])
    db = database_for(layout, recipe)
    assert db.ingredient_named("牛肉") == "牛すね肉（カレー・シチュー用）"  # the note is not part of the name
    assert db.ingredient_named("パセリ") == "パセリ（みじん切り）"
    assert db.ingredient_named("ひき肉") == "合いびき肉"  # 合い + ひき: the second part voiced
    assert db.ingredient_named("豚肉") == "豚肉"  # no listed name it is a short form of


def test_an_a_code_naming_a_listed_ingredient_by_its_short_name_gets_no_second_container():
    from kitchen_planner.planning.objects import kitchen_ingredients

    recipe = analysis("r", ["パセリ（みじん切り）", "水"], [[["sprinkle", "A:パセリ", "U:皿"], ["add", "A:湯"]]])
    assert kitchen_ingredients(recipe) == ("パセリ（みじん切り）", "水", "湯")


def test_food_taken_out_to_wait_leaves_the_pan_in_use_and_food_served_makes_the_plate_the_place():
    """「取り出す」 sets food aside (transfer_senses.tsv aside): the next 「焼く」 is the pan's, not the plate's;
    「盛る」 serves it: the next 「散らす」 is onto the plate."""
    recipe = _with_verbs(analysis("r", ["鶏肉", "玉ねぎ", "パセリ"], [
        [["add", "F:鶏肉", "E:フライパン"], ["bake"], ["transfer"]],
        [["add", "F:玉ねぎ"], ["bake"], ["transfer"], ["sprinkle", "F:パセリ"]],
    ]), {(1, 2): "取り出す", (2, 2): "盛る"})
    resolved, snapshots = composed_resolution(recipe)
    aside, onion, bake = resolved[2], resolved[3], resolved[4]
    assert aside.executable and aside.sources == ("frying_pan",) and aside.target == "plate"
    assert onion.executable and onion.target == "frying_pan", onion.reason
    assert bake.executable and bake.target == "frying_pan", bake.reason
    sprinkle = resolved[-1]
    assert sprinkle.executable and sprinkle.target == "plate"


def test_a_task_refused_in_the_cookware_it_names_leaves_that_cookware_in_use():
    """「フライパンにバター（分量外）を溶かし、マッシュルームを入れる」: the butter is used up, so the melting is
    refused, but the mushrooms still go into the frying pan, not the pot in use before."""
    recipe = analysis("r", ["水", "人参", "バター", "マッシュルーム"], [
        [["add", "A:水", "F:人参", "A:バター", "E:鍋"], ["boil"]],
        [["dissolve", "E:フライパン", "A:バター"], ["add", "F:マッシュルーム"], ["stir_fry"]],
    ])
    resolved, _ = composed_resolution(recipe)
    melt, add, fry = resolved[2:]
    assert not melt.executable and melt.target == "frying_pan"
    assert add.executable and add.target == "frying_pan", add.reason
    assert fry.executable and fry.target == "frying_pan" and fry.tool == "turner", fry.reason
    assert fry.heat == "medium"  # 炒める on a burner that is off switches it on, as a heater operation does


def test_a_step_done_meanwhile_uses_a_second_pot_and_the_work_then_goes_on_in_the_first():
    """「煮込んでいる間に、ブロッコリーは塩を加えた熱湯でゆでる」 (parallel_cues.tsv): the stew pot is busy, so the
    salted water goes into the second pot; the next step adds to the stew again."""
    recipe = analysis("r", ["水", "牛肉", "ブロッコリー", "塩", "湯", "じゃがいも"], [
        [["add", "A:水", "F:牛肉", "E:鍋"], ["simmer", "C:low", "S:90分"]],
        [["cut", "F:ブロッコリー"], ["add", "A:塩", "A:湯"], ["parboil", "S:2分"]],
        [["add", "F:じゃがいも"], ["simmer", "S:20分"]],
    ])
    recipe = with_texts(recipe, {2: "煮込んでいる間に、ブロッコリーは小房に分け、塩を加えた熱湯で2分ほどゆでる。"})
    resolved, snapshots = composed_resolution(recipe)
    salt, boil = resolved[3], resolved[4]
    assert salt.executable and salt.target not in ("pot", None) and snapshots[0].model_of(salt.target) == "pot"
    assert boil.executable and boil.target == salt.target, boil.reason
    assert "ブロッコリー" in boil.foods  # the food the step just prepared is what is boiled
    assert "still cooking" in " ".join(salt.filled)
    potato, simmer = resolved[5], resolved[6]
    assert potato.executable and potato.target == "pot" and simmer.target == "pot"
    assert "牛肉" in snapshots[-1].object("pot").contents and "ブロッコリー" not in snapshots[-1].object("pot").contents


def test_without_a_meanwhile_cue_the_pot_in_use_takes_the_food():
    recipe = analysis("r", ["水", "牛肉", "塩"], [
        [["add", "A:水", "F:牛肉", "E:鍋"], ["simmer", "S:90分"]],
        [["add", "A:塩"], ["simmer", "S:2分"]],
    ])
    resolved, _ = composed_resolution(recipe)
    assert resolved[2].executable and resolved[2].target == "pot"


def test_seasonings_sprinkled_on_a_food_just_prepared_are_part_of_its_preparation():
    """「牛肉は一口大に切り、塩、こしょうをふる」: no container named; the seasonings go on the cut beef in its own
    container, before cooking starts, never into an empty bowl."""
    recipe = analysis("r", ["牛肉", "塩", "こしょう", "サラダ油"], [
        [["cut", "F:牛肉"], ["sprinkle", "A:塩", "A:こしょう"]],
        [["heat", "A:サラダ油", "E:鍋"], ["transfer", "F:@1|牛肉"]],
    ])
    resolved, snapshots = composed_resolution(recipe)
    cut, season = resolved[0], resolved[1]
    assert is_prerequisite(cut) and is_prerequisite(season), season.reason
    assert season.target == cut.sources[0] and "on 牛肉" in season.reason
    assert set(snapshots[2].object(season.target).contents) == {"牛肉", "塩", "こしょう"}
    beef = resolved[-1]
    assert beef.executable and beef.target == "pot" and set(beef.foods) == {"牛肉", "塩", "こしょう"}


def test_a_mix_in_cookware_on_a_heater_uses_the_turner_not_the_whisk():
    recipe = analysis("r", ["玉ねぎ", "卵", "牛乳"], [
        [["add", "F:玉ねぎ", "E:フライパン"], ["mix"]],
        [["add", "F:卵", "F:牛乳", "U:ボウル"], ["mix"]],
    ])
    resolved, _ = composed_resolution(recipe)
    assert resolved[1].tool == "turner" and resolved[3].tool == "whisk"


def test_a_referenced_food_not_in_that_steps_container_is_taken_where_it_is():
    """「7のブロッコリーを添える」 after step 7 set the mushrooms aside on the plate: the broccoli, from where it is,
    not everything on the plate."""
    recipe = analysis("r", ["ブロッコリー", "マッシュルーム", "バター"], [
        [["add", "A:バター", "F:マッシュルーム", "E:フライパン"], ["stir_fry", "C:medium"], ["transfer", "U:皿"]],
        [["serve", "F:@1|ブロッコリー"]],
    ])
    resolved, snapshots = composed_resolution(recipe)
    serve = resolved[-1]
    assert serve.foods == ("ブロッコリー",), serve.reason
    assert serve.sources != ("plate",)


def test_a_step_done_meanwhile_with_no_free_burner_for_a_second_pot_is_refused_with_the_reason():
    """The pan and the stew pot take both burners: no third heater fits in front of the robot, so the broccoli is
    not boiled in the stew (the tasks are refused, naming the busy pot)."""
    recipe = analysis("r", ["水", "牛肉", "ブロッコリー", "塩", "湯", "きのこ"], [
        [["add", "A:水", "F:牛肉", "E:鍋"], ["simmer", "C:low", "S:90分"]],
        [["cut", "F:ブロッコリー"], ["add", "A:塩", "A:湯"], ["parboil", "S:2分"],
         ["add", "F:きのこ", "E:フライパン"], ["stir_fry", "C:medium"]],
    ])
    recipe = with_texts(recipe, {2: "煮込んでいる間に、ブロッコリーは塩を加えた熱湯でゆで、フライパンできのこを炒める。"})
    from kitchen_planner.planning.kitchen import compose_kitchen

    kitchen = compose_kitchen(recipe, validate=False)
    assert "pot_2" not in kitchen.pieces
    resolved, snapshots = resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)
    salt, boil, mushrooms = resolved[3], resolved[4], resolved[5]
    assert not salt.executable and "pot is still cooking" in salt.reason
    assert not boil.executable and "pot is still cooking" in boil.reason
    assert mushrooms.executable and mushrooms.target == "frying_pan"
    assert "ブロッコリー" not in snapshots[-1].object("pot").contents


def test_ingredient_groups_first_used_in_one_step_can_share_a_container():
    """For a table with no room for a container per group: the groups first taken out in the same step merge."""
    from kitchen_planner.planning.kitchen import ingredient_groups, ingredient_groups_by_step

    recipe = analysis("r", ["水", "人参", "玉ねぎ", "塩", "パセリ"], [
        [["add", "A:水", "E:鍋"], ["add", "F:人参"], ["add", "F:玉ねぎ"]],
        [["sprinkle", "A:塩"]],
    ])
    groups = ingredient_groups(recipe)
    assert len(groups) == 5
    merged = ingredient_groups_by_step(recipe, groups)
    assert merged == (("水", "人参", "玉ねぎ"), ("塩",), ("パセリ",))


def test_oil_put_in_before_the_sentence_cooks_goes_into_the_pan_not_the_mixing_bowl():
    """「規定量入れる」 (the listed ingredients, not the oil only a step names), then 「油をしいて焼く」: the oil goes where
    the sentence bakes, the frying pan."""
    recipe = analysis("r", ["卵", "砂糖"], [
        [["add", "F:卵", "U:ボウル"], ["add"], ["mix"]],
        [["add", "A:油"], ["bake"]],
    ])
    recipe = with_texts(recipe, {1: "ボウルに卵を割り、規定量入れる。"})
    resolved, _ = composed_resolution(recipe)
    assert resolved[1].foods == ("砂糖",)
    oil, bake = resolved[3], resolved[4]
    assert oil.executable and oil.target == "frying_pan", oil.reason
    assert bake.executable and bake.target == "frying_pan"


def test_taking_food_out_of_an_appliance_moves_nothing():
    """「レンジで加熱する。取り出して粗熱を取る」: 取り出す with nothing named, the food in a bowl on no heater: refused
    with that reason, and the cabbage stays in the bowl for the next 「和える」."""
    recipe = _with_verbs(analysis("r", ["キャベツ", "ツナ"], [
        [["add", "F:キャベツ", "U:ボウル"], ["microwave"]],
        [["transfer"], ["rest"]],
        [["add", "F:ツナ"], ["mix"]],
    ]), {(2, 0): "取り出す"})
    resolved, snapshots = composed_resolution(recipe)
    out = resolved[2]
    assert not out.executable and "taken out of an appliance" in out.reason
    mix = resolved[-1]
    assert mix.executable and set(snapshots[-1].object(mix.target).contents) == {"キャベツ", "ツナ"}


def test_a_mixture_put_into_the_pan_in_use_is_the_other_mixture_not_the_pans_oil():
    """「フライパンに油を熱し、タネを並べ入れる」: タネ (no listed ingredient) is the mixture in the bowl; the oil stays."""
    recipe = _with_verbs(analysis("r", ["ひき肉", "玉ねぎ", "サラダ油"], [
        [["add", "F:ひき肉", "F:玉ねぎ", "U:ボウル"], ["mix"]],
        [["add", "A:サラダ油", "E:フライパン"], ["heat", "C:medium"], ["transfer", "F:タネ"], ["bake", "S:2分"]],
    ]), {(2, 2): "並べ入れる"})
    resolved, _ = composed_resolution(recipe)
    put, bake = resolved[4], resolved[5]
    assert put.executable and put.sources == ("mixing_bowl",) and put.target == "frying_pan", put.reason
    assert set(put.foods) == {"ひき肉", "玉ねぎ"}
    assert bake.executable and bake.target == "frying_pan"


def test_a_referenced_food_taken_out_of_the_pot_it_cooked_in_moves_alone_with_a_tool():
    """「【1】の豚肉を取り出す」: the pork leaves the pot with a tool, the ladle (default_tools.tsv from:pot: a turner's
    blade does not reach a deep pot's floor); the water and the leek stay."""
    recipe = _with_verbs(analysis("r", ["豚肉", "長ねぎ", "水"], [
        [["add", "A:水", "F:豚肉", "F:長ねぎ", "E:鍋"], ["parboil", "S:20分"]],
        [["transfer", "F:@1|豚肉"]],
    ]), {(2, 0): "取り出す"})
    resolved, snapshots = composed_resolution(recipe)
    out = resolved[-1]
    assert out.executable and out.foods == ("豚肉",) and out.sources == ("pot",) and out.tool == "ladle", out.reason
    assert set(snapshots[-1].object("pot").contents) == {"水", "長ねぎ"}


def test_a_batter_ladled_with_no_destination_goes_from_its_bowl_into_the_heated_pan():
    """「フライパンに油をひいて熱し、生地をお玉で落とす」: 生地 is what was mixed in the bowl (not the pan's oil), and a
    mixture not yet cooked goes into the pan in use, not onto the plate."""
    recipe = analysis("r", ["卵", "小麦粉", "サラダ油"], [
        [["add", "F:卵", "F:小麦粉", "U:ボウル"], ["mix"]],
        [["heat", "E:フライパン", "C:medium"], ["add", "A:サラダ油"], ["transfer", "F:生地", "T:お玉"], ["bake"]],
    ])
    resolved, _ = composed_resolution(recipe)
    drop, bake = resolved[4], resolved[5]
    assert drop.executable and drop.sources == ("mixing_bowl",) and drop.target == "frying_pan", drop.reason
    assert set(drop.foods) == {"卵", "小麦粉"}
    assert bake.executable and bake.target == "frying_pan"


def test_a_lid_the_step_puts_on_itself_later_is_not_put_back_by_the_task_before():
    """「残りの卵も入れて火を止め、蓋をする」: the add leaves the lid off; the step's own 蓋をする puts it on."""
    recipe = _with_verbs(analysis("r", ["だし汁", "卵"], [
        [["add", "A:だし汁", "E:フライパン"], ["heat", "C:medium"], ["cover"], ["simmer", "S:5分"]],
        [["add", "F:卵"], ["heat_off"], ["cover"]],
    ]), {(1, 2): "蓋をする", (2, 2): "蓋をする"})
    resolved, _ = composed_resolution(recipe)
    egg, cover = resolved[4], resolved[6]
    assert egg.executable and egg.lid_off == (("pan_lid", "frying_pan"),) and egg.lid_on == ()
    assert cover.executable and cover.lid_on == (("pan_lid", "frying_pan"),), cover.reason


def test_food_spread_in_the_pan_stays_there_and_is_baked_and_turned_there():
    """「生地を流し入れて丸く広げる」 (transfer_senses.tsv within): the batter is moved inside the hot plate, not served
    onto the plate; the task is refused with its reason and the bake and flip after it work on the hot plate.  A food
    from its ingredient container goes into the cookware in use (「上に豚肉を広げる」)."""
    recipe = _with_verbs(analysis("r", ["小麦粉", "水", "豚肉"], [
        [["add", "F:小麦粉", "A:水", "U:ボウル"], ["mix"]],
        [["pour", "F:@1", "E:ホットプレート", "C:heated"], ["transfer"], ["transfer", "F:豚肉"], ["bake", "S:5分"],
         ["flip"]],
    ]), {(2, 1): "広げる", (2, 2): "広げる"})
    resolved, _ = composed_resolution(recipe)
    pour, spread, pork, bake, flip = resolved[2:]
    assert pour.executable and pour.target == "hot_plate"
    assert not spread.executable and "広げる" in spread.reason and "within hot_plate" in spread.reason
    assert pork.executable and pork.target == "hot_plate" and pork.foods == ("豚肉",), pork.reason
    assert bake.executable and bake.target == "hot_plate", bake.reason
    assert flip.executable and flip.target == "hot_plate", flip.reason


def test_a_within_verb_naming_the_container_the_food_is_in_works_it_there_not_served():
    """「玉ねぎを鍋の端に寄せる」: the destination named is where the onion is; nothing moves out of it (since session 12
    the turner works it there: planning/within.py, tests/test_within12.py)."""
    recipe = _with_verbs(analysis("r", ["玉ねぎ"], [
        [["add", "F:玉ねぎ", "E:鍋"], ["simmer"], ["transfer", "F:玉ねぎ", "E:鍋"]],
    ]), {(1, 2): "寄せる"})
    resolved, snapshots = composed_resolution(recipe)
    assert resolved[2].executable and resolved[2].target == "pot" and resolved[2].sources == (), resolved[2].reason
    assert snapshots[-1].object("pot").contents == ("玉ねぎ",)


def test_a_seasoning_two_tasks_put_in_is_taken_in_parts():
    """「油をひいて卵を焼き…再び油をひく」: the list's oil is the total; the first task takes part of it, so the second
    finds the rest in its container (not 'already in the pan'); a food (F) named twice is one portion."""
    recipe = analysis("r", ["卵", "サラダ油"], [
        [["add", "A:サラダ油", "E:フライパン"], ["add", "F:卵"], ["bake"], ["transfer", "U:皿"]],
        [["add", "A:サラダ油", "E:フライパン"], ["add", "F:卵"]],
    ])
    resolved, _ = composed_resolution(recipe)
    first_oil, first_egg, second_oil = resolved[0], resolved[1], resolved[4]
    assert first_oil.executable and "サラダ油" in parts_of(first_oil)
    assert first_egg.executable and not parts_of(first_egg)  # the egg moves whole
    assert second_oil.executable and second_oil.target == "frying_pan", second_oil.reason
    assert second_oil.sources[0].startswith("ingredient")


def test_a_step_reference_before_a_container_names_the_container_not_a_food():
    """「にんじんは切り、1の鍋に加える」 (spec section 3a rule 10: F:@1 with E:鍋): what goes in is the carrot the
    step has just prepared, not the pot's own contents ('already in pot')."""
    from kitchen_planner.types import CodeType

    recipe = analysis("r", ["じゃがいも", "水", "にんじん"], [
        [["add", "F:じゃがいも", "A:水", "E:鍋"], ["parboil"]],
        [["cut", "F:にんじん"], ["add", "F:@1", "E:鍋"]],
    ])
    step = recipe.steps[1]
    sentence = step.sentences[0]
    cut, add = sentence.tasks
    ref, pot = add.codes
    add = dataclasses.replace(add, codes=(dataclasses.replace(ref, surface="1", start=8),
                                          dataclasses.replace(pot, surface="鍋", start=10)))
    sentence = dataclasses.replace(sentence, text="にんじんは切り、1の鍋に加える", tasks=(cut, add))
    recipe = dataclasses.replace(recipe, steps=(recipe.steps[0], dataclasses.replace(step, sentences=(sentence,))))
    assert add.of_type(CodeType.E)[0].start == 10
    resolved, _ = composed_resolution(recipe)
    added = resolved[-1]
    assert added.executable and added.target == "pot" and added.foods == ("にんじん",), added.reason
    # 「1を鍋に加える」 (を, not の) moves step 1's result
    sentence = dataclasses.replace(sentence, text="にんじんは切り、1を鍋に加える")
    recipe = dataclasses.replace(recipe, steps=(recipe.steps[0], dataclasses.replace(step, sentences=(sentence,))))
    resolved, _ = composed_resolution(recipe)
    assert not resolved[-1].executable and "already in pot" in resolved[-1].reason


def test_a_seasoning_sharing_the_prepared_foods_container_seasons_it_there():
    """「きゅうりは輪切りにして塩をふる」 with the salt in the cucumber's container (a group): part of the cucumber's
    preparation, not sprinkled into the pot in use."""
    from kitchen_planner.planning.layout import load_layout

    layout = load_layout()
    bowls = [o for o in layout.objects if o.role == "ingredient_bowl"]
    contents = {bowls[0].name: ("じゃがいも",), bowls[1].name: ("水",), bowls[2].name: ("きゅうり", "塩")}
    objects = tuple(dataclasses.replace(o, contents=contents.get(o.name, ())) if o.role == "ingredient_bowl" else o
                    for o in layout.objects)
    layout = dataclasses.replace(layout, objects=objects)
    recipe = analysis("r", ["じゃがいも", "水", "きゅうり", "塩"], [
        [["add", "F:じゃがいも", "A:水", "U:ボウル"]],
        [["cut", "F:きゅうり"], ["sprinkle", "A:塩"]],
    ])
    resolved, _ = resolve_recipe(ObjectDatabase.from_layout(layout, recipe), recipe)
    sprinkle = resolved[-1]
    assert is_prerequisite(sprinkle) and "塩 on きゅうり" in sprinkle.reason, sprinkle.reason


def test_a_task_in_a_closed_appliance_is_a_persons_before_starting_or_during_cooking():
    """The robot does not load a fridge (vocab/planning/appliances.tsv): 「バターを冷蔵庫で冷やす」 on a raw ingredient is
    mise-en-place.  The oven it loads (planning/appliances.py, since session 11): 「オーブンを予熱する」 sets it, and
    「生地をオーブンで焼く」 with the dough in the mixing bowl is refused (a top-grasped bowl does not go in); nothing is
    executed on other cookware in their place."""

    recipe = analysis("r", ["バター", "小麦粉", "砂糖"], [
        [["rest", "A:バター", "E:冷蔵庫"]],
        [["heat", "E:オーブン", "C:preheat"], ["add", "A:バター", "F:小麦粉", "A:砂糖", "U:ボウル"], ["mix"],
         ["bake", "E:オーブン", "S:15分"]],
    ])
    resolved, _ = composed_resolution(recipe)
    chill, preheat, add, mix, bake = resolved
    assert is_prerequisite(chill) and chill.reason.startswith("before starting: rest バター in 冷蔵庫")
    assert preheat.executable and preheat.heater == "oven" and preheat.heat == "180C" and preheat.sources == ()
    assert add.executable and mix.executable
    assert not bake.executable and not is_prerequisite(bake) and "cannot go into oven" in bake.reason


def test_a_mixture_stirred_again_then_poured_is_stirred_in_its_container_and_poured_into_the_pan():
    """「水溶き片栗粉をもう一度混ぜてから回し入れる」: the slurry is stirred where it is (not put into the pan first), and
    the pour that names no food pours it into the cookware in use; a mix followed by no such pour works in the pan."""
    recipe = analysis("r", ["豚肉", "水溶き片栗粉"], [
        [["stir_fry", "F:豚肉", "E:フライパン"], ["mix", "F:水溶き片栗粉"], ["pour"], ["mix"]],
    ])
    resolved, snapshots = composed_resolution(recipe)
    fry, stir, pour, mix = resolved
    assert stir.executable and stir.target.startswith("ingredient") and not stir.sources, stir.filled
    assert pour.executable and pour.sources == (stir.target,) and pour.target == "frying_pan", pour.reason
    assert pour.foods == ("水溶き片栗粉",)
    assert mix.executable and mix.target == "frying_pan"
    assert "水溶き片栗粉" in snapshots[-1].object("frying_pan").contents


def test_a_heat_off_after_the_food_is_served_switches_off_the_heater_left_on():
    """「器に盛り、火を止める」: the plate is on no heater; the one heater that is on (under the pan the food came
    from) is switched off.  With two heaters on, which one is not known: refused with the reason."""
    recipe = analysis("r", ["豚肉"], [
        [["stir_fry", "F:豚肉", "E:フライパン"], ["transfer", "U:皿"], ["heat_off"]],
    ])
    resolved, snapshots = composed_resolution(recipe)
    off = resolved[-1]
    assert off.executable and off.target == "frying_pan" and off.heat == "off", off.reason
    assert all(o.heat != "medium" for o in snapshots[-1].objects if o.role == "heater")
    recipe = analysis("r", ["豚肉", "水"], [
        [["boil", "A:水", "E:鍋"], ["stir_fry", "F:豚肉", "E:フライパン"], ["transfer", "U:皿"], ["heat_off"]],
    ])
    resolved, _ = composed_resolution(recipe)
    assert not resolved[-1].executable and "not on a heater" in resolved[-1].reason


def test_food_taken_out_before_is_not_taken_out_again_and_goes_back_into_the_pan():
    """「取り出しておいた卵を戻し入れる」 (a relative clause recalling an earlier 取り出す): the egg waits on the plate, on no
    heater, so there is nothing to take it out of (refused with the reason, not moved again); 戻し入れる puts it back
    into the pan in use, not into the plate's place."""
    recipe = _with_verbs(analysis("r", ["卵", "トマト"], [
        [["stir_fry", "F:卵", "E:フライパン"], ["transfer"]],
        [["stir_fry", "F:トマト"], ["transfer", "F:卵"], ["add", "F:卵"], ["heat_off"]],
    ]), {(1, 1): "取り出す", (2, 1): "取り出す", (2, 2): "戻す"})
    resolved, _ = composed_resolution(recipe)
    _, aside, tomato, again, back, off = resolved
    assert aside.executable and aside.target == "plate"
    assert tomato.executable and tomato.target == "frying_pan", tomato.reason
    assert not again.executable and "out already" in again.reason
    # 戻し入れる from the plate: the plate is not poured from (vocab/planning/emptying.tsv: no spout, no grasp the
    # verifier accepts; planned, it failed with E605); the egg set aside on it is lifted back with the turner
    # (planning/lifting.py), into the pan, never into the plate's place
    assert back.executable and getattr(back, "lifted", False), back
    assert back.sources == ("plate",) and back.target == "frying_pan" and back.tool == "turner"
    assert off.executable and off.target == "frying_pan"


def test_oil_put_in_before_a_stir_fry_goes_into_the_pan_the_stir_fry_implies():
    """「油を敷いてきちんと炒める」 naming no cookware, first thing of the recipe: the oil goes where the sentence stir-fries
    next (implied_cookware.tsv: the frying pan), not into the first container of the layout (a mixing bowl)."""
    recipe = analysis("r", ["豚肉", "油"], [[["cut", "F:豚肉"]], [["add", "A:油"], ["stir_fry"]]])
    resolved, _ = composed_resolution(recipe)
    oil, fry = resolved[1:]
    assert oil.executable and oil.target == "frying_pan", (oil.target, oil.filled)
    assert fry.executable and fry.target == "frying_pan", fry.reason


def test_a_garnish_sharing_the_seasonings_container_is_still_sprinkled_onto_the_plate():
    """「塩、こしょうで味を調え、器に盛ってパセリを散らす」 with the parsley in the container of the salt and pepper: the
    garnish (F) is not 'sprinkled on the seasonings' as a preparation; the robot sprinkles it onto the plate."""
    from kitchen_planner.planning.layout import load_layout

    layout = load_layout()
    bowls = [o for o in layout.objects if o.role == "ingredient_bowl"]
    contents = {bowls[0].name: ("じゃがいも",), bowls[1].name: ("塩", "こしょう", "パセリ")}
    objects = tuple(dataclasses.replace(o, contents=contents.get(o.name, ())) if o.role == "ingredient_bowl" else o
                    for o in layout.objects)
    layout = dataclasses.replace(layout, objects=objects)
    recipe = analysis("r", ["じゃがいも", "塩", "こしょう", "パセリ"], [
        [["add", "F:じゃがいも", "U:ボウル"]],
        [["season", "A:塩", "A:こしょう"], ["transfer", "U:皿"], ["sprinkle", "F:パセリ"]],
    ])
    resolved, _ = resolve_recipe(ObjectDatabase.from_layout(layout, recipe), recipe)
    sprinkle = resolved[-1]
    assert sprinkle.executable and sprinkle.target == "plate" and sprinkle.foods == ("パセリ",), sprinkle.reason


def _grouped(recipe, groups, surfaces):
    """``recipe`` with ingredient lines in groups (index -> group marks) and food codes written as a group's mark
    ((step, task, word) -> surface), as the analysis writes 「Bを加える」."""
    ingredients = tuple(dataclasses.replace(i, groups=groups.get(k, ())) for k, i in enumerate(recipe.recipe.ingredients))
    steps = []
    for step in recipe.steps:
        sentences = []
        for sentence in step.sentences:
            tasks = tuple(dataclasses.replace(task, codes=tuple(
                dataclasses.replace(c, surface=surfaces.get((step.n, k, c.word), c.surface)) for c in task.codes))
                for k, task in enumerate(sentence.tasks))
            sentences.append(dataclasses.replace(sentence, tasks=tasks))
        steps.append(dataclasses.replace(step, sentences=tuple(sentences)))
    return dataclasses.replace(recipe, recipe=dataclasses.replace(recipe.recipe, ingredients=ingredients),
                               steps=tuple(steps))


def _two_group_recipe():
    """【A】酒 ねぎ, 豚肉, 【B】味噌 酒: 「Aと豚肉を鍋に入れてゆでる」「Bは混ぜ合わせておく」「フライパンで…Bを加える」."""
    recipe = analysis("r", ["酒", "ねぎ", "豚肉", "味噌", "酒"], [
        [["add", "A:酒", "F:ねぎ", "F:豚肉", "E:鍋"], ["parboil"]],
        [["mix", "A:味噌", "A:酒"]],
        [["add", "A:味噌", "A:酒", "E:フライパン"], ["stir_fry"]],
    ])
    return _grouped(recipe, {0: ("A",), 1: ("A",), 3: ("B",), 4: ("B",)},
                    {(1, 0, "酒"): "A", (1, 0, "ねぎ"): "A", (2, 0, "味噌"): "B", (2, 0, "酒"): "B",
                     (3, 0, "味噌"): "B", (3, 0, "酒"): "B"})


def test_a_name_listed_in_two_groups_is_two_ingredients_each_named_by_its_group():
    """酒 in 【A】 and in 【B】: 「Aを入れる」 takes group A's 酒, 「Bを加える」 group B's (``酒（B）``), each whole from its
    own container (not one 酒 used twice, the second group's mixed where the first one went)."""
    from kitchen_planner.planning.objects import kitchen_ingredients, listed_entries

    recipe = _two_group_recipe()
    assert kitchen_ingredients(recipe) == ("酒", "ねぎ", "豚肉", "味噌", "酒（B）")
    assert [e[2] for e in listed_entries(recipe)] == [("A",), ("A",), (), ("B",), ("B",)]
    resolved, snapshots = composed_resolution(recipe)
    add_a, _, _, add_b, _ = resolved
    assert add_a.executable and "酒" in add_a.foods and "酒（B）" not in add_a.foods and not parts_of(add_a)
    assert add_b.executable and set(add_b.foods) == {"味噌", "酒（B）"} and add_b.target == "frying_pan", add_b
    pot = snapshots[-1].object("pot")
    assert "酒" in pot.contents and "酒（B）" not in pot.contents


def test_raw_foods_mixed_together_while_a_pot_cooks_are_mixed_apart_from_it():
    """「Bは混ぜ合わせておく」 while the pork boils in the pot (the current container): B's seasonings are mixed in their
    own shared container, never in the pot; in separate containers with no empty bowl, refused with the reason."""
    recipe = _two_group_recipe()
    resolved, snapshots = composed_resolution(recipe)
    mix = resolved[2]
    assert mix.executable and mix.target.startswith("ingredient") and mix.target != "pot", mix
    assert set(snapshots[3].object(mix.target).contents) == {"味噌", "酒（B）"}
    assert "味噌" not in snapshots[3].object("pot").contents

    # each food in its own container and no empty bowl: refused, not mixed in the pot
    from kitchen_planner.planning.layout import load_layout

    layout = load_layout()
    kept = tuple(o for o in layout.objects if o.role != "cookware" or o.name != "mixing_bowl")
    recipe = analysis("r", ["豚肉", "味噌", "酒"], [[["add", "F:豚肉", "E:ホットプレート"], ["bake"]],
                                                  [["mix", "A:味噌", "A:酒"]]])
    resolved, _ = resolve_recipe(ObjectDatabase.from_layout(dataclasses.replace(layout, objects=kept), recipe), recipe)
    assert resolved[1].executable, resolved[1]
    mix = resolved[-1]
    assert not mix.executable and "no empty bowl" in mix.reason and "hot_plate" in mix.reason, mix


def test_raw_foods_mixed_in_a_sentence_that_stir_fries_them_next_are_mixed_in_the_pan():
    """「フライパンに油を熱し、1をほぐしながら炒める」: the mix is part of the stir-fry (the sentence cooks next with no
    cookware named), so the foods go into the pan in use, not mixed apart in their own container."""
    recipe = analysis("r", ["豚肉", "酒", "片栗粉", "油"], [
        [["add", "A:油", "E:フライパン"], ["heat", "C:medium"]],
        [["mix", "F:豚肉", "A:酒", "A:片栗粉"], ["stir_fry"]],
    ])
    resolved, snapshots = composed_resolution(recipe)
    mix, fry = resolved[2:]
    assert mix.executable and mix.target == "frying_pan", mix
    assert fry.executable and fry.target == "frying_pan", fry.reason
    assert {"豚肉", "酒", "片栗粉"} <= set(snapshots[-1].object("frying_pan").contents)


def test_a_drain_leaves_the_liquid_behind_and_the_food_goes_on_alone():
    """「スパゲッティはザルで湯を切り、フライパンに加える」: after the drain the pot's 湯 (drained_liquids.tsv) is gone, so
    the add moves the pasta alone, never the boiling water into the pan.  A drain of food with no drained liquid (a
    person's: the robot drains only the pot) changes nothing."""
    from kitchen_planner.planning.objects import drained_liquid

    recipe = analysis("r", ["湯", "スパゲッティ", "油"], [
        [["add", "A:湯", "E:鍋"], ["boil"], ["add", "F:スパゲッティ"], ["parboil"]],
        [["add", "A:油", "E:フライパン"], ["heat"]],
        [["drain", "F:スパゲッティ"], ["add", "F:@1", "E:フライパン"]],
    ])
    resolved, snapshots = composed_resolution(recipe)
    drain, add = resolved[-2:]
    # the robot drains it (planning/drain.py: the pot poured out into the colander in its bowl; a person where the
    # kitchen has none, tests/test_drain11.py), the 湯 poured away the same
    assert drain.executable and drain.drained == (("pot", "湯"),), drain
    assert add.executable and "湯" not in add.foods and "スパゲッティ" in add.foods, add
    assert "湯" not in snapshots[-1].object("frying_pan").contents
    assert drained_liquid("湯") and drained_liquid("水") and not drained_liquid("スパゲッティ")

    fried = analysis("r", ["豚肉", "油"], [[["add", "A:油", "E:フライパン"], ["heat"], ["stir_fry", "F:豚肉"]],
                                         [["drain", "F:豚肉"]]])
    resolved, snapshots = composed_resolution(fried)
    assert not resolved[-1].executable and "pours away" not in resolved[-1].reason
    assert snapshots[-1].object("frying_pan").contents == snapshots[-2].object("frying_pan").contents


def test_serving_then_pouring_the_liquid_takes_the_pieces_first_and_the_liquid_after_both_ladled_out_of_the_pot():
    """「器に盛り、煮汁をかける」 from the pot: the serving takes the solid pieces (F) with the ladle, the liquid (water
    and seasonings, A) stays in the pot, and 煮汁 (content_parts.tsv) names it there: ladled over the plate, never
    「already on the plate」 and never the pot carried full over it.  Served alone, the dish goes out whole."""
    from kitchen_planner.planning.objects import content_part

    simmered = [["add", "A:水", "A:醤油", "F:かぼちゃ", "E:鍋"], ["simmer"]]
    recipe = analysis("r", ["水", "醤油", "かぼちゃ"], [simmered, [["transfer", "U:皿"], ["pour", "F:煮汁"]]])
    resolved, snapshots = composed_resolution(recipe)
    serve, pour = resolved[-2:]
    assert serve.executable and serve.foods == ("かぼちゃ",) and serve.tool == "ladle", serve
    assert pour.executable and pour.sources == ("pot",) and set(pour.foods) == {"水", "醤油"}, pour
    assert pour.target == "plate" and pour.tool == "ladle"
    assert set(snapshots[-1].object("plate").contents) == {"水", "醤油", "かぼちゃ"}
    assert content_part("煮汁") == "liquid" and content_part("具") == "solid" and content_part("かぼちゃ") is None

    whole = analysis("r", ["水", "醤油", "かぼちゃ"], [simmered, [["transfer", "U:皿"]]])
    resolved, _ = composed_resolution(whole)
    assert set(resolved[-1].foods) == {"水", "醤油", "かぼちゃ"}


def test_boiled_food_added_from_the_pot_into_a_bowl_is_ladled_out_without_its_water():
    """「ゆでたブロッコリーをボウルに入れる」 from the pot: default_tools.tsv ``from:pot`` gives the ladle for the add too,
    and only the named food moves; the water stays in the pot (not the full pot poured into the bowl)."""
    recipe = analysis("r", ["水", "ブロッコリー", "ツナ"], [
        [["add", "A:水", "F:ブロッコリー", "E:鍋"], ["parboil", "S:3分"]],
        [["add", "F:ブロッコリー", "U:ボウル"], ["add", "F:ツナ"], ["mix"]],
    ])
    resolved, snapshots = composed_resolution(recipe)
    out = resolved[2]
    assert out.executable and out.sources == ("pot",) and out.foods == ("ブロッコリー",) and out.tool == "ladle", out
    assert snapshots[3].object("pot").contents == ("水",)


def test_an_add_naming_a_tool_that_cannot_add_pours_its_source_without_the_tool():
    """「箸がささる程度になったらこんにゃくを入れる」: 箸 stands in a state clause and attaches to the add (spec 3a rule 5);
    tongs have no adding motion (preconditions.TOOL_USES), so the source is poured as with no tool named, the tool
    left out with a note, never the task refused.  A tool that can add (the spoon) is kept."""
    recipe = analysis("r", ["水", "こんにゃく"], [
        [["add", "A:水", "E:鍋"], ["boil"]],
        [["add", "F:こんにゃく", "T:菜箸"]],
    ])
    resolved, snapshots = composed_resolution(recipe)
    add = resolved[-1]
    assert add.executable and add.tool is None and add.sources and add.target == "pot", add
    assert any("tongs (菜箸) not used: it cannot add" in line for line in add.filled), add.filled
    assert "こんにゃく" in snapshots[-1].object("pot").contents

    spooned = analysis("r", ["水", "砂糖"], [
        [["add", "A:水", "E:鍋"], ["boil"]],
        [["add", "F:砂糖", "T:スプーン"]],
    ])
    resolved, _ = composed_resolution(spooned)
    assert resolved[-1].executable and resolved[-1].tool == "spoon", resolved[-1]

    # 「竹串がすっと通るようになったら絹さやを加え」: 竹串 has no model (vocab/T.tsv) and no tool stands in for adding
    skewered = analysis("r", ["水", "絹さや"], [
        [["add", "A:水", "E:鍋"], ["boil"]],
        [["add", "F:絹さや", "T:竹串"]],
    ])
    resolved, _ = composed_resolution(skewered)
    add = resolved[-1]
    assert add.executable and add.tool is None and add.target == "pot", add
    assert "tool 竹串 not used (no model): the source is poured" in add.filled, add.filled
    # a mix naming a tool with no model still takes the kitchen's tool for mixing, or is refused: it needs one
    stirred = analysis("r", ["水", "砂糖"], [[["add", "A:水", "F:砂糖", "U:ボウル"], ["mix", "T:竹串"]]])
    resolved, _ = composed_resolution(stirred)
    assert resolved[-1].tool is not None or not resolved[-1].executable, resolved[-1]


def test_a_part_of_a_listed_food_named_alone_moves_that_food_from_where_it_is():
    """「大葉を皿に乗せ、そのうえに梅肉を載せる」 with 梅干し listed: 梅肉 is part of 梅干し (food_wholes.tsv), so the
    transfer takes the 梅干し out of its ingredient container, never 「the food is already in plate」 (the current
    mixture).  A part whose whole is not listed is still refused with the reason."""
    from kitchen_planner.planning.objects import whole_of

    recipe = analysis("r", ["梅干し", "大葉"], [[["transfer", "F:大葉", "U:皿"], ["transfer", "F:梅肉"]]])
    resolved, snapshots = composed_resolution(recipe)
    leaf, plum = resolved
    assert leaf.executable and plum.executable, (leaf, plum)
    assert plum.foods == ("梅干し",) and plum.target == "plate" and plum.sources != ("plate",), plum
    assert any(line.startswith("梅肉 = part of 梅干し") for line in plum.filled), plum.filled
    assert set(snapshots[-1].object("plate").contents) == {"大葉", "梅干し"}
    assert whole_of("梅肉") == "梅干し" and whole_of("卵黄") == "卵" and whole_of("大葉") is None

    unlisted = analysis("r", ["大葉"], [[["transfer", "F:梅肉", "U:皿"]]])
    resolved, _ = composed_resolution(unlisted)
    assert not resolved[-1].executable and "梅肉" in resolved[-1].reason, resolved[-1]


def test_a_food_mixed_alone_in_its_ingredient_container_is_put_in_the_mixing_bowl_first():
    """「白身を切る」 with 卵 listed (卵白 part of 卵, food_wholes.tsv), then 「顆粒だしを入れる」: the eggs are mixed in the
    mixing bowl, put in first, not in the small container the mise-en-place left them in (which would make that
    container the current mixture, every later add refused as 'already in' it); the dashi then goes into the bowl."""
    recipe = analysis("r", ["卵", "顆粒だし"], [[["mix", "F:卵白"]], [["add", "A:顆粒だし"], ["mix"]]])
    resolved, snapshots = composed_resolution(recipe)
    assert all(task.executable for task in resolved), resolved
    cut, add, mix = resolved
    assert cut.target == "mixing_bowl" and cut.foods == ("卵",) and cut.sources and cut.sources != ("mixing_bowl",)
    assert add.target == "mixing_bowl" and mix.target == "mixing_bowl", (add, mix)
    assert set(snapshots[-1].object("mixing_bowl").contents) == {"卵", "顆粒だし"}
