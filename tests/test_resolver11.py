"""Session 11: tasks the resolver skipped for a wrong reason or resolved to nonsense (issue 10), each rule with the
case it must still refuse (docs/resolver-skips-session11.md)."""

from __future__ import annotations

from dataclasses import replace

from kitchen_planner.planning.kitchen import compose_kitchen
from kitchen_planner.planning.objects import DURING_COOKING, ObjectDatabase, is_prerequisite, resolve_recipe
from kitchen_planner.types import Code, CodeType, Role
from planning_cases import analysis


def resolve(recipe, layout=None):
    layout = layout if layout is not None else compose_kitchen(recipe, validate=False).layout
    return resolve_recipe(ObjectDatabase.from_layout(layout, recipe), recipe)


def with_code(recipe, step: int, task: int, code: int, **changes):
    """``recipe`` with one code changed (its role: a に complement, or its surface: a group's mark)."""
    steps = list(recipe.steps)
    sentence = steps[step - 1].sentences[0]
    tasks = list(sentence.tasks)
    codes = list(tasks[task].codes)
    codes[code] = replace(codes[code], **changes)
    tasks[task] = replace(tasks[task], codes=tuple(codes))
    steps[step - 1] = replace(steps[step - 1], sentences=(replace(sentence, tasks=tuple(tasks)),))
    return replace(recipe, steps=tuple(steps))


def with_verb(recipe, step: int, task: int, verb: str):
    """``recipe`` with one task's V headword set (並べる: transfer_senses.tsv ``into``)."""
    steps = list(recipe.steps)
    sentence = steps[step - 1].sentences[0]
    tasks = list(sentence.tasks)
    tasks[task] = replace(tasks[task], verb=Code(type=CodeType.V, id=-1, word=verb, surface=verb))
    steps[step - 1] = replace(steps[step - 1], sentences=(replace(sentence, tasks=tuple(tasks)),))
    return replace(recipe, steps=tuple(steps))


def with_groups(recipe, groups: dict[str, tuple[str, ...]]):
    """``recipe`` with ingredient lines put in groups (【A】 黒砂糖, 水（黒みつ用）)."""
    ingredients = tuple(replace(i, groups=groups.get(i.name, ())) for i in recipe.recipe.ingredients)
    return replace(recipe, recipe=replace(recipe.recipe, ingredients=ingredients))


# ------------------------------------------------------------------ a food listed again with a note


def test_water_with_the_food_it_dissolves_is_the_line_noted_for_that_food():
    """「片栗粉を水で溶く」 with 水 and 水（片栗粉用） listed: the water for the starch, not the soup's water already in the
    pot (which put the starch into the soup)."""
    recipe = analysis("r", ["鶏ささみ", "水", "片栗粉", "水（片栗粉用）"], [
        [["add", "A:水", "E:鍋"], ["boil"], ["add", "F:鶏ささみ"]],
        [["mix", "F:片栗粉", "A:水"], ["pour"]]])
    resolved, snapshots = resolve(recipe)
    mix, pour = resolved[-2:]
    assert mix.executable, mix.reason
    assert mix.target != "pot" and "水（片栗粉用）" in snapshots[-3].object(mix.target).contents + mix.foods
    assert pour.executable, pour.reason
    assert pour.target == "pot" and {"片栗粉", "水（片栗粉用）"} <= set(pour.foods)


def test_a_group_mark_names_the_noted_line_in_that_group():
    """「小鍋にAを入れる」 with 【A】 黒砂糖, 水（黒みつ用） and a plain 水 listed before: A's water."""
    recipe = analysis("r", ["粉寒天", "水", "黒砂糖", "水（黒みつ用）"], [
        [["add", "A:水", "F:粉寒天", "E:鍋"]],
        [["add", "A:黒砂糖", "A:水"]]])
    recipe = with_groups(with_code(recipe, 2, 0, 1, surface="A"), {"黒砂糖": ("A",), "水（黒みつ用）": ("A",)})
    resolved, _ = resolve(recipe)
    assert resolved[-1].executable, resolved[-1].reason
    assert set(resolved[-1].foods) == {"黒砂糖", "水（黒みつ用）"}


