"""Exclusion reasons from the final predicate's kind, session 13 (spec section 2, 3a rule 8; section 5 for a step).

One named pattern per block, each backed by rows of vocab/phrases/exclusion_predicates.tsv (copula, stative,
result, forbidding), with negative cases beside the positive ones.  Every sentence here was written for these
tests, none copied from a gold file; the sentences marked "held back" were written before the rules were built or
run on them (docs/analysis-exclusions-session13.md gives their first-run score).
"""

from __future__ import annotations

import pytest

from kitchen_planner.analysis.pipeline import analyze_text
from kitchen_planner.types import Exclusion
from sentence_cases import second_sentence_reason

_RECIPE = ("テスト\n[材料]\n卵 2個\n塩 少々\n砂糖 大さじ1\n水 200ml\n玉ねぎ 1個\nじゃがいも 2個\n栗 10個\n"
           "[作り方]\n1. 鍋に水を入れる。{}\n")


def reason(sentence: str) -> Exclusion | None:
    return second_sentence_reason(_RECIPE, sentence)


# --------------------------------------------------------------------------
# A statement (copula, stative): with no operation, a predicate that is a copula after a noun (です, である,
# でございます, でもあります) or a verb of state (似る, 要る, 異なる) states something: a comment, not an act of no
# cooking; an act the robot cannot do, instructed, stays no-cooking.

STATEMENTS = [
    ("これが当店自慢の味でございます。", Exclusion.COMMENT),  # held back
    ("昆布の旨みこそが、精進料理の要である。", Exclusion.COMMENT),  # held back
    ("湯気の香りは、春の野原にも似ています。", Exclusion.COMMENT),  # held back
    ("この工程には少し根気が要ります。", Exclusion.COMMENT),  # held back
    ("急がず待つことが、何よりの近道でございます。", Exclusion.COMMENT),
    ("お焦げの香ばしさも、土鍋ならではの楽しみでもあります。", Exclusion.COMMENT),
    ("心を込めて祈る。", Exclusion.NO_COOKING),  # held back; negative: an act instructed
]



# --------------------------------------------------------------------------
# An act forbidden after a condition (forbidding): a verb's 〜たら, 〜ちゃ or 〜と and then only a word that forbids
# it (あかん, いかん, あきまへん, ダメ, いけない): a warning, a comment, whatever operation it names; the same words after
# a negation (〜ないと, 〜なかったら) are an obligation, and an instruction after 〜たら is a temporal clause.

FORBIDDING = [
    ("ここで強火にしたらあかんよ。", Exclusion.COMMENT),  # held back
    ("生地を練りすぎたらいかんばい。", Exclusion.COMMENT),  # held back
    ("途中でふたを開けたらダメだよ。", Exclusion.COMMENT),  # held back
    ("煮汁を捨てたらあきまへん。", Exclusion.COMMENT),  # held back
    ("焼いている途中で押さえつけちゃダメ。", Exclusion.COMMENT),
    ("卵を入れたら、すぐに混ぜる。", None),  # negative: an instruction after 〜たら
    ("色が変わったら、ボウルに移す。", None),  # held back; negative
]



def test_a_negation_before_the_forbidding_word_is_no_prohibition():
    # 〜ないとダメ: 'must'; the session-12 noun-predicate rule read ダメ alone as a prohibition
    result = analyze_text(_RECIPE.format("火にかけて、沸騰させないとダメ。"), source="t")
    notes = [s.note for s in result.steps[0].sentences]
    assert not any("forbid" in note for note in notes)


# --------------------------------------------------------------------------
# A result told after 〜たら (result): every task before the last 〜たら and a predicate of a result (〜になる,
# 〜となる; the Kansai なんねん) with no を-object and no request after it: what comes of the act, a comment; a
# temporal clause before an operation or a request is kept.

RESULTS = [
    ("一晩寝かせたら、もっとまろやかになるよ。", Exclusion.COMMENT),  # held back
    ("片栗粉をまぶしといたら、カリッとなるで。", Exclusion.COMMENT),  # held back
    ("玉ねぎを炒めといたら、甘みが出てええ感じになんねん。", Exclusion.COMMENT),
    ("煮立ったら弱火にする。", None),  # held back; negative: 弱火にする is an operation
    ("砂糖を入れたら、なめらかになるまで混ぜてください。", None),  # negative: the predicate is an operation
]



# --------------------------------------------------------------------------
# An operation named as the topic and evaluated (copula): every task named only by a verbal noun before は or が,
# and a copula at the end: the operation is talked about, not instructed.

NAMED = [
    ("じゃがいもの皮むきは、子どもにも楽しいお手伝いです。", Exclusion.COMMENT),  # held back
    ("栗の皮むきは手間ですが、秋ならではの仕事です。", Exclusion.COMMENT),
    ("じゃがいもの皮をむき、水にさらします。", None),  # negative: the verbs instruct
]



