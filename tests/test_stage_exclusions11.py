"""Exclusions, session 11: sentence shapes whose reason the gold files of two or more development corpora (or the
spec) agree on, found among the exclusion errors of webstyle10/dev and the other development corpora (spec section
2, 3a rules 8, 9, 16).  The grouping of every error, and the shapes left alone as gold disagreements, are in
docs/analysis-exclusions-session11.md.

Every sentence here was written for these tests in the pattern (no recipe line copied).  Each block names its shape
and has negative cases beside the positive ones.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from kitchen_planner.analysis import sequencing  # noqa: E402
from kitchen_planner.analysis.phrases import default_phrases  # noqa: E402
from kitchen_planner.analysis.pipeline import analyze_text  # noqa: E402
from kitchen_planner.types import Exclusion  # noqa: E402
from sentence_cases import second_sentence  # noqa: E402

_INGREDIENTS = ("テスト\n[材料]\n卵 2個\n塩 少々\n水 200ml\nじゃがいも 2個\n鶏もも肉 1枚\nキャベツ 1/4個\n"
                "砂糖 大さじ1\nしょうゆ 大さじ1\nみりん 大さじ1\n牛乳 100ml\nパセリ 少々\nえび 8尾\n")
_RECIPE = _INGREDIENTS + "[作り方]\n1. 鍋に水を入れる。{}\n"


def _sentence(sentence: str):
    return second_sentence(_RECIPE, sentence)


def _reason(sentence: str) -> Exclusion | None:
    return _sentence(sentence).excluded


# --------------------------------------------------------------------------
# The words that make a condition besides conditionals.tsv (vocab/phrases/condition_words.tsv) serve both the
# sequencer (a token あれ|ば, 場合, なら, or one ending in けれ|ば opens a condition) and the exclusion stage (a
# shortage's conditional, 少なくなったら, keeps a sentence only when it is the sentence's only condition).
CONDITION_WORDS = [
    ("パセリがあれば散らす。", Exclusion.CONDITIONAL),  # あれ|ば: an option (rule 8)
    ("味が薄ければ塩を足す。", Exclusion.CONDITIONAL),  # 薄けれ|ば: a judgement
    ("汁気が少なくなったら火を止める。", None),  # negative: a shortage alone is a temporal clause (spec section 2)
    ("汁気が少なくなって固い場合は、火を止める。", Exclusion.CONDITIONAL),  # 場合: another condition
    ("焦げそうなら火を止める。", Exclusion.CONDITIONAL),  # なら
]


@pytest.mark.parametrize("sentence, expected", CONDITION_WORDS)
def test_condition_words_open_a_condition(sentence, expected):
    assert _reason(sentence) is expected


def test_the_sequencers_marker_filter_is_read_from_the_condition_words_table():
    table = default_phrases()["condition_words"]
    assert {"あれ", "なけれ", "場合", "なら"} <= sequencing._OTHER_MARKERS
    assert sequencing._OTHER_MARKERS == {p.removesuffix("ば") for p in table.patterns("word")}
    assert set(sequencing._MARKER_ENDINGS) == {"ければ", "けれ"}


# --------------------------------------------------------------------------
# A wish that the text helps (参考になれば幸いです) is a comment only where it names nothing a reference points to
# (vocab/phrases/pointers.tsv: レシピ, ページ, 記事, リンク, 動画, こちら) and no link (spec 3a rule 16).
POINTERS = [
    ("参考になれば幸いです。", Exclusion.COMMENT),
    ("お役に立てれば幸いです。", Exclusion.COMMENT),
    ("下味のつけ方は前の記事を参考にしてください。", Exclusion.REFERENCE),  # negative: 記事 is pointed to
    ("包み方は動画を参考にしてね。", Exclusion.REFERENCE),
]


@pytest.mark.parametrize("sentence, expected", POINTERS)
def test_a_wish_to_help_is_a_comment_unless_it_points_somewhere(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# Repeating the steps before (remark_shapes.tsv repeat: 繰り返す as the predicate of a sentence with no operation) is
# no new action: a comment, not no-cooking (gold webstyle9/dev l07 6, webstyle10/dev k06 6 and NOTES 5).  The verb
# as an adverb beside an operation (繰り返し焼く) keeps the sentence.
REPEAT = [
    ("これを3回繰り返す。", Exclusion.COMMENT),
    ("生地がなくなるまでくり返してください。", Exclusion.COMMENT),
    ("同じ作業を2回繰返す。", Exclusion.COMMENT),
    ("同じように繰り返し焼く。", None),  # negative: an operation instructed
]


@pytest.mark.parametrize("sentence, expected", REPEAT)
def test_repeating_the_steps_before_is_a_comment(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# What is left (remark_shapes.tsv leftover, 残りは as the topic) with no operation is advice after the fact, a
# comment, under a condition word too (〜にでもして: gold webstyle10/dev s07 2, s06 6; webstyle/frozen b06 3).  An
# instruction on the rest of a food (残りの卵を加える, 残りは鍋に加えて混ぜる) is kept.
LEFTOVER = [
    ("残りは翌朝のスープにでもしてね。", Exclusion.COMMENT),
    ("残りはお弁当にでもどうぞ。", Exclusion.COMMENT),
    ("残りは冷凍して保存してください。", Exclusion.COMMENT),
    ("残りの卵を加える。", None),  # negative: an operation on the rest
    ("残りは鍋に加えて混ぜる。", None),  # negative
]


@pytest.mark.parametrize("sentence, expected", LEFTOVER)
def test_what_is_left_is_advice_after_the_fact(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# An option's ば (あれば, なければ: conditionals.tsv framing) opens no consequence: 「…し、背ワタがあれば取る」 is an
# optional clause in a sentence with another action, kept (spec 3a rule 8; gold webstyle10/dev d05 1), not a
# consequence explained (〜ば, then no operation).  A hypothetical ば (切れば) still explains one; an option alone is
# still conditional.
OPTION_CLAUSE = [
    ("鶏もも肉は水気を拭き、余分な脂があれば除く。", None),
    ("えびは殻をむき、背ワタがあれば取る。", None),
    ("よく冷やしてから切れば、きれいに切れます。", Exclusion.COMMENT),  # negative: a consequence
    ("パセリがあれば散らす。", Exclusion.CONDITIONAL),  # negative: the only action optional
]


@pytest.mark.parametrize("sentence, expected", OPTION_CLAUSE)
def test_an_options_ba_opens_no_consequence(sentence, expected):
    assert _reason(sentence) is expected


def test_the_action_beside_an_optional_clause_keeps_its_task():
    sentence = _sentence("鶏もも肉は水気を拭き、余分な脂があれば除く。")
    assert sentence.excluded is None and sentence.tasks[0].operation == "wipe"


# --------------------------------------------------------------------------
# A check of the state with a probe (竹串を刺して…出ればOK) is no-cooking, as tasting (gold webstyle6/dev b02,
# webstyle8/dev b03, webstyle10/dev d03 8, s07 7 and NOTES 7): also where the probe names its tool with で (竹串で
# 刺して) and where what is seen is 何も (何もついてこなければ), in a sentence with no task.  A state approved with no
# probe is a comment (session 10); a task in a clause before the probe keeps the sentence (gold webstyle10 NOTES 7:
# a skewer check inside a sentence with an action is kept).
PROBE = [
    ("竹串で刺して、何もついてこなければOK。", Exclusion.NO_COOKING),
    ("レンジを止めて、つまようじで刺して生地がつかなければOKです。", Exclusion.NO_COOKING),
    ("竹串を刺して、何もついてこなければ蒸し上がりです。", Exclusion.NO_COOKING),
    ("表面にツヤがあればOKです。", Exclusion.COMMENT),  # negative: no probe
    ("フライパンで焼いて、焼き色がつけばOK。", None),  # negative: で names the pan of a task
    ("ふたをして3分蒸し、竹串を刺して何もついてこなければ蒸し上がり。", None),  # negative: tasks before the probe
]


@pytest.mark.parametrize("sentence, expected", PROBE)
def test_a_probe_check_is_no_cooking(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# A description of what happens (〜が…します, no operation) may open on a て-clause with its own subject that has
# a を-object (パン粉が牛乳を吸って、タネがしっとりします): the object is the subject's, no act of the cook's, so the
# sentence is a comment (gold webstyle10/dev v01 3; the shape of session 7's descriptions).  A て-clause with no
# subject of its own (指で押して、…) is the cook's act: not read as a description.
DESCRIPTION = [
    ("パン粉が牛乳を吸って、タネがしっとりします。", Exclusion.COMMENT),
    ("片栗粉が水分を吸って、生地が少しもちっとします。", Exclusion.COMMENT),
    ("指で押して、弾力が出てきます。", Exclusion.NO_COOKING),  # negative: the cook's act, no description
]


@pytest.mark.parametrize("sentence, expected", DESCRIPTION)
def test_a_clause_with_its_own_subject_is_no_act_of_the_cook(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# A variant for some readers: a topic or case naming an allergy (remark_shapes.tsv information) before a comma, then
# a verb predicate (〜に代えてください, 〜を選んでください, 〜を使うこともできます) is an action that hangs on their
# case, conditional (spec section 2; gold webstyle10/dev v01 2, v02 10, v07 10), not an allergy note.  An allergy
# label line, or a request whose allergy word is not in the opening topic, stays a comment.
VARIANT = [
    ("卵アレルギーのお子さんには、卵を同量の豆腐に代えてください。", Exclusion.CONDITIONAL),
    ("乳アレルギーの場合は、牛乳を豆乳にしてください。", Exclusion.CONDITIONAL),
    ("小麦アレルギーのある方は、しょうゆの代わりにたまりしょうゆを使うこともできます。", Exclusion.CONDITIONAL),
    ("アレルギー表示：卵、乳、小麦", Exclusion.COMMENT),  # negative: a label line
    ("しょうゆの原材料については、各メーカーのアレルギー表示をご確認ください。", Exclusion.COMMENT),  # negative
]


@pytest.mark.parametrize("sentence, expected", VARIANT)
def test_a_variant_for_readers_with_an_allergy_is_conditional(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# A note's label opens a sentence and ends none (webstyle8, webstyle9 and webstyle10 NOTES; spec 3a rule 8's ※
# notes): a ※ mark, or a tips.tsv label in brackets (【注意】, 【ポイント】, 【メモ】), is no step title (rule 9); the
# sentence is judged by its content (【注意】…加えること keeps its add; a ※ remark is a comment).  A heading in
# brackets (【下ごしらえ】) is still split off as not-procedure.
def _first_step(text: str):
    return analyze_text(_INGREDIENTS + "[作り方]\n1. " + text + "\n").steps[0].sentences


NOTE_LABELS = [
    ("【注意】卵は常温に戻してから加えること。", [None]),
    ("※使用するしょうゆには、小麦を含むものがあります。", [Exclusion.COMMENT]),
    ("【メモ】冷凍で2週間保存できます。", [Exclusion.COMMENT]),
    ("【ポイント】強火で一気に焼くと香ばしく仕上がります。", [Exclusion.COMMENT]),
    ("【下ごしらえ】じゃがいもは皮をむいて切る。", [Exclusion.NOT_PROCEDURE, None]),  # negative: a heading
]


@pytest.mark.parametrize("text, expected", NOTE_LABELS)
def test_a_notes_label_opens_a_sentence_and_ends_none(text, expected):
    assert [s.excluded for s in _first_step(text)] == expected


def test_the_instruction_under_a_caution_label_keeps_its_task():
    (sentence,) = _first_step("【注意】卵は常温に戻してから加えること。")
    assert "add" in [t.operation for t in sentence.tasks]
