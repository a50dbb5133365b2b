"""Ways of writing that keep a step's meaning give the same tasks (spec/motion-codes.md section 1).

A word is matched on its dictionary form, script variants are one word, and quantities are not codes: a step
written with furigana, old kanji, kanji numerals, full-width digits, another politeness level or broken across
lines is the same step.  The negatives are words that only look like a variant and must stay as written.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from kitchen_planner.analysis.kana_verbs import homophone_verbs
from kitchen_planner.analysis.morphology import kana_spelling, reading_spellings, tokenize
from kitchen_planner.analysis.pipeline import analyze_text, load_default_vocabulary
from kitchen_planner.analysis.variants import (digits_in_quantities, drop_furigana, fold_old_kanji,
                                               join_broken_lines, kanji_value, normalise_step)

ROOT = Path(__file__).resolve().parent.parent
INGREDIENTS = "豚肉 200g\n玉ねぎ 1個\n卵 2個\n塩 少々\nサラダ油 大さじ1\n"


def _tasks(step: str) -> list[tuple[str, tuple[tuple[str, str], ...]]]:
    """The tasks of a one-step recipe: operation and its codes as (type, word), in order."""
    analysis = analyze_text(f"テスト\n[材料]\n{INGREDIENTS}\n[作り方]\n1. {step}\n")
    return [(task.operation, tuple((code.type.value, code.word) for code in task.codes))
            for task in analysis.steps[0].tasks]


# --------------------------------------------------------------------------
# Same tasks as the plain form

SAME_AS_PLAIN = [
    # furigana: a reading in brackets after the kanji word it reads
    ("鍋（なべ）にサラダ油を熱し、豚肉（ぶたにく）を中火（ちゅうび）で炒める。", "鍋にサラダ油を熱し、豚肉を中火で炒める。"),
    ("包丁(ほうちょう)で玉ねぎを切る。", "包丁で玉ねぎを切る。"),
    ("豚肉は一口（ひとくち）大に切る。", "豚肉は一口大に切る。"),  # furigana inside a word (一口大)
    # kanji numerals, with 十/百 or positional, and full-width digits
    ("弱火で十五分煮る。", "弱火で15分煮る。"),
    ("そのまま一〇分置く。", "そのまま10分置く。"),
    ("オーブンを百八十度に予熱する。", "オーブンを180度に予熱する。"),
    ("十分ほど煮る。", "10分ほど煮る。"),
    ("塩を大さじ二加える。", "塩を大さじ2加える。"),
    ("中火で３分焼く。", "中火で3分焼く。"),
    ("全体を二回混ぜる。", "全体を2回混ぜる。"),
    # old kanji forms (旧字体)
    ("豚肉を燒く。", "豚肉を焼く。"),
    ("鹽をふる。", "塩をふる。"),
    # a sentence broken across lines after a comma
    ("鍋にサラダ油を熱し、\n豚肉を炒める。", "鍋にサラダ油を熱し、豚肉を炒める。"),
    ("焼き色がついたら、\n裏返して弱火で3分焼く。", "焼き色がついたら、裏返して弱火で3分焼く。"),
    ("豚肉を、\n中火で炒める。", "豚肉を、中火で炒める。"),
    # kana spellings of kanji words (children's recipes): nouns and heat words by their reading, kana verbs
    # UniDic reads as a homophone (くわえる: 銜える), verbal nouns with する split into particles (かね|つ|する)
    ("なべにサラダあぶらをいれる。", "鍋にサラダ油を入れる。"),
    ("ぶたにくをちゅうびでいためる。", "豚肉を中火で炒める。"),
    ("れいぞうこで30分ひやす。", "冷蔵庫で30分冷やす。"),
    ("たまねぎをくわえて、いためる。", "玉ねぎを加えて、炒める。"),
    ("しおをくわえます。", "塩を加えます。"),
    ("なべをかねつする。", "鍋を加熱する。"),
    ("みずがにたったら、よわびにする。", "水が煮立ったら、弱火にする。"),
    ("ひをとめて、ふたをする。", "火を止めて、蓋をする。"),  # a verb phrase with a noun: ひ|を|とめ (ひ read as 碑)
    ("フライパンをねっし、ぶたにくをいれる。", "フライパンを熱し、豚肉を入れる。"),  # ねっ|し (練る) is 熱する
    # politeness: plain, polite and request forms of the same verb
    ("豚肉を炒めます。", "豚肉を炒める。"),
    ("豚肉を炒めてください。", "豚肉を炒める。"),
    ("玉ねぎを加えて混ぜます。", "玉ねぎを加えて混ぜる。"),
]


@pytest.mark.parametrize("variant, plain", SAME_AS_PLAIN)
def test_variant_gives_the_plain_forms_tasks(variant, plain):
    expected = _tasks(plain)
    assert expected, f"the plain form {plain!r} gives no task: the pair tests nothing"
    assert _tasks(variant) == expected


# --------------------------------------------------------------------------
# Words that only look like a variant stay distinct


def test_enough_is_not_ten_minutes():
    """十分に冷ます is じゅうぶん (enough): no duration; 十分ほど煮る is ten minutes."""
    assert normalise_step("十分に冷ます。") == "十分に冷ます。"
    assert normalise_step("十分ほど煮る。") == "10分ほど煮る。"
    assert not any(word == "10分" for _, codes in _tasks("十分に冷ます。") for _, word in codes)


@pytest.mark.parametrize("text", ["一口大に切る。", "一度に加える。", "二度揚げする。", "三つ葉を散らす。", "七味をふる。",
                                  "ごま油を一回しかける。", "鍋一杯に水を張る。"])
def test_words_that_begin_with_a_numeral_stay(text):
    assert digits_in_quantities(text) == text


def test_a_bracketed_explanation_is_not_furigana():
    """Only kana that read the word before them are dropped: an explanation in kana stays."""
    assert drop_furigana("卵（といたもの）を加える。") == "卵（といたもの）を加える。"
    assert drop_furigana("だし（かつお）を注ぐ。") == "だし（かつお）を注ぐ。"
    assert drop_furigana("玉ねぎ（たまねぎ）を切る。") == "玉ねぎを切る。"
    assert drop_furigana("塩（しお）をふる。") == "塩をふる。"


def test_a_line_ending_a_sentence_still_splits():
    """Only a line ending at a comma continues; one ending in 。 or with no mark is a sentence of its own."""
    assert join_broken_lines("熱し、\n炒める。") == "熱し、炒める。"
    assert join_broken_lines("熱する。\n炒める。") == "熱する。\n炒める。"
    assert join_broken_lines("材料を切る\n炒める。") == "材料を切る\n炒める。"


def test_old_kanji_fold_only_old_forms():
    assert fold_old_kanji("燒き目をつけ、鹽をふる") == "焼き目をつけ、塩をふる"
    assert fold_old_kanji("焼き目をつけ、塩をふる") == "焼き目をつけ、塩をふる"


def test_a_kana_reading_two_operations_share_is_no_answer():
    """あげる is 揚げる (deep_fry) or 上げる (heat, lift): reading alone cannot choose, so 火からあげる is no deep_fry."""
    vocabulary = load_default_vocabulary()
    verb = next(m for m in tokenize("火からあげる。") if m.pos1 == "動詞")
    assert homophone_verbs(vocabulary, verb) == ()
    assert not any(operation == "deep_fry" for operation, _ in _tasks("火からあげる。"))
    meant = next(m for m in tokenize("にんじんをくわえる。") if m.pos1 == "動詞")
    assert {entry.attribute("operation") for entry in homophone_verbs(vocabulary, meant)} == {"add"}
    written = next(m for m in tokenize("にんじんを加える。") if m.pos1 == "動詞")
    assert homophone_verbs(vocabulary, written) == ()  # a verb in kanji is read by its key, not its reading


def test_kana_spellings_keep_katakana_and_skip_one_kana_words():
    """Katakana is not folded (カラメル is not からめる): a katakana word has no kana spelling; a one-kana reading
    (湯: ゆ) is a particle or syllable too often to be indexed."""
    assert kana_spelling("フライパン") == ""
    assert kana_spelling("サラダ油") == "サラダあぶら"
    vocabulary = load_default_vocabulary()
    hot_water = [entry for entry in vocabulary.lookup_word("湯") if entry.word == "湯"]
    assert hot_water and all(len(spelling) >= 2 for entry in hot_water for spelling in reading_spellings(entry))
    assert "mix" not in [operation for operation, _ in _tasks("カラメルをかける。")]  # からめる would be mix


@pytest.mark.parametrize("text, word", [("ラップなしでレンジにかける。", "梨"),  # なし: 無し (without)
                                        ("煮沸消毒した瓶に入れる。", "豚タン"),  # し|た (did) is not 舌
                                        ("さらに3分焼く。", "皿")])  # さらに (more) is not 皿
def test_a_homophone_keeps_its_own_reading(text, word):
    """A kana word UniDic reads as another word of the same sound is not matched by the table word's reading."""
    assert not any(code_word == word for _, codes in _tasks(text) for _, code_word in codes)