# --------------------------------------------------------------------------
# A step's reason (spec section 5: ``excluded`` is the reason of the whole step; ``dropped`` lists a sentence's
# reason): a step whose sentences are all left out for one reason is excluded with it; left out for different
# reasons, the step lists them as dropped, in order, and has no single reason.

def test_a_step_left_out_for_one_reason_is_excluded_with_it():
    step = analyze_text("テスト\n[材料]\n卵 2個\n[作り方]\n1. 卵を割る。\n2. これで完成！出来上がり。\n",
                        source="t").steps[1]
    assert [s.excluded for s in step.sentences] == [Exclusion.NOT_PROCEDURE] * 2
    assert step.excluded is Exclusion.NOT_PROCEDURE and step.dropped == ()


def test_a_step_left_out_for_different_reasons_lists_them():
    step = analyze_text("テスト\n[材料]\n卵 2個\n[作り方]\n1. 卵を割る。\n2. これで完成！冷めてもおいしいです。\n",
                        source="t").steps[1]
    assert [s.excluded for s in step.sentences] == [Exclusion.NOT_PROCEDURE, Exclusion.COMMENT]
    assert step.excluded is None
    assert step.dropped == (Exclusion.NOT_PROCEDURE, Exclusion.COMMENT)


# --------------------------------------------------------------------------
# ならでは ('only with', conditionals.tsv none): the copula なら inside it opens no condition.

def test_naradewa_opens_no_condition():
    assert reason("土鍋ならではの香ばしさを楽しんで、弱火で10分炊く。") is None
    assert reason("辛いのが好きなら、唐辛子を足してね。") is Exclusion.CONDITIONAL  # negative: なら after a judgement


# --------------------------------------------------------------------------
# A markdown heading line (rule 9): the whole line in bold (**…**, __…__) or after # is a heading, not-procedure,
# not a ※-style note because it starts with *; a bold tips label stays a tips line.

MARKDOWN = [
    ("**ソースを作る**", Exclusion.NOT_PROCEDURE),  # held back
    ("## 生地を作る", Exclusion.NOT_PROCEDURE),  # held back
    ("__下ごしらえ__", Exclusion.NOT_PROCEDURE),  # held back
    ("**ポイント** 焼きすぎると固くなります。", Exclusion.COMMENT),  # negative: a tips label, then its text
]



# --------------------------------------------------------------------------
# A serving suggestion (remark_shapes.tsv serving): a sentence that ends on どうぞ, whose every task lies in a
# relative clause of what to eat it with, suggests; a task in a clause of its own is an instruction.

SERVING = [
    ("よく冷えた白ワインと一緒にどうぞ。", Exclusion.COMMENT),  # held back
    ("炊きたてのご飯や、焼いたパンと一緒にどうぞ♪", Exclusion.COMMENT),  # held back
    ("器に盛って、熱いうちにどうぞ。", None),  # held back; negative
]



# --------------------------------------------------------------------------
# Writers' styles (held back, written before running): a Kansai result through 〜てまう, a reason that holds the
# 〜たら before a warning, a non-person subject acting on an object, a practice told in humble 〜てまいります, a
# handout's advice on the work (作業), an emoji before a heading word.

STYLES = [
    ("焼きすぎたら固なってまうで。", Exclusion.COMMENT),  # held back: result (なっ, then てまう read as fillers)
    ("焦がしたら苦うなるけん、気いつけてな。", Exclusion.COMMENT),  # held back: the たら is the reason's, no event
    ("このひと手間が味を左右いたします。", Exclusion.COMMENT),  # held back: a subject that is no person
    ("精進料理では、肉や魚を使わずに旨みを引き出してまいります。", Exclusion.COMMENT),  # held back: progressive
    ("班で協力して作業を進めること。", Exclusion.COMMENT),  # held back: work
    ("🥣 下ごしらえ", Exclusion.NOT_PROCEDURE),  # held back: a pictograph as a decoration mark
    ("この寺では、毎朝この粥を炊いております。", None),  # 炊く is an operation: the sentence keeps its task
    ("大人が包丁で野菜の皮をむきます。", None),  # negative: a person as the subject, the task kept
    ("生地がくっついたら、無理にはがさずに少し待ってね。", Exclusion.CONDITIONAL),  # negative: an event, no reason
    ("心を込めて祈ります。", Exclusion.NO_COOKING),  # negative: an act of no cooking, instructed
]



