"""Patterns of real recipe pages that the session-9 blind corpus (webstyle9: a school 家庭科 handout, live cooking-class
transcripts, Q&A forum answers, local-government 郷土料理 pages; opened for development in session 9) showed the
analysis missing: one named pattern per block, each backed by a vocab row or a small rule, with positive and negative
cases side by side (docs/analysis-errors-webstyle9.md gives the error classes, their counts and where else they occur).

Every sentence here was written for these tests; the corpus only showed which class of writing to look for.
"""

from __future__ import annotations

import pytest

from tests.test_stage_tables import stages, tasks_of  # noqa: F401 (a fixture)

# --------------------------------------------------------------------------
# Cloths and mats typed by use (spec section 1; sheets.tsv rows ふきん, ぬれぶきん (kind fabric), 巻きす (sheet)): a
# fabric cloth or a rolling mat that wraps, covers or lines something is U; a cloth that wipes, or that a hot pan is
# set on, stays T, and a paper cloth that wraps a food to blot it stays T.

CLOTHS_BY_USE = [
    ("ふきんで包んだふたをして、弱火で10分蒸す。", [("wrap", {"U:ふきん"}), ("cover", set()),
                                                   ("steam", {"C:low", "S:10分"})]),
    ("鍋の底にふきんを敷いて、器を並べる。", [("transfer", {"E:鍋", "U:ふきん"}), ("transfer", {"U:皿"})]),
    ("巻きすで包んで、形を整える。", [("wrap", {"U:巻きす"}), ("shape", set())]),
    ("ふきんでテーブルを拭く。", [("wipe", {"T:ふきん"})]),
    ("ぬれぶきんの上にフライパンを置く。", [("transfer", {"T:ぬれぶきん", "E:フライパン"})]),
    ("豆腐をキッチンペーパーで包む。", [("wrap", {"F:豆腐", "T:キッチンペーパー"})]),
]


