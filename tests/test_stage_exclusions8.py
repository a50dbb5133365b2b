"""Exclusion reasons decided by the shape of a sentence, session 8 (spec section 2, 3a rules 8, 9 and 16).

One named pattern per block, each backed by rows of vocab/phrases (remark_shapes.tsv: judgement, obligation,
adjust, eating, serving, editorial, byline, consequence; references.tsv; comments.tsv; headings.tsv), with
negative cases beside the positive ones. Every sentence here was written for these tests; the development corpora
(webstyle7/dev, webstyle6/dev and the older ones) only showed which class of sentence to look for, and the classes
real pages carry that the corpora under-represent (serving suggestions, variations, equipment notes, allergy
notes, credits) were written from the brief.
"""

from __future__ import annotations

import pytest

from kitchen_planner.analysis.pipeline import analyze_text
from kitchen_planner.types import Exclusion
from sentence_cases import second_sentence, second_sentence_reason

_RECIPE = ("テスト\n[材料]\n卵 2個\n塩 少々\n砂糖 大さじ1\n水 200ml\nごはん 300g\n鶏もも肉 1枚\n紅しょうが 適量\n"
           "[作り方]\n1. 鍋に水を入れる。{}\n")


def analysed(sentence: str):
    return second_sentence(_RECIPE, sentence)


def reason(sentence: str) -> Exclusion | None:
    return second_sentence_reason(_RECIPE, sentence)


# --------------------------------------------------------------------------
# A judgement of a state (remark_shapes.tsv, judgement and obligation): an adjective or ない/たい in a conditional
# form (〜かったら, 〜ければ, 〜いなら) judges the food's state, so the actions of its clause are conditional (rule 8),
# not a temporal clause (焼き色がついたら, a verb); a judgement inside a topic covers its own clause only, and
# 〜なければならない is no condition.

JUDGEMENTS = [
    ("生地がゆるかったら粉を少し足してね。", Exclusion.CONDITIONAL),
    ("よかったら、仕上げにごまを散らしてください。", Exclusion.CONDITIONAL),  # 良い: an offer
    ("甘めが好きで物足りないなら、砂糖を足す。", Exclusion.CONDITIONAL),  # ない + なら
    ("中まで火が通らなかったら、もう1分焼いて。", Exclusion.CONDITIONAL),  # ない + たら after a verb
    ("焼き色がついたら裏返す。", None),  # negative: a verb in 〜たら is temporal
    ("鶏肉は厚ければ半分に切り、塩をふってなじませる。", None),  # negative: the judgement covers the cut only
]


@pytest.mark.parametrize("sentence, expected", JUDGEMENTS)
def test_a_judged_state_makes_its_clause_conditional(sentence, expected):
    assert reason(sentence) is expected


def test_a_judgement_inside_a_topic_keeps_the_other_actions():
    result = analysed("鶏肉は厚ければ半分に切り、塩をふってなじませる。")
    assert [t.operation for t in result.tasks][-2:] == ["sprinkle", "rest"]


# --------------------------------------------------------------------------
# Changing an amount to taste (remark_shapes.tsv, adjust): a sentence with no operation whose predicate adjusts a
# quantity is a remark on the quantities, a comment, also under a condition of taste; a real operation under the
# same condition stays conditional.

ADJUSTING = [
    ("酸味はお好みで酢の量を調節してください。", Exclusion.COMMENT),  # 調節する: verbal noun before する
    ("ピリ辛が好みなら、ラー油を増やしてね。", Exclusion.COMMENT),
    ("甘いのが苦手な人は、砂糖を減らしてね。", Exclusion.COMMENT),  # under a condition: still a remark
    ("塩気は控えめにして、最後に加減してください。", Exclusion.COMMENT),
    ("辛いのが苦手な人は、一味をふらずに盛ってね。", Exclusion.CONDITIONAL),  # negative: an operation (盛る)
]


