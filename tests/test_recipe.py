"""Reading recipes: the recipe data format, schema.org JSON-LD and HTML, encodings, quantities, bad input."""

from __future__ import annotations

import json

import pytest

from kitchen_planner.errors import RecipeError
from kitchen_planner.analysis.reader import parse_quantity, parse_recipe_text, read_recipe

PANCAKE = """ホットケーキ
ホットケーキミックスで作る基本のホットケーキ。

[ingredients]
ホットケーキミックス 100g
水 100cc

[steps]
① HMと水をボールに入れ、泡立て器でよくかき混ぜる
② 熱したホットプレートの上に、お玉で生地を流します
"""

# Every quantity form listed in spec/recipe-format.md: (text, value, upper, unit, vague)
QUANTITIES = [
    ("100g", 100, None, "g", None),
    ("500cc", 500, None, "cc", None),
    ("1/2袋", 0.5, None, "袋", None),
    ("1/3片", 1 / 3, None, "片", None),
    ("大さじ1", 1, None, "大さじ", None),
    ("小さじ1/2", 0.5, None, "小さじ", None),
    ("大1", 1, None, "大さじ", None),
    ("小さじ2/3", 2 / 3, None, "小さじ", None),
    ("大匙4", 4, None, "大さじ", None),
    ("1カップ", 1, None, "カップ", None),
    ("2〜3個", 2, 3, "個", None),
    ("400~500g", 400, 500, "g", None),
    ("大さじ1~", 1, None, "大さじ", None),
    ("1個（大）", 1, None, "個", None),
    ("少々", None, None, None, "少々"),
    ("適量", None, None, None, "適量"),
    ("適宜", None, None, None, "適宜"),
    ("ひとつまみ", None, None, None, "ひとつまみ"),
    ("お好みで", None, None, None, "お好みで"),
    ("１００ｇ", 100, None, "g", None),
    ("カップ1/2", 0.5, None, "カップ", None),
    ("1と1/2カップ", 1.5, None, "カップ", None),
]


@pytest.mark.parametrize("text, value, upper, unit, vague", QUANTITIES, ids=[q[0] for q in QUANTITIES])
def test_every_listed_quantity_parses(text, value, upper, unit, vague):
    quantity = parse_quantity(text)
    assert quantity.unit == unit and quantity.vague == vague
    if value is None:
        assert quantity.value is None
    else:
        assert quantity.value == pytest.approx(value)
    assert quantity.upper == (pytest.approx(upper) if upper is not None else None)


def test_recipe_data_format_sections_groups_and_numbers():
    text = """鶏の照り焼き
甘辛い定番。
二行目の説明。

［材料］
鶏もも肉\u30001枚
卵(60g 程度) 2個
塩こしょう
【A】
酒 大さじ1
しょうゆ\t大さじ1.5

【☆調味料】
砂糖 小さじ1

★オレンジマーマレード 80g
A みりん 大さじ1

[作り方]
(1) 鶏肉を切る
2) Aを混ぜる
３．☆を加える
"""
    recipe = parse_recipe_text(text, "teriyaki.txt")
    assert recipe.name == "鶏の照り焼き"
    assert recipe.description == "甘辛い定番。\n二行目の説明。"
    names = [i.name for i in recipe.ingredients]
    assert names == ["鶏もも肉", "卵(60g 程度)", "塩こしょう", "酒", "しょうゆ", "砂糖", "オレンジマーマレード", "みりん"]
    by_name = {i.name: i for i in recipe.ingredients}
    assert by_name["塩こしょう"].quantity is None
    assert by_name["卵(60g 程度)"].quantity.value == 2
    assert by_name["酒"].groups == ("A",) and by_name["しょうゆ"].groups == ("A",)
    assert set(by_name["砂糖"].groups) == {"☆", "調味料"}
    assert by_name["オレンジマーマレード"].groups == ("★",)  # blank line ended the ☆ group; its own mark
    assert by_name["みりん"].groups == ("A",)
    assert [s.n for s in recipe.steps] == [1, 2, 3]
    assert recipe.steps[2].text == "☆を加える"
    assert by_name["鶏もも肉"].line == 6