@pytest.mark.parametrize("sentence, expected", CLOTHS_BY_USE)
def test_cloths_and_mats_are_typed_by_use(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# 戻す / もどす in the sense of rehydrating (水で戻す) or of room temperature (室温に戻す) is the listed 戻す as written
# (spec section 3: transfer; webstyle9 NOTES 10; V row 315 removed, 室温に戻す moved out of row 300). A soaking verb
# before it (水につけて戻す) is one marinate (result_verbs.tsv), and 室温に置く stays rest (置く for a time).

RETURNED_TO = [
    ("干ししいたけは水でもどして、軸を取る。", [("transfer", {"F:干し椎茸", "A:水"}), ("trim", set())]),
    ("卵とバターは常温に戻しておく。", [("transfer", {"F:卵", "A:バター"})]),
    ("干ししいたけはぬるま湯につけて戻す。", [("marinate", {"F:干し椎茸", "A:ぬるま湯"})]),
    ("バターは室温に置いてやわらかくする。", [("rest", {"A:バター"})]),
]


@pytest.mark.parametrize("sentence, expected", RETURNED_TO)
def test_modosu_is_the_listed_transfer(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# Dividing a mass into portions to shape them (生地を8等分して丸める, 6等分して…にぎる) is part of the shaping
# (portion_verbs.tsv row 等分): one shape on the division's codes. With another operation between (4等分し、手に油を
# 塗って…) or alone (かぼちゃを4等分する), 等分する stays cut (V row 415); 4等分に切る is the cut 切る.

PORTIONED_TO_SHAPE = [
    ("生地を8等分して丸め、手で平らにのばす。", [("shape", {"F:生地"}), ("shape", set())]),
    ("6等分して、両手で空気を抜きながら小判形にまとめる。", [("shape", set())]),
    ("タネを4等分し、手にサラダ油を塗ってから丸める。", [("cut", {"F:タネ"}), ("spread", {"A:サラダ油"}),
                                                  ("shape", set())]),
    ("かぼちゃを4等分する。", [("cut", {"F:かぼちゃ"})]),
]


@pytest.mark.parametrize("sentence, expected", PORTIONED_TO_SHAPE)
def test_portions_divided_for_shaping_are_one_shape(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# 水分を飛ばす (drying a food on the heat) is no boiling off: spec section 3 lists (アルコールを) 飛ばす under boil, and
# V row 174 keeps アルコール, 酒 and 酸味 as its objects (webstyle6 m06), not 水分 / 水気 (webstyle9 NOTES 12).

DRYING_ON_THE_HEAT = [
    ("湯を切り、鍋を弱火にかけて水分をとばす。", [("drain", set()), ("heat", {"E:鍋", "C:low"})]),
    ("ふたを取って水分を飛ばし、皿に取る。", [("cover", set()), ("transfer", {"U:皿"})]),
    ("酒を加えてアルコールを飛ばす。", [("add", {"A:酒"}), ("boil", set())]),
]


@pytest.mark.parametrize("sentence, expected", DRYING_ON_THE_HEAT)
def test_drying_off_moisture_is_no_boil(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# A relative clause of the operation just instructed restates it (spec 3a rules 2a, 13; webstyle9 NOTES 13):
# 玉ねぎを切り、切った玉ねぎを… is one cut, also across a sentence of its step (「…切る。肉を切ったまな板は…」), when
# its foods are those of that operation (or, where it named none, foods named before). With another operation
# between, on a food named for the first time, or opening a new step (the earlier step's product: webstyle/frozen
# a14 4 codes it, webstyle9 q04 6 does not), it is a task again (rule 12).

RELATIVE_RESTATING = [
    ("玉ねぎを切り、切った玉ねぎをボウルに入れる。", [("cut", {"F:玉ねぎ"}), ("add", {"F:玉ねぎ", "U:ボウル"})]),
    ("玉ねぎを炒め、切ったトマトを加える。", [("stir_fry", {"F:玉ねぎ"}), ("cut", {"F:トマト"}),
                                            ("add", {"F:トマト"})]),
]


@pytest.mark.parametrize("sentence, expected", RELATIVE_RESTATING)
def test_a_relative_clause_of_the_operation_just_instructed_restates_it(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


def _recipe_tasks(steps: list[str]) -> list[list[tuple[str, set[str]]]]:
    from kitchen_planner.analysis.pipeline import analyze_recipe
    from kitchen_planner.analysis.reader import parse_recipe_text

    text = "テスト\n[ingredients]\n卵 3個\n豚肉 200g\n玉ねぎ 1個\n[steps]\n" + \
        "".join(f"{n}. {s}\n" for n, s in enumerate(steps, 1))
    analysis = analyze_recipe(parse_recipe_text(text, "<relative restating>"))
    return [[(t.operation, {f"{c.type.value}:{c.word}" for c in t.codes}) for s in step.sentences for t in s.tasks]
            for step in analysis.steps]


def test_a_relative_clause_restates_across_sentences_of_its_step():
    tasks = _recipe_tasks(["卵焼き器に卵液を流し、手前に巻く。巻いた卵を奥に寄せ、残りの卵液を流す。",
                           "豚肉を切る。豚肉を切った包丁を洗う。"])
    assert [op for op, _ in tasks[0]] == ["pour", "wrap", "transfer", "pour"]
    assert [op for op, _ in tasks[1]] == ["cut", "wash"]
    # opening a new step, it names the earlier step's product: a task (webstyle/frozen a14 4, 「2回目以降巻いた卵を」)
    next_step = _recipe_tasks(["卵焼き器に卵液を流し、手前に巻く。", "巻いた卵を奥に寄せる。"])
    assert [op for op, _ in next_step[1]] == ["wrap", "transfer"]
    # another operation in between: the relative clause is a task again
    again = _recipe_tasks(["卵を巻き、油をひく。巻いた卵を奥に寄せる。"])
    assert [op for op, _ in again[0]] == ["wrap", "add", "wrap", "transfer"]
    # a food named for the first time was not the object of the cut just instructed: a cut of its own
    first_named = _recipe_tasks(["豚肉を広げる。ひと口大に切る。", "半分に切った大葉を豚肉の上にのせる。"])
    assert [op for op, _ in first_named[1]] == ["cut", "transfer"]


# --------------------------------------------------------------------------
# A transcript's video timestamp opening a step ([03:10] …, ［05:40］…, (1:02:30) …) is a step opener like a step number:
# no sentence of the step (reader._without_timestamp; webstyle9 NOTES 2). A time inside the text stays.

def test_a_timestamp_opening_a_step_is_no_sentence():
    from kitchen_planner.analysis.reader import parse_recipe_text

    text = "テスト\n[材料]\n玉ねぎ 1個\n[作り方]\n[03:10] 玉ねぎは薄切りにします。\n［05:40］ 鍋で炒めます。\n" \
        "(1:02:30) 3:00になったら火を止めます。\n"
    steps = parse_recipe_text(text, "<timestamps>").steps
    assert [s.text for s in steps] == ["玉ねぎは薄切りにします。", "鍋で炒めます。", "3:00になったら火を止めます。"]
    assert [s.n for s in steps] == [1, 2, 3]


# --------------------------------------------------------------------------
# A topic written as a list (薄力粉とベーキングパウダーは…, 小麦粉、砂糖、塩は…) before a verb in no table (ふるう) is the
# next operation's object, every food of the list, as a single topic is (rules 2b, 5; webstyle9 NOTES 14). A
# cookware topic (ボウルと泡立て器は) is no food and goes with its own clause.

LISTED_TOPICS = [
    ("薄力粉とベーキングパウダーはふるってから入れる。", [("add", {"F:薄力粉", "F:ベーキングパウダー"})]),
    ("小麦粉、砂糖、塩はふるってから加える。", [("add", {"F:小麦粉", "A:砂糖", "A:塩"})]),
    ("小麦粉はふるってから加える。", [("add", {"F:小麦粉"})]),
]


@pytest.mark.parametrize("sentence, expected", LISTED_TOPICS)
def test_a_listed_topic_before_an_unlisted_verb_goes_to_the_next_operation(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected


# --------------------------------------------------------------------------
# うぶ毛 / 産毛 (the fuzz of edamame or peaches) is a part removed like ヘタ or 筋: 取る with it is trim (V row 144
# objects; spec section 3 "(ヘタ・芯・種・筋・背ワタ・石づきを) 取る", not exhaustive; webstyle9 NOTES 11).

FUZZ_REMOVED = [
    ("キャベツは塩で揉み、うぶ毛を取る。", [("knead", {"F:キャベツ", "A:塩"}), ("trim", set())]),
    ("じゃがいもは産毛を取る。", [("trim", {"F:じゃがいも"})]),
    ("アクを取る。", [("skim", set())]),
]


@pytest.mark.parametrize("sentence, expected", FUZZ_REMOVED)
def test_removing_the_fuzz_is_trim(stages, sentence, expected):
    assert tasks_of(stages, sentence) == expected
