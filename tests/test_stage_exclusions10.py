"""Exclusions, session 10: sentence shapes whose reason the gold files of two or more development corpora agree on
and that written variants showed the analysis missed (spec section 2, 3a rule 8).  The grouping of every exclusion
error of the development corpora, and the shapes left alone as gold disagreements, are in
docs/analysis-exclusions-session10.md.

Every sentence here was written for these tests in the pattern (no recipe line copied).  Each block names its shape
and has negative cases beside the positive ones.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from kitchen_planner.types import Exclusion  # noqa: E402
from sentence_cases import second_sentence  # noqa: E402

_INGREDIENTS = ("テスト\n[材料]\n卵 2個\n塩 少々\n水 200ml\nじゃがいも 2個\n鶏もも肉 1枚\nキャベツ 1/4個\n"
                "砂糖 大さじ1\nしょうゆ 大さじ1\nみりん 大さじ1\n牛乳 100ml\n")
_RECIPE = _INGREDIENTS + "[作り方]\n1. 鍋に水を入れる。{}\n"


def _sentence(sentence: str):
    return second_sentence(_RECIPE, sentence)


def _reason(sentence: str) -> Exclusion | None:
    return _sentence(sentence).excluded


# --------------------------------------------------------------------------
# A remedy for too much (remark_shapes.tsv excess: 過ぎる after a verb's or adjective's stem, in a conditional form)
# hangs on a judgement of the state: conditional (rule 8), as 〜すぎるようなら and 〜すぎた場合は already were (gold
# webstyle/dev b07, webstyle/frozen a09 b06 b08 b11, webstyle5/dev n07).  An excess with no remedy after it is a
# consequence (a comment), an excess that is no condition (焼きすぎないように) keeps its tasks, and another action
# beside the remedy keeps the sentence (an optional clause in a sentence with another action, rule 8).
EXCESS = [
    ("煮汁が少なくなりすぎたら、水を足してください。", Exclusion.CONDITIONAL),
    ("煮詰まりすぎたら、水を少し加えてのばす。", Exclusion.CONDITIONAL),
    ("とろみがつきすぎたら、牛乳を加えてのばしてください。", Exclusion.CONDITIONAL),
    ("生地が固くなりすぎれば、牛乳を足してください。", Exclusion.CONDITIONAL),
    ("水分が減りすぎていたら、水を100mlほど足す。", Exclusion.CONDITIONAL),
    ("混ぜすぎると固くなるので注意してください。", Exclusion.COMMENT),  # negative: no remedy, a warning
    ("焼きすぎないように、弱火で3分焼く。", None),  # negative: no condition
    ("少し煮詰めすぎたら、水を足して、じゃがいもを加えて煮る。", None),  # negative: another action follows
]


@pytest.mark.parametrize("sentence, expected", EXCESS)
def test_a_remedy_for_too_much_is_conditional(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# A shortage (remark_shapes.tsv shortage; conditionals.tsv 〜が少なくなったら, 〜が減ってきたら, 〜が足りなくなったら)
# makes a top-up conditional (gold webstyle4/dev m02, webstyle6/dev m03 and b05, webstyle9/dev e07), in a ※ note too;
# where the shortage is the sentence's only condition, any other action after it is a temporal clause (spec section 2:
# 煮汁が少なくなったら火を止める is heat_off, as 煮詰まったら火を止める in webstyle/frozen a07 and b09).
SHORTAGES = [
    ("途中で煮汁が少なくなったら、水を少し足す。", Exclusion.CONDITIONAL),
    ("湯が減ってきたら、熱湯を加えてください。", Exclusion.CONDITIONAL),
    ("※油が足りなくなったら、少しずつ足してください。", Exclusion.CONDITIONAL),
    ("水が減ってきたら、差し水をする。", Exclusion.CONDITIONAL),  # a verbal noun with する, no task
    ("汁気が少なくなったら火を止める。", None),  # negative: another operation, a temporal clause
    ("煮汁が減ってきたら、じゃがいもを加えて煮る。", None),  # negative: the next step of the procedure
    ("煮汁が少なくなるまで煮る。", None),  # negative: until
]


@pytest.mark.parametrize("sentence, expected", SHORTAGES)
def test_only_a_top_up_after_a_shortage_is_conditional(sentence, expected):
    assert _reason(sentence) is expected


def test_the_temporal_clause_of_a_shortage_keeps_its_task():
    assert [t.operation for t in _sentence("汁気が少なくなったら火を止める。").tasks] == ["heat_off"]


# --------------------------------------------------------------------------
# A state approved (remark_shapes.tsv approval: 〜ばOK, 〜たら大丈夫), with no operation, tells the reader what to look
# for: a comment (gold webstyle/dev 粉っぽさがなくなればOKです, webstyle7/dev h06), also where the state is 〜があれば
# (no option 「あれば」, something you may have); an action after it keeps its reason.
APPROVALS = [
    ("表面にツヤがあればOKです。", Exclusion.COMMENT),
    ("指で押して弾力があればOK！", Exclusion.COMMENT),
    ("ツノが立てばオッケー。", Exclusion.COMMENT),
    ("中まで火が通っていれば大丈夫です。", Exclusion.COMMENT),
    ("まだ赤い部分があれば、もう1分焼いてください。", Exclusion.CONDITIONAL),  # negative: an action under the state
    ("あれば青ねぎを散らす。", Exclusion.CONDITIONAL),  # negative: an option (rule 8)
]


@pytest.mark.parametrize("sentence, expected", APPROVALS)
def test_a_state_approved_is_a_comment(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# The writer's account (remark_shapes.tsv account: a topic placing the sentence in the past or another person's
# kitchen, 今回は, 昔は, 母は, with a predicate in the past tense) is a comment whatever operations it names (spec
# section 2: 今回は冷凍のものを使った; gold webstyle9/dev g03 g04 昔は…, webstyle/frozen a07 祖母は…).  The same
# topic with an instruction, and a past-tense sentence with no such topic, are no account.
ACCOUNTS = [
    ("今回は時短のため、レンジで加熱しました。", Exclusion.COMMENT),
    ("前回はしょうゆを入れすぎてしまいました。", Exclusion.COMMENT),
    ("母はいつもここでみりんを足していました。", Exclusion.COMMENT),
    ("昔は大鍋でじゃがいもを煮ていました。", Exclusion.COMMENT),
    ("今回はキャベツを使うので、ざく切りにしてください。", None),  # negative: an instruction, not past
    ("じゃがいもを切って、鍋に入れました。", None),  # negative: no account's topic (a step told in the past)
]


@pytest.mark.parametrize("sentence, expected", ACCOUNTS)
def test_the_writers_account_is_a_comment(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# An option (お好みで, あれば) over an operation, then an invitation to eat tried (〜て食べてみてください): the
# invitation is a serving suggestion, so the sentence's only action is the option, conditional (rule 8), as with
# 〜て召し上がれ (gold devset and webstyle5/dev keep such options beside a transfer; webstyle/frozen a03 alone is
# conditional).  A suggestion to try with no option, or an option whose predicate is no eating, stays a remark.
OPTIONS_TO_EAT_WITH = [
    ("お好みで卵黄をのせて、食べてみてください。", Exclusion.CONDITIONAL),
    ("お好みでごまを散らして、食べてみてね。", Exclusion.CONDITIONAL),
    ("あればのりをのせて召し上がってみてください。", Exclusion.CONDITIONAL),
    ("キャベツをのせて焼いてみてね。", Exclusion.COMMENT),  # negative: no option, a suggestion to try
    ("お好みの具材で作ってみてね。", Exclusion.COMMENT),  # negative: no operation named, no eating
    ("ぜひ熱いうちに食べてみてください。", Exclusion.COMMENT),  # negative: no option
]


@pytest.mark.parametrize("sentence, expected", OPTIONS_TO_EAT_WITH)
def test_an_option_before_an_invitation_to_eat_is_conditional(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# A conditionals.tsv pattern is whole words (sequencing._conditional_marker): 「もし」 is the adverb, not the particle
# も before a word starting with し (玉ねぎ|も|しっかり, 鶏肉|も|しょうが), which made a plain instruction
# conditional and dropped its tasks.  The options and conditions themselves still count.
WHOLE_WORD_CONDITIONS = [
    ("玉ねぎもしっかり炒める。", None),
    ("鶏肉もしょうがと一緒に焼く。", None),
    ("卵もしっかり溶いておく。", None),
    ("もし味が薄ければ、塩を少し足す。", Exclusion.CONDITIONAL),  # the spec's own conditional
    ("もしも固ければ、水を少し足してください。", Exclusion.CONDITIONAL),
    ("お好みでごまを散らす。", Exclusion.CONDITIONAL),
]


@pytest.mark.parametrize("sentence, expected", WHOLE_WORD_CONDITIONS)
def test_a_condition_word_is_a_whole_word(sentence, expected):
    assert _reason(sentence) is expected


def test_a_particle_before_a_word_keeps_the_tasks_codes():
    tasks = _sentence("玉ねぎもしっかり炒める。").tasks
    assert [(t.operation, sorted(f"{c.type.value}:{c.word}" for c in t.codes)) for t in tasks] == \
        [("stir_fry", ["F:玉ねぎ", "S:しっかり"])]


# --------------------------------------------------------------------------
# The writer's household as the topic (remark_shapes.tsv household: 我が家では, うちでは opening the sentence), with no
# request, tells the writer's habit as 私は does (gold webstyle9/dev 私はここで面取りまでしちゃいます; webstyle6/dev
# b05 …うちはうるち米を少し混ぜるんよ; webstyle7/dev …うちの定番です): a comment.  A request keeps it an instruction,
# and 〜うちは after a verb or adjective is a time (熱いうちは), no household.
HOUSEHOLDS = [
    ("我が家ではいつもしょうゆを少し足します。", Exclusion.COMMENT),
    ("うちではここでバターを加えます。", Exclusion.COMMENT),
    ("わが家では最後にみりんを回しかけます。", Exclusion.COMMENT),
    ("うちではここでバターを加えてください。", None),  # negative: a request
    ("熱いうちは、ふたをしたまま10分置く。", None),  # negative: a time, not a household
    ("しょうゆを少し足します。", None),  # negative: no topic
]


@pytest.mark.parametrize("sentence, expected", HOUSEHOLDS)
def test_the_writers_household_as_the_topic_is_a_habit(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# Q&A answers' voice (the writer answering a reader): the writer's own case (remark_shapes.tsv hypothetical: 私なら,
# 僕だったら, 私の場合は) opens an opinion, a comment, not an option judged on the food (なら made it conditional); a
# wish that the text helps (helpful: 参考になれば幸いです) points to no recipe: a comment, not a reference (rule 16).
# A request after 私なら, a pointer with 参考に, and a condition on the food stay as they were.
QA_VOICE = [
    ("私なら、ここで少しみりんを足しますね。", Exclusion.COMMENT),
    ("僕だったら、ここで火を止めます。", Exclusion.COMMENT),
    ("私の場合は、ここで一度ざるにあげてしまいます。", Exclusion.COMMENT),
    ("参考になれば幸いです。", Exclusion.COMMENT),
    ("少しでもお役に立てれば嬉しいです。", Exclusion.COMMENT),
    ("焼き方は前回のレシピを参考にしてください。", Exclusion.REFERENCE),  # negative: a pointer
    ("甘いのが好きなら、砂糖を少し足してください。", Exclusion.CONDITIONAL),  # negative: no writer
]


@pytest.mark.parametrize("sentence, expected", QA_VOICE)
def test_the_writers_own_case_and_a_wish_to_help_are_comments(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# Foods chosen by a judgement of their state (remark_shapes.tsv selection: an adjective or a negated verb, then もの
# or の, then は: 大きいものは, 火が通っていないものは) are as 大きければ (gold conditional in webstyle/dev b18,
# webstyle/frozen a07; a state chosen, webstyle8/dev c02): a sentence whose every task is done to them is conditional.
# An adjective on a named food (大きいじゃがいもは) is a description, and another action keeps the sentence.
SELECTIONS = [
    ("大きいものは、半分に切ってください。", Exclusion.CONDITIONAL),
    ("火が通っていないものは、さらに1分焼く。", Exclusion.CONDITIONAL),
    ("固いのは、もう少し煮てください。", Exclusion.CONDITIONAL),
    ("大きいじゃがいもは半分に切る。", None),  # negative: a named food
    ("じゃがいもは皮をむいて、大きいものは半分に切る。", None),  # negative: another action before it
    ("やわらかいものから順に鍋に入れる。", None),  # negative: an order, no topic
]


@pytest.mark.parametrize("sentence, expected", SELECTIONS)
def test_foods_chosen_by_their_state_make_a_conditional(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# A tips label alone in Latin letters (tips.tsv: POINT, Tips), cut off by 「!」 (rule 1), labels a note as 【ポイント】
# alone does: a comment, not a line with no Japanese and no cooking.  Other Latin text stays as it was.
def _step_reasons(step_text: str):
    from kitchen_planner.analysis.pipeline import analyze_text
    recipe = _INGREDIENTS + "[作り方]\n" + step_text + "\n"
    return [(s.text, s.excluded) for s in analyze_text(recipe).steps[0].sentences]


def test_a_latin_tips_label_alone_is_a_comment():
    assert _step_reasons("1. 鍋に水を入れる。Point! 卵は常温に戻しておくとよい。")[1] == ("Point!", Exclusion.COMMENT)
    assert _step_reasons("1. 鍋に水を入れる。\n★TIPS★\n卵は常温に戻しておくとよい。")[1] == ("★TIPS★", Exclusion.COMMENT)


def test_other_latin_text_alone_is_no_label():
    from kitchen_planner.analysis.pipeline import analyze_text
    sentence = analyze_text(_INGREDIENTS + "[作り方]\n1. 鍋に水を入れる。\nOK!\n").steps[0].sentences[1]
    assert sentence.text == "OK!" and "tips label" not in sentence.note