def test_the_plain_line_stays_when_the_task_names_no_food_of_a_note():
    """「鍋に水を入れる」 with 水 and 水（片栗粉用） listed: the plain water."""
    recipe = analysis("r", ["水", "片栗粉", "水（片栗粉用）"], [[["add", "A:水", "E:鍋"]]])
    (add,), _ = resolve(recipe)
    assert add.executable and add.foods == ("水",)


# ------------------------------------------------------------------ cooked food taken into cold water


def _cold_water_recipe(more=()):
    recipe = analysis("r", ["さやいんげん", "冷水", "しょうゆ", "湯"], [
        [["cut", "F:さやいんげん"], ["parboil", "F:さやいんげん", "A:湯", "E:鍋"], ["transfer", "A:冷水"], *more],
        [["add", "A:しょうゆ", "E:鍋"], ["boil"]],
        [["sprinkle", "F:さやいんげん"]]])
    return with_code(recipe, 1, 2, 0, role=Role.TARGET)


def test_food_taken_into_cold_water_leaves_the_pot_and_waits_there():
    """「湯で茹でて冷水にとる」: the beans go out of the pot into the cold water's container (a person's task: an
    ingredient's container accepts no food from the robot), not the cold water into the pot; the water they boiled in
    is poured away with them (the soy sauce later goes into an empty pot)."""
    resolved, snapshots = resolve(_cold_water_recipe())
    take = resolved[2]
    assert not take.executable and not is_prerequisite(take) and DURING_COOKING in take.reason
    after = snapshots[3]
    assert after.object("pot").contents == ()
    assert "さやいんげん" in after.holding("冷水").contents
    sprinkle = resolved[-1]
    assert sprinkle.executable and sprinkle.sources == (after.holding("冷水").name,) and sprinkle.target == "pot"


def test_food_waiting_in_the_cold_water_is_worked_during_cooking_not_before_starting():
    """「冷水にとって水気を絞る」: the squeeze acts on the cooked beans where they wait: a person's task during cooking,
    never a mise-en-place line."""
    resolved, snapshots = resolve(_cold_water_recipe(more=(["drain"],)))
    squeeze = resolved[3]
    waiting = snapshots[3].holding("さやいんげん").name
    assert snapshots[3].object(waiting).role == "ingredient_bowl"  # out of the pot, in the cold water's container
    assert not is_prerequisite(squeeze) and DURING_COOKING in squeeze.reason and waiting in squeeze.reason


def test_a_transfer_onto_cold_water_with_nothing_cooking_is_not_a_take_out():
    """Nothing is in cookware on a heater: the rule does not apply (the old resolution stands)."""
    recipe = with_code(analysis("r", ["さやいんげん", "冷水"], [[["transfer", "A:冷水"]]]), 1, 0, 0, role=Role.TARGET)
    (take,), _ = resolve(recipe)
    assert "out of" not in take.reason


# ------------------------------------------------------------------ a transfer naming no food after a preparation


def test_a_transfer_naming_no_food_moves_the_food_just_prepared():
    """「豆腐はキッチンペーパーで包み、耐熱皿にのせ」: the tofu, not "no food is on a heater"."""
    recipe = analysis("r", ["豆腐"], [[["wrap", "F:豆腐"], ["transfer", "U:耐熱容器"]]])
    (wrap, put), _ = resolve(recipe)
    assert is_prerequisite(wrap)
    assert put.executable, put.reason
    assert put.foods == ("豆腐",) and put.target == "heatproof_dish"


def test_a_transfer_naming_no_food_after_cooking_still_takes_the_food_on_the_heater():
    """A preparation of an earlier step, with the pan cooking since: the pan's food is served, not the prepared one."""
    recipe = analysis("r", ["玉ねぎ", "パセリ"], [
        [["cut", "F:パセリ"]],
        [["add", "F:玉ねぎ", "E:フライパン"], ["stir_fry"]],
        [["transfer", "U:皿"]]])
    resolved, _ = resolve(recipe)
    serve = resolved[-1]
    assert serve.executable and serve.sources == ("frying_pan",) and "パセリ" not in serve.foods


# ------------------------------------------------------------------ 並べる into the pan heated with oil