def test_unnumbered_steps_and_blank_line_blocks():
    text = "汁\n[steps]\n湯を沸かす\n\n味噌を溶く\nよく混ぜる\n"
    recipe = parse_recipe_text(text, "x.txt")
    assert [(s.n, s.text) for s in recipe.steps] == [(1, "湯を沸かす"), (2, "味噌を溶く\nよく混ぜる")]
    lines = parse_recipe_text("汁\n[steps]\n湯を沸かす\n味噌を溶く\n", "y.txt")
    assert [s.text for s in lines.steps] == ["湯を沸かす", "味噌を溶く"]


@pytest.mark.parametrize("encoding", ["utf-8", "utf-8-sig", "cp932", "euc_jp"])
def test_japanese_encodings_are_read(tmp_path, encoding):
    path = tmp_path / f"pancake-{encoding}.txt"
    text = PANCAKE if encoding != "euc_jp" else PANCAKE.replace("①", "1.").replace("②", "2.")  # EUC-JP has no ①
    path.write_bytes(text.encode(encoding))
    recipe = read_recipe(path)
    assert recipe.name == "ホットケーキ"
    assert recipe.ingredients[0].name == "ホットケーキミックス"
    assert recipe.steps[1].text.startswith("熱したホットプレート")


def test_json_ld_with_howto_sections_and_graph(tmp_path):
    document = {"@context": "https://schema.org", "@graph": [
        {"@type": "WebPage", "name": "page"},
        {"@type": ["Recipe"], "name": "ホットケーキ", "description": "基本",
         "recipeIngredient": ["ホットケーキミックス 100g", "水 100cc", "★砂糖 大さじ1"],
         "recipeInstructions": [
             {"@type": "HowToSection", "name": "生地", "itemListElement": [
                 {"@type": "HowToStep", "text": "HMと水をボールに入れ、泡立て器でよくかき混ぜる"}]},
             {"@type": "HowToStep", "text": "熱したホットプレートに生地を流します"},
             "3分焼きます"]}]}
    path = tmp_path / "pancake.json"
    path.write_text(json.dumps(document, ensure_ascii=False), encoding="utf-8")
    recipe = read_recipe(path)
    assert recipe.name == "ホットケーキ"
    assert [i.name for i in recipe.ingredients] == ["ホットケーキミックス", "水", "砂糖"]
    assert recipe.ingredients[2].groups == ("★",)
    assert [s.text for s in recipe.steps] == ["HMと水をボールに入れ、泡立て器でよくかき混ぜる",
                                              "熱したホットプレートに生地を流します", "3分焼きます"]


def test_html_page_with_ld_json(tmp_path):
    page = """<!doctype html><html><head><title>x</title>
<script type="application/ld+json">{"@type": "BreadcrumbList"}</script>
<script type="application/ld+json">
{"@context": "https://schema.org", "@type": "Recipe", "name": "味噌汁",
 "recipeIngredient": ["味噌 大さじ2", "水 400ml"],
 "recipeInstructions": "鍋に水を入れて沸かす。<br>味噌を溶く。"}
</script></head><body>ignored</body></html>"""
    path = tmp_path / "miso.html"
    path.write_text(page, encoding="utf-8")
    recipe = read_recipe(path)
    assert recipe.name == "味噌汁"
    assert recipe.ingredients[1].quantity.unit == "ml"
    assert [s.text for s in recipe.steps] == ["鍋に水を入れて沸かす。", "味噌を溶く。"]


BAD_INPUTS = {
    "empty": (b"", "E101"),
    "only-whitespace": (b"  \n\n", "E101"),
    "no-steps": ("ホットケーキ\n[ingredients]\n水 100cc\n".encode(), "E105"),
    "binary": (bytes(range(256)) * 4, "E102"),
    "utf16-cut-short": (PANCAKE.encode("utf-16")[:-1], "E104"),  # UTF-16 is read (test_reader13); half a character is not
    "unknown-encoding": ("café crème brûlée\n[steps]\nmélanger à la cuillère\n".encode("latin-1") + b"\xff\xfe\x80",
                         "E104"),
    "empty-steps": ("汁\n[steps]\n\n".encode(), "E106"),
    "bad-json-ld": (b'{"@type": "Recipe", "name": ', "E107"),
    "json-without-recipe": (b'{"@type": "Person", "name": "x"}', "E107"),
}


@pytest.mark.parametrize("name", sorted(BAD_INPUTS))
def test_bad_input_is_a_coded_error_naming_the_file(tmp_path, name):
    data, code = BAD_INPUTS[name]
    path = tmp_path / f"{name}.txt"
    path.write_bytes(data)
    with pytest.raises(RecipeError) as raised:
        read_recipe(path)
    assert raised.value.code == code
    assert str(path) in str(raised.value)
    assert str(raised.value).startswith(f"[{code}]")