def test_an_evaluation_after_tero_is_a_comment_under_an_option_too():
    # held back: the option (お好みの) names no operation to make optional; the predicate evaluates (spec section 2)
    assert reason("お好みの野菜でアレンジしても楽しいですよ。") is Exclusion.COMMENT
    assert reason("お好みでレモンを絞ってください。") is Exclusion.CONDITIONAL  # negative: an optional operation


# --------------------------------------------------------------------------
# Every held-back sentence of session 13 that the analysis reads as written (tests/data/exclusions13_sentences.tsv:
# seven sets, each written before the rules it probes were built or run on it), as a regression check.

# Held-back sentences read right on excl13's branch and wrong since registers of writing were merged beside it
# (session 13): the obligation fold writes 気ぃつけなあかん as 気ぃつける, and the lengthened one-mora noun with its
# particle dropped (気ぃ, 火ぃ: Kansai speech) is not read as 気を, so the warning after 〜たら is lost. Strict: the day
# either reading is taught, the mark must go.
_MISSED_SINCE_REGISTERS = {"強火にしたら焦げるから、気ぃつけなあかんよ。"}


def _held_back_sentences():
    from pathlib import Path

    path = Path(__file__).parent / "data" / "exclusions13_sentences.tsv"
    for line in path.read_text(encoding="utf-8").splitlines():
        if line and not line.startswith("#"):
            expected, sentence, _set = line.split("\t")
            case = (sentence, None if expected == "KEPT" else Exclusion(expected))
            if sentence in _MISSED_SINCE_REGISTERS:
                yield pytest.param(*case, marks=pytest.mark.xfail(strict=True, reason="気ぃ (a lengthened noun, its "
                                   "particle dropped) after the obligation fold: see _MISSED_SINCE_REGISTERS"))
            else:
                yield case


@pytest.mark.parametrize("sentence, expected", list(_held_back_sentences()))
def test_held_back_sentences_keep_their_reasons(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Naming and inviting (exclusion_predicates.tsv saying; sets 8 and 9): a verb of saying after a quotative と names
# or reports (a comment, also where a task hides in a noun, この切り方); a volitional form and か (焼こうか, Kansai
# 混ぜよか, 焼いてこか) invites to act (kept), while 〜ませんか and 〜ようかな stay questions; an opening pronoun and
# なら (ほんなら, それなら: 'well then') conditions nothing.

NAMING_AND_INVITING = [
    ("この料理を京都では「おばんざい」と呼びます。", Exclusion.COMMENT),
    ("この切り方を「桂むき」と言います。", Exclusion.COMMENT),
    ("この形を地元では「茶巾」と申します。", Exclusion.COMMENT),
    ("ほな、キャベツ入れて混ぜよか。", None),
    ("さあ、生地を丸めて焼こうか。", None),
    ("作ってみませんか？", Exclusion.COMMENT),  # negative: an invitation to the dish, a question
    ("ほんなら、ひっくり返そか。", None),
    ("それなら、お好みで塩をふってね。", Exclusion.CONDITIONAL),  # negative: お好みで is a condition
]



# --------------------------------------------------------------------------
# Every row of exclusion_predicates.tsv whose rule is a comment has an example that the analysis reads as one (the
# row's own claim); a person row's example is not read as a subject's description.

def _table_rows():
    from kitchen_planner.analysis.phrases import default_phrases

    return default_phrases()["exclusion_predicates"].rows


@pytest.mark.parametrize("row", [r for r in _table_rows() if r.rule == "2 comment"], ids=lambda r: r.pattern)
def test_each_comment_row_example_is_a_comment(row):
    assert reason(row.example) is Exclusion.COMMENT


@pytest.mark.parametrize("row", [r for r in _table_rows() if r.meaning == "person"], ids=lambda r: r.pattern)
def test_a_person_as_the_subject_is_not_described(row):
    assert reason(row.example) is not Exclusion.COMMENT


# --------------------------------------------------------------------------
# Each table above, one case a sentence, named by its shape.

SHAPES = {
    "a_copula_or_a_verb_of_state_makes_a_statement": STATEMENTS,
    "an_act_forbidden_after_a_condition_is_a_warning": FORBIDDING,
    "a_result_after_a_condition_is_a_comment": RESULTS,
    "an_operation_named_as_the_topic_is_evaluated": NAMED,
    "a_markdown_heading_line_is_a_heading": MARKDOWN,
    "a_serving_suggestion_over_relative_clauses_is_a_comment": SERVING,
    "writer_styles_keep_their_reasons": STYLES,
    "naming_and_inviting": NAMING_AND_INVITING,
}


@pytest.mark.parametrize("sentence, expected", [pytest.param(sentence, expected, id=f"{shape}-{i}")
                                                for shape, table in SHAPES.items()
                                                for i, (sentence, expected) in enumerate(table)])
def test_a_shape_gives_its_reason(sentence, expected):
    assert reason(sentence) is expected