def test_arranging_naming_no_food_in_a_pan_holding_only_oil_puts_the_mixture_in():
    """「フライパンに油を熱して並べ、焼く」: the patties mixed in the bowl go into the pan, not the oil onto the plate."""
    recipe = analysis("r", ["ひき肉", "玉ねぎ", "植物油"], [
        [["add", "F:ひき肉", "F:玉ねぎ", "U:ボウル"], ["mix"]],
        [["heat", "E:フライパン", "A:植物油"], ["transfer"], ["bake"]]])
    resolved, _ = resolve(with_verb(recipe, 2, 1, "並べる"))
    arrange, bake = resolved[-2:]
    assert arrange.executable, arrange.reason
    assert arrange.sources == ("mixing_bowl",) and arrange.target == "frying_pan" and "ひき肉" in arrange.foods
    assert bake.executable and bake.target == "frying_pan"


def test_arranging_in_a_pan_already_holding_food_is_not_redirected():
    """The pan holds the onions stir-fried: 並べる naming no food is not given the bowl's mixture."""
    recipe = analysis("r", ["ひき肉", "玉ねぎ"], [
        [["add", "F:ひき肉", "U:ボウル"], ["mix"]],
        [["add", "F:玉ねぎ", "E:フライパン"], ["stir_fry"], ["transfer"]]])
    resolved, _ = resolve(with_verb(recipe, 2, 2, "並べる"))
    assert "mixing_bowl" not in resolved[-1].sources


# ------------------------------------------------------------------ a name for a food the list does not name


def test_a_dish_named_again_is_where_the_task_naming_it_put_it():
    """「ハンバーグを器に盛り、同じフライパンにAを入れて煮立てる。ハンバーグに大根おろしをのせ」: ハンバーグ is on the
    plate now, not the sauce in the pan."""
    recipe = analysis("r", ["ひき肉", "大根おろし", "しょうゆ"], [
        [["add", "F:ひき肉", "E:フライパン"], ["bake"]],
        [["transfer", "F:ハンバーグ", "U:皿"], ["add", "A:しょうゆ", "E:フライパン"], ["boil"]],
        [["transfer", "F:ハンバーグ", "F:大根おろし"]]])
    recipe = with_code(recipe, 3, 0, 0, role=Role.TARGET)
    resolved, _ = resolve(recipe)
    top = resolved[-1]
    assert top.executable, top.reason
    assert top.foods == ("大根おろし",) and top.target == "plate"


def test_a_name_never_moved_before_is_still_the_current_mixture():
    """生地 with no task moving it before: the mixture in use, as before."""
    recipe = analysis("r", ["薄力粉", "牛乳"], [
        [["add", "F:薄力粉", "F:牛乳", "U:ボウル"], ["mix"]],
        [["pour", "F:生地", "E:フライパン"]]])
    resolved, _ = resolve(recipe)
    assert resolved[-1].executable and resolved[-1].sources == ("mixing_bowl",)


# ------------------------------------------------------------------ beaten in its container, then put where named


def test_an_egg_beaten_then_put_into_a_named_container_is_beaten_in_its_own():
    """「卵をよく溶いて、マグに入れる」 after oil went into the mug: the egg is beaten where it is, then put in, not
    beaten in the mug with the oil and the add refused."""
    recipe = analysis("r", ["サラダ油", "卵", "牛乳"], [
        [["add", "A:サラダ油", "U:マグカップ"]],
        [["mix", "F:卵"], ["add", "U:マグカップ"]]])
    resolved, _ = resolve(recipe)
    mix, add = resolved[-2:]
    assert mix.executable and mix.target != "mug"
    assert add.executable, add.reason
    assert add.foods == ("卵",) and add.target == "mug"


def test_a_mix_naming_no_food_before_a_put_in_naming_a_container_mixes_where_it_is():
    """「よく混ぜてから鍋に入れる」 naming no food: the rule needs the mix to name its foods; the mix works the bowl in use."""
    recipe = analysis("r", ["卵", "牛乳"], [
        [["add", "F:卵", "F:牛乳", "U:ボウル"]],
        [["mix"], ["add", "E:鍋"]]])
    resolved, _ = resolve(recipe)
    mix = resolved[-2]
    assert mix.executable and mix.target == "mixing_bowl"


# ------------------------------------------------------------------ 水溶き片栗粉 mixed in its own container