def test_a_50_megabyte_file_is_refused_without_reading_it_whole(tmp_path):
    path = tmp_path / "huge.txt"
    with path.open("wb") as handle:
        handle.write(PANCAKE.encode())
        handle.seek(50 * 1024 * 1024)
        handle.write(b"\n")
    with pytest.raises(RecipeError) as raised:
        read_recipe(path)
    assert raised.value.code == "E103" and "52.4 MB" in str(raised.value)


def test_missing_file():
    with pytest.raises(RecipeError) as raised:
        read_recipe("/nonexistent/recipe.txt")
    assert raised.value.code == "E108"


def test_duplicate_section_names_its_line():
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text("x\n[steps]\n1. 焼く\n[steps]\n2. 返す\n", "dup.txt")
    assert raised.value.line == 4 and raised.value.code == "E105"


def test_circled_step_numbers_need_no_space():
    recipe = parse_recipe_text("丼\n[steps]\n①鶏肉は切る\n③⑤を盛る\n", "circled.txt")
    assert [(s.n, s.text) for s in recipe.steps] == [(1, "鶏肉は切る"), (3, "⑤を盛る")]


# ---------------------------------------------------------------------------
# Ingredient lists as sites write them (issue 8, item 5): one row per form, positive and negative.
# Each row: (ingredient section, [(name, quantity text or None, groups), ...]).

