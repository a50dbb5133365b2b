"""Recipe pages as real sites publish them (session 12): microdata, RDFa, JSON-LD as pages ship it, declared
legacy encodings, pages with no structured data, and recipe text pasted from a page.

The pages in tests/fixtures/pages12/ were written for these tests (README there); each test says what shape of
page it stands for.  Each of the 13 readable pages was refused (11) or misread (2) by the reader before session 12;
the other four stand for what cannot be read and the coded error it gets.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kitchen_planner.analysis.reader import parse_html, parse_json_ld, parse_recipe_text, read_recipe
from kitchen_planner.errors import RecipeError

PAGES = Path(__file__).parent / "fixtures" / "pages12"


def _items(recipe):
    return [(i.name, i.quantity.text if i.quantity else None, i.groups) for i in recipe.ingredients]


def _steps(recipe):
    return [s.text for s in recipe.steps]


# ---------------------------------------------------------------------------
# The fixture pages, read whole

def test_microdata_with_name_and_amount_in_neighbouring_elements():
    recipe = read_recipe(PAGES / "microdata-spans.html")
    assert recipe.name == "豚こまと玉ねぎのしょうが焼き"
    assert recipe.description == "ごはんが進む甘辛味。"  # <b> inside a word is no word break
    assert _items(recipe) == [("豚こま切れ肉", "200g", ()), ("玉ねぎ", "1/2個", ()), ("しょうが", "1かけ", ()),
                              ("しょうゆ", "大さじ2", ())]  # the legacy itemprop="ingredients" too
    assert _steps(recipe) == ["玉ねぎは薄切りにし、しょうがはすりおろす。",
                              "フライパンに油を熱し、豚肉を炒める。",  # the ruby reading いた is no text
                              "玉ねぎを加えてしんなりするまで炒め、しょうゆとしょうがを加えて絡める。"]


def test_microdata_howto_sections_steps_and_a_group_header_item():
    recipe = read_recipe(PAGES / "microdata-howto.html")
    assert recipe.name == "鶏の照り焼き"  # <meta itemprop="name" content=...>
    assert _items(recipe) == [("鶏もも肉", "1枚", ()), ("しょうゆ", "大さじ2", ("A",)), ("みりん", "大さじ2", ("A",))]
    assert _steps(recipe) == ["鶏肉は余分な脂を取り、フォークで皮目に穴をあける。",
                              "フライパンに皮目を下にして入れ、中火で5分焼く。",  # text, not the summary name
                              "裏返してふたをし、弱火で5分蒸し焼きにする。", "Aを加えて煮からめる。"]


def test_rdfa_lite_recipe_with_howto_steps():
    recipe = read_recipe(PAGES / "rdfa.html")
    assert recipe.name == "ほうれん草のおひたし"
    assert _items(recipe) == [("ほうれん草", "1束", ()), ("だし汁", "大さじ3", ()), ("しょうゆ", "小さじ2", ())]
    assert _steps(recipe) == ["鍋に湯を沸かし、ほうれん草を1分ゆでる。", "水にとって絞り、4cm長さに切る。",
                              "だし汁としょうゆをかける。"]


def test_shift_jis_page_declared_by_meta_charset_with_little_japanese_in_it():
    data = (PAGES / "microdata-br-sjis.html").read_bytes()
    with pytest.raises(UnicodeDecodeError):
        data.decode("utf-8")
    recipe = read_recipe(PAGES / "microdata-br-sjis.html")
    assert recipe.name == "ゆで卵"
    assert _items(recipe) == [("卵", "2個", ()), ("水", "適量", ())]
    assert _steps(recipe) == ["鍋に卵とかぶるくらいの水を入れる。", "中火にかけ、沸騰したら8分ゆでる。",
                              "冷水にとって殻をむく。"]  # one element, lines at <br>, numbers taken off


def test_euc_jp_page_declared_by_http_equiv():
    recipe = read_recipe(PAGES / "eucjp-http-equiv.html")
    assert recipe.name == "冷奴"
    assert _steps(recipe) == ["豆腐は水けをきって器に盛る。", "しょうがをすりおろしてのせる。"]


def test_bom_and_crlf_page_with_instructions_on_the_list_itself():
    assert (PAGES / "bom-crlf.html").read_bytes().startswith(b"\xef\xbb\xbf<!DOCTYPE html>\r\n")
    recipe = read_recipe(PAGES / "bom-crlf.html")
    assert _items(recipe) == [("ごはん", "300g", ()), ("しょうゆ", "小さじ2", ())]
    assert _steps(recipe) == ["ごはんを三角ににぎる。", "グリルで両面を焼き、しょうゆを塗ってさらに焼く。"]


def test_json_ld_in_a_comment_with_raw_line_breaks_tabs_and_trailing_commas():
    recipe = read_recipe(PAGES / "ld-loose.html")
    assert recipe.name == "かぼちゃの煮物"  # the second block; @type a list holding a full IRI
    assert _items(recipe) == [("かぼちゃ", "1/4個", ()), ("水", "200ml", ()), ("砂糖", "大さじ1", ())]
    assert _steps(recipe) == ["かぼちゃは種を取り、一口大に切る。", "鍋にかぼちゃと水を入れて火にかける。",
                              "煮立ったら砂糖を加え、落としぶたをして10分煮る。"]


def test_json_ld_in_cdata_recipe_inside_an_item_list_with_iri_types():
    recipe = read_recipe(PAGES / "ld-cdata-itemlist.html")
    assert recipe.name == "だし巻き卵"
    assert _items(recipe)[2:] == [("薄口しょうゆ", "小さじ1/2", ("調味料",)), ("砂糖", "小さじ1", ("調味料",))]
    assert _steps(recipe) == ["ボウルに卵を割りほぐし、だし汁と調味料を混ぜる。",  # text over the name
                              "卵焼き器に油を熱し、卵液の1/3を流して巻く。",  # a step with only a name
                              "残りの卵液を2回に分けて流し、同様に巻く。"]


def test_json_ld_text_with_html_tags_and_entities():
    recipe = read_recipe(PAGES / "ld-html-strings.json")
    assert recipe.name == "肉じゃが & みそ汁"
    assert _items(recipe) == [("牛こま切れ肉", "150g", ()), ("じゃがいも", "3個", ()), ("玉ねぎ", "1個", ()),
                              ("にんじん", "1/2本", ()),  # &amp;nbsp; written twice over
                              ("しょうゆ", "大さじ3", ("タレ",)), ("砂糖", "大さじ2", ("タレ",))]  # <タレ> a header
    assert _steps(recipe) == ["じゃがいもは4等分に切り、水にさらす。", "鍋に油を熱し、牛肉を炒める。",
                              "野菜と水を加え、煮立ったらタレを入れて15分煮る。"]  # one <li> a step


def test_json_ld_instructions_with_each_number_on_its_own_line():
    recipe = read_recipe(PAGES / "ld-numbered-lines.json")
    assert _steps(recipe) == ["きゅうりは乱切りにする。", "ポリ袋にきゅうりと塩を入れてもむ。", "冷蔵庫で30分おく。"]


def test_page_with_no_structured_data_read_under_its_headings():
    recipe = read_recipe(PAGES / "visible-lists.html")
    assert recipe.name == "基本のポテトサラダ"
    assert recipe.description == "ほくほくのじゃがいもで作る定番の副菜です。"
    assert _items(recipe) == [("じゃがいも", "2個", ()), ("きゅうり", "1/2本", ()), ("マヨネーズ", "大さじ3", ("調味料",)),
                              ("塩", "少々", ("調味料",))]
    assert _steps(recipe) == ["じゃがいもは皮をむいて一口大に切り、やわらかくなるまでゆでる。",
                              "湯を捨てて鍋をゆすり、水けをとばして粗くつぶす。",
                              "きゅうりは薄切りにして塩もみし、水けを絞る。",
                              "じゃがいもが冷めたら、きゅうりと調味料を加えて混ぜる。"]  # コツ・ポイント ends them
    assert [s.line for s in recipe.steps] == [19, 20, 21, 22]  # the page's lines
    assert recipe.ingredients[0].line == 11


def test_page_with_a_table_of_ingredients_and_numbered_step_boxes():
    recipe = read_recipe(PAGES / "visible-table.html")
    assert recipe.name == "豆腐とわかめのみそ汁"  # the <title> up to the site's name
    assert _items(recipe) == [("豆腐", "1/2丁", ()), ("乾燥わかめ", "大さじ1", ()), ("だし汁", "400ml", ()),
                              ("みそ", "大さじ2", ())]
    assert [(s.n, s.text) for s in recipe.steps] == [(1, "豆腐はさいの目に切る。"), (2, "鍋にだし汁を煮立て、豆腐とわかめを入れる。"),
                                                    (3, "火を弱めてみそを溶き入れる。")]  # ■ポイント ends them


def test_recipe_text_pasted_from_a_page_without_brackets():
    recipe = read_recipe(PAGES / "pasted.txt")
    assert recipe.name == "豚肉と小松菜の炒めもの"
    assert recipe.description == "サイトからコピーしたレシピ。"
    assert _items(recipe) == [("豚こま切れ肉", "150g", ()), ("小松菜", "1束", ()),
                              ("しょうゆ", "大さじ1", ("合わせ調味料",)), ("みりん", "大さじ1", ("合わせ調味料",))]
    assert [(s.n, s.text, s.line) for s in recipe.steps] == [
        (1, "小松菜は4cm長さに切る。", 12), (2, "フライパンに油を熱し、豚肉を炒める。", 14),
        (3, "小松菜を加えて炒め、合わせ調味料を回し入れる。", 16)]  # コツ・ポイント and 生い立ち are no steps


@pytest.mark.parametrize("name, code, line, words", [
    ("no-recipe.html", "E107", None, ["ld+json", "microdata", "RDFa", "材料 / 作り方"]),
    ("microdata-no-steps.html", "E106", 5, ["recipeInstructions"]),
    ("ld-broken.html", "E107", 6, ["invalid JSON"]),
    ("pasted-no-headings.txt", "E105", None, ["[steps]", "作り方"]),
])
def test_pages_that_cannot_be_read_get_a_coded_error_naming_file_and_line(name, code, line, words):
    with pytest.raises(RecipeError) as raised:
        read_recipe(PAGES / name)
    error = raised.value
    assert error.code == code and error.line == line
    assert str(error).startswith(f"[{code}] {PAGES / name}")
    for word in words:
        assert word in error.message


# ---------------------------------------------------------------------------
# Each capability on its own example

def _page(body: str, head: str = "") -> str:
    return f'<!DOCTYPE html><html><head><meta charset="utf-8">{head}</head><body>{body}</body></html>'


def test_microdata_property_written_under_both_names_gives_one_ingredient():
    page = _page('<div itemscope itemtype="http://schema.org/Recipe"><span itemprop="name">湯豆腐</span>'
                 '<p itemprop="ingredients recipeIngredient">豆腐 1丁</p>'
                 '<p itemprop="recipeInstructions">豆腐を煮る。</p></div>')
    assert _items(parse_html(page, "both.html")) == [("豆腐", "1丁", ())]


def test_microdata_properties_of_a_nested_item_stay_with_it():
    page = _page('<div itemscope itemtype="https://schema.org/Recipe"><h1 itemprop="name">焼き魚</h1>'
                 '<div itemprop="author" itemscope itemtype="https://schema.org/Person"><span itemprop="name">山田</span></div>'
                 '<p itemprop="recipeIngredient">鮭 2切れ</p><p itemprop="recipeInstructions">鮭を焼く。</p></div>')
    recipe = parse_html(page, "nested.html")
    assert recipe.name == "焼き魚"


def test_microdata_recipe_nested_in_a_web_page_item():
    page = _page('<body itemscope itemtype="https://schema.org/WebPage"><main itemprop="mainEntity" itemscope '
                 'itemtype="https://schema.org/Recipe"><h1 itemprop="name">おでん</h1>'
                 '<p itemprop="recipeIngredient">大根 1/2本</p>'
                 '<div itemprop="recipeInstructions">大根を下ゆでする。<br/>だしで煮る。</div></main></body>')
    recipe = parse_html(page, "webpage.html")
    assert recipe.name == "おでん" and _steps(recipe) == ["大根を下ゆでする。", "だしで煮る。"]


def test_microdata_steps_in_paragraphs_without_end_tags():
    page = _page('<div itemscope itemtype="https://schema.org/Recipe"><h1 itemprop="name">冷やしトマト</h1>'
                 '<ul><li itemprop="recipeIngredient">トマト 2個<li itemprop="recipeIngredient">塩 少々</ul>'
                 '<div itemprop="recipeInstructions"><p>トマトを冷やす。<p>くし形に切って塩をふる。</div></div>')
    recipe = parse_html(page, "unclosed.html")
    assert _items(recipe) == [("トマト", "2個", ()), ("塩", "少々", ())]
    assert _steps(recipe) == ["トマトを冷やす。", "くし形に切って塩をふる。"]


def test_microdata_nested_too_deep_is_a_coded_error():
    page = _page('<div itemscope itemtype="https://schema.org/Recipe">' + '<div itemprop="x" itemscope>' * 100)
    with pytest.raises(RecipeError) as raised:
        parse_html(page, "deep.html")
    assert raised.value.code == "E112" and raised.value.line == 1


def test_rdfa_with_schema_prefix_and_content_attribute():
    page = _page('<div vocab="http://schema.org/" typeof="schema:Recipe"><meta property="schema:name" content="麦茶">'
                 '<span property="recipeIngredient">麦茶パック 1袋</span>'
                 '<p property="recipeInstructions">水に入れて冷蔵庫で2時間おく。</p></div>')
    recipe = parse_html(page, "rdfa.html")
    assert recipe.name == "麦茶" and _steps(recipe) == ["水に入れて冷蔵庫で2時間おく。"]


def test_json_ld_comes_before_microdata_of_the_same_page():
    ld = json.dumps({"@type": "Recipe", "name": "JSON-LDの名前", "recipeInstructions": ["煮る。"]}, ensure_ascii=False)
    page = _page('<div itemscope itemtype="https://schema.org/Recipe"><h1 itemprop="name">microdataの名前</h1>'
                 '<p itemprop="recipeInstructions">焼く。</p></div>',
                 head=f'<script type="application/ld+json">{ld}</script>')
    assert parse_html(page, "both.html").name == "JSON-LDの名前"


def test_json_ld_recipe_without_steps_falls_back_to_the_microdata_steps():
    ld = json.dumps({"@type": "Recipe", "name": "ゆで枝豆", "recipeIngredient": ["枝豆 200g"]}, ensure_ascii=False)
    page = _page('<div itemscope itemtype="https://schema.org/Recipe"><h1 itemprop="name">ゆで枝豆</h1>'
                 '<p itemprop="recipeInstructions">塩ゆでにする。</p></div>',
                 head=f'<script type="application/ld+json">{ld}</script>')
    assert _steps(parse_html(page, "split.html")) == ["塩ゆでにする。"]


def test_trailing_commas_are_dropped_but_commas_inside_strings_kept():
    text = '{"@type": "Recipe", "recipeIngredient": ["塩, こしょう 各少々", "卵 1個",], ' \
           '"recipeInstructions": ["卵を溶き, 塩を加える。",],}'
    recipe = parse_json_ld(text, "commas.json")
    assert [i.name for i in recipe.ingredients] == ["塩", "こしょう", "卵"]
    assert _steps(recipe) == ["卵を溶き, 塩を加える。"]


def test_json_syntax_error_inside_a_comment_wrapper_keeps_its_line():
    page = ('<html><head><script type="application/ld+json">\n<!--\n{"@type": "Recipe",\n'
            '"name": "x" "recipeInstructions": []}\n-->\n</script></head></html>')
    with pytest.raises(RecipeError) as raised:
        parse_html(page, "wrapped.html")
    assert raised.value.code == "E107" and raised.value.line == 4


def test_compact_iri_types_of_recipe_and_howto_section():
    text = json.dumps({"@context": {"schema": "https://schema.org/"}, "@type": "schema:Recipe",
                       "recipeInstructions": [{"@type": "schema:HowToSection", "name": "仕上げ", "itemListElement": [
                           {"@type": "schema:HowToStep", "text": "器に盛る。"}]}]}, ensure_ascii=False)
    assert _steps(parse_json_ld(text, "compact.json")) == ["器に盛る。"]


def test_bracketed_letter_header_in_json_ld_is_not_taken_for_an_html_tag():
    text = json.dumps({"@type": "Recipe", "recipeIngredient": ["<A>", "酒 大さじ1", "<b>塩</b> 少々"],
                       "recipeInstructions": "<p>Aを混ぜる。</p><p>塩をふる。</p>"}, ensure_ascii=False)
    recipe = parse_json_ld(text, "letter.json")
    assert _items(recipe) == [("酒", "大さじ1", ("A",)), ("塩", "少々", ("A",))]
    assert _steps(recipe) == ["Aを混ぜる。", "塩をふる。"]


def test_a_page_that_declares_shift_jis_but_is_utf8_is_read_as_utf8(tmp_path):
    page = _page('<div itemscope itemtype="https://schema.org/Recipe"><h1 itemprop="name">焼きなす</h1>'
                 '<p itemprop="recipeInstructions">なすを焼く。</p></div>').replace('charset="utf-8"', 'charset="Shift_JIS"')
    path = tmp_path / "mislabelled.html"
    path.write_bytes(page.encode("utf-8"))
    assert read_recipe(path).name == "焼きなす"


def test_a_page_that_declares_euc_jp_but_is_shift_jis_is_told_by_its_text(tmp_path):
    ld = json.dumps({"@type": "Recipe", "name": "焼きなす", "recipeIngredient": ["なす 2本", "しょうが 1かけ"],
                     "recipeInstructions": ["なすを焼いて皮をむく。", "しょうがをすりおろしてのせる。"]}, ensure_ascii=False)
    page = _page("", head=f'<script type="application/ld+json">{ld}</script>').replace('charset="utf-8"',
                                                                                       'charset="EUC-JP"')
    data = page.encode("cp932")
    with pytest.raises(UnicodeDecodeError):
        data.decode("euc_jp")
    path = tmp_path / "wrong-declaration.html"
    path.write_bytes(data)
    assert _steps(read_recipe(path)) == ["なすを焼いて皮をむく。", "しょうがをすりおろしてのせる。"]


def test_visible_text_needs_both_headings():
    page = _page("<h1>おにぎり</h1><h2>作り方</h2><ol><li>ごはんをにぎる。</li></ol>")
    with pytest.raises(RecipeError) as raised:
        parse_html(page, "steps-only.html")
    assert raised.value.code == "E107"


def test_visible_text_keeps_sub_headings_inside_the_steps():
    page = _page("<h1>親子丼</h1><h2>材料</h2><ul><li>鶏もも肉 1枚</li></ul><h2>作り方</h2>"
                 "<h3>下ごしらえ</h3><ol><li>鶏肉を切る。</li></ol><h3>煮る</h3><ol><li>だしで煮て卵でとじる。</li></ol>"
                 "<h2>関連レシピ</h2><ul><li>牛丼</li></ul>")
    assert _steps(parse_html(page, "sub.html")) == ["下ごしらえ", "鶏肉を切る。", "煮る", "だしで煮て卵でとじる。"]


def test_steps_with_the_number_on_its_own_line_in_recipe_data():
    recipe = parse_recipe_text("卵焼き\n[作り方]\n1\n卵を溶く。\n2\n焼いて巻く。\n", "alone.txt")
    assert [(s.n, s.text, s.line) for s in recipe.steps] == [(1, "卵を溶く。", 3), (2, "焼いて巻く。", 5)]


def test_tips_heading_in_bracketed_recipe_data_stays_in_the_steps():
    """The format says the [steps] section runs to the end; the analysis, not the reader, excludes tips."""
    recipe = parse_recipe_text("卵焼き\n[作り方]\n1. 卵を溶く。\n2. 焼く。\nコツ・ポイント\n弱火で焼く。\n", "tips.txt")
    assert recipe.steps[-1].text == "焼く。\nコツ・ポイント\n弱火で焼く。"


@pytest.mark.parametrize("heading", ["材料（2人分）", "＜材料＞", "【材料】2人前", "■材料", "材料　4人分"])
def test_ingredient_headings_as_pages_write_them(heading):
    recipe = parse_recipe_text(f"湯豆腐\n{heading}\n豆腐 1丁\n作り方\n豆腐を煮る。\n", "headings.txt")
    assert _items(recipe) == [("豆腐", "1丁", ())] and _steps(recipe) == ["豆腐を煮る。"]


def test_a_line_that_only_starts_with_a_heading_word_is_no_heading():
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text("湯豆腐\n材料を切る。\n作り方は簡単です。\n", "not-headings.txt")
    assert raised.value.code == "E105"


def test_boxed_mark_and_name_heads_a_group_of_ingredients():
    recipe = parse_recipe_text("炒め物\n[材料]\n豚肉 200g\n■合わせ調味料\nしょうゆ 大さじ1\n酒 大さじ1\n\n卵 1個\n"
                               "[作り方]\n1. 炒める。\n", "boxed.txt")
    assert _items(recipe) == [("豚肉", "200g", ()), ("しょうゆ", "大さじ1", ("■", "合わせ調味料")),
                              ("酒", "大さじ1", ("■", "合わせ調味料")), ("卵", "1個", ())]


def test_boxed_mark_that_also_marks_items_is_no_heading():
    recipe = parse_recipe_text("炒め物\n[材料]\n■豚肉 200g\n■塩こしょう\nキャベツ 1/4個\n[作り方]\n1. 炒める。\n",
                               "marks.txt")
    assert _items(recipe) == [("豚肉", "200g", ("■",)), ("塩こしょう", None, ("■",)), ("キャベツ", "1/4個", ())]


def test_visible_text_reads_a_description_list_of_ingredients_and_number_lines():
    page = _page("<h1>湯豆腐</h1><h2>材料</h2><dl><dt>豆腐</dt><dd>1丁</dd><dt>昆布</dt><dd>5cm</dd></dl><hr>"
                 "<h2>作り方</h2><p>1<br>鍋に昆布と水を入れる。</p><p>2<br>豆腐を入れて温める。</p>")
    recipe = parse_html(page, "dl.html")
    assert _items(recipe) == [("豆腐", "1丁", ()), ("昆布", "5cm", ())]
    assert _steps(recipe) == ["鍋に昆布と水を入れる。", "豆腐を入れて温める。"]


def test_iso_2022_jp_page_declared_by_meta_charset(tmp_path):
    page = _page('<div itemscope itemtype="https://schema.org/Recipe"><h1 itemprop="name">きんぴら</h1>'
                 '<p itemprop="recipeIngredient">ごぼう 1本</p><p itemprop="recipeInstructions">ごぼうを炒める。</p></div>')
    path = tmp_path / "jis.html"
    path.write_bytes(page.replace('charset="utf-8"', 'charset="ISO-2022-JP"').encode("iso2022_jp"))
    recipe = read_recipe(path)
    assert recipe.name == "きんぴら" and _steps(recipe) == ["ごぼうを炒める。"]


def test_instructions_flattened_into_one_numbered_line_are_split_at_their_numbers():
    text = json.dumps({"@type": "Recipe", "recipeInstructions": [
        "1. 玉ねぎを切る。 2. バターで炒める。 3. 牛乳を加えて煮る。"]}, ensure_ascii=False)
    assert _steps(parse_json_ld(text, "flat.json")) == ["玉ねぎを切る。", "バターで炒める。", "牛乳を加えて煮る。"]
    circled = json.dumps({"@type": "Recipe", "recipeInstructions": "①切る。②炒める。③①を盛る。"}, ensure_ascii=False)
    assert _steps(parse_json_ld(circled, "circled.json")) == ["切る。", "炒める。", "①を盛る。"]


@pytest.mark.parametrize("text", ["1. 切る。②の卵を入れる。",  # ② a reference: a particle follows
                                  "1. 切る。3. 焼く。",  # not the next number
                                  "鍋に入れる。2. 煮る。"])  # not numbered from its start
def test_a_number_inside_a_step_that_is_no_step_number_splits_nothing(text):
    document = json.dumps({"@type": "Recipe", "recipeInstructions": text}, ensure_ascii=False)
    assert len(parse_json_ld(document, "one.json").steps) == 1


def test_ld_json_type_with_a_charset_parameter_and_a_broken_block_before_the_recipe():
    ld = json.dumps({"@type": "Recipe", "name": "甘酒", "recipeInstructions": ["温める。"]}, ensure_ascii=False)
    page = _page("", head='<script type="application/ld+json">{"@type": "WebSite",</script>'
                          f'<script type="application/ld+json; charset=utf-8">{ld}</script>')
    assert parse_html(page, "param.html").name == "甘酒"


def test_a_page_fragment_saved_alone_is_read_as_html(tmp_path):
    path = tmp_path / "fragment.html"
    path.write_text('<div itemscope itemtype="https://schema.org/Recipe"><h2 itemprop="name">焼きいも</h2>'
                    '<p itemprop="recipeInstructions">さつまいもをオーブンで焼く。</p></div>', encoding="utf-8")
    assert read_recipe(path).name == "焼きいも"


def test_every_section_heading_row_reads_its_own_example():
    from kitchen_planner.analysis.phrases import _read_table
    from kitchen_planner.analysis.reader import _heading_kind

    path = Path(__file__).parents[1] / "vocab" / "reader" / "section_headings.tsv"
    rows = _read_table(path, ("ingredients", "steps", "after"))
    assert len(rows) >= 20
    for row in rows:
        assert _heading_kind(row.example) == row.meaning, (row.line, row.example)


def test_visible_headings_are_read_when_the_json_ld_holds_no_recipe():
    page = _page("<h1>ゆで卵</h1><h2>材料</h2><ul><li>卵 2個</li></ul><h2>作り方</h2><ol><li>卵を8分ゆでる。</li></ol>",
                 head='<script type="application/ld+json">{"@type": "BreadcrumbList", "itemListElement": []}</script>')
    recipe = parse_html(page, "crumbs.html")
    assert recipe.name == "ゆで卵" and _steps(recipe) == ["卵を8分ゆでる。"]


def test_step_numbers_given_as_list_items_of_their_own():
    text = json.dumps({"@type": "Recipe", "recipeInstructions": ["1", "米を研ぐ。", "2", "30分浸水させて炊く。"]},
                      ensure_ascii=False)
    assert _steps(parse_json_ld(text, "items.json")) == ["米を研ぐ。", "30分浸水させて炊く。"]


def test_an_item_whose_end_tag_is_omitted_ends_at_its_next_sibling_even_with_inline_elements_open():
    page = _page('<div itemscope itemtype="https://schema.org/Recipe"><h1 itemprop="name">冷しゃぶ</h1><ul>'
                 '<li itemprop="recipeIngredient">豚しゃぶ用肉 <b>200g'
                 '<li itemprop="recipeIngredient">レタス 4枚</ul>'
                 '<div itemprop="recipeInstructions">肉をゆでて冷ます。</div></div>')
    assert _items(parse_html(page, "omitted.html")) == [("豚しゃぶ用肉", "200g", ()), ("レタス", "4枚", ())]


@pytest.mark.parametrize("line", ["2人分", "4〜5人前", "作りやすい分量", "材料（2人分）", "＜材料＞"])
def test_servings_or_ingredients_heading_copied_into_the_list_is_no_ingredient(line):
    recipe = parse_recipe_text(f"湯豆腐\n[材料]\n{line}\n豆腐 1丁\n[作り方]\n豆腐を煮る。\n", "servings.txt")
    assert _items(recipe) == [("豆腐", "1丁", ())]


def test_a_servings_line_ends_the_group_before_it():
    recipe = parse_recipe_text("丼\n[材料]\n【A】\nしょうゆ 大さじ1\n2人分\nごはん 2杯\n[作り方]\n盛る。\n", "end.txt")
    assert _items(recipe) == [("しょうゆ", "大さじ1", ("A",)), ("ごはん", "2杯", ())]


def test_a_visible_ingredient_line_too_long_names_the_page_line():
    page = ("<html><body>\n<h1>汁</h1>\n<h2>材料</h2>\n<ul>\n<li>水 1l</li>\n<li>" + "塩" * 150 + " 少々</li>\n</ul>\n"
            "<h2>作り方</h2>\n<ol><li>煮る。</li></ol></body></html>")
    with pytest.raises(RecipeError) as raised:
        parse_html(page, "long.html")
    assert raised.value.code == "E114" and raised.value.line == 6
