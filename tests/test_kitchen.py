"""The kitchen composed from a recipe's needs, written as model directives and read back."""

from __future__ import annotations

import json
import pathlib

import pytest
from click.testing import CliRunner

from kitchen_planner.planning.kitchen import compose_kitchen, ingredient_groups, layout_needs
from kitchen_planner.planning.layout import load_layout, parse_layout
from kitchen_planner.planning.objects import ObjectDatabase
from kitchen_planner.planning.procedure import build_procedure
from planning_cases import analysis, pancake_analysis

PANCAKE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "pancake.txt"
TWENTY = pathlib.Path(__file__).resolve().parent / "data" / "fixtures" / "twenty_ingredients.txt"


def statuses(layout, recipe):
    return [(s.step, s.operation, s.status) for s in
            build_procedure(recipe, ObjectDatabase.from_layout(layout, recipe)).statuses]


def test_ingredients_share_a_container_with_those_the_same_task_takes_first():
    recipe = analysis("r", ["玉ねぎ", "醤油", "みりん", "塩"], [
        [["cut", "F:玉ねぎ"]], [["add", "A:醤油", "A:みりん", "E:鍋"]], [["add", "F:玉ねぎ"]]])
    assert ingredient_groups(recipe) == (("玉ねぎ",), ("醤油", "みりん"), ("塩",))  # in recipe order


def test_pancake_kitchen_has_what_the_recipe_names_and_implies():
    kitchen = compose_kitchen(pancake_analysis(), validate=False)
    assert set(kitchen.pieces) == {"hot_plate", "mixing_bowl", "plate", "whisk", "ladle", "turner"}
    bowls = [o for o in kitchen.layout.objects if o.role == "ingredient_bowl"]
    assert [o.contents for o in bowls] == [("ホットケーキミックス", "水")]  # added together: one container
    assert all(s == "planned" for *_, s in statuses(kitchen.layout, pancake_analysis()))


def test_a_pan_stands_on_a_burner_and_the_kitchen_passes_the_reach_and_collision_check():
    recipe = analysis("r", ["玉ねぎ", "油"], [[["add", "A:油", "E:フライパン"], ["heat"]],
                                             [["stir_fry", "F:玉ねぎ"]], [["transfer", "U:皿"]]])
    kitchen = compose_kitchen(recipe, seed=1)  # validate_layout: IK and collision for every object
    pan, burner = kitchen.layout.object("frying_pan"), kitchen.layout.object("burner_1")
    assert pan.pose[:2] == burner.pose[:2] and pan.pose[2] > 0.0 and burner.vocab_word == "コンロ"
    procedure = build_procedure(recipe, ObjectDatabase.from_layout(kitchen.layout, recipe))
    stir = next(r for r in procedure.resolved if r.operation == "stir_fry")
    assert stir.executable and stir.target == "frying_pan" and stir.tool == "turner"
    assert stir.sources and stir.foods == ("玉ねぎ",)  # put in from its container first


@pytest.mark.slow
def test_a_twenty_ingredient_recipe_fits():
    names = [f"材料{k}" for k in range(20)]
    recipe = analysis("twenty", names, [[["add", f"F:{name}", "E:鍋"]] for name in names] + [[["simmer"]]])
    kitchen = compose_kitchen(recipe)
    bowls = [o for o in kitchen.layout.objects if o.role == "ingredient_bowl"]
    assert len(bowls) == 20 and {f for o in bowls for f in o.contents} == set(names)
    assert all(s == "planned" for *_, s in statuses(kitchen.layout, recipe))


def test_the_written_kitchen_reads_back_with_its_mise_en_place():
    recipe = analysis("r", ["玉ねぎ", "水"], [[["cut", "F:玉ねぎ"]], [["add", "F:玉ねぎ", "A:水", "E:鍋"], ["boil"]]])
    kitchen = compose_kitchen(recipe, validate=False)
    text = kitchen.yaml("a header")
    assert "# contents: ingredient_1 = 玉ねぎ, 水" in text and "# vocab: burner_2 = E:コンロ" in text
    back = parse_layout(text, "kitchen.dmd.yaml")
    assert [(o.name, o.pose, o.contents, o.vocab_word) for o in back.objects] == \
           [(o.name, o.pose, o.contents, o.vocab_word) for o in kitchen.layout.objects]
    assert statuses(back, recipe) == statuses(kitchen.layout, recipe)