INGREDIENT_FORMS = {
    "tree-drawn header": (
        "豚肉 200g\n合わせ調味料\n├しょうゆ 大さじ2\n├酒 大さじ1\n└砂糖 小さじ1\n卵 1個",
        [("豚肉", "200g", ()), ("しょうゆ", "大さじ2", ("合わせ調味料",)), ("酒", "大さじ1", ("合わせ調味料",)),
         ("砂糖", "小さじ1", ("合わせ調味料",)), ("卵", "1個", ())]),
    "indented header": (
        "鶏肉 1枚\nソース\n  ケチャップ 大さじ2\n\u3000ウスターソース 大さじ1\nキャベツ 2枚",
        [("鶏肉", "1枚", ()), ("ケチャップ", "大さじ2", ("ソース",)), ("ウスターソース", "大さじ1", ("ソース",)),
         ("キャベツ", "2枚", ())]),
    "bare line with no members is an ingredient": (
        "塩こしょう\n鶏肉 1枚",
        [("塩こしょう", None, ()), ("鶏肉", "1枚", ())]),
    "every line indented is no header": (
        "  鶏肉 1枚\n  塩 少々",
        [("鶏肉", "1枚", ()), ("塩", "少々", ())]),
    "letter and name in brackets": (
        "【B 甘酢だれ】\n酢 大さじ2\n砂糖 大さじ1",
        [("酢", "大さじ2", ("B", "甘酢だれ")), ("砂糖", "大さじ1", ("B", "甘酢だれ"))]),
    "a note in the header is no name": (
        "【B（※先に混ぜる）】\n片栗粉 小さじ1\n水 小さじ2",
        [("片栗粉", "小さじ1", ("B",)), ("水", "小さじ2", ("B",))]),
    "letter in parentheses as a header": (
        "(b)\nごま油 少々",
        [("ごま油", "少々", ("b",))]),
    "letter in parentheses on the line": (
        "(a)しょうゆ 大さじ1\n（ａ）みりん 大さじ1\n水 100ml",
        [("しょうゆ", "大さじ1", ("A",)), ("みりん", "大さじ1", ("A",)), ("水", "100ml", ())]),
    "header drawn with long dashes": (
        "―たれ―\n味噌 大さじ1\n砂糖 大さじ1\n\n豆腐 1丁",
        [("味噌", "大さじ1", ("たれ",)), ("砂糖", "大さじ1", ("たれ",)), ("豆腐", "1丁", ())]),
    "header drawn with hyphens": (
        "--- ソース ---\nバター 10g",
        [("バター", "10g", ("ソース",))]),
    "header drawn with equals signs": (
        "＝合わせ調味料＝\n酒 大さじ1",
        [("酒", "大さじ1", ("合わせ調味料",))]),
    "header in double angle brackets": (
        "《たれ》\nみりん 大さじ1",
        [("みりん", "大さじ1", ("たれ",))]),
    "header ending in a colon": (
        "トッピング：\n青ねぎ 適量",
        [("青ねぎ", "適量", ("トッピング",))]),
    "long vowel mark at the end of a name is kept": (
        "ーバターー\nバター 10g",
        [("バター", "10g", ("バター",))]),
    "a symbol on some lines is a group": (
        "鶏肉 1枚\n♦しょうゆ 大さじ1\n♦みりん 大さじ1",
        [("鶏肉", "1枚", ()), ("しょうゆ", "大さじ1", ("♦",)), ("みりん", "大さじ1", ("♦",))]),
    "a symbol on every line is a bullet": (
        "▼鶏肉 1枚\n▼しょうゆ 大さじ1",
        [("鶏肉", "1枚", ()), ("しょうゆ", "大さじ1", ())]),
    "a middle dot bullet is no group": (
        "・鶏肉 1枚\n・塩 少々",
        [("鶏肉", "1枚", ()), ("塩", "少々", ())]),
    "two items, one amount each": (
        "塩、こしょう 各少々",
        [("塩", "少々", ()), ("こしょう", "少々", ())]),
    "two items joined by a middle dot with 各": (
        "しょうゆ・みりん 各大さじ1",
        [("しょうゆ", "大さじ1", ()), ("みりん", "大さじ1", ())]),
    "a middle dot inside a name without 各 is one item": (
        "ミックス・ベジタブル 50g",
        [("ミックス・ベジタブル", "50g", ())]),
    "a comma list without 各 still gives each item": (
        "塩、黒こしょう 少々",
        [("塩", "少々", ()), ("黒こしょう", "少々", ())]),
    "a comma inside brackets is not a list": (
        "ミックスナッツ（くるみ、アーモンド） 30g",
        [("ミックスナッツ（くるみ、アーモンド）", "30g", ())]),
    "ellipsis separator": (
        "玉ねぎ…1/2個\nにんじん……1本",
        [("玉ねぎ", "1/2個", ()), ("にんじん", "1本", ())]),
    "dotted leaders": (
        "じゃがいも・・・2個\n砂糖...大さじ1\n牛乳 ‥‥ 200ml",
        [("じゃがいも", "2個", ()), ("砂糖", "大さじ1", ()), ("牛乳", "200ml", ())]),
    "colon separator": (
        "キャベツ：1/4個\n水: 200ml",
        [("キャベツ", "1/4個", ()), ("水", "200ml", ())]),
    "quantity in brackets": (
        "豚肉（200g）\n卵【2個】\n玉ねぎ(1/2個)\n塩（少々）",
        [("豚肉", "200g", ()), ("卵", "2個", ()), ("玉ねぎ", "1/2個", ()), ("塩", "少々", ())]),
    "a note in brackets is not a quantity": (
        "鶏もも肉（皮なし）\n卵(60g 程度) 2個",
        [("鶏もも肉（皮なし）", None, ()), ("卵(60g 程度)", "2個", ())]),
    "a bare header ends the bracket group before it": (
        "(A)\n\u3000水 150ml\n\u3000しょうゆ 大さじ1\n水溶き片栗粉\n\u3000片栗粉 小さじ2\n\u3000水 大さじ1",
        [("水", "150ml", ("A",)), ("しょうゆ", "大さじ1", ("A",)), ("片栗粉", "小さじ2", ("水溶き片栗粉",)),
         ("水", "大さじ1", ("水溶き片栗粉",))]),
    "a tree-drawn header ends the bracket group before it": (
        "【下味】\n酒……小さじ1\n合わせ調味料\n├砂糖　小さじ1/2\n└水　大さじ1",
        [("酒", "小さじ1", ("下味",)), ("砂糖", "小さじ1/2", ("合わせ調味料",)), ("水", "大さじ1", ("合わせ調味料",))]),
    "a bracket header ends the group before it without a blank line": (
        "【A】\n酒 大さじ1\n【B】\n酢 大さじ2",
        [("酒", "大さじ1", ("A",)), ("酢", "大さじ2", ("B",))]),
    "a servings line is no group": (
        "（2人分）\n鶏肉 1枚\n【4〜5人前】\n塩 少々\n(作りやすい分量)\n砂糖 10g",
        [("鶏肉", "1枚", ()), ("塩", "少々", ()), ("砂糖", "10g", ())]),
    "a group named like a count is still a group": (
        "【1人分のたれ】\nしょうゆ 大さじ1",
        [("しょうゆ", "大さじ1", ("1人分のたれ",))]),
    "a mark in brackets on the item line": (
        "【A】しょうゆ 大さじ1\n[B]酢 大さじ2\n【☆】ごま油 少々\n鶏肉 1枚",
        [("しょうゆ", "大さじ1", ("A",)), ("酢", "大さじ2", ("B",)), ("ごま油", "少々", ("☆",)), ("鶏肉", "1枚", ())]),
    "a letter with a colon or a dot": (
        "A:酒 大さじ1\nA．砂糖 小さじ1\n卵 1個",
        [("酒", "大さじ1", ("A",)), ("砂糖", "小さじ1", ("A",)), ("卵", "1個", ())]),
    "a note in brackets before a name is no group": (
        "（お好みで）青ねぎ 適量\n(1)しょうゆ 大さじ1",
        [("（お好みで）青ねぎ", "適量", ()), ("(1)しょうゆ", "大さじ1", ())]),
    "spec marks still work": (
        "☆酒 大さじ1\nA みりん 大さじ1",
        [("酒", "大さじ1", ("☆",)), ("みりん", "大さじ1", ("A",))]),
}


