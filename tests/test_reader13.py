"""Recipe pages as real sites publish them (session 13): HowToSection names, amount-first ingredient lines,
microdata group headings outside itemprop, RDFa rel/about, UTF-16, escaped HTML in JSON strings, @graph @id
references, ingredient objects, media among the steps, several Recipes on a page, AMP pages, JSON-LD and microdata
that disagree, ItemList steps.

The pages in tests/fixtures/pages13/ and what each should read as (expected.json) were written before the reader
was run on them (README there).  ``PYTHONPATH=. python3 tests/test_reader13.py`` prints how many are read, refused and misread.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from fixture_pages import expectations, fixture_page_tests, print_counts

from kitchen_planner.analysis.reader import parse_quantity, parse_recipe_text, read_recipe
from kitchen_planner.errors import RecipeError

PAGES = Path(__file__).parent / "fixtures" / "pages13"
EXPECTED = expectations(PAGES)


test_fixture_page_reads_as_expected, test_every_fixture_page_has_an_expectation = fixture_page_tests(PAGES)


if __name__ == "__main__":
    print_counts(PAGES, EXPECTED)


# ---------------------------------------------------------------------------
# Each capability on its own examples (written for these tests)

def _page(body: str, head: str = "") -> str:
    return f'<!DOCTYPE html><html lang="ja"><head><meta charset="utf-8">{head}</head><body>{body}</body></html>'


def _ld(document: dict) -> str:
    return json.dumps(document, ensure_ascii=False)


def _recipe(**fields) -> dict:
    return {"@context": "https://schema.org", "@type": "Recipe", "name": fields.pop("name", "試作"),
            "recipeIngredient": fields.pop("recipeIngredient", ["塩 少々"]), **fields}


@pytest.mark.parametrize("line, name, quantity", [
    ("300g 鶏むね肉", "鶏むね肉", "300g"),           # a number with its unit, then the name
    ("小さじ1/2 塩", "塩", "小さじ1/2"),            # a spoon measure first
    ("1/4 カップ 酢", "酢", "1/4 カップ"),          # number and unit as two words
    ("3 卵黄", "卵黄", "3"),                        # a bare count
    ("適量 揚げ油", "揚げ油", "適量"),              # a named vague amount
    ("鶏むね肉 300g", "鶏むね肉", "300g"),          # the format's own order is unchanged
    ("2cm角の豆腐 100g", "2cm角の豆腐", "100g"),    # a name that begins with a size is no amount
    ("1個 (150g) りんご", "(150g) りんご", "1個"),  # the note stays with the name
])
def test_an_ingredient_line_written_amount_first(line, name, quantity):
    recipe = parse_recipe_text(f"試作\n[材料]\n{line}\n[作り方]\n1. 混ぜる。\n", "amount.txt")
    assert [(i.name, i.quantity.text) for i in recipe.ingredients] == [(name, quantity)]


def test_utf16_without_bom_is_told_by_its_nul_bytes_and_binary_data_is_not(tmp_path):
    text = "枝豆\n[材料]\n枝豆 200g\n[作り方]\n1. 塩ゆでする。\n"
    little = tmp_path / "le.txt"
    little.write_bytes(text.encode("utf-16-le"))
    assert [s.text for s in read_recipe(little).steps] == ["塩ゆでする。"]
    binary = tmp_path / "image.txt"
    binary.write_bytes(bytes(range(256)) * 40)  # NULs at both byte positions of a pair
    with pytest.raises(RecipeError) as raised:
        read_recipe(binary)
    assert raised.value.code == "E102"


def test_html_escaped_inside_a_json_string_is_html():
    recipe = parse_recipe_text(_ld(_recipe(recipeInstructions="&lt;p&gt;切る。&lt;/p&gt;&lt;p&gt;煮る。&lt;/p&gt;")))
    assert [s.text for s in recipe.steps] == ["切る。", "煮る。"]


def test_br_lines_inside_a_paragraph_are_one_step_unless_they_are_numbered():
    one = parse_recipe_text(_ld(_recipe(recipeInstructions="<p>卵を割る。<br>よく溶く。</p><p>焼く。</p>")))
    assert [s.text for s in one.steps] == ["卵を割る。\nよく溶く。", "焼く。"]
    numbered = parse_recipe_text(_ld(_recipe(recipeInstructions="<p>1. 卵を割る。<br>2. 溶く。</p><p>3. 焼く。</p>")))
    assert [s.text for s in numbered.steps] == ["卵を割る。", "溶く。", "焼く。"]
    only_breaks = parse_recipe_text(_ld(_recipe(recipeInstructions="卵を割る。<br>焼く。")))
    assert [s.text for s in only_breaks.steps] == ["卵を割る。", "焼く。"]  # no blocks: a <br> ends a step


def test_section_names_are_the_steps_sections_not_sentences():
    recipe = parse_recipe_text(_ld(_recipe(recipeInstructions=[
        {"@type": "HowToStep", "text": "米を研ぐ。"},
        {"@type": "HowToSection", "name": "炊く", "itemListElement": [
            {"@type": "HowToStep", "text": "水に30分浸す。"},
            {"@type": "HowToSection", "name": "蒸らし", "itemListElement": ["10分蒸らす。"]}]}])))
    assert [(s.text, s.section) for s in recipe.steps] == [("米を研ぐ。", ""), ("水に30分浸す。", "炊く"),
                                                           ("10分蒸らす。", "炊く / 蒸らし")]


def test_section_name_is_written_in_the_analysis_json_only_where_there_is_one():
    from kitchen_planner.analysis.document import _recipe_step_json
    from kitchen_planner.types import Step

    assert _recipe_step_json(Step(1, "切る。", 0, "下ごしらえ"))["section"] == "下ごしらえ"
    assert "section" not in _recipe_step_json(Step(2, "煮る。", 0))


def test_steps_named_by_id_are_read_and_a_self_reference_is_read_once():
    graph = {"@context": "https://schema.org", "@graph": [
        {"@type": "HowToStep", "@id": "#a", "text": "皮をむく。"},
        {"@type": "HowToSection", "@id": "#s", "name": "煮る", "itemListElement": [{"@id": "#b"}, {"@id": "#s"}]},
        {"@type": "HowToStep", "@id": "#b", "text": "10分煮る。"},
        _recipe(recipeInstructions=[{"@id": "#a"}, {"@id": "#s"}])]}
    recipe = parse_recipe_text(_ld(graph))
    assert [(s.text, s.section) for s in recipe.steps] == [("皮をむく。", ""), ("10分煮る。", "煮る")]


def test_a_step_id_in_another_ld_json_block_of_the_page_is_found():
    steps = {"@context": "https://schema.org", "@type": "HowToStep", "@id": "#only", "text": "器に盛る。"}
    recipe = _recipe(recipeInstructions=[{"@id": "#only"}])
    page = _page("", f'<script type="application/ld+json">{_ld(recipe)}</script>'
                     f'<script type="application/ld+json">{_ld(steps)}</script>')
    assert [s.text for s in parse_recipe_text(page).steps] == ["器に盛る。"]


def test_list_items_in_their_positions_and_media_are_no_steps():
    recipe = parse_recipe_text(_ld(_recipe(recipeInstructions=[
        {"@type": "ListItem", "position": "2", "item": {"@type": "HowToStep", "text": "焼く。"}},
        {"@type": "ListItem", "position": "1", "item": {"@type": "HowToStep", "text": "こねる。"}},
        {"@type": "ListItem", "position": "3", "item": {"@type": "ImageObject", "name": "焼き上がり"}}])))
    assert [s.text for s in recipe.steps] == ["こねる。", "焼く。"]
    unpositioned = parse_recipe_text(_ld(_recipe(recipeInstructions=[
        {"@type": "HowToStep", "text": "焼く。", "position": 2}, {"@type": "HowToStep", "text": "冷ます。"}])))
    assert [s.text for s in unpositioned.steps] == ["焼く。", "冷ます。"]  # not every item has a position


@pytest.mark.parametrize("item, line", [
    ({"@type": "HowToSupply", "name": "米", "requiredQuantity": {"@type": "QuantitativeValue", "value": 2.0,
                                                                 "unitText": "合"}}, ("米", "2合")),
    ({"@type": "HowToSupply", "name": "水", "requiredQuantity": "400ml"}, ("水", "400ml")),
    ({"@type": "PropertyValue", "name": "昆布", "value": "5cm"}, ("昆布", "5cm")),
    ({"@type": "HowToSupply", "name": "塩"}, ("塩", None)),
])
def test_an_ingredient_object_is_its_name_and_amount(item, line):
    recipe = parse_recipe_text(_ld(_recipe(recipeIngredient=[item], recipeInstructions=["炊く。"])))
    assert [(i.name, i.quantity.text if i.quantity else None) for i in recipe.ingredients] == [line]


def test_of_several_recipes_the_marked_one_else_the_first_with_steps():
    side = _recipe(name="副菜", recipeInstructions=["和える。"])
    stub = _recipe(name="主菜")
    main = _recipe(name="主菜", recipeInstructions=["焼く。"])
    assert parse_recipe_text(_ld([stub, side, main])).name == "副菜"  # nothing marked: the first with steps
    page = {"@context": "https://schema.org", "@graph": [
        side, {"@type": "WebPage", "@id": "https://example.jp/p", "mainEntity": {"@id": "#main"}},
        {**main, "@id": "#main"}]}
    assert parse_recipe_text(_ld(page)).name == "主菜"  # the WebPage's mainEntity, by @id
    inline = {"@context": "https://schema.org", "@type": "WebPage", "hasPart": [side], "mainEntity": main}
    assert parse_recipe_text(_ld(inline)).name == "主菜"


def test_a_marked_recipe_without_steps_is_refused_rather_than_another_read():
    side = _recipe(name="副菜", recipeInstructions=["和える。"])
    page = {"@context": "https://schema.org", "@graph": [side, {**_recipe(name="主菜"), "mainEntityOfPage": "#"}]}
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text(_ld(page), "marked.json")
    assert raised.value.code == "E106"


MICRODATA_INGREDIENTS = """<div itemscope itemtype="https://schema.org/Recipe"><h1 itemprop="name">試作</h1>
<p>{lead}</p><ul>{items}</ul><ol><li itemprop="recipeInstructions">煮る。</li></ol></div>"""


@pytest.mark.parametrize("lead, items, expected", [
    # a heading element between items heads the items after it
    ("", '<li itemprop="recipeIngredient">大根 1/2本</li><li>煮汁</li><li itemprop="recipeIngredient">だし 400ml</li>',
     [("大根", ()), ("だし", ("煮汁",))]),
    # a page's lead before the list is no heading; the list's own heading (材料（2人分）) neither
    ("ことこと煮る冬の味", '<li>材料（2人分）</li><li itemprop="recipeIngredient">大根 1/2本</li>', [("大根", ())]),
    # before the first item a header by its own form is one
    ("", '<li>■煮汁</li><li itemprop="recipeIngredient">だし 400ml</li>', [("だし", ("煮汁",))]),
    # a note or a sentence between items heads nothing
    ("", '<li itemprop="recipeIngredient">大根 1/2本</li><li>※皮つきでもよい。</li>'
         '<li itemprop="recipeIngredient">だし 400ml</li>', [("大根", ()), ("だし", ())]),
])
def test_microdata_group_headings_written_without_itemprop(lead, items, expected):
    recipe = parse_recipe_text(_page(MICRODATA_INGREDIENTS.format(lead=lead, items=items)))
    assert [(i.name, i.groups) for i in recipe.ingredients] == expected


def test_a_metadata_line_inside_the_instructions_is_no_step_but_a_step_with_a_time_in_it_is():
    page = _page('<div itemscope itemtype="https://schema.org/Recipe"><h1 itemprop="name">試作</h1>'
                 '<div itemprop="recipeInstructions"><p>所要時間 <span itemprop="totalTime">40分</span></p>'
                 '<p>オーブンで<time itemprop="cookTime" datetime="PT20M">20分</time>焼く。</p>'
                 '<figure><img src="x.jpg" alt=""><figcaption>焼き上がり</figcaption></figure></div></div>')
    assert [s.text for s in parse_recipe_text(page).steps] == ["オーブンで20分焼く。"]


def test_a_step_that_is_a_figure_keeps_its_caption():
    page = _page('<div itemscope itemtype="https://schema.org/Recipe"><h1 itemprop="name">試作</h1>'
                 '<div itemprop="recipeInstructions"><figure><img src="x.jpg" alt="">'
                 '<figcaption>生地を丸く広げる。</figcaption></figure></div></div>')
    assert [s.text for s in parse_recipe_text(page).steps] == ["生地を丸く広げる。"]


def test_rdfa_rel_chains_typed_nodes_and_about_adds_properties_to_a_subject():
    page = _page('<div vocab="https://schema.org/" typeof="Recipe" resource="#r"><h1 property="name">試作</h1>'
                 '<ul rel="recipeInstructions"><li typeof="HowToStep"><p property="text">切る。</p></li>'
                 '<li typeof="HowToStep"><p property="text">煮る。</p></li></ul></div>'
                 '<p><a rel="nofollow" href="/x">関連</a></p>'
                 '<ul about="#r"><li property="recipeIngredient">大根 1/2本</li></ul>')
    recipe = parse_recipe_text(page)
    assert [s.text for s in recipe.steps] == ["切る。", "煮る。"]
    assert [i.name for i in recipe.ingredients] == ["大根"]


def test_quantity_of_an_amount_first_line_parses_as_usual():
    assert parse_quantity("1/4 カップ").value == 0.25 and parse_quantity("1/4 カップ").unit == "カップ"


def test_fact_lines_beside_headings_are_no_ingredient_and_no_step_in_pasted_text():
    text = ("肉じゃが\n材料（2人分）\n分量：2人分\n牛肉 150g\n作り方\n調理時間 30分\n"
            "1. 牛肉を炒める。\n2. 20分煮る。\n")
    recipe = parse_recipe_text(text, "pasted.txt")
    assert [(i.name, i.line) for i in recipe.ingredients] == [("牛肉", 4)]  # the file's line numbers
    assert [(s.text, s.line) for s in recipe.steps] == [("牛肉を炒める。", 7), ("20分煮る。", 8)]
    bracketed = parse_recipe_text("肉じゃが\n[作り方]\n調理時間：30分\n1. 煮る。\n", "data.txt")
    assert len(bracketed.steps) == 2  # the format's [steps] section runs to its end: every line is kept


def test_every_recipe_fact_row_reads_its_own_example():
    from kitchen_planner.analysis.phrases import _read_table
    from kitchen_planner.analysis.reader import _is_fact_line

    rows = _read_table(Path(__file__).parents[1] / "vocab" / "reader" / "recipe_facts.tsv", ("fact",))
    assert len(rows) >= 10
    for row in rows:
        assert _is_fact_line(row.example), (row.line, row.example)
    assert not _is_fact_line("時間をかけてじっくり煮る。") and not _is_fact_line("分量外の塩 少々")


@pytest.mark.parametrize("line, expected", [
    ("鶏肉 200g、玉ねぎ 1個", [("鶏肉", "200g"), ("玉ねぎ", "1個")]),    # items joined by 、, each its amount
    ("塩、こしょう 各少々", [("塩", "少々"), ("こしょう", "少々")]),      # one amount for both: as before
    ("牛乳 1,000ml", [("牛乳", "1,000ml")]),                              # a comma inside a number
    ("【たれ】みそ 大さじ2", [("みそ", "大さじ2")]),                       # a bracketed group opens the item
    ("（冷凍）えび 100g", [("（冷凍）えび", "100g")]),                     # round brackets are a note
])
def test_items_joined_on_one_line_and_groups_named_at_an_items_start(line, expected):
    recipe = parse_recipe_text(f"試作\n[材料]\n{line}\n[作り方]\n1. 混ぜる。\n", "items.txt")
    assert [(i.name, i.quantity.text) for i in recipe.ingredients] == expected
    if line.startswith("【"):
        assert recipe.ingredients[0].groups == ("たれ",)


def test_a_single_step_that_numbers_every_step_is_split_and_one_that_does_not_is_kept():
    split = parse_recipe_text(_ld(_recipe(recipeInstructions=[{"@type": "HowToStep", "text": "1. 洗う。\n2. 切る。"}])))
    assert [s.text for s in split.steps] == ["洗う。", "切る。"]
    kept = parse_recipe_text(_ld(_recipe(recipeInstructions=[{"@type": "HowToStep", "text": "洗う。\n切る。"}])))
    assert [s.text for s in kept.steps] == ["洗う。\n切る。"]
    two = parse_recipe_text(_ld(_recipe(recipeInstructions=[{"@type": "HowToStep", "text": "1. 洗う。\n2. 切る。"},
                                                            {"@type": "HowToStep", "text": "煮る。"}])))
    assert len(two.steps) == 2  # a step of several lines among other steps stays one step


def test_a_step_label_is_no_text_and_the_description_is():
    recipe = parse_recipe_text(_ld(_recipe(recipeInstructions=[
        {"@type": "HowToStep", "name": "Step 1", "description": "洗う。"},
        {"@type": "HowToStep", "name": "皮をむく"},  # a name that says what to do is the step
        {"@type": "HowToStep", "name": "手順3"}])))
    assert [s.text for s in recipe.steps] == ["洗う。", "皮をむく"]


def test_howto_step_and_supply_stand_for_instructions_and_ingredients():
    recipe = parse_recipe_text(_ld({"@type": "Recipe", "name": "試作", "supply": ["米 2合"], "step": ["炊く。"]}))
    assert [i.name for i in recipe.ingredients] == ["米"] and [s.text for s in recipe.steps] == ["炊く。"]


def test_a_json_ld_recipe_without_ingredients_takes_the_pages_own_list():
    recipe = _recipe(recipeInstructions=["ゆでる。"])
    del recipe["recipeIngredient"]
    script = f'<script type="application/ld+json">{_ld(recipe)}</script>'
    visible = "<h2>材料</h2><ul><li>そうめん 2束</li></ul><h2>作り方</h2><ol><li>ゆでる。</li></ol>"
    assert [i.name for i in parse_recipe_text(_page(visible, script)).ingredients] == ["そうめん"]
    assert parse_recipe_text(_page("<p>今日のおすすめ</p>", script)).ingredients == ()  # nothing to take: none
    listed = _ld(_recipe(recipeIngredient=["ひやむぎ 2束"], recipeInstructions=["ゆでる。"]))
    page = _page(visible, f'<script type="application/ld+json">{listed}</script>')
    assert [i.name for i in parse_recipe_text(page).ingredients] == ["ひやむぎ"]  # the JSON-LD's own list wins


def test_a_marked_section_that_is_not_cdata_is_a_bogus_comment_not_a_traceback():
    """Python's HTML parser stops with an AssertionError on 「<![if !IE]>」 (old conditional markup) and on a
    mistyped 「<![DOCTYPE」; browsers read both as comments."""
    page = ('<html><![DOCTYPE html]><body><![if !IE]><p>新しいブラウザでご覧ください</p><![endif]>'
            '<h2>材料</h2><ul><li>卵 1個</li></ul><h2>作り方</h2><ol><li>焼く。</li></ol></body></html>')
    recipe = parse_recipe_text(page, "conditional.html")
    assert [s.text for s in recipe.steps] == ["焼く。"] and [i.name for i in recipe.ingredients] == ["卵"]


def test_a_metadata_property_with_a_content_attribute_inside_the_instructions():
    page = _page('<div itemscope itemtype="https://schema.org/Recipe"><h1 itemprop="name">試作</h1>'
                 '<ol itemprop="recipeInstructions"><li>調理時間 <span itemprop="totalTime" content="PT30M">30分</span>'
                 '</li><li>オーブンで<span itemprop="cookTime" content="PT20M">20分</span>焼く。</li>'
                 '<li>冷ます。<meta itemprop="image" content="x.jpg"></li></ol></div>')
    recipe = parse_recipe_text(page)
    # a <span> is a neighbour element, kept apart by a space (html_items: name and amount spans)
    assert [s.text for s in recipe.steps] == ["オーブンで 20分 焼く。", "冷ます。"]


def test_a_long_chain_of_step_references_is_a_coded_error_not_a_recursion_error():
    nodes = [{"@type": "HowToSection", "@id": f"#s{n}", "name": "x", "itemListElement": [{"@id": f"#s{n + 1}"}]}
             for n in range(5000)]
    graph = {"@graph": [_recipe(recipeInstructions=[{"@id": "#s0"}]), *nodes]}
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text(_ld(graph), "chain.json")
    assert raised.value.code == "E112" and "chain.json" in str(raised.value)


def test_a_step_named_twice_is_read_once_so_shared_references_cannot_multiply():
    nodes = [{"@type": "HowToSection", "@id": f"#s{n}", "name": "x",
              "itemListElement": [{"@id": f"#s{n + 1}"}, {"@id": f"#s{n + 1}"}]} for n in range(40)]
    nodes.append({"@type": "HowToStep", "@id": "#s40", "text": "煮る。"})
    recipe = parse_recipe_text(_ld({"@graph": [_recipe(recipeInstructions=[{"@id": "#s0"}]), *nodes]}))
    assert [s.text for s in recipe.steps] == ["煮る。"]  # 2**40 paths, one node


def test_rdfa_subjects_that_contain_each_other_are_read_without_recursing_forever():
    page = _page('<div vocab="https://schema.org/" typeof="Recipe" resource="#r"><h1 property="name">試作</h1>'
                 '<div property="hasPart" typeof="Recipe" resource="#r"></div>'
                 '<ol><li property="recipeInstructions">焼く。</li></ol></div>')
    assert [s.text for s in parse_recipe_text(page).steps] == ["焼く。"]