def test_once_stays_once():
    """一回 and 一度 (once) are adverbs, not counts: they keep their kanji (二回 is a count)."""
    assert digits_in_quantities("一回取り出して混ぜる。") == "一回取り出して混ぜる。"
    assert digits_in_quantities("二回混ぜる。") == "2回混ぜる。"


@pytest.mark.parametrize("numeral, value", [("十五", 15), ("三〇〇", 300), ("百八十", 180), ("二百", 200), ("十", 10),
                                            ("千五百", 1500), ("五", 5), ("二三百", None)])
def test_kanji_value(numeral, value):
    assert kanji_value(numeral) == value


# --------------------------------------------------------------------------
# The perturbation tool: deterministic, and the gold follows the text


def _perturb_module():
    spec = importlib.util.spec_from_file_location("perturb_corpus", ROOT / "tools" / "perturb_corpus.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_perturbation_is_seeded_and_the_gold_follows():
    perturb = _perturb_module()
    text = "弱火で15分煮て、1と2を加えます。"
    first = perturb.transform_text(text, "kanji-numerals", 11)
    assert first == perturb.transform_text(text, "kanji-numerals", 11)
    assert "1と2" in first  # step references are not quantities
    rewritten = perturb.kanji_numerals("15分", 11)
    assert rewritten in first
    assert perturb.adjust_gold('[simmer, "S:15分"]', "kanji-numerals", 11) == f'[simmer, "S:15分|{rewritten}"]'
    assert perturb.politeness("豚肉を炒める。", "polite") == "豚肉を炒めます。"
    assert perturb.politeness("豚肉を炒めます。", "request") == "豚肉を炒めてください。"
    assert perturb.hiragana("玉ねぎを炒める。") == "たまねぎをいためる。"


def test_a_step_broken_after_a_comma_stays_one_step():
    """One step a line (no numbers), and a JSON-LD instruction text: a line ending in 、 continues the step; a line
    ending in 。 still ends it."""
    from kitchen_planner.analysis.reader import parse_json_ld, parse_recipe_text

    text = "テスト\n[材料]\n豚肉 200g\n[作り方]\n鍋に油を熱し、\n豚肉を炒める。\n火を止める。\n"
    assert [step.text for step in parse_recipe_text(text).steps] == ["鍋に油を熱し、\n豚肉を炒める。", "火を止める。"]
    data = ('{"@type": "Recipe", "name": "テスト", "recipeIngredient": ["豚肉 200g"], '
            '"recipeInstructions": "鍋に油を熱し、\\n豚肉を炒める。\\n火を止める。"}')
    assert [step.text for step in parse_json_ld(data).steps] == ["鍋に油を熱し、\n豚肉を炒める。", "火を止める。"]
