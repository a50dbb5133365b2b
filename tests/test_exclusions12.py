"""Exclusions, session 12: general shapes of non-actionable text found among the exclusion errors of webstyle11/dev
(meal-kit cards, appliance makers' pages, children's hiragana, OCR'd Showa cookbooks) and the other development
corpora (spec section 2, 3a rule 8).  The rows are in vocab/phrases/remark_shapes.tsv (meanings permission,
omission, safety, prohibition, done, appliance; shortage, cleanup and aftermeal rows added).

Every sentence here was written for these tests (no recipe line copied).  Each block names its shape and has
negative cases beside the positive ones.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from kitchen_planner.analysis import exclusions  # noqa: E402
from kitchen_planner.analysis.phrases import default_phrases  # noqa: E402
from kitchen_planner.analysis.pipeline import analyze_text  # noqa: E402
from kitchen_planner.analysis.sequencing import SentenceTasks  # noqa: E402
from kitchen_planner.types import Exclusion  # noqa: E402
from sentence_cases import second_sentence  # noqa: E402

_RECIPE = ("テスト\n[材料]\n卵 2個\n塩 少々\n水 200ml\nじゃがいも 2個\n鶏もも肉 1枚\nキャベツ 1/4個\n"
           "砂糖 大さじ1\nしょうゆ 大さじ1\nパセリ 少々\n粉チーズ 適量\n[作り方]\n1. 鍋に水を入れる。{}\n")


def _sentence(sentence: str):
    return second_sentence(_RECIPE, sentence)


def _reason(sentence: str) -> Exclusion | None:
    return _sentence(sentence).excluded


# --------------------------------------------------------------------------
# A permission or a substitute (〜てもよい, 〜でもOK, 〜で代用できます): the action is optional, conditional
# (spec section 2 "an optional action", rule 8).  An evaluation of the alternative (〜ても美味しい, the spec's own
# comment example), a negation (〜なくても大丈夫), a tool used (〜を使ってもOK), leaving a food out (抜いても), a ※
# note, and a permission inside brackets are not.
PERMISSIONS = [
    ("仕上げに粉チーズを振ってもよい。", Exclusion.CONDITIONAL),  # an operation permitted
    ("焼き上がったらパセリを散らしてもOKです。", Exclusion.CONDITIONAL),  # casual OK, です
    ("じゃがいもは皮ごと煮てもかまいません。", Exclusion.CONDITIONAL),  # かまいません
    ("しょうゆがなければ、塩でも大丈夫です。", Exclusion.CONDITIONAL),  # a substitute under a lack
    ("鍋がなければ、深めのフライパンでも代用できます。", Exclusion.CONDITIONAL),  # 代用できる
    ("忙しい朝は冷凍のキャベツでもいいけど、最後に加えてね。", Exclusion.CONDITIONAL),  # then instructions for it
    ("焼いたあとに粉チーズをかけても美味しい。", Exclusion.COMMENT),  # negative: an evaluation (spec example)
    ("キャベツは細かく刻まなくても大丈夫です。", Exclusion.COMMENT),  # negative: nothing to do
    ("手で混ぜるのが大変なら、ミキサーを使ってもOK。", Exclusion.COMMENT),  # negative: a tool, no operation
    ("辛いのが苦手なら、しょうゆは抜いても大丈夫です。", Exclusion.COMMENT),  # negative: leaving a food out
    ("※仕上げに粉チーズを振ってもよい。", Exclusion.COMMENT),  # negative: a ※ note stays advice (rule 8)
    ("翌日は、つぶして卵焼きの具にしてもいい。", Exclusion.COMMENT),  # negative: after the meal (rule 8)
    ("今回は新じゃがを使ったけど、普通のじゃがいもでもOK。", Exclusion.COMMENT),  # negative: the writer's account
]


@pytest.mark.parametrize("sentence, expected", PERMISSIONS)
def test_a_permitted_operation_or_substitute_is_conditional(sentence, expected):
    assert _reason(sentence) is expected


def test_a_permission_in_brackets_keeps_the_instruction():
    analysed = _sentence("じゃがいもを水に10分さらす（一晩でもOK）。")
    assert analysed.excluded is None
    assert [t.operation for t in analysed.tasks] == ["marinate"]


# --------------------------------------------------------------------------
# A safety reminder or an adult's help, with no operation: a comment, not an act of no cooking.  Read by the
# words' dictionary forms, so hiragana text (おとな, やくそく) is read as 大人, 約束.
SAFETY = [
    ("ここから先は大人の人と一緒にやりましょう。", Exclusion.COMMENT),
    ("ここからは おとなの ひとに てつだって もらおう。", Exclusion.COMMENT),  # hiragana
    ("ほうちょうの やくそくを まもろう！", Exclusion.COMMENT),  # hiragana 約束
    ("鍋のふちは熱いので、火傷に気をつけましょう。", Exclusion.COMMENT),
]


@pytest.mark.parametrize("sentence, expected", SAFETY)
def test_a_safety_reminder_with_no_operation_is_a_comment(sentence, expected):
    assert _reason(sentence) is expected


def test_a_safety_word_beside_an_operation_keeps_the_task():
    analysed = _sentence("大人の人と一緒に、じゃがいもを鍋に入れよう。")
    assert analysed.excluded is None
    assert "add" in [t.operation for t in analysed.tasks]


# --------------------------------------------------------------------------
# A statement to the reader, a plain verb and よ, no operation: a comment (what can be done, what happens).
STATEMENTS = [
    ("ピクニックにも もっていけるよ。", Exclusion.COMMENT),
    ("時間がたつと ふっくら ふくらむよ。", Exclusion.COMMENT),
]


@pytest.mark.parametrize("sentence, expected", STATEMENTS)
def test_a_plain_statement_ending_on_yo_is_a_comment(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# A prohibition noun as the predicate (禁物, 厳禁, NG): a warning, comment, whatever its clause names.
PROHIBITIONS = [
    ("煮立てるは禁物なり。", Exclusion.COMMENT),  # old written copula なり
    ("ここで強火にするのは厳禁です。", Exclusion.COMMENT),
    ("混ぜすぎはNG。", Exclusion.COMMENT),
]


@pytest.mark.parametrize("sentence, expected", PROHIBITIONS)
def test_a_prohibition_is_a_comment(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# Work already done (済み): information about the food, a comment, not a cut.
def test_work_already_done_is_information():
    assert _reason("キャベツはカット済みです。") is Exclusion.COMMENT
    assert _reason("キャベツはざく切りにする。") is None  # negative: the instruction itself


# --------------------------------------------------------------------------
# Appliance control: every clause ends on a verb that works the appliance (取り付ける, セットする, 押す, 選ぶ):
# no-cooking, whatever a compound noun inside reads as (まぜ羽 is no mix).  A clause with an operation keeps it.
APPLIANCE = [
    ("まぜ羽を本体に取り付け、内釜をセットする。", Exclusion.NO_COOKING, []),  # まぜ read as mix, 取り付け as 取る
    ("メニューで「煮物」を選び、スタートボタンを押す。", Exclusion.NO_COOKING, []),
    ("ふたをして、スタートボタンを押す。", None, ["cover"]),  # negative: the cover is kept (rule 2)
    ("炊飯器のスイッチを入れる。", Exclusion.NO_COOKING, []),  # a control acted on (appliance_control): no add
    ("ホットプレートの電源を切る。", Exclusion.NO_COOKING, []),  # no cut
    # negative: the food's add keeps the sentence (the switch clause's own add is a sequencing leftover, not checked)
    ("鍋にじゃがいもを入れてスイッチを入れる。", None, ["add"]),
    ("クッキーを天板に並べる。", None, ["transfer"]),  # negative: クッキー is no キー (one token)
]


@pytest.mark.parametrize("sentence, expected, operations", APPLIANCE)
def test_appliance_control_is_no_cooking(sentence, expected, operations):
    analysed = _sentence(sentence)
    assert analysed.excluded is expected
    if expected is None:
        assert [t.operation for t in analysed.tasks][:len(operations)] == operations


# --------------------------------------------------------------------------
# Old printing: the small っ written full size (減つたら) is a shortage's conditional; 〜すること is the top-up's
# instruction: conditional.  Hand washing in children's hiragana (てを せっけんで あらおう) is no-cooking.
def test_an_old_spelling_shortage_then_a_top_up_is_conditional():
    assert _reason("途中で水が減つたら差し水をすること。") is Exclusion.CONDITIONAL
    assert _reason("水が減ったら差し水をすること。") is Exclusion.CONDITIONAL  # the modern spelling


def test_washing_hands_with_soap_in_hiragana_is_no_cooking():
    # (without よく UniDic reads あらおう as two interjections: a tokenisation matter, not this rule's)
    assert _reason("りょうりの まえに、てを せっけんで よく あらおう。") is Exclusion.NO_COOKING
    assert _reason("じゃがいもを よく あらおう。") is None  # negative: a food washed


# --------------------------------------------------------------------------
def test_the_session12_rows_are_read_from_remark_shapes():
    table = default_phrases()["remark_shapes"]
    assert {"良い", "大丈夫", "代用"} <= set(table.patterns("permission"))
    assert {"大人", "約束"} <= set(table.patterns("safety"))
    assert "禁物" in table.patterns("prohibition")
    assert "済み" in table.patterns("done")
    assert {"取り付ける", "セット", "押す"} <= set(table.patterns("appliance"))
    assert {"抜く", "省く"} <= set(table.patterns("omission"))
    assert "減つ" in table.patterns("shortage")


# --------------------------------------------------------------------------
# A note label on a line of its own (附記。, メモ。; tips.tsv) opens a note: the sentences after it in the step are
# advice, comment (rule 8), whatever they name.  A label inside a sentence (メモ用紙) is no label line.
def test_the_sentences_after_a_label_line_are_a_note():
    analysis = analyze_text(_RECIPE.format("附記。卵を落としても宜しい。仕上げに塩を少しふる。"))
    reasons = [s.excluded for s in analysis.steps[0].sentences]
    assert reasons == [None, Exclusion.COMMENT, Exclusion.COMMENT, Exclusion.COMMENT]


def test_a_label_word_inside_a_sentence_opens_no_note():
    analysis = analyze_text(_RECIPE.format("メモの通りに塩を少しふる。"))
    assert [s.excluded for s in analysis.steps[0].sentences] == [None, None]


# --------------------------------------------------------------------------
# A sentence of marks only after another sentence of the step (marks a page leaves after a 。; a stray closing 』
# of a scanned page now stays with the sentence it closes, test_variants12) has no words: nothing is left out, and
# no task comes of it.  A step of marks only (♪♪♪, the golden case nojp_symbols) stays excluded as no-cooking, and
# a line in Latin letters only is still read (no Japanese).
def test_a_sentence_of_marks_only_is_not_left_out():
    # Marks right after a sentence's end mark stay with that sentence (textnorm.split_sentences, session 13), so
    # nothing is left out and the instruction keeps its task.
    step = analyze_text(_RECIPE.format("♪♪")).steps[0]
    assert step.excluded is None and all(sentence.excluded is None for sentence in step.sentences)
    assert [sentence.text for sentence in step.sentences] == ["鍋に水を入れる。♪♪"] and step.sentences[0].tasks
    assert _reason("Enjoy!") is Exclusion.NO_COOKING
    alone = analyze_text(_RECIPE.format("") + "2. ♪♪♪\n")
    assert alone.steps[1].excluded is Exclusion.NO_COOKING


# --------------------------------------------------------------------------
# Conditions and options written in hiragana (conditionals.tsv, condition_words.tsv: ばあい, おこのみで, このみで),
# as children's pages write 場合 and お好みで; the concession ばあいでも stays no condition.
HIRAGANA_CONDITIONS = [
    ("やわらかい ばあいは、こむぎこを すこし たす。", Exclusion.CONDITIONAL),
    ("おこのみで パセリを ちらしてね。", Exclusion.CONDITIONAL),
    ("このみで しおを ふる。", Exclusion.CONDITIONAL),
    ("さめた ばあいでも、なべに もどして あたためる。", None),  # negative: even if, the action is instructed
]


@pytest.mark.parametrize("sentence, expected", HIRAGANA_CONDITIONS)
def test_conditions_in_hiragana(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# A food chosen by a negated state (a selection, remark_shapes.tsv selection, session 10's 大きいものは, now with the
# food named): every task done to it is conditional (rule 8).  A negation with a を-object is the cook's own
# choice, no state judged.
SELECTIONS = [
    ("殻が開かないはまぐりは、取り除く。", Exclusion.CONDITIONAL),
    ("中まで火の通らないじゃがいもは、もう少し煮る。", Exclusion.CONDITIONAL),
    ("皮をむかないじゃがいもは、たわしでよく洗う。", None),  # negative: a を-object, the cook's choice
]


@pytest.mark.parametrize("sentence, expected", SELECTIONS)
def test_a_food_chosen_by_a_negated_state(sentence, expected):
    assert _reason(sentence) is expected


# --------------------------------------------------------------------------
# A verb's 〜ては and then a word that forbids it (〜てはいけない, 〜てはダメ, 〜てはならない): a warning, comment, even
# though the verb names an operation (the robot must not do it).  〜なくてはならない is an obligation, not this.
FORBIDDEN_ACTS = [
    ("焼いている間は、ふたを開けてはいけません。", Exclusion.COMMENT),
    ("ここでかき混ぜてはダメ！", Exclusion.COMMENT),
    ("生地を強くこねてはならない。", Exclusion.COMMENT),
]


@pytest.mark.parametrize("sentence, expected", FORBIDDEN_ACTS)
def test_a_forbidden_act_is_a_warning(sentence, expected):
    assert _reason(sentence) is expected


def test_te_wa_with_no_prohibition_keeps_the_instruction():
    assert _reason("卵を割ってボウルに入れてください。") is None  # negative: an instruction with て
    assert _reason("煮立ってはじめて火を弱める。") is None  # negative: 〜てはじめて, no prohibition word


def test_an_obligation_is_not_read_as_a_prohibition():
    # the shape alone (the sequencer drops the negated verb's task, so the sentence's reason is decided elsewhere)
    no_tasks = SentenceTasks(tasks=(), conditional=False, commentary=False, had_verbs=True, flat=(), codes_found=True)
    assert not exclusions._forbids(_sentence("生地をこねなくてはならない。").morphemes, no_tasks)
    assert exclusions._forbids(_sentence("生地をこねてはならない。").morphemes, no_tasks)


# --------------------------------------------------------------------------
# A page number pointed to (→P.23, p.45) with no operation: a reference (rule 16); a step label (STEP.1) and a
# pointer in brackets inside an instruction are not.
PAGE_POINTERS = [
    ("ソースの作り方は→P.23", Exclusion.REFERENCE),
    ("たれは p.48 を見てね。", Exclusion.REFERENCE),
    ("鍋に水を入れる（→P.12）。", None),  # negative: the instruction is kept
]


@pytest.mark.parametrize("sentence, expected", PAGE_POINTERS)
def test_a_page_pointer_is_a_reference(sentence, expected):
    assert _reason(sentence) is expected
