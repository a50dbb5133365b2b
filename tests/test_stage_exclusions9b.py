"""Exclusions, session 9 (second pass): sentence shapes seen on webstyle9/dev (school handouts, transcribed
classes, Q&A answers, local-government pages) that decide whether and why a sentence is left out (spec section 2,
3a rules 1, 8, 9).

Every sentence here was written for these tests; the corpus only showed which shape of sentence to look for.  Each
block names its shape and has negative cases beside the positive ones.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from kitchen_planner.analysis.pipeline import analyze_text  # noqa: E402
from kitchen_planner.types import Exclusion  # noqa: E402
from sentence_cases import second_sentence  # noqa: E402

_INGREDIENTS = ("テスト\n[材料]\n卵 2個\n塩 少々\n水 200ml\nじゃがいも 2個\n鶏もも肉 1枚\nキャベツ 1/4個\n"
                "砂糖 大さじ1\n")
_RECIPE = _INGREDIENTS + "[作り方]\n1. 鍋に水を入れる。{}\n"


def _reason(sentence: str) -> Exclusion | None:
    return second_sentence(_RECIPE, sentence).excluded


def _first_step(step_text: str):
    return analyze_text(_INGREDIENTS + "[作り方]\n" + step_text + "\n").steps[0].sentences


# --------------------------------------------------------------------------
# A clock time opening a transcribed step (「[03:10] …」, a stream's archive) says where the video is: like a step
# number it is no sentence and no heading (rules 1, 9); a title in the same brackets is still a heading.

def test_a_timestamp_opening_a_step_is_no_heading():
    sentences = _first_step("[03:10] じゃがいもは皮をむいて、一口大に切ってください。")
    assert [s.excluded for s in sentences] == [None]
    assert [t.operation for t in sentences[0].tasks] == ["peel", "cut"]
    assert "03:10" not in sentences[0].text


def test_a_bracketed_title_is_still_a_heading():
    sentences = _first_step("[下ごしらえ] じゃがいもは皮をむいて、一口大に切ってください。")
    assert sentences[0].excluded is Exclusion.NOT_PROCEDURE
    assert [t.operation for t in sentences[1].tasks] == ["peel", "cut"]


# --------------------------------------------------------------------------
# A check of the food's state (rule 8, as tasting: no-cooking): a probe in a て-clause, then what is seen under a
# conditional form with its own subject, then a noun naming the state found.  A temporal clause of an operation
# (湯が沸いたら) keeps its task; a state with no probe (竹串がすっと通ればOK) is a guide, a comment.
CHECKS = [
    ("菜箸の先に卵液を少しつけて、ジュッと音がすれば適温です。", Exclusion.NO_COOKING),
    ("竹串を刺して、澄んだ汁が出てきたら蒸し上がりです。", Exclusion.NO_COOKING),
    ("菜箸を油に入れて、細かい泡が出たら170℃くらいの合図。", Exclusion.NO_COOKING),
    ("竹串がすっと通ればOK。", Exclusion.COMMENT),
]


@pytest.mark.parametrize("sentence, expected", CHECKS)
def test_a_check_of_the_state_is_no_cooking(sentence, expected):
    assert _reason(sentence) is expected


def test_a_temporal_clause_after_a_probe_keeps_its_tasks():
    sentence = second_sentence(_RECIPE, "卵を割り入れて、白身が固まったら火を止める。")
    assert sentence.excluded is None
    assert [t.operation for t in sentence.tasks] == ["crack", "heat_off"]


# --------------------------------------------------------------------------
# Clean-up after the dish is eaten or served is after the fact (rule 8, remark_shapes.tsv aftermeal): after 試食
# (a class tasting what it cooked) whatever it names, and washing up with no food right after the dish is served; the
# same wash before the dish is done is no such thing, and a wash of a food after serving is kept.

def test_clean_up_after_tasting_is_a_comment():
    assert _reason("試食がすんだら、使った道具を洗って、ふきんでふいて元の場所に戻す。") is Exclusion.COMMENT
    assert _reason("使った道具を洗って、ふきんでふいて元の場所に戻す。") is not Exclusion.COMMENT  # no meal named


def test_washing_up_after_serving_is_a_comment():
    sentences = _first_step("器に盛り付ける。フライパンは冷めてから洗う。")
    assert [s.excluded for s in sentences] == [None, Exclusion.COMMENT]
    kept = _first_step("鍋に水を入れる。フライパンは冷めてから洗う。")  # nothing served yet
    assert kept[1].excluded is not Exclusion.COMMENT
    food = _first_step("器に盛り付ける。キャベツを水で洗う。")  # a food washed: an instruction
    assert food[1].excluded is None


def test_a_state_seen_with_no_probe_is_no_check():
    assert _reason("白っぽくなって、ボウルにくっつくくらいの粘りが出たらOKです。") is not Exclusion.NO_COOKING


def test_washing_with_no_cookware_named_after_no_serving_is_kept():
    sentences = _first_step("キャベツを冷水にとる。指で血合いをていねいに洗い流し、キッチンペーパーで水気を拭き取る。")
    assert sentences[1].excluded is None


# --------------------------------------------------------------------------
# An embedded question (a か after a verb, with a verb after it): what is asked about is not instructed.  With every
# task inside it, the sentence is read by its main predicate: an act that is no cooking (班で話し合おう) is no-cooking,
# what varies (〜によって分かれます) a comment.  A task after the question (確かめてから、皿に盛る) is kept.

def test_every_task_in_an_embedded_question():
    assert _reason("焼く前と焼いた後で大きさがどう変わったか、班で話し合おう。") is Exclusion.NO_COOKING
    assert _reason("キャベツを入れるかどうかは家庭によって分かれますね。") is Exclusion.COMMENT


def test_a_task_after_an_embedded_question_is_kept():
    sentence = second_sentence(_RECIPE, "火が通ったか確かめてから、皿に盛る。")
    assert sentence.excluded is None
    assert [t.operation for t in sentence.tasks] == ["transfer"]


# --------------------------------------------------------------------------
# A bracketed label over remarks only (「【昔の分量】…でした。…といわれます。」, a note) heads no step it carries out:
# the step is a comment, the label too.  A bracketed title over an instruction is still a heading (rule 9).

def test_a_label_over_remarks_only_is_a_comment():
    sentences = _first_step("【昔の分量】砂糖 2合が一家のぶんでした。この料理は祖母の味だといわれます。")
    assert [s.excluded for s in sentences] == [Exclusion.COMMENT] * 3


def test_a_title_over_an_instruction_stays_a_heading():
    sentences = _first_step("【下ごしらえ】キャベツはざく切りにする。この料理は祖母の味だといわれます。")
    assert [s.excluded for s in sentences] == [Exclusion.NOT_PROCEDURE, None, Exclusion.COMMENT]


# --------------------------------------------------------------------------
# The writer as the topic (私は, 僕も: remark_shapes.tsv writer) with no request tells of the writer's own habit, a
# comment (spec section 2: 今回は冷凍のものを使った) whatever it names; a request keeps its task, and so does the
# same sentence with no first person.

def test_what_the_writer_does_is_a_comment():
    assert _reason("私はここで皮までむいちゃいます。") is Exclusion.COMMENT
    assert _reason("僕もいつも最後に卵を入れます。") is Exclusion.COMMENT


def test_a_request_or_no_first_person_keeps_its_task():
    assert [t.operation for t in second_sentence(_RECIPE, "ここで皮までむいちゃいます。").tasks] == ["peel"]
    assert second_sentence(_RECIPE, "私は、卵を入れてください。").excluded is None


# --------------------------------------------------------------------------
# A storage note under its label (保存：…, tips.tsv) is after the fact (rule 8), a comment whatever it names; a
# sentence that starts with the word in a compound (保存容器に移す) is an instruction.

def test_a_storage_note_under_its_label_is_a_comment():
    assert _reason("保存：1個ずつラップで包み、冷凍で1か月。") is Exclusion.COMMENT
    assert _reason("保存方法：粗熱を取ってから容器に入れ、冷蔵で3日。") is Exclusion.COMMENT


def test_a_storage_container_opening_an_instruction_is_kept():
    sentence = second_sentence(_RECIPE, "保存容器に移し、冷蔵庫で冷やす。")
    assert sentence.excluded is None
    assert [t.operation for t in sentence.tasks] == ["transfer", "rest"]


# --------------------------------------------------------------------------
# With no operation, a sentence whose every verb is negated or a manner (〜ないで, 〜ずに, 〜ように) says how, or what
# not to do, and asks for no act: a comment, as 「混ぜないでください！」 in earlier gold.  A verb asked for (とっておいて,
# 確かめて) keeps the sentence an action that is no cooking.
HOW = [
    ("ぐるぐる混ぜないで、下からすくうように、そうそう、上手！", Exclusion.COMMENT),
    ("鍋から目を離さないで。", Exclusion.COMMENT),
    ("戻し汁は捨てずにとっておいてくださいね！", Exclusion.NO_COOKING),
    ("指で触って確かめてね。", Exclusion.NO_COOKING),
]


@pytest.mark.parametrize("sentence, expected", HOW)
def test_only_negated_or_manner_verbs_is_advice(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# A top-up after something runs out (〜がなくなったら…足す; remark_shapes.tsv shortage, topup) is a remedy that hangs
# on what is seen: conditional (rule 8), as 少なくなったら.  Another action after the same clause is a temporal clause
# and kept (水分がなくなったらふたを取る), and so is a top-up with no shortage before it.
SHORTAGES = [
    ("途中で水がなくなったら、熱湯を少し足す。", Exclusion.CONDITIONAL),
    ("水分がほとんどなくなったら、ふたを取る。", None),
    ("煮汁がなくなったら火を止める。", None),
    ("熱湯を少し足す。", None),
]


@pytest.mark.parametrize("sentence, expected", SHORTAGES)
def test_a_top_up_after_a_shortage_is_conditional(sentence, expected):
    assert _reason(sentence) is expected