def test_starch_dissolved_in_its_container_is_that_mixture_later():
    """「片栗粉は水で溶いておく…水溶き片栗粉を加える」 with 片栗粉 and 水 listed (水溶き片栗粉 not): the starch and its
    water, not the pot's contents (food_wholes.tsv 水溶き片栗粉 -> 片栗粉)."""
    recipe = analysis("r", ["だし", "片栗粉", "水"], [
        [["mix", "F:片栗粉", "A:水"]],
        [["add", "A:だし", "E:鍋"], ["boil"]],
        [["add", "F:水溶き片栗粉"]]])
    resolved, _ = resolve(recipe)
    add = resolved[-1]
    assert add.executable, add.reason
    assert set(add.foods) == {"片栗粉", "水"} and add.target == "pot"


# ------------------------------------------------------------------ the closed appliance in use


def _rice_cooker_recipe():
    return analysis("r", ["米", "しょうゆ", "水", "鶏肉", "バター"], [
        [["add", "F:米", "E:炊飯器"], ["add", "A:しょうゆ"], ["pour", "A:水"]],
        [["cut", "F:鶏肉"], ["transfer"]],
        [["simmer"]],
        [["add", "A:バター"], ["mix"], ["transfer", "U:皿"]]])


def test_tasks_after_food_went_into_the_rice_cooker_are_done_in_it_by_a_person():
    """「炊飯器に米を入れ、しょうゆを加え、水を注ぐ…鶏肉を切ってのせる…炊く」: every task naming no other container is
    in the rice cooker (a person's: mise-en-place while the food is raw), never put into the kitchen's bowl or pot;
    after it cooked, the butter, the stir and the serving are a person's during cooking."""
    resolved, _ = resolve(_rice_cooker_recipe())
    assert not any(t.executable for t in resolved), [(t.operation, t.target) for t in resolved if t.executable]
    assert all(is_prerequisite(t) for t in resolved[:6]), [t.reason for t in resolved[:6]]
    assert all("炊飯器" in t.reason for t in resolved[:6] if t.operation != "cut")
    after = resolved[6:]
    assert all(not is_prerequisite(t) and DURING_COOKING in t.reason and "炊飯器" in t.reason for t in after)


def test_a_task_naming_cookware_after_the_rice_cooker_is_the_robot_s_again():
    """「炊飯器に米を入れて炊く。フライパンにバターを入れ」: the frying pan is named; the robot does it."""
    recipe = analysis("r", ["米", "バター"], [
        [["add", "F:米", "E:炊飯器"], ["simmer"]],
        [["add", "A:バター", "E:フライパン"], ["heat"]]])
    resolved, _ = resolve(recipe)
    assert resolved[2].executable and resolved[2].target == "frying_pan"
    assert resolved[3].executable and resolved[3].target == "frying_pan"


# ------------------------------------------------------------------ a batter left to rest, a ladleful of it


def test_a_batter_left_to_rest_is_still_the_mixture_a_later_pour_names():
    """「なめらかになるまで混ぜます。5分ほど置きます。フライパンを熱し…生地を流し入れます」: the bowl's last operation is
    the rest, not a mix; 生地 is still its batter, not "nothing has been prepared"."""
    recipe = analysis("r", ["米粉", "豆乳"], [
        [["add", "F:米粉", "F:豆乳", "U:ボウル"], ["mix"]],
        [["rest", "S:5分"]],
        [["heat", "E:フライパン"], ["pour", "F:生地"]]])
    resolved, _ = resolve(recipe)
    pour = resolved[-1]
    assert pour.executable, pour.reason
    assert pour.sources == ("mixing_bowl",) and pour.target == "frying_pan"


def test_a_ladleful_of_batter_leaves_the_rest_in_the_bowl():
    """「卵液をお玉1杯流し入れ…卵液を流して」 (portions.tsv): part of the egg moves; the second pour takes the rest."""
    recipe = analysis("r", ["卵", "だし"], [
        [["add", "F:卵", "A:だし", "U:ボウル"], ["mix"]],
        [["pour", "F:溶き卵", "E:卵焼き器"]],
        [["pour", "F:溶き卵"]]])
    steps = list(recipe.steps)
    steps[1] = replace(steps[1], sentences=(replace(steps[1].sentences[0], text="卵液をお玉1杯流し入れる"),))
    first = replace(steps[1].sentences[0].tasks[0].codes[0], surface="卵液", start=0)
    steps[1] = replace(steps[1], sentences=(replace(steps[1].sentences[0], tasks=(replace(
        steps[1].sentences[0].tasks[0], codes=(first,) + steps[1].sentences[0].tasks[0].codes[1:]),)),))
    resolved, _ = resolve(replace(recipe, steps=tuple(steps)))
    first_pour, second_pour = resolved[-2:]
    assert first_pour.executable and "卵" in getattr(first_pour, "parts", ())
    assert second_pour.executable, second_pour.reason
    assert second_pour.sources == ("mixing_bowl",)