@pytest.mark.parametrize("form", sorted(INGREDIENT_FORMS))
def test_ingredient_list_forms(form):
    section, expected = INGREDIENT_FORMS[form]
    recipe = parse_recipe_text(f"テスト\n[材料]\n{section}\n[作り方]\n1. 焼く\n", "forms.txt")
    got = [(i.name, i.quantity.text if i.quantity else None, i.groups) for i in recipe.ingredients]
    assert got == expected


def test_json_ld_ingredients_read_the_same_forms():
    document = {"@type": "Recipe", "name": "x", "recipeInstructions": ["合わせ調味料で味をつける"],
                "recipeIngredient": ["豚肉（200g）", "合わせ調味料", "├しょうゆ…大さじ2", "└砂糖 大さじ1",
                                     "塩、こしょう 各少々"]}
    recipe = parse_recipe_text(json.dumps(document, ensure_ascii=False), "x.json")
    assert [(i.name, i.quantity.text, i.groups) for i in recipe.ingredients] == [
        ("豚肉", "200g", ()), ("しょうゆ", "大さじ2", ("合わせ調味料",)), ("砂糖", "大さじ1", ("合わせ調味料",)),
        ("塩", "少々", ()), ("こしょう", "少々", ())]


GROUP_NAMED_IN_A_STEP = {
    "tree-drawn header": ("合わせ調味料\n├しょうゆ 大さじ2\n└砂糖 大さじ1", "合わせ調味料を加えて炒める。",
                          {"しょうゆ", "砂糖"}),
    "bracket header by name": ("【B 甘酢だれ】\n酢 大さじ2\n砂糖 大さじ1", "甘酢だれを加える。", {"酢", "砂糖"}),
    "bracket header by letter": ("【B 甘酢だれ】\n酢 大さじ2\n砂糖 大さじ1", "Bを加える。", {"酢", "砂糖"}),
    "dash header": ("―たれ―\nしょうゆ…大さじ2\nみりん……大さじ1", "たれを回し入れる。", {"しょうゆ", "みりん"}),
}


@pytest.mark.parametrize("form", sorted(GROUP_NAMED_IN_A_STEP))
def test_a_group_answers_to_its_name_in_a_step(form):
    """「合わせ調味料で味をつける」 names every member of the group (extraction expands Ingredient.groups)."""
    from kitchen_planner.analysis.pipeline import analyze_text

    section, step, members = GROUP_NAMED_IN_A_STEP[form]
    analysis = analyze_text(f"テスト\n[材料]\n豚肉 200g\n{section}\n[作り方]\n1. {step}\n", "group.txt")
    named = {code.word for sentence in analysis.steps[0].sentences for code in sentence.flat}
    assert members <= named, named
    assert "豚肉" not in named  # only the group's members


def test_a_group_name_not_in_the_list_names_nothing():
    from kitchen_planner.analysis.pipeline import analyze_text

    analysis = analyze_text("テスト\n[材料]\n―たれ―\nしょうゆ 大さじ2\n[作り方]\n1. ソースを加える。\n", "none.txt")
    assert "しょうゆ" not in {code.word for sentence in analysis.steps[0].sentences for code in sentence.flat}
