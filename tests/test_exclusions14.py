"""Exclusion reasons that carry to unseen writing, session 14 (spec section 2, 3a rules 8 and 9).

One named shape per block, with negative cases beside the positive ones; docs/analysis-exclusions-session14.md gives
the cause table these come from (counted in corpora) and the first-run scores.  Every sentence here was written for
these tests, none copied from a gold file; "held back" marks a sentence of set 3, written after the rules of set 1
were built and before they ran on it.
"""

from __future__ import annotations

import pytest

from kitchen_planner.analysis.phrases import default_phrases
from kitchen_planner.types import Exclusion
from sentence_cases import second_sentence, second_sentence_reason

_RECIPE = ("テスト\n[材料]\n卵 2個\n塩 少々\n水 200ml\n玉ねぎ 1個\nにんじん 1本\nねぎ 1本\nしょうゆ 大さじ1\n"
           "[作り方]\n1. 鍋に水を入れる。{}\n")


def reason(sentence: str) -> Exclusion | None:
    return second_sentence_reason(_RECIPE, sentence)


# --------------------------------------------------------------------------
# A check of the state (rule 8, as tasting): a probe put in, in a て-clause with a を-object, then what is seen (under
# 〜ば/〜たら with its own subject, or as a degree before が: 〜くらいが, 〜程度が), then a noun that names the state
# found.  A completion word there (焼き上がり, 出来上がり) keeps the sentence not-procedure, as the gold of
# ../shared/recipes reads it (puripuri-6 step 4, which the hidden gold follows; webstyle6-13's notes said
# no-cooking): the lead reverted excl14's no-cooking for it.

CHECKS = [
    ("竹串を刺して、赤い汁が出てこなければ焼き上がりです。", Exclusion.NOT_PROCEDURE),
    ("つまようじを刺してみて、生地がくっついてこなければ出来上がり。", Exclusion.NOT_PROCEDURE),  # 出来上がり: UniDic's verb
    ("竹串を中心に刺してみて、何もついてこなければ焼き上がりです。", Exclusion.NOT_PROCEDURE),  # held back
    ("パン粉を少し落として、すぐに浮いてくるくらいが目安です。", Exclusion.NO_COOKING),  # a degree before が
    ("パン粉をひとつまみ落として、すぐにジュワッと広がる程度が目安。", Exclusion.NO_COOKING),  # held back
    ("菜箸を油に入れて、細かい泡が立つくらいが適温です。", Exclusion.NO_COOKING),  # held back; the add of a tool
    ("菜箸を入れて、細かい泡が出てくれば揚げ頃です。", Exclusion.NO_COOKING),  # 揚げ|頃: a verb fused into the noun
]

NOT_CHECKS = [
    ("卵を回し入れて、全体が固まれば完成です。", None),  # a food acted on, then its completion: kept
    ("にんじんを加えて、全体に油が回れば完成です。", None),  # held back
    ("ふたを取って、汁気がなくなれば出来上がり。", None),  # held back; an operation with no tool put in
    ("ねぎを散らして、香りが立てば出来上がり。", None),  # no consequence explained: a completion word ends it
    ("ふたをして5分焼き、竹串を刺して透明な汁が出れば焼き上がりです。", None),  # a task before the probe's clause
    ("竹串を刺して、透明な汁が出るまで焼く。", None),  # held back; an until-clause, an instruction
    ("完成！", Exclusion.NOT_PROCEDURE),  # completion alone stays not-procedure (section 2)
]


@pytest.mark.parametrize("sentence,expected", CHECKS + NOT_CHECKS)
def test_a_probe_check_is_excluded_and_an_operation_with_its_completion_is_kept(sentence, expected):
    assert reason(sentence) is expected


def test_a_concession_is_no_probe():
    # 〜ても: 'even if it is turned over', no probe put in; a statement of the state (a comment, as before)
    assert reason("ボウルをひっくり返しても落ちないくらいが目安です。") is Exclusion.COMMENT


def test_every_degree_row_example_is_read_as_a_check():
    for row in default_phrases()["exclusion_predicates"].rows:
        if row.meaning == "degree":
            assert reason(row.example) is Exclusion.NO_COOKING, row


# --------------------------------------------------------------------------
# A step's number said as a label (rule 9): ステップ3。, 手順3です。 alone are headings (not-procedure), as STEP 3; a
# label that begins an instruction keeps the instruction.

LABELS = [
    ("ステップ4。", Exclusion.NOT_PROCEDURE),
    ("ステップ7。", Exclusion.NOT_PROCEDURE),  # held back
    ("ステップ３", Exclusion.NOT_PROCEDURE),  # held back; full-width digit
    ("手順5です。", Exclusion.NOT_PROCEDURE),
    ("工程2。", Exclusion.NOT_PROCEDURE),  # held back
    ("STEP2.", Exclusion.NOT_PROCEDURE),
    ("ステップ1で切った野菜を加える。", None),  # held back; an instruction naming the step
]


@pytest.mark.parametrize("sentence,expected", LABELS)
def test_a_step_label_said_alone_is_a_heading(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# The reader asked to say something, or a device's offer to work itself (a voice readout): an act that is no
# cooking (section 2's 念じる), not a name reported (これを「…」と言います, a comment) nor a question to the reader.

VOICE = [
    ("「次へ」と言ってください。", Exclusion.NO_COOKING),
    ("「ストップ」と言ってください。", Exclusion.NO_COOKING),  # held back
    ("タイマーを10分にセットしますか？", Exclusion.NO_COOKING),
    ("タイマーを5分にセットしましょうか？", Exclusion.NO_COOKING),  # held back
    ("この盛り付け方を「天盛り」と言います。", Exclusion.COMMENT),  # held back; naming: a comment
    ("なぜ先に塩を振るのでしょうか？", Exclusion.COMMENT),  # a question about cooking stays a comment
]


@pytest.mark.parametrize("sentence,expected", VOICE)
def test_asked_to_say_or_to_work_a_device_is_no_cooking(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# A device's report that it set itself (タイマーを…にセットしました), with no task: every clause works an appliance and
# the last has a を-object and no negation: no-cooking, not the writer's account; a negated press forbids (a comment).

APPLIANCE_REPORTS = [
    ("タイマーを15分にセットしました。", Exclusion.NO_COOKING),
    ("タイマーを20分に設定しました。", Exclusion.NO_COOKING),
    ("強く押さないで←ここ大事", Exclusion.COMMENT),  # a negated verb works nothing
]


@pytest.mark.parametrize("sentence,expected", APPLIANCE_REPORTS)
def test_a_device_report_of_a_setting_is_no_cooking(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# A heading word decorated on both sides (◆下ごしらえ◆, as ★ポイント★ decorates a tips label) is a heading (rule 9).

@pytest.mark.parametrize("sentence", ["◆下ごしらえ◆", "★仕上げ★", "■仕上げ"])
def test_a_heading_word_decorated_on_both_sides_is_a_heading(sentence):
    assert reason(sentence) is Exclusion.NOT_PROCEDURE