@pytest.mark.parametrize("sentence, expected", ADJUSTING)
def test_adjusting_an_amount_is_a_remark(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Telling the reader to eat (remark_shapes.tsv, eating): a serving suggestion, a comment, not an action of no
# cooking; 〜ていただく after a verb is no eating, and an eating sentence with an operation keeps it.

EATING = [
    ("焼きたてのうちにお召し上がりください。", Exclusion.COMMENT, 0),
    ("冷たく冷えたところをいただきましょう。", Exclusion.COMMENT, 0),
    ("最後の一滴までゆっくり味わってね。", Exclusion.COMMENT, 0),
    ("器に盛って、熱々を食べてください。", None, 1),  # negative: 盛る is kept
]


@pytest.mark.parametrize("sentence, expected, tasks", EATING)
def test_telling_the_reader_to_eat_is_a_serving_suggestion(sentence, expected, tasks):
    result = analysed(sentence)
    assert result.excluded is expected
    if expected is None:
        assert len(result.tasks) == tasks


# --------------------------------------------------------------------------
# A named food offered as an option (remark_shapes.tsv, serving; conditionals.tsv, clause and framing): with no
# verb, 〜はお好みでどうぞ is that food added as an option, conditional (rule 8); the bare invitation, naming no
# food, and one naming no option, stay remarks.

OFFERS = [
    ("紅しょうがはお好みでどうぞ♪", Exclusion.CONDITIONAL),
    ("卵黄もあればどうぞ。", Exclusion.CONDITIONAL),  # あれば: a framing option
    ("お好みでどうぞ。", Exclusion.COMMENT),  # negative: no food named
    ("温かいごはんと一緒にどうぞ。", Exclusion.COMMENT),  # negative: no option, a serving suggestion
]


@pytest.mark.parametrize("sentence, expected", OFFERS)
def test_a_named_food_offered_as_an_option_is_conditional(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Credits (rule 16; remark_shapes.tsv, editorial and byline): a copyright line in Latin letters and a byline are
# comments, not text with no cooking nor a pointer; a real pointer stays a reference.

CREDITS = [
    ("© 2026 Tanaka Kitchen", Exclusion.COMMENT),
    ("Copyright (C) Example Foods, All rights reserved.", Exclusion.COMMENT),
    ("この記事を書いた人：フードコーディネーター 森", Exclusion.COMMENT),
    ("Enjoy!", Exclusion.NO_COOKING),  # negative: no Japanese and no credit mark
    ("関連記事：鶏むね肉のやわらか照り焼き", Exclusion.REFERENCE),  # negative: a pointer
]


@pytest.mark.parametrize("sentence, expected", CREDITS)
def test_credits_are_comments(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# A consequence explained (remark_shapes.tsv, consequence): a clause in 〜と/〜ば and then a predicate that is no
# operation, with no を-object after the clause and no request, explains what happens: a comment, whatever
# operation the clause names. A request or an operation as the predicate keeps the tasks.

CONSEQUENCES = [
    ("形をしっかり押さえとくと、煮てる途中で崩れへんよ。", Exclusion.COMMENT),  # simmer in a time phrase
    ("生地を冷やしてから型で抜くと、きれいに抜けます。", Exclusion.COMMENT),  # rest before the clause
    ("強めに握っておけば、焼いても崩れへんよ。", Exclusion.COMMENT),  # 〜ば; the negative predicate
    ("冷めると固くなるので、熱いうちに切ってください。", None),  # negative: the predicate is the cut
    ("水を加えると、すぐ煮立つので蓋をしてね。", None),  # negative: a request, and an operation
]


@pytest.mark.parametrize("sentence, expected", CONSEQUENCES)
def test_a_consequence_explained_is_a_comment(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# The author's account (exclusions.py, past statement): a predicate that is a noun or adjective in the past
# (〜でした, 〜かった) tells what happened, a comment, even where its clauses name operations or a 〜ときは frame
# (which would make it conditional); a past verb (〜ました) may be a blog's instruction and is left alone.

ACCOUNTS = [
    ("前に作ったときは砂糖を入れすぎて、甘すぎる失敗作でした。", Exclusion.COMMENT),
    ("去年は鍋で煮たけど、ちょっと固かった。", Exclusion.COMMENT),
    ("鶏肉を焼きました。", None),  # negative: a past verb, kept
]


@pytest.mark.parametrize("sentence, expected", ACCOUNTS)
def test_an_account_in_the_past_is_a_comment(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Pointers (references.tsv: 〜のページへ, 〜レシピもチェック, 〜のリンクから, レシピ集; rule 16) are references.

POINTERS = [
    ("たれの作り方は「万能だれ」のページへ。", Exclusion.REFERENCE),
    ("おすすめの副菜レシピもチェックしてみてね♪", Exclusion.REFERENCE),
    ("手順の動画はプロフィールのリンクから見られます。", Exclusion.REFERENCE),
    ("ページを押さえながら卵を割り入れる。", None),  # negative: no pointer phrase, an action
]


@pytest.mark.parametrize("sentence, expected", POINTERS)
def test_pointers_to_other_pages_are_references(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# Information lines (exclusions.py; remark_shapes.tsv, information): a short label and a colon with no verb after
# it, or an allergy, nutrition or cost note, is a comment, also where it lists foods (which alone would be a
# complemented add); a label that names a food over a list of foods stays an add, and a decorated tips label
# (★ポイント★, tips.tsv) opens a comment line as a bracketed one does.

INFORMATION = [
    ("使用した型：直径15cmの丸型", Exclusion.COMMENT),  # a verb in the label only
    ("アレルギー表示：卵、小麦、乳", Exclusion.COMMENT),  # foods listed under a label naming none
    ("特定原材料の使用：なし", Exclusion.COMMENT),
    ("エネルギー 410kcal（1人分）", Exclusion.COMMENT),
    ("★ポイント★ 卵は火を止めてから加えること。", Exclusion.COMMENT),
    ("■コツ　強火で一気に焼き上げる。", Exclusion.COMMENT),
    ("仕上げ：砂糖を加えてよく混ぜる。", None),  # negative: a verb after the colon (and a heading)
]


@pytest.mark.parametrize("sentence, expected", INFORMATION)
def test_information_lines_are_comments(sentence, expected):
    assert reason(sentence) is expected


def test_a_food_label_over_foods_stays_an_add():
    result = analysed("卵液：卵、砂糖、塩")
    assert result.excluded is None and result.tasks and all(t.complemented for t in result.tasks)


# --------------------------------------------------------------------------
# Step headings (spec 3a rule 9; headings.tsv): a heading word after a decoration mark and a space (■仕上げ …), and a
# heading ending in a plain verb before a colon (キャベツを切る：…) are their own sentence, not-procedure; a colon
# inside a ratio (1:1.2) is no heading.

_STEP_RECIPE = "テスト\n[材料]\n卵 2個\n砂糖 大さじ1\nキャベツ 1/4個\n[作り方]\n1. ボウルに卵を割り入れる。\n2. {}\n"


def step_reasons(text: str) -> list[Exclusion | None]:
    return [s.excluded for s in analyze_text(_STEP_RECIPE.format(text)).steps[1].sentences]


HEADINGS = [
    ("■仕上げ 器に盛って砂糖をふる。", [Exclusion.NOT_PROCEDURE, None]),
    ("◆下準備 キャベツはざく切りにする。", [Exclusion.NOT_PROCEDURE, None]),
    ("キャベツを切る：キャベツは芯を除いてざく切りにする。", [Exclusion.NOT_PROCEDURE, None]),
    ("卵液を作る：卵に砂糖を加えて溶きほぐす。", [Exclusion.NOT_PROCEDURE, None]),
    ("卵と砂糖の割合は1:2くらいで混ぜる。", [None]),  # negative: a ratio's colon
]


@pytest.mark.parametrize("text, expected", HEADINGS)
def test_marked_and_colon_headings_are_their_own_sentence(text, expected):
    assert step_reasons(text) == expected


# --------------------------------------------------------------------------
# Addressing the reader as a reader (remark_shapes.tsv, address): a request with no operation that asks for
# feedback, a subscription or care (教えてね, お願いします, ご注意ください) is a comment, not an action of no cooking;
# an instruction to the cook with no operation stays no-cooking.

ADDRESSES = [
    ("作ってみたら感想を教えてくださいね。", Exclusion.COMMENT),
    ("よかったら高評価ボタンもお願いします！", Exclusion.COMMENT),
    ("鍋の縁は熱いのでご注意ください。", Exclusion.COMMENT),
    ("手を水でぬらしておきます。", Exclusion.NO_COOKING),  # negative: the cook's act
]


@pytest.mark.parametrize("sentence, expected", ADDRESSES)
def test_addressing_the_reader_is_a_comment(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# A tip named as the topic (remark_shapes.tsv, tip: 〜のコツは, 〜のポイントは, 〜の決め手は), a recommendation
# (comments.tsv, decisive: 〜ことをおすすめします) and a noun predicate after a nominaliser with no copula
# (remark_shapes.tsv, nominal: 〜のが基本) are comments, also where the tip names an operation; an operation before
# the topic keeps its sentence.

TIPS_AND_STATEMENTS = [
    ("ふわふわに焼くコツは、卵白をしっかり泡立てておくこと。", Exclusion.COMMENT),
    ("このたれの決め手は、最後に加える酢です。", Exclusion.COMMENT),
    ("弱めの中火で時間をかけて焼くことをおすすめします。", Exclusion.COMMENT),
    ("焦らずに待つのがいちばんの近道。", Exclusion.COMMENT),
    ("砂糖を加えて混ぜ、混ぜ方のポイントは底から返すように。", None),  # negative: operations before the topic
]


@pytest.mark.parametrize("sentence, expected", TIPS_AND_STATEMENTS)
def test_tips_and_statements_are_comments(sentence, expected):
    assert reason(sentence) is expected


def test_eating_under_a_condition_is_a_serving_suggestion():
    assert reason("甘いものが好きな子なら、これならぺろりと食べます。") is Exclusion.COMMENT


# --------------------------------------------------------------------------
# Advice on an operation instructed before (remark_shapes.tsv, proverb and state): a predicate that stands for
# that operation (行う, やる) with every task in a reason clause or in the state to act in (〜した状態で, 〜したまま)
# is a comment; an operation of its own before the pro-verb keeps the sentence.

PRO_VERBS = [
    ("沸いた湯に入れると跳ねるので、必ず火を止めた状態で行ってください。", Exclusion.COMMENT),
    ("生地がだれるけん、冷やしたままやってな。", Exclusion.COMMENT),
    ("砂糖を加えて、同じように残りも行ってください。", None),  # negative: add is an instruction
]


@pytest.mark.parametrize("sentence, expected", PRO_VERBS)
def test_advice_on_an_operation_done_before_is_a_comment(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# In context (exclusions.refine_in_context, the sentence before in the step): a reason and a repeat of the
# operations and foods just instructed explain that instruction, a comment; a new operation or food keeps the
# sentence. After a test whose outcome hangs on 〜ば, a state clause then more of an operation (remark_shapes.tsv,
# more: さらに, もう少し) is the other outcome, conditional; with no test before, it is a temporal clause.

def second_reason(first: str, second: str) -> Exclusion | None:
    return reason_in_step(first + second)[1]


def reason_in_step(text: str) -> list[Exclusion | None]:
    recipe = "テスト\n[材料]\n卵 2個\n砂糖 大さじ1\n鶏もも肉 1枚\n[作り方]\n1. {}\n".format(text)
    return [s.excluded for s in analyze_text(recipe).steps[0].sentences]


IN_CONTEXT = [
    ("鍋に砂糖を入れて弱火で溶かす。", "砂糖は焦げやすいので、必ず弱火で溶かしてね。", Exclusion.COMMENT),
    ("鶏もも肉を皮目から焼く。", "脂が出やすいので、鶏もも肉は皮目から焼くこと。", Exclusion.COMMENT),
    ("鶏もも肉を皮目から焼く。", "火が通りにくいので、蓋をして焼く。", None),  # negative: cover is new
    ("鶏もも肉を皮目から焼く。", "卵は焦げやすいので、弱火で焼く。", None),  # negative: a new food
    ("竹串を刺して、何もついてこなければ焼き上がり。", "生地がついてきたら、もう少し焼いてください。",
     Exclusion.CONDITIONAL),
    ("蓋をして弱火で焼く。", "生地が膨らんできたら、さらに2分焼く。", None),  # negative: no test before
]


@pytest.mark.parametrize("first, second, expected", IN_CONTEXT)
def test_the_sentence_before_settles_a_repeat_or_an_outcome(first, second, expected):
    assert second_reason(first, second) is expected


def test_a_tip_word_in_a_reason_keeps_the_instruction():
    # the predicate is an operation (火にかける): the tip word is no topic of the sentence
    result = analysed("コツは特にいらないので、鍋をそのまま火にかける。")
    assert result.excluded is None and result.tasks


# --------------------------------------------------------------------------
# A choice of what to use (remark_shapes.tsv, use: 使う, 用いる, 使用する): with every task in a relative clause of
# the thing used, the sentence chooses a food or tool, a comment (spec section 2: 今回は冷凍のものを使った); an
# operation of its own keeps the sentence.

CHOICES = [
    ("卵は冷蔵庫から出したばかりの冷たいものを使ってください。", Exclusion.COMMENT),
    ("衣には一度ふるった薄力粉を用いる。", Exclusion.COMMENT),
    ("鶏もも肉を切り、ボウルに入れて、塩を使ってもみ込む。", None),  # negative: operations of their own
]


@pytest.mark.parametrize("sentence, expected", CHOICES)
def test_a_choice_of_what_to_use_is_a_comment(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# A heading on its own line (spec 3a rule 9; remark_shapes.tsv steplabel; headings.tsv): a step label (STEP 3), a
# heading in brackets (【仕上げ】, ＜たれを作る＞) or a heading word (下準備) alone is not-procedure, not a remark; a
# tips label in brackets stays a comment (＜POINT＞, 【コツ】), and a bracketed group mark (【A】) is no heading.

BARE_HEADINGS = [
    ("STEP 4", Exclusion.NOT_PROCEDURE),
    ("手順2：", Exclusion.NOT_PROCEDURE),
    ("【盛り付け】", Exclusion.NOT_PROCEDURE),
    ("＜甘酢だれを作る＞", Exclusion.NOT_PROCEDURE),
    ("◆下ごしらえ", Exclusion.NOT_PROCEDURE),
    ("＜POINT＞", Exclusion.COMMENT),
    ("【コツ】", Exclusion.COMMENT),
]


@pytest.mark.parametrize("line, expected", BARE_HEADINGS)
def test_a_heading_on_its_own_is_not_procedure(line, expected):
    assert step_reasons(line) == [expected]


def test_a_bracketed_group_mark_is_no_heading():
    assert step_reasons("【A】") != [Exclusion.NOT_PROCEDURE]


# --------------------------------------------------------------------------
# When or how to make a part (remark_shapes.tsv, make: 作る as the predicate of a sentence with no operation) is a
# remark, a comment, not no-cooking; naming the dish stays not-procedure. できれば (conditionals.tsv, framing) is an
# option as あれば is.

MAKING = [
    ("たれは食べる直前に作る。", Exclusion.COMMENT),
    ("小さな子ども用には、こしょうを入れずに作ってください。", Exclusion.COMMENT),
    ("今日は親子丼を作ります。", Exclusion.NOT_PROCEDURE),  # negative: the dish named
    ("できれば、ひと晩置いて味をなじませてください。", Exclusion.CONDITIONAL),
]


@pytest.mark.parametrize("sentence, expected", MAKING)
def test_making_a_part_is_a_remark_and_if_possible_is_an_option(sentence, expected):
    assert reason(sentence) is expected


# --------------------------------------------------------------------------
# A column's explanations (remark_shapes.tsv, question, hearsay, depends; exclusions._describes_an_act): a question
# to the reader, what is said and what varies are comments; an act named by a relative clause whose head is the
# subject of a predicate that is no operation is described, a comment. A relative clause whose head is the topic
# of an instruction keeps its task (rule 12).

COLUMN = [
    ("どうして先に砂糖を入れるのか。", Exclusion.COMMENT),
    ("週末に作ってみませんか？", Exclusion.COMMENT),
    ("炒め物は強火が命、とよく言われます。", Exclusion.COMMENT),
    ("季節によって、大根の甘さがかなり違います。", Exclusion.COMMENT),
    ("卵を加える順番が、仕上がりを左右します。", Exclusion.COMMENT),
    ("切った鶏もも肉は塩をふってなじませる。", None),  # negative: the relative clause's head is a topic
]


@pytest.mark.parametrize("sentence, expected", COLUMN)
def test_a_columns_explanations_are_comments(sentence, expected):
    assert reason(sentence) is expected


def test_a_group_mark_over_its_foods_is_no_information_line():
    result = analysed("A：砂糖、塩")
    assert result.excluded is None and result.tasks


# --------------------------------------------------------------------------
# An alternative remarked on (remark_shapes.tsv, alternative: a noun with でも) with no operation is a comment.

ALTERNATIVES = [
    ("魚焼きグリルでも焼けます。", Exclusion.COMMENT),
    # session 12: a substitute permitted (〜でも大丈夫) is an optional action, conditional (remark_shapes.tsv
    # permission; gold in webstyle6, 9 and 10, comment in webstyle/frozen a19 only)
    ("冷凍のいんげんでも大丈夫。", Exclusion.CONDITIONAL),
    ("手を水でぬらしておきます。", Exclusion.NO_COOKING),  # negative: で without も, an act
]


@pytest.mark.parametrize("sentence, expected", ALTERNATIVES)
def test_an_alternative_remarked_on_is_a_comment(sentence, expected):
    assert reason(sentence) is expected


def test_an_adverbial_phrase_before_a_colon_is_no_label():
    result = analysed("最後に：砂糖、塩")
    assert result.excluded is None and result.tasks


# --------------------------------------------------------------------------
# A possibility stated (remark_shapes.tsv, potential: 〜られます as the predicate) says what can be done, a comment,
# though the verb names an operation; what is left after the meal (leftover: 残ったら) with no operation is advice
# after the fact, a comment (rule 8).

AFTER_THE_FACT = [
    ("焼いたものは、そのまま冷凍庫に入れられます。", Exclusion.COMMENT),
    ("残ったら小分けにして冷凍しておきましょう。", Exclusion.COMMENT),
    ("鍋に入れて中火で煮る。", None),  # negative: no potential
]


@pytest.mark.parametrize("sentence, expected", AFTER_THE_FACT)
def test_possibilities_and_leftovers_are_comments(sentence, expected):
    assert reason(sentence) is expected


def test_a_pointer_to_an_earlier_post_is_a_reference():
    assert reason("合わせ酢は前回の投稿で作ったものを使います。") is Exclusion.REFERENCE