def test_returning_the_heat_moves_no_batter():
    """「弱火に戻し」 read as a transfer with a heat level: no food is moved by it (the pour after it does)."""
    recipe = analysis("r", ["米粉", "豆乳"], [
        [["add", "F:米粉", "F:豆乳", "U:ボウル"], ["mix"]],
        [["heat", "E:フライパン"], ["transfer", "C:low"], ["pour", "F:生地"]]])
    recipe = with_verb(recipe, 2, 1, "戻す")
    resolved, _ = resolve(recipe)
    back, pour = resolved[-2:]
    assert not back.executable
    assert pour.executable and pour.sources == ("mixing_bowl",)


def test_taking_food_out_of_the_appliance_ends_its_use():
    """「オーブンに入れて焼く…オーブンから取り出し、そのまま冷ます」: the cooling after the take-out is not in the oven."""
    recipe = analysis("r", ["生地"], [
        [["add", "F:生地", "U:ボウル"], ["mix"]],
        [["transfer", "E:オーブン"], ["bake", "E:オーブン"]],
        [["transfer", "E:オーブン"], ["rest"]]])
    recipe = with_verb(recipe, 3, 0, "取り出す")
    resolved, _ = resolve(recipe)
    cool = resolved[-1]
    assert "オーブン" not in cool.reason


# ------------------------------------------------------------------ the food waiting after a take-out


def test_food_taken_into_cold_water_is_what_the_next_step_serves():
    """「冷水にとって水気を絞る。器に盛り」: nothing cooks; the spinach waiting in the cold water is served, not
    "no food is on a heater"."""
    recipe = analysis("r", ["ほうれん草", "湯", "冷水"], [
        [["parboil", "F:ほうれん草", "A:湯", "E:鍋"], ["transfer", "A:冷水"], ["drain"]],
        [["transfer", "U:皿"]]])
    recipe = with_code(recipe, 1, 1, 0, role=Role.TARGET)
    resolved, snapshots = resolve(recipe)
    serve = resolved[-1]
    assert serve.executable, serve.reason
    assert serve.foods == ("ほうれん草",) and serve.target == "plate"
    assert "冷水" not in serve.foods


def test_food_waiting_is_not_served_while_something_cooks():
    """Drained food waits while a pan cooks on: 盛る naming no food serves the pan's food."""
    recipe = analysis("r", ["ほうれん草", "湯", "冷水", "玉ねぎ"], [
        [["parboil", "F:ほうれん草", "A:湯", "E:鍋"], ["transfer", "A:冷水"]],
        [["add", "F:玉ねぎ", "E:フライパン"], ["stir_fry"], ["transfer", "U:皿"]]])
    recipe = with_code(recipe, 1, 1, 0, role=Role.TARGET)
    resolved, _ = resolve(recipe)
    assert resolved[-1].sources == ("frying_pan",)


# ------------------------------------------------------------------ the food a person worked on during cooking


def test_an_add_naming_no_food_after_a_person_s_task_of_the_step_takes_that_food():
    """「(電子レンジで加熱した)豆腐は手でちぎって同じフライパンに入れ」: the tear is a person's (the tofu is in the dish
    out of the microwave), and the add takes the tofu from that dish, not "names no food"."""
    recipe = analysis("r", ["木綿豆腐", "サラダ油"], [
        [["transfer", "F:木綿豆腐", "U:耐熱容器"]],
        [["add", "A:サラダ油", "E:フライパン"], ["heat"]],
        [["cut", "F:木綿豆腐"], ["add", "E:フライパン"]]])
    resolved, _ = resolve(recipe)
    tear, add = resolved[-2:]
    assert not tear.executable and DURING_COOKING in tear.reason
    assert add.executable, add.reason
    assert add.foods == ("木綿豆腐",) and add.sources == ("heatproof_dish",) and add.target == "frying_pan"


