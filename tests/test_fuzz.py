"""Property tests (hypothesis): hostile input to the readers, the analysis, the gold loader and the layout
loader gives a value or a coded KitchenPlannerError, never another exception.

Fixed seed, no example database and a small budget keep the file under a minute and the same on every run;
``tools/fuzz.py`` runs the same targets for longer with mutation of real files.  Inputs that once broke a
reader are pinned with ``@example`` (and, from the issue's reproducers, in tests/test_reliability.py).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, example, given, seed, settings
from hypothesis import strategies as st

from kitchen_planner.analysis.reader import (MAX_STEP_CHARS, parse_html, parse_json_ld, parse_quantity,
                                             parse_recipe_text)
from kitchen_planner.errors import KitchenPlannerError
from kitchen_planner.evaluation.gold import parse_gold, parse_gold_text
from kitchen_planner.planning.layout import parse_layout

ROOT = Path(__file__).resolve().parent.parent
SEED = 20261217
FAST = settings(max_examples=150, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
SLOW = settings(max_examples=40, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])

# Pieces recipes are written with: sections, step numbers, group marks and headers, units, separators.
TOKENS = ["[材料]", "[作り方]", "[ingredients]", "[steps]", "\n", "\n\n", "1. ", "2) ", "（3）", "①", "⑳", "１．",
          "【A】", "【B 甘酢だれ】", "【C（※先に混ぜる）】", "(b)", "＜たれ＞", "―たれ―", "--- ソース ---", "合わせ調味料",
          "├", "└", "  ", "\u3000", "\t", "☆", "★", "※", "♦", "▼", "・", "…", "……", "・・・", "：", ":", "、", "各",
          "大さじ", "小さじ", "カップ", "1/2", "0/0", "1と1/2", "2〜3", "〜", "~", "g", "ml", "個", "少々", "適量",
          "半分", "180度", "3分", "30秒", "1時間", "中火", "鍋", "フライパン", "ボウル", "豚肉", "玉ねぎ", "塩", "こしょう",
          "しょうゆ", "を", "に", "で", "と", "炒める", "加える", "混ぜる", "切る", "焼く", "煮る", "。", "、", "(", ")",
          "（", "）", "「", "」", "『", "』", "[", "]", "{", "}", "<", ">", "999999999", "０", "\u0301", "\ufeff", "\r",
          "\x00", "\x1b", "\ud800", "\U0001f600", "@1", "1を", "2と3を"]
PIECES = st.one_of(st.sampled_from(TOKENS), st.text(max_size=4))
RECIPE_TEXT = st.lists(PIECES, max_size=60).map("".join)


def _only_coded_errors(function, *arguments):
    """Call; a KitchenPlannerError is an answer, anything else fails the test (raised as it is)."""
    try:
        return function(*arguments)
    except KitchenPlannerError as error:
        assert str(error).startswith("[E") and "\n" not in str(error)
        return None


# --------------------------------------------------------------------------
# Readers


@seed(SEED)
@FAST
@given(st.builds(lambda head, body: f"テスト\n{head}\n[作り方]\n{body}", RECIPE_TEXT, RECIPE_TEXT))
@example("x\n[材料]\n合わせ調味料\n├\n└\n[作り方]\n1. 焼く")
@example("x\n[材料]\n―――\nー\n・・・\n[作り方]\n1. 焼く")
def test_recipe_data_reader(text):
    recipe = _only_coded_errors(parse_recipe_text, text, "fuzz.txt")
    if recipe is None:
        return
    assert recipe.steps and all(len(step.text) <= MAX_STEP_CHARS for step in recipe.steps)
    for ingredient in recipe.ingredients:
        assert ingredient.name
        if ingredient.quantity is not None and ingredient.quantity.value is not None:
            assert math.isfinite(ingredient.quantity.value)


@seed(SEED)
@FAST
@given(RECIPE_TEXT)
@example("1/0個")
@example("大さじ0/0")
@example("9" * 400 + "g")
def test_quantities(text):
    quantity = parse_quantity(text)
    assert quantity.text == text
    for value in (quantity.value, quantity.upper):
        assert value is None or not math.isnan(value)


JSON_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | RECIPE_TEXT,
    lambda children: st.lists(children, max_size=4) | st.dictionaries(
        st.sampled_from(["@type", "@graph", "text", "name", "itemListElement", "recipeIngredient",
                         "recipeInstructions", "mainEntity", "x"]), children, max_size=4),
    max_leaves=20)


@seed(SEED)
@FAST
@given(st.fixed_dictionaries({"@type": st.sampled_from(["Recipe", ["Recipe"], "HowToStep", 5, None]),
                              "recipeIngredient": JSON_VALUES, "recipeInstructions": JSON_VALUES,
                              "name": JSON_VALUES}), st.booleans())
@example({"@type": "Recipe", "recipeIngredient": 5, "recipeInstructions": ["焼く"], "name": "x"}, False)
def test_json_ld_reader(document, as_html):
    text = json.dumps(document, ensure_ascii=False)
    if as_html:
        page = f'<html><script type="application/ld+json">{text}</script></html>'
        recipe = _only_coded_errors(parse_html, page, "fuzz.html")
    else:
        recipe = _only_coded_errors(parse_json_ld, text, "fuzz.json")
    if recipe is not None:
        json.dumps([recipe.name, [step.text for step in recipe.steps]], ensure_ascii=False).encode("utf-8")


@seed(SEED)
@FAST
@given(st.lists(st.sampled_from(['{', '}', '[', ']', '"', ':', ',', '"@type"', '"Recipe"', '1', '-',
                                 '"recipeInstructions"', '"\\ud800"', '\\', 'e9999', 'NaN', 'Infinity',
                                 '<script type="application/ld+json">', '</script>', '<!--', '<br>', '&#0;',
                                 '&#xd800;']), max_size=40).map("".join))
def test_json_and_html_text(text):
    _only_coded_errors(parse_recipe_text, text, "fuzz.json")
    _only_coded_errors(parse_html, "<html>" + text, "fuzz.html")


# --------------------------------------------------------------------------
# The analysis


@pytest.fixture(scope="module")
def vocabulary():
    from kitchen_planner.analysis.pipeline import load_default_vocabulary

    return load_default_vocabulary()


@seed(SEED)
@SLOW
@given(st.builds(lambda ingredients, steps: f"テスト\n[材料]\n{ingredients}\n[作り方]\n{steps}", RECIPE_TEXT,
                 RECIPE_TEXT))
def test_analysis(vocabulary, text):
    from kitchen_planner.analysis.document import analysis_json_text, motion_code_tree
    from kitchen_planner.analysis.pipeline import analyze_recipe

    recipe = _only_coded_errors(parse_recipe_text, text, "fuzz.txt")
    if recipe is None:
        return
    analysis = _only_coded_errors(analyze_recipe, recipe, vocabulary)
    if analysis is not None:
        json.loads(analysis_json_text(analysis))
        motion_code_tree(analysis)


# --------------------------------------------------------------------------
# Gold files


GOLD_VALUES = st.recursive(st.none() | st.booleans() | st.integers() | st.text(max_size=8) |
                           st.sampled_from(["mix", "add", "A:水", "F:@1|卵", "C:high", "V:x", "not_procedure", ":"]),
                           lambda children: st.lists(children, max_size=4) | st.dictionaries(
                               st.sampled_from(["n", "tasks", "excluded", "dropped", "id", "recipe", "steps", "x"]),
                               children, max_size=4), max_leaves=16)


@seed(SEED)
@FAST
@given(st.fixed_dictionaries({"id": GOLD_VALUES, "steps": st.lists(GOLD_VALUES, max_size=4)}))
@example({"id": "x", "steps": [{"n": 1, "excluded": ["a"]}]})
@example({"id": "x", "steps": [{"n": 1, "dropped": [["a"]]}]})
@example({"id": "x", "steps": [{"n": 1, "tasks": [[["mix"], "A:水"]]}]})
def test_gold_values(data):
    _only_coded_errors(parse_gold, data, "fuzz.yaml")


@seed(SEED)
@FAST
@given(st.lists(st.sampled_from(["id: x\n", "steps:\n", "  - n: 1\n", "    tasks:\n", "      - [mix, 'A:水']\n",
                                 "    excluded: ", "[", "]", "{", "}", "&a ", "*a ", "!!python/object ", "- ", ": ",
                                 "2024-13-45", "9" * 50, "\t", "'", '"', "\n", "~", "? ", "|\n", "%YAML 1.1\n---\n"]),
                max_size=30).map("".join))
def test_gold_text(text):
    _only_coded_errors(parse_gold_text, text, "fuzz.yaml")


# --------------------------------------------------------------------------
# Layouts


DEFAULT_LAYOUT = (ROOT / "models" / "sdf" / "layouts" / "default.dmd.yaml").read_text(encoding="utf-8")


@seed(SEED)
@FAST
@given(st.data())
def test_layout_mutations(data):
    lines = DEFAULT_LAYOUT.splitlines(keepends=True)
    for _ in range(data.draw(st.integers(1, 4))):
        if not lines:
            break
        position = data.draw(st.integers(0, len(lines) - 1))
        action = data.draw(st.sampled_from(["delete", "duplicate", "replace", "insert"]))
        if action == "delete":
            del lines[position]
        elif action == "duplicate":
            lines.insert(position, lines[position])
        elif action == "replace":
            line = lines[position]
            column = data.draw(st.integers(0, max(0, len(line) - 1)))
            piece = data.draw(st.sampled_from(["", "[", "{", "&a", "*a", "9" * 45, "-", ": ", "nan", "1e999", "'"]))
            lines[position] = line[:column] + piece + line[column + 1:]
        else:
            lines.insert(position, data.draw(st.sampled_from(["- add_model: {}\n", "x: *missing\n", "  - [\n",
                                                              "directives: []\n", "- add_weld: 5\n"])))
    _only_coded_errors(parse_layout, "".join(lines), "fuzz.dmd.yaml")


@seed(SEED)
@FAST
@given(GOLD_VALUES)
def test_layout_of_any_yaml_value(value):
    _only_coded_errors(parse_layout, yaml.safe_dump({"directives": value}, allow_unicode=True), "fuzz.dmd.yaml")