def test_a_contents_comment_for_an_unknown_instance_is_refused():
    from kitchen_planner.errors import SceneError

    text = compose_kitchen(pancake_analysis(), validate=False).yaml() + "# contents: nowhere = 塩\n"
    with pytest.raises(SceneError, match=r"E509.*nowhere"):
        parse_layout(text, "k.dmd.yaml")


def test_a_given_layout_lacking_a_pot_is_reported_per_step():
    recipe = analysis("r", ["じゃがいも", "水"], [[["add", "F:じゃがいも", "A:水", "E:鍋"]], [["boil"]]])
    lacks = layout_needs(recipe, load_layout())
    assert [(step, op) for step, op, _ in lacks] == [(1, "add"), (2, "boil")]
    assert "鍋" in lacks[0][2]


def test_layout_command_writes_a_kitchen_that_plan_and_procedure_accept(tmp_path):
    from kitchen_planner.cli.planning import layout_command, procedure_command

    target = tmp_path / "kitchen.dmd.yaml"
    result = CliRunner().invoke(layout_command, [str(PANCAKE), "-o", str(target)])
    assert result.exit_code == 0, result.output
    assert load_layout(target).object("hot_plate").role == "heater"
    result = CliRunner().invoke(procedure_command, [str(PANCAKE), "--layout", str(target), "--format", "json"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.output)
    assert report["summary"]["planned"] == 7 and report["summary"]["skipped"] == 0
    assert {t["status"] for t in report["tasks"]} == {"planned"}


def test_plan_refuses_a_recipe_with_nothing_executable(tmp_path):
    from kitchen_planner.cli.planning import plan_command

    recipe = tmp_path / "cut.txt"
    recipe.write_text("玉ねぎを切る\n\n[材料]\n玉ねぎ 1個\n\n[作り方]\n1. 玉ねぎを薄切りにする。\n", encoding="utf-8")
    job = tmp_path / "cut.job"
    result = CliRunner().invoke(plan_command, [str(recipe), "-o", str(job)])
    assert result.exit_code == 1 and "[E606]" in result.output and "nothing executable" in result.output
    assert not job.exists()


def test_a_named_hand_tool_without_its_own_row_model_gets_its_model_and_works():
    """菜箸 has no model in vocab/T.tsv; vocab/planning/models.tsv gives it the tongs, which the kitchen then holds."""
    recipe = analysis("r", ["卵"], [[["add", "F:卵", "U:ボウル"], ["mix", "T:菜箸"]]])
    kitchen = compose_kitchen(recipe, validate=False)
    assert "tongs" in kitchen.pieces
    procedure = build_procedure(recipe, ObjectDatabase.from_layout(kitchen.layout, recipe))
    mix = procedure.resolved[-1]
    assert mix.executable and mix.tool == "tongs" and mix.target == "mixing_bowl"


def test_part_of_a_pans_contents_is_lifted_out_with_a_tool_not_poured():
    recipe = analysis("r", ["鶏肉", "酒"], [[["add", "F:鶏肉", "E:フライパン"], ["add", "A:酒"], ["heat"]],
                                           [["transfer", "F:鶏肉", "U:皿"]]])
    kitchen = compose_kitchen(recipe, validate=False)
    procedure = build_procedure(recipe, ObjectDatabase.from_layout(kitchen.layout, recipe))
    take = procedure.resolved[-1]
    assert take.executable and take.sources == ("frying_pan",) and take.foods == ("鶏肉",)
    assert take.tool == "turner"  # the sake stays in the pan


def test_a_stew_kitchen_has_the_pot_lid_placed_clear_of_everything():
    recipe = analysis("stew", ["水", "人参"], [[["add", "A:水", "E:鍋"], ["boil"], ["add", "F:人参"], ["cover"],
                                               ["simmer", "S:10分"]]])
    from test_objects import _with_verbs

    recipe = _with_verbs(recipe, {(1, 3): "蓋をする"})
    kitchen = compose_kitchen(recipe, validate=False)
    assert {"pot", "pot_lid", "burner_2"} <= set(kitchen.pieces)
    lid = kitchen.layout.object("pot_lid")
    assert lid.role == "lid" and lid.pose[2] == 0.0  # on the table beside, not on the pot yet
    assert all(s == "planned" for *_, s in statuses(kitchen.layout, recipe))


STEW_TEXT = """人参のスープ

[材料]
人参 1本
水 300ml

[作り方]
1. 鍋に水を入れて火にかける。
2. 人参を加え、蓋をして弱火で10分煮る。
"""


@pytest.mark.slow
def test_a_short_stew_with_a_lid_plans_and_verifies_end_to_end_in_its_composed_kitchen(tmp_path):
    """END TO END (Drake planning and the independent verifier; about 1-2 min on an idle machine): a real analysis of
    a short stew, its composed kitchen with the pot and its lid, the lid put on by the robot, all planned and verified."""
    from kitchen_planner.cli.planning import plan_command

    recipe = tmp_path / "stew.txt"
    recipe.write_text(STEW_TEXT, encoding="utf-8")
    job, report = tmp_path / "job.txt", tmp_path / "report.json"
    result = CliRunner().invoke(plan_command, [str(recipe), "-o", str(job), "--report", str(report)])
    assert result.exit_code == 0, result.output
    assert "verified" in result.output
    document = json.loads(report.read_text(encoding="utf-8"))
    operations = {t["operation"]: t["status"] for t in document["tasks"]}
    assert operations.get("cover") == "planned" and operations.get("simmer") == "planned"
    assert document["summary"]["skipped"] == 0


def crowded_recipe():
    """Two burners (frying pan with its lid, pot), a mixing bowl with a whisk, a turner, a plate and nine
    ingredients each moved on its own: more than the table round the robot holds."""
    from test_objects import _with_verbs

    names = [f"材料{k}" for k in range(9)]
    return _with_verbs(analysis("crowded", names, [
        [["add", f"F:{name}", "U:ボウル"] for name in names[:3]] + [["mix", "T:泡立て器"]],
        [["add", f"F:{name}", "E:鍋"] for name in names[3:6]] + [["simmer", "C:low"]],
        [["add", f"F:{name}", "E:フライパン"] for name in names[6:]] + [["stir_fry", "C:medium", "T:フライ返し"]],
        [["cover", "E:フライパン"], ["bake", "C:low", "S:2分"]],
        [["transfer", "U:皿"]],
    ]), {(4, 0): "蓋をする"})


def crowded_thirteen_pieces_recipe():
    """Two burners (pan, lid, pot), a microwave with its heat-proof dish, a ladle, tongs, a rubber spatula, a whisk,
    a turner, a bowl, a plate and ten ingredients: more than the table holds (also used by test_kitchen_layout13)."""
    from test_objects import _with_verbs

    names = [f"材料{k}" for k in range(10)]
    return _with_verbs(analysis("crowded13", names, [
        [["add", f"F:{name}", "U:ボウル"] for name in names[:3]] + [["mix", "T:泡立て器"]],
        [["add", f"F:{name}", "E:鍋"] for name in names[3:6]] + [["simmer", "C:low"], ["mix", "T:お玉"]],
        [["add", f"F:{name}", "E:フライパン"] for name in names[6:9]]
        + [["stir_fry", "C:medium", "T:フライ返し"], ["mix", "T:ゴムベラ"], ["mix", "T:菜箸"]],
        [["cover", "E:フライパン"], ["bake", "C:low", "S:2分"]],
        [["add", f"F:{names[9]}", "U:耐熱容器"], ["microwave", "E:電子レンジ", "S:3分"]],
        [["transfer", "U:皿"]],
    ]), {(3, 0): "蓋をする"})


def test_a_kitchen_of_thirteen_pieces_leaves_out_more_than_three_rather_than_failing():
    """Two burners (pan, lid, pot), a microwave with its heat-proof dish, a ladle, tongs, a rubber spatula, a
    whisk, a turner, a bowl, a plate and ten ingredients: leaving out three pieces is not enough, and the recipe
    must still get a kitchen (E515 for the whole recipe loses every task), each piece left out with its reason."""
    recipe = crowded_thirteen_pieces_recipe()
    kitchen = compose_kitchen(recipe, validate=False)
    left = [name for name, _ in kitchen.left_out]
    assert len(left) > 3, "this kitchen fits with three left out: the test no longer needs more"
    assert not set(left) & {"burner_1", "burner_2", "frying_pan", "pot"}
    assert all("no room on the table" in why for _, why in kitchen.left_out)
    assert not set(left) & {o.name for o in kitchen.layout.objects}


def test_a_kitchen_with_no_room_for_every_piece_leaves_out_the_cheapest_and_says_why():
    from kitchen_planner.planning.kitchen import needed_pieces, ingredient_groups, roomier

    recipe = crowded_recipe()
    groups = ingredient_groups(recipe)
    pieces = needed_pieces(recipe, groups)
    assert {"pan_lid", "plate", "whisk", "turner", "mixing_bowl"} <= {p.name for p in pieces}
    # what is left out costs the fewest tasks: the lid's cover task here, not the plate's transfer
    smaller, first, why = roomier(recipe, pieces, groups)
    assert first == "pan_lid" and "1 task" in why and "no room on the table" in why
    assert "pan_lid" not in {p.name for p in smaller}


def test_a_crowded_kitchen_merges_containers_when_that_keeps_more_tasks_than_leaving_a_piece_out():
    """The nine ingredient containers do not fit beside every piece: leaving the pan's lid out loses its cover
    task, putting the ingredients first used in one step into one container loses none, so the kitchen merges
    (before session 8 it left the lid out first, whatever that cost: webstyle3 dev d04's beef stew 38 -> 32)."""
    from kitchen_planner.planning.kitchen import ingredient_groups_by_step

    recipe = crowded_recipe()
    kitchen = compose_kitchen(recipe, validate=False)
    assert kitchen.left_out == ()
    assert kitchen.ingredient_groups == ingredient_groups_by_step(recipe, ingredient_groups(recipe))
    assert all(s == "planned" for *_, s in statuses(kitchen.layout, recipe))


def test_smaller_kitchens_come_best_first_by_the_tasks_they_keep():
    """The kitchens compose_kitchen tries, in order: the whole one, then by executable tasks kept (most first),
    from either ingredient grouping, each with its pieces left out and why."""
    from kitchen_planner.planning.kitchen import _executable_tasks, _smaller_kitchens, ingredient_groups

    recipe = crowded_recipe()
    tried = []
    for groups, pieces, left_out in _smaller_kitchens(recipe):
        tried.append((len(_executable_tasks(recipe, pieces, groups)), groups, [n for n, _ in left_out]))
        if len(tried) == 5:
            break
    assert tried[0][1] == ingredient_groups(recipe) and tried[0][2] == []  # the whole kitchen first
    kept = [k for k, *_ in tried[1:]]
    assert kept == sorted(kept, reverse=True)  # then best first
    assert tried[1][2] == [] and len(tried[1][1]) < len(tried[0][1])  # merged, nothing left out: every task kept
    assert tried[1][0] == tried[0][0] > tried[2][0]  # the next one loses a task (a piece left out)
    assert any(groups == tried[0][1] and left for _, groups, left in tried[2:])  # leaving out is still tried


def test_a_piece_whose_tasks_another_piece_does_goes_first_and_its_tasks_still_run():
    """菜箸 (tongs) stirring a pan: without room for them the turner stirs, and the procedure says so."""
    from kitchen_planner.planning.kitchen import ingredient_groups, needed_pieces, roomier

    recipe = analysis("r", ["豚肉", "キャベツ"], [
        [["add", "F:豚肉", "E:フライパン"], ["stir_fry", "C:medium", "T:菜箸"]],
        [["add", "F:キャベツ"], ["flip"], ["transfer", "U:皿"]],
    ])
    groups = ingredient_groups(recipe)
    pieces = needed_pieces(recipe, groups)
    assert {"tongs", "turner"} <= {p.name for p in pieces}
    smaller, name, why = roomier(recipe, pieces, groups)
    assert name == "tongs" and "the rest of the kitchen does its tasks" in why
    database = ObjectDatabase.from_layout(__import__("kitchen_planner.planning.kitchen", fromlist=["x"])
                                          ._virtual_layout(smaller, groups), recipe)
    stir = build_procedure(recipe, database).resolved[1]
    assert stir.executable and stir.tool == "turner" and any("in place of 菜箸" in f for f in stir.filled)


def test_small_groups_go_into_prep_cups_on_trays_and_large_ones_keep_a_bowl():
    from kitchen_planner.planning.kitchen import CUP_MAX_INGREDIENTS, _container_units
    from kitchen_planner.planning.layout import TRAY_SLOTS

    groups = (("a",), tuple("bcdefg"), ("h",), ("i", "j"), ("k",), ("l",), ("m",))
    free = _container_units(groups, trays=False)
    assert [(t, [c.model for c in cups]) for t, cups in free] == [(None, ["small_bowl"])] * len(groups)
    units = _container_units(groups, trays=True)
    trays = [(t.name, [c.name for c in cups]) for t, cups in units if t is not None]
    small = [k for k, g in enumerate(groups, start=1) if len(g) <= CUP_MAX_INGREDIENTS]
    names = [f"ingredient_{k}" for k in small]
    slots = len(TRAY_SLOTS)
    assert trays == [(f"tray_{n + 1}", names[n * slots:(n + 1) * slots]) for n in range(-(-len(names) // slots))]
    assert [(t, [(c.name, c.model) for c in cups]) for t, cups in units if t is None] == \
           [(None, [("ingredient_2", "small_bowl")])]
    assert all(c.model == "prep_cup" for t, cups in units if t is not None for c in cups)


def test_a_kitchen_with_few_containers_has_no_trays():
    kitchen = compose_kitchen(pancake_analysis(), validate=False)
    assert not [o for o in kitchen.layout.objects if o.role == "tray" or o.model_name == "prep_cup"]


def _twenty():
    from kitchen_planner.analysis.pipeline import analyze_file

    return analyze_file(TWENTY)


@pytest.fixture(scope="module")
def twenty_kitchen():
    recipe = _twenty()
    return recipe, compose_kitchen(recipe)  # validate_layout: IK and collision for every object


@pytest.mark.slow
def test_a_twenty_ingredient_recipe_places_every_piece_and_every_ingredient(twenty_kitchen):
    """Every piece and ingredient on the table, checked by IK and collision.  Since session 7 the one-pot recipe
    also needs the ladle (served out of the pot): its prep cups on trays no longer fit in PLACEMENT_TRIES greedy
    placements and the kitchen stands its fifteen containers as small bowls; any cups stand in tray slots (trays
    on a crowded table: tests/test_appliances.py)."""
    from kitchen_planner.planning.layout import FOOTPRINTS, TRAY_SLOTS, slot_pose
    from kitchen_planner.planning.objects import kitchen_ingredients

    recipe, kitchen = twenty_kitchen
    assert len(recipe.recipe.ingredients) == 20 and kitchen.left_out == ()
    layout = kitchen.layout
    placed = {o.name for o in layout.objects}
    assert set(kitchen.pieces) <= placed and {"pot", "pot_lid", "plate"} <= set(kitchen.pieces)
    containers = [o for o in layout.objects if o.role == "ingredient_bowl"]
    assert len(containers) == len(kitchen.ingredient_groups)
    assert sorted(f for o in containers for f in o.contents) == sorted(kitchen_ingredients(recipe))
    trays = [o for o in layout.objects if o.role == "tray"]
    cups = [o for o in containers if o.model_name == "prep_cup"]
    assert len(cups) + len([o for o in containers if o.model_name == "small_bowl"]) == len(containers)
    assert not cups or trays
    slots = {slot_pose(t.pose, k)[:2]: t.name for t in trays for k in range(len(TRAY_SLOTS))}
    for cup in cups:  # each cup stands in a slot of a tray, on its top
        assert any(abs(cup.pose[0] - x) < 5e-4 and abs(cup.pose[1] - y) < 5e-4 for x, y in slots), cup.name  # mm: 4 decimals
        assert cup.pose[2] > 0.0
    assert all(o.model_name in FOOTPRINTS for o in layout.objects if o.role not in ("robot", "table"))
    assert layout_needs(recipe, layout) == ()  # every task the full virtual kitchen can do, this one does


@pytest.mark.slow
def test_the_twenty_ingredient_kitchen_round_trips_through_layout_and_procedure(twenty_kitchen, tmp_path):
    from kitchen_planner.cli.planning import layout_command, procedure_command

    recipe, kitchen = twenty_kitchen
    target = tmp_path / "kitchen.dmd.yaml"
    result = CliRunner().invoke(layout_command, [str(TWENTY), "-o", str(target)])
    assert result.exit_code == 0, result.output
    back = load_layout(target)
    assert [(o.name, o.model_name, o.contents) for o in back.objects] == \
           [(o.name, o.model_name, o.contents) for o in kitchen.layout.objects]
    for mine, theirs in zip(kitchen.layout.objects, back.objects):
        assert theirs.pose == pytest.approx(mine.pose, abs=1e-4)
    given = CliRunner().invoke(procedure_command, [str(TWENTY), "--layout", str(target), "--format", "json"])
    composed = CliRunner().invoke(procedure_command, [str(TWENTY), "--format", "json"])
    assert given.exit_code == 0 and composed.exit_code == 0, given.output + composed.output
    assert json.loads(given.output)["tasks"] == json.loads(composed.output)["tasks"]
    assert json.loads(given.output)["summary"]["planned"] > 10


def two_burner_twenty_ingredient_recipe():
    """Twenty ingredients, each moved on its own: four whisked in a bowl, eight simmered in the covered pot, eight
    stir-fried in the frying pan, then served: two burners, both cookware, a lid, a whisk, a turner and a plate."""
    from test_objects import _with_verbs

    names = [f"材料{k}" for k in range(20)]
    return _with_verbs(analysis("two burners, twenty ingredients", names, [
        [["add", f"F:{n}", "U:ボウル"] for n in names[:4]] + [["whisk", "T:泡立て器"]],
        [["add", f"F:{n}", "E:鍋"] for n in names[4:12]] + [["simmer", "C:low"]],
        [["add", f"F:{n}", "E:フライパン"] for n in names[12:]] + [["stir_fry", "C:medium", "T:フライ返し"]],
        [["cover", "E:鍋"], ["simmer", "C:low", "S:10分"]],
        [["transfer", "U:皿"]],
    ]), {(4, 0): "蓋をする"})


@pytest.mark.slow
def test_a_two_burner_twenty_ingredient_kitchen_fits_with_its_plate():
    """Every piece the heavy recipe needs stands on the table, the plate among them, every ingredient in a
    container, and the arrangement passes the reach and collision check (compose_kitchen validates it)."""
    from kitchen_planner.planning.objects import kitchen_ingredients

    recipe = two_burner_twenty_ingredient_recipe()
    kitchen = compose_kitchen(recipe)
    placed = {o.name for o in kitchen.layout.objects}
    assert kitchen.left_out == ()
    assert {"burner_1", "burner_2", "frying_pan", "pot", "pot_lid", "plate", "whisk", "turner"} <= placed
    assert set(kitchen.pieces) <= placed
    containers = [o for o in kitchen.layout.objects if o.role == "ingredient_bowl"]
    assert sorted(f for o in containers for f in o.contents) == sorted(kitchen_ingredients(recipe))
    assert layout_needs(recipe, kitchen.layout) == ()