def test_a_person_s_task_of_an_earlier_step_does_not_name_the_food_of_a_later_add():
    """The tear was in the step before: the rule does not name the food of 「フライパンに入れる」 in the next step (the
    older fallback, the current mixture, does what it did)."""
    recipe = analysis("r", ["木綿豆腐", "サラダ油"], [
        [["transfer", "F:木綿豆腐", "U:耐熱容器"]],
        [["cut", "F:木綿豆腐"]],
        [["add", "E:フライパン"]]])
    resolved, _ = resolve(recipe)
    assert not any("a person's task" in line for line in resolved[-1].filled)


# ------------------------------------------------------------------ into the pan heated with oil; what the sentence named


def test_an_add_naming_no_food_into_the_oiled_pan_takes_the_food_prepared_before():
    """「フライパンにサラダ油を入れて温めて、(ぶりを)…入れて焼きます」 with the object dropped: the salted, floured fish
    waiting in the bowl goes in, not "names no food" (and everything after it no longer works an empty pan)."""
    recipe = analysis("r", ["ぶり", "塩", "サラダ油"], [
        [["sprinkle", "A:塩", "F:ぶり", "U:ボウル"]],
        [["add", "A:サラダ油", "E:フライパン"], ["heat"], ["add"], ["bake"], ["flip"]]])
    resolved, _ = resolve(recipe)
    add, bake, flip = resolved[-3:]
    assert add.executable, add.reason
    assert add.sources == ("mixing_bowl",) and "ぶり" in add.foods and add.target == "frying_pan"
    assert bake.executable and flip.executable


def test_an_add_naming_no_food_into_a_pan_already_cooking_food_is_still_refused():
    """The pan holds the onions: the bowl's fish is not guessed into it."""
    recipe = analysis("r", ["ぶり", "玉ねぎ"], [
        [["add", "F:ぶり", "U:ボウル"], ["mix"]],
        [["add", "F:玉ねぎ", "E:フライパン"], ["stir_fry"], ["add"]]])
    resolved, _ = resolve(recipe)
    assert "mixing_bowl" not in resolved[-1].sources


def test_a_take_out_naming_no_food_takes_what_its_sentence_just_named():
    """「ししとうもすき間で一緒に焼いて、焼けたら先に取り出し」: the peppers, not the fish cooking beside them."""
    recipe = analysis("r", ["ぶり", "ししとう"], [
        [["add", "F:ぶり", "E:フライパン"], ["bake"]],
        [["bake", "F:ししとう"], ["transfer"]]])
    resolved, snapshots = resolve(with_verb(recipe, 2, 1, "取り出す"))
    out = resolved[-1]
    assert out.executable, out.reason
    assert out.foods == ("ししとう",) and "ぶり" in snapshots[-1].object("frying_pan").contents


def test_cooking_in_the_rice_cooker_names_everything_put_in_it():
    """「塩こしょうを振って、普通モードで炊く」: the checklist line of the cooking names every food in the rice cooker,
    not only the seasoning sprinkled just before."""
    recipe = analysis("r", ["米", "水", "塩"], [
        [["add", "F:米", "E:炊飯器"], ["pour", "A:水"]],
        [["sprinkle", "A:塩"], ["simmer"]]])
    resolved, _ = resolve(recipe)
    cook = resolved[-1]
    assert cook.operation == "simmer" and is_prerequisite(cook)
    assert {"米", "水", "塩"} <= set(cook.foods)


def test_a_take_out_after_seasoning_takes_the_food_not_the_seasoning():
    """「塩、こしょうをふって取り出す」: the seasonings named before are on the meat; the meat is taken out with them."""
    recipe = analysis("r", ["豚ひき肉", "塩"], [
        [["add", "F:豚ひき肉", "E:フライパン"], ["stir_fry"], ["sprinkle", "A:塩"], ["transfer"]]])
    resolved, _ = resolve(with_verb(recipe, 1, 3, "取り出す"))
    out = resolved[-1]
    assert out.executable and "豚ひき肉" in out.foods

