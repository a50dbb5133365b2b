"""Exclusions, session 9: evaluate's per-sentence counting (spec section 5) and the sentence shapes that decide a
reason on unseen writing (spec section 2, 3a rule 8).

Every sentence here was written for these tests; the development corpora only showed which shape of sentence to
look for.  Each block names its shape and has negative cases beside the positive ones.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from kitchen_planner.evaluation.gold import GoldRecipe, GoldStep, GoldTask  # noqa: E402
from kitchen_planner.evaluation.scoring import score_recipe, summarise  # noqa: E402
from kitchen_planner.types import (  # noqa: E402
    Exclusion,
    Ingredient,
    Recipe,
    RecipeAnalysis,
    SentenceAnalysis,
    StepAnalysis,
    Task,
)


# --------------------------------------------------------------------------
# Counting: exclusion precision and recall are per sentence (spec section 5, "exclusion accuracy per sentence").
# A step the analysis excludes as a whole leaves out each of its sentences with its own reason; a gold step
# excluded as a whole leaves out each sentence the analysis read in it with the step's reason; a gold step that
# lists dropped reasons with no tasks is the same step written sentence by sentence.

def _sentence(excluded: Exclusion | None = None, *tasks: Task) -> SentenceAnalysis:
    return SentenceAnalysis(text="", morphemes=(), matches=(), tasks=tasks, excluded=excluded)


def _measures(gold_steps, predicted_steps) -> tuple[float, float]:
    recipe = Recipe(name="r", description="", ingredients=(Ingredient("卵", None),), steps=(), source="r.txt")
    score = score_recipe(GoldRecipe(id="r", recipe="r.txt", steps=tuple(gold_steps), source="r.yaml"),
                         RecipeAnalysis(recipe=recipe, steps=tuple(predicted_steps)))
    evaluation = summarise([score])
    return (evaluation.measure("exclusion precision (left-out sentences by reason)"),
            evaluation.measure("exclusion recall (left-out sentences by reason)"))


def test_a_step_excluded_whole_counts_each_sentence_with_its_reason():
    # gold lists each sentence of a step with no action; the analysis lists them too (session 13: mixed reasons
    # give the step no single reason, spec section 5)
    gold_steps = [GoldStep(1, (), None, ("conditional", "conditional", "reference"))]
    predicted = [StepAnalysis(1, (_sentence(Exclusion.CONDITIONAL), _sentence(Exclusion.CONDITIONAL),
                                  _sentence(Exclusion.REFERENCE)))]
    assert predicted[0].excluded is None
    assert predicted[0].dropped == (Exclusion.CONDITIONAL, Exclusion.CONDITIONAL, Exclusion.REFERENCE)
    assert _measures(gold_steps, predicted) == (1.0, 1.0)


def test_a_gold_step_excluded_whole_counts_each_sentence_read():
    gold_steps = [GoldStep(1, (), "comment", ())]
    both = [StepAnalysis(1, (_sentence(Exclusion.COMMENT), _sentence(Exclusion.COMMENT)))]
    assert _measures(gold_steps, both) == (1.0, 1.0)
    one_reason_differs = [StepAnalysis(1, (_sentence(Exclusion.COMMENT), _sentence(Exclusion.NO_COOKING)))]
    assert _measures(gold_steps, one_reason_differs) == (0.5, 0.5)
    # the analysis keeps one sentence of the two: one agreeing left-out sentence of two in gold
    one_kept = [StepAnalysis(1, (_sentence(None, Task("flip", ())), _sentence(Exclusion.COMMENT)))]
    assert _measures(gold_steps, one_kept) == (1.0, 0.5)


def test_a_kept_step_counts_its_dropped_sentences_only():
    gold_steps = [GoldStep(1, (GoldTask("flip", ()),), None, ("comment",))]
    predicted = [StepAnalysis(1, (_sentence(None, Task("flip", ())), _sentence(Exclusion.COMMENT),
                                  _sentence(Exclusion.CONDITIONAL)))]
    assert _measures(gold_steps, predicted) == (0.5, 1.0)


# --------------------------------------------------------------------------
# Sentence shapes.  Each sentence is the second of a step whose first is an instruction, so its reason is its own.

from kitchen_planner.analysis.pipeline import analyze_text  # noqa: E402
from sentence_cases import second_sentence  # noqa: E402

_RECIPE = ("テスト\n[材料]\n卵 2個\n塩 少々\n水 200ml\nさんま 2尾\n鶏もも肉 1枚\nキャベツ 1/4個\nソース 適量\n"
           "[作り方]\n1. 鍋に水を入れる。{}\n")


def _reason(sentence: str) -> Exclusion | None:
    return second_sentence(_RECIPE, sentence).excluded


def _operations(sentence: str) -> list[str]:
    analysed = second_sentence(_RECIPE, sentence)
    return [t.operation for t in analysed.tasks] if analysed.excluded is None else []


# A request that hangs on something seen (remark_shapes.tsv event, consequence): a conditional form after a verb
# (〜たら, 〜ば, 〜場合は), then a predicate that asks the reader to act but is no operation, is an action that
# depends on what is seen: conditional (rule 8), not no-cooking.  A result stated after the clause stays no-cooking;
# a clause before a listed operation is a temporal clause and keeps its task (spec section 2).
EVENTS = [
    ("途中で湯が減って豆が見えてきたら、差し水をしてな。", Exclusion.CONDITIONAL),
    ("皮が網にくっついたら、無理にはがさずに少し待て。", Exclusion.CONDITIONAL),
    ("煙が上がったら、魚を網の端によけるべし。", Exclusion.CONDITIONAL),
    ("泡があふれそうな場合は、ふたをずらしてください。", Exclusion.CONDITIONAL),
    ("竹串でつついて、すっと崩れたら煮えとるよ。", Exclusion.NO_COOKING),  # a result stated, no request
    ("指で触って確かめてね。", Exclusion.NO_COOKING),  # a request, but no conditional clause
]


@pytest.mark.parametrize("sentence, expected", EVENTS)
def test_a_request_that_hangs_on_something_seen_is_conditional(sentence, expected):
    assert _reason(sentence) is expected


def test_a_temporal_clause_before_an_operation_keeps_its_task():
    assert _operations("湯が沸いたら、卵を入れてね。") == ["boil", "add"]  # rule 3: 沸く is boil
    assert _operations("色が変わったら、卵を入れてね。") == ["add"]  # rule 2b: a state clause, no task


# A statement whose predicate is a noun or adjectival noun right after its subject (a が-phrase or a pronoun), with no
# copula: 「…くらいがベスト」, 「←これ大事」; a verb compounded into the noun (焼き|どき) is no operation.  Listing what
# to add (塩を少々, after を) is the complemented add of rule 2.
NOMINAL = [
    ("火は、炭が白くなったくらいがベスト。", Exclusion.COMMENT),
    ("強く押さないで←これ大事", Exclusion.COMMENT),
    ("炭の炎が落ち着いて、灰をかぶったくらいが焼きどき。", Exclusion.COMMENT),
    ("温度が高すぎて、油がすぐに焦げる。", Exclusion.COMMENT),  # 高|すぎて is a degree, not an act before it
]


@pytest.mark.parametrize("sentence, expected", NOMINAL)
def test_a_noun_predicate_after_its_subject_is_a_comment(sentence, expected):
    assert _reason(sentence) is expected


def test_a_listed_amount_stays_an_addition():
    assert _operations("塩を少々。") == ["add"]


# A question to the reader that names foods but no verb (a complemented add read from its nouns) is a comment; a
# statement of the same nouns is a complemented add.
def test_a_question_naming_a_food_with_no_verb_is_a_comment():
    assert _reason("みんなは卵とろとろ派？") is Exclusion.COMMENT
    assert _reason("卵はとろとろ派?") is Exclusion.COMMENT
    assert _reason("卵を。") is None


# Advice on eating (remark_shapes.tsv eating, anywhere in a sentence with no operation): what the diner should leave
# or when, 「ハーブは食べないで、よけてください」, is a comment (spec section 2's 食べる時に… example), not no-cooking;
# a sentence with no operation and no eating stays no-cooking.
def test_advice_on_eating_with_no_operation_is_a_comment():
    assert _reason("ローリエは食べないで、よけてください。") is Exclusion.COMMENT
    assert _reason("食べさせる前に、必ず大人が温度を確かめましょう。") is Exclusion.COMMENT
    assert _reason("ローリエは、よけておいてください。") is Exclusion.NO_COOKING


# An emoji closes a phrase as ♪ does (phrases.PhraseEnding): a remark after an emoji break that ends on an appraisal
# (comments.tsv 映える) is the remark alone, and its consequence clause (〜と映える) explains nothing before the
# break: the action before it stays (spec section 2: a sentence with any action is kept).
def test_an_action_before_an_emoji_break_stays_beside_the_remark():
    assert _operations("ソースをかけて完成🎉 マヨは細く描くと映える📸") == ["pour"]
    assert _reason("パセリを散らすと映えます。") is Exclusion.COMMENT  # the appraisal alone: no instruction


def test_an_ending_closed_by_an_emoji_is_read_as_closed_by_a_mark():
    from kitchen_planner.analysis.phrases import default_phrases
    decisive = default_phrases()["comments"].ending_pattern("decisive")
    assert decisive.search("マヨは細く描くと映える📸") and decisive.search("マヨは細く描くと映える♪")
    assert not decisive.search("映える器に盛る📸")


# A line that opens a step with a clause ending on a completion word before a space (「一晩漬けたら完成🎉 …」) is a
# sentence, not a heading (rule 9 takes a short title: a verb in its dictionary form or a noun phrase).
def test_a_completion_clause_before_a_space_is_no_heading():
    analysis = analyze_text("テスト\n[材料]\n卵 2個\nめんつゆ 50ml\n[作り方]\n1. 鍋に湯を沸かす。\n"
                            "2. 卵をめんつゆに一晩漬けたら完成🎉 3日で食べてね\n"  # 漬けたら is no relative clause of 完成
                            "3. 焼き加減を確認 竹串を刺して確かめる。\n")
    step_2, step_3 = analysis.steps[1], analysis.steps[2]
    assert step_2.sentences[0].excluded is None and "marinate" in [t.operation for t in step_2.tasks]
    assert step_3.sentences[0].excluded is Exclusion.NOT_PROCEDURE  # a noun phrase with a particle: a heading


# Step titles (rule 9) before a space: a causative in its dictionary form (味を含ませる, 生地を休ませる) ends a title
# as a plain verb does; 付け合わせ (the side dish's section, headings.tsv) is a heading word as 仕上げ is.
def _first_step(text: str):
    return analyze_text("テスト\n[材料]\n大根 1/2本\nしょうゆ 大さじ2\nにんじん 1本\n[作り方]\n" + text + "\n").steps[0]


@pytest.mark.parametrize("line, heading", [
    ("1. 味を含ませる\u3000しょうゆを加え、さらに15分煮る。", "味を含ませる"),
    ("1. 生地を休ませる 生地をラップで包み、冷蔵庫で30分置く。", "生地を休ませる"),
    ("1. 付け合わせ にんじんは輪切りにしてゆでる。", "付け合わせ"),
])
def test_a_title_before_a_space_is_not_procedure(line, heading):
    step = _first_step(line)
    assert step.sentences[0].text == heading and step.sentences[0].excluded is Exclusion.NOT_PROCEDURE
    assert step.tasks  # the instructions after it keep their tasks


def test_a_side_dish_named_in_a_sentence_is_no_heading():
    step = _first_step("1. 付け合わせのにんじんを輪切りにする。")
    assert len(step.sentences) == 1 and step.sentences[0].excluded is None


# After the meal (remark_shapes.tsv aftermeal): care of a tool or advice once the meal is eaten (食べ終わった…)
# is after the fact (rule 8), a comment, whatever operations it names; the same care during the cooking is kept.
def test_care_after_the_meal_is_a_comment():
    assert _reason("食べ終わった鍋は、熱いうちにお湯を入れて汚れを落とし、油を薄く塗っておく。") is Exclusion.COMMENT
    assert _reason("食べ終わったら、フライパンに湯を入れて火にかけておく。") is Exclusion.COMMENT
    assert _operations("食後のデザートに、いちごを器に盛る。") == ["transfer"]  # a dessert for after the meal
    assert _operations("フライパンを洗ったら、油を薄く塗る。") == ["wash", "spread"]  # during the cooking


# Another use of the dish suggested (remark_shapes.tsv also): a task that puts the dish into a food marked 〜にも
# ("also") and acts on no food is a serving suggestion, a comment; a food acted on, or a plain destination, keeps it.
def test_another_use_of_the_dish_suggested_is_a_comment():
    assert _reason("お弁当にも入れてね〜 #きんぴら #作り置き") is Exclusion.COMMENT
    assert _reason("うどんにものせてみてね。") is Exclusion.COMMENT
    assert _operations("卵をお弁当に入れてね。") == ["add"]
    assert _operations("ごはんにのせてね #丼") == ["transfer"]
    assert _operations("鍋にも油を塗る。") == ["spread"]


# Hashtags closing a line are no part of its ending (phrases.PhraseEnding): 「卵を入れる #簡単」 ends on 入れる, an
# instruction, not on 簡単 (a decisive remark); a line of tags alone is read as written.
def test_hashtags_closing_a_line_are_no_part_of_its_ending():
    assert _operations("卵を入れる #簡単 #時短") == ["add"]
    assert _reason("焼くだけで美味しい #おうちごはん") is Exclusion.COMMENT  # 美味しい ends it before the tag
    assert _operations("器に盛る #1") == ["transfer"]  # #1 is no tag
    from kitchen_planner.analysis.phrases import default_phrases
    decisive = default_phrases()["comments"].ending_pattern("decisive")
    assert not decisive.search("卵を入れる #簡単") and decisive.search("とても簡単 #時短") and decisive.search("#簡単")
