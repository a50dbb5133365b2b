"""Recipe pages as sites, CMSs and plugins publish them (session 14): a Recipe at any depth of a site's JSON (API
answers, lists of posts, ``__NEXT_DATA__``, a ``window.__INITIAL_STATE__`` blob), JSON-LD lists of lists, loose
JSON-LD (comments, a BOM, objects written one after another, a JSON string of JSON), recipeInstructions and
recipeIngredient shapes (value objects, superseded ``steps``, lists of lists, unit fields), print views with a
plugin's English headings, and what stays refused with the file and line.

The pages in tests/fixtures/pages14/ and what each should read as (expected.json) were written before the reader
was run on them (README there).  ``PYTHONPATH=. python3 tests/test_reader14.py`` prints how many are read, refused
and misread.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from fixture_pages import expectations, fixture_page_tests, print_counts

from kitchen_planner.analysis.reader import parse_recipe_text
from kitchen_planner.errors import RecipeError

PAGES = Path(__file__).parent / "fixtures" / "pages14"
EXPECTED = expectations(PAGES)


test_fixture_page_reads_as_expected, test_every_fixture_page_has_an_expectation = fixture_page_tests(PAGES)


if __name__ == "__main__":
    print_counts(PAGES, EXPECTED)


# ---------------------------------------------------------------------------
# Each rule on its own examples (written for these tests)

def _ld(document) -> str:
    return json.dumps(document, ensure_ascii=False)


def _recipe(**fields) -> dict:
    return {"@context": "https://schema.org", "@type": "Recipe", "name": fields.pop("name", "試作"),
            "recipeIngredient": fields.pop("recipeIngredient", ["塩 少々"]),
            "recipeInstructions": fields.pop("recipeInstructions", ["混ぜる。"]), **fields}


def _page(body: str, head: str = "") -> str:
    return f'<!DOCTYPE html><html lang="ja"><head><meta charset="utf-8">{head}</head><body>{body}</body></html>'


def _script(text: str, kind: str = "application/ld+json", attrs: str = "") -> str:
    return f'<script type="{kind}"{attrs}>{text}</script>'


def test_comments_outside_strings_are_blanked_and_slashes_inside_strings_kept():
    text = ('{"@type": "Recipe", // 型\n"name": "a//b /* c */", /* 材料 */ "recipeIngredient": ["塩 少々"],\n'
            '"recipeInstructions": ["混ぜる。"]}')
    assert parse_recipe_text(text, "c.json").name == "a//b /* c */"


def test_an_unclosed_block_comment_is_refused_with_its_line():
    text = '{"@type": "Recipe",\n"name": "試作", /* ここから\n"recipeInstructions": ["混ぜる。"]}'
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text(text, "open.json")
    assert raised.value.code == "E107" and raised.value.line == 2 and "open.json" in str(raised.value)


def test_objects_written_one_after_another_are_read_as_a_list_and_other_extra_text_is_refused():
    two = _ld({"@type": "WebSite", "name": "台所"}) + "\n" + _ld(_recipe(name="二つ目"))
    assert parse_recipe_text(_page(_script(two)), "two.html").name == "二つ目"
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text(_page(_script(_ld(_recipe()) + " おわり")), "extra.html")
    assert raised.value.code == "E107" and "Extra data" in str(raised.value)


def test_a_json_string_of_json_is_read_and_one_that_is_no_json_is_refused():
    inner = _ld(_recipe(name="二重"))
    assert parse_recipe_text(_page(_script(json.dumps(inner))), "s.html").name == "二重"
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text(_page(_script(json.dumps('{"@type": "Recipe", '))), "bad.html")
    assert raised.value.code == "E107" and "JSON string" in str(raised.value)


def test_a_byte_order_mark_at_the_start_of_a_block_is_no_fault():
    assert parse_recipe_text(_page(_script("\ufeff" + _ld(_recipe(name="印つき")))), "b.html").name == "印つき"


def test_a_recipe_where_json_ld_nests_it_is_preferred_to_one_deeper_under_other_keys():
    data = {"@graph": [{"@type": "WebPage", "related": {"@type": "Recipe", "name": "別"}}, _recipe(name="本命")]}
    assert parse_recipe_text(_ld(data), "g.json").name == "本命"
    deep = {"items": [{"x": {"y": [_recipe(name="深い")]}}]}
    assert parse_recipe_text(_ld(deep), "d.json").name == "深い"


def test_an_untyped_object_is_a_recipe_only_with_both_schema_properties_and_no_typed_recipe():
    untyped = {"recipeIngredient": ["塩 少々"], "recipeInstructions": ["混ぜる。"], "name": "型なし"}
    assert parse_recipe_text(_ld({"data": untyped}), "u.json").name == "型なし"
    assert parse_recipe_text(_ld({"a": untyped, "b": _recipe(name="型つき")}), "t.json").name == "型つき"
    with pytest.raises(RecipeError) as raised:  # ingredients alone are no recipe
        parse_recipe_text(_ld({"data": {"recipeIngredient": ["塩 少々"]}}), "i.json")
    assert raised.value.code == "E107"


def test_value_objects_are_their_values():
    recipe = parse_recipe_text(_ld(_recipe(name={"@value": "値", "@language": "ja"},
                                           recipeInstructions=[{"@type": "HowToStep", "text": {"@value": "焼く。"}}])))
    assert (recipe.name, [s.text for s in recipe.steps]) == ("値", ["焼く。"])


def test_a_data_script_is_read_and_a_script_of_code_is_passed_over():
    state = _ld({"props": {"pageProps": {"r": _recipe(name="次")}}})
    page = _page(_script("var x = 1; f(x);", "text/javascript") + _script(state, "application/json", ' id="__NEXT_DATA__"'))
    assert parse_recipe_text(page, "n.html").name == "次"
    blob = _page("<script>\nwindow['__STATE__'] = " + _ld({"r": _recipe(name="状態")}) + ";\n</script>")
    assert parse_recipe_text(blob, "w.html").name == "状態"
    code = _page("<script>window.__NUXT__=(function(a){return {r:a}})(1);</script>")
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text(code, "code.html")
    assert raised.value.code == "E107" and "JSON data scripts" in str(raised.value)


def test_structured_data_in_ld_json_beats_a_data_script():
    page = _page(_script(_ld(_recipe(name="LD"))) + _script(_ld({"r": _recipe(name="データ")}), "application/json"))
    assert parse_recipe_text(page, "p.html").name == "LD"


@pytest.mark.parametrize("item, line", [
    ({"name": "豚肉", "amount": "200", "unit": "g"}, ("豚肉", "200g")),
    ({"name": "しょうゆ", "amount": 2, "unit": "大さじ"}, ("しょうゆ", "大さじ2")),    # a spoon before its number
    ({"name": "酢", "amount": "1/2", "unitText": "カップ"}, ("酢", "1/2カップ")),
    ({"name": "塩", "amount": "少々", "unit": "g"}, ("塩", "少々")),               # no number: the unit is not added
])
def test_an_ingredient_objects_unit_field_joins_a_bare_number(item, line):
    recipe = parse_recipe_text(_ld(_recipe(recipeIngredient=[item])))
    assert [(i.name, i.quantity.text) for i in recipe.ingredients] == [line]


def test_ingredient_lists_of_lists_are_read_in_order():
    recipe = parse_recipe_text(_ld(_recipe(recipeIngredient=[["卵 2個", ["砂糖 大さじ1"]], "塩 少々"])))
    assert [i.name for i in recipe.ingredients] == ["卵", "砂糖", "塩"]


def test_a_section_with_the_superseded_steps_property_is_read():
    recipe = parse_recipe_text(_ld(_recipe(recipeInstructions=[
        {"@type": "HowToSection", "name": "下準備", "steps": ["洗う。", {"@type": "HowToStep", "text": "切る。"}]}])))
    assert [(s.text, s.section) for s in recipe.steps] == [("洗う。", "下準備"), ("切る。", "下準備")]


def test_english_plugin_headings_head_the_steps_and_what_follows_them():
    page = _page("<h1>試作</h1><h3>Ingredients</h3><ul><li>卵 2個</li></ul><h3>Method</h3><ol><li>溶く。</li></ol>"
                 "<h3>Notes</h3><p>冷やす。</p>")
    assert [s.text for s in parse_recipe_text(page, "e.html").steps] == ["溶く。"]


def test_type_names_the_reader_knows_are_matched_in_any_case_and_others_are_not_recipes():
    assert parse_recipe_text(_ld({**_recipe(name="小文字"), "@type": "RECIPE"})).name == "小文字"
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text(_ld({**_recipe(), "@type": "RecipeCollection"}), "c.json")
    assert raised.value.code == "E107"


def test_objects_with_numbered_keys_are_lists_in_key_order():
    recipe = parse_recipe_text(_ld(_recipe(recipeIngredient={"1": "卵 2個", "0": "塩 少々"},
                                           recipeInstructions={"10": "焼く。", "2": "溶く。"})))
    assert [i.name for i in recipe.ingredients] == ["塩", "卵"]
    assert [s.text for s in recipe.steps] == ["溶く。", "焼く。"]


def test_null_ingredient_items_are_passed_over_and_other_kinds_still_refused():
    assert [i.name for i in parse_recipe_text(_ld(_recipe(recipeIngredient=[None, "卵 2個"]))).ingredients] == ["卵"]
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text(_ld(_recipe(recipeIngredient=[True])), "t.json")
    assert raised.value.code == "E107" and "item 1" in str(raised.value)


def test_a_string_holding_json_ld_anywhere_is_read_and_other_strings_are_left():
    held = {"seo": {"raw": _ld(_recipe(name="文字列"))}, "note": '{"@type": "not closed'}
    assert parse_recipe_text(_ld(held), "h.json").name == "文字列"


def test_headings_in_rich_text_are_sections_of_steps_and_groups_of_ingredients():
    recipe = parse_recipe_text(_ld(_recipe(
        recipeIngredient="<h3>材料（2人分）</h3><ul><li>卵 2個</li></ul><h4>たれ</h4><ul><li>酢 大さじ1</li></ul>",
        recipeInstructions="<ol><li>溶く。</li></ol><h3>仕上げ</h3><ol><li>焼く。</li></ol>")))
    assert [(i.name, i.groups) for i in recipe.ingredients] == [("卵", ()), ("酢", ("たれ",))]
    assert [(s.text, s.section) for s in recipe.steps] == [("溶く。", ""), ("焼く。", "仕上げ")]


def test_a_blank_line_in_a_plain_ingredient_string_still_ends_its_group():
    recipe = parse_recipe_text(_ld(_recipe(recipeIngredient="【たれ】\n酢 大さじ1\n\n卵 2個")))
    assert [(i.name, i.groups) for i in recipe.ingredients] == [("酢", ("たれ",)), ("卵", ())]


def test_bullets_go_only_when_every_line_has_the_same_one():
    bulleted = parse_recipe_text(_ld(_recipe(recipeInstructions="・溶く。\n・焼く。")))
    assert [s.text for s in bulleted.steps] == ["溶く。", "焼く。"]
    mixed = parse_recipe_text(_ld(_recipe(recipeInstructions="-18℃で凍らせる。\n切る。")))
    assert [s.text for s in mixed.steps] == ["-18℃で凍らせる。", "切る。"]


def test_a_headline_names_a_recipe_with_no_name():
    document = _recipe()
    del document["name"]
    assert parse_recipe_text(_ld({**document, "headline": "見出し"})).name == "見出し"


def test_a_posts_rendered_html_in_a_sites_json_is_read_under_the_posts_title():
    html = "<h2>材料</h2><ul><li>卵 2個</li></ul><h2>作り方</h2><ol><li>溶く。</li></ol>"
    posts = [{"title": {"rendered": "一つ目"}, "content": {"rendered": "<p>お知らせです。</p>"}},
             {"title": {"rendered": "二つ目"}, "content": {"rendered": html}}]
    assert parse_recipe_text(_ld(posts), "posts.json").name == "二つ目"
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text(_ld(posts[:1]), "news.json")
    assert raised.value.code == "E107" and "news.json" in str(raised.value)


def test_an_amount_alone_on_the_line_after_its_name_is_that_ingredients_amount():
    recipe = parse_recipe_text("試作\n[材料]\n卵\n2個\n塩 少々\n砂糖\n[作り方]\n1. 混ぜる。\n", "cells.txt")
    assert [(i.name, i.quantity.text if i.quantity else None) for i in recipe.ingredients] == [
        ("卵", "2個"), ("塩", "少々"), ("砂糖", None)]


def test_an_amount_line_after_a_line_with_its_own_amount_stays_apart():
    recipe = parse_recipe_text("試作\n[材料]\n卵 2個\n少々\n[作り方]\n1. 混ぜる。\n", "own.txt")
    assert [i.name for i in recipe.ingredients] == ["卵", "少々"]


def test_a_step_text_that_is_a_list_is_its_items_and_one_item_stays_one_step():
    listed = parse_recipe_text(_ld(_recipe(recipeInstructions=[{"@type": "HowToStep", "text": "<ul><li>洗う。</li><li>切る。</li></ul>"}])))
    assert [s.text for s in listed.steps] == ["洗う。", "切る。"]
    single = parse_recipe_text(_ld(_recipe(recipeInstructions=[{"@type": "HowToStep", "text": "<ul><li>洗う。</li></ul>"}])))
    assert [s.text for s in single.steps] == ["洗う。"]


def test_microformat_classes_are_read_as_the_recipe_properties_they_stand_for():
    page = _page('<div class="card h-recipe"><h2 class="p-name">小さな</h2><ul><li class="p-ingredient">卵 2個</li></ul>'
                 '<ol class="e-instructions"><li>溶く。</li><li>焼く。</li></ol></div>')
    recipe = parse_recipe_text(page, "mf.html")
    assert (recipe.name, [i.name for i in recipe.ingredients], [s.text for s in recipe.steps]) == (
        "小さな", ["卵"], ["溶く。", "焼く。"])


def test_property_classes_outside_a_microformat_root_are_no_recipe():
    page = _page('<ul><li class="ingredient">卵 2個</li></ul><ol class="instructions"><li>溶く。</li></ol>')
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text(page, "classes.html")
    assert raised.value.code == "E107"


def test_a_devalue_payload_is_decoded_and_an_ordinary_list_of_numbers_is_not():
    from kitchen_planner.analysis.reader import _devalued

    payload = [["Reactive", 1], {"r": 2}, {"@type": 3, "name": 4}, "Recipe", "名", ]
    assert _devalued(payload) == {"r": {"@type": "Recipe", "name": "名"}}
    numbers = [{"a": 1}, "x"]
    assert _devalued(numbers) == {"a": "x"}
    assert _devalued([1, 2, 3]) == [1, 2, 3]  # a list of numbers, not objects: as it is
    assert _devalued([{"self": 0}, 1]) == {"self": None}  # an index that leads round to itself


def test_an_image_heading_is_read_by_its_alt_text_and_other_images_are_no_text():
    page = _page('<h1>試作</h1><img src="a.jpg" alt="完成写真"><h2><img src="h.png" alt="材料"></h2><ul><li>卵 2個</li></ul>'
                 '<h2><img src="s.png" alt="作り方"></h2><ol><li>溶く。<img src="p.jpg" alt="溶いた卵"></li></ol>')
    recipe = parse_recipe_text(page, "img.html")
    assert ([i.name for i in recipe.ingredients], [s.text for s in recipe.steps]) == (["卵"], ["溶く。"])


def test_data_vocabulary_names_read_as_recipe_properties():
    page = _page('<div itemscope itemtype="http://data-vocabulary.org/Recipe"><h1 itemprop="name">旧</h1>'
                 '<span itemprop="ingredient" itemscope><span itemprop="name">卵</span> <span itemprop="amount">2個</span></span>'
                 '<div itemprop="instructions"><p>溶く。</p><p>焼く。</p></div></div>')
    recipe = parse_recipe_text(page, "dv.html")
    assert ([(i.name, i.quantity.text) for i in recipe.ingredients], [s.text for s in recipe.steps]) == (
        [("卵", "2個")], ["溶く。", "焼く。"])
