"""The analysis pipeline end to end: the paper's pancake (Figs. 7 and 8) and the stage contracts."""

from __future__ import annotations

from pathlib import Path

import pytest

from kitchen_planner.evaluation.gold import load_gold, step_matches, explain_step_mismatch
from kitchen_planner.analysis.pipeline import analyze_file, analyze_text
from kitchen_planner.types import CodeType, Exclusion

ROOT = Path(__file__).resolve().parent.parent
PANCAKE = ROOT / "examples" / "pancake.txt"

# The paper's Fig. 8 in the spec's flat form (section 4): type, and word as the spec writes it.
FIG8 = [
    [("U", "ボウル")],
    [("V", "add"), {("A", "水"), ("F", "ホットケーキミックス")}],
    [("V", "mix"), {("S", "よく"), ("T", "泡立て器")}],
    [("E", "ホットプレート")],
    [("C", "heated")],
    [("V", "pour"), {("F", "生地"), ("T", "お玉")}],
    [("V", "bake"), {("S", "3分")}],
    [("V", "flip"), set()],
    [("U", "皿")],
    [("C", "low")],
    [("V", "bake"), {("S", "2分")}],
    [("V", "transfer"), set()],
]


@pytest.fixture(scope="module")
def pancake():
    return analyze_file(PANCAKE)


def _flat_groups(analysis):
    """The flat form grouped as Fig. 8 prints it: each E/U/C code alone, each V with its dependents as a set."""
    groups = []
    for step in analysis.steps:
        for sentence in step.sentences:
            tasks = iter(sentence.tasks)
            for code in sentence.flat:
                if code.type == CodeType.V:
                    task = next(tasks)
                    groups.append([("V", task.operation), set()])
                elif code.type in (CodeType.A, CodeType.F, CodeType.S, CodeType.T):
                    groups[-1][1].add((code.type.value, code.word))
                else:
                    groups.append([(code.type.value, code.word)])
    return groups


def test_pancake_flat_form_is_the_papers_fig_8(pancake):
    assert _flat_groups(pancake) == FIG8


def test_pancake_task_form_equals_the_gold(pancake):
    gold = load_gold(ROOT / "tests" / "data" / "fixtures" / "pancake.gold.yaml")
    by_n = {s.n: s for s in pancake.steps}
    for gold_step in gold.steps:
        assert step_matches(gold_step, by_n[gold_step.n]), explain_step_mismatch(gold_step, by_n[gold_step.n])


def test_shared_development_pancake_too(shared_recipes):
    analysis = analyze_file(shared_recipes / "pancake.txt")
    gold = load_gold(shared_recipes / "gold" / "pancake.yaml")
    by_n = {s.n: s for s in analysis.steps}
    assert all(step_matches(g, by_n[g.n]) for g in gold.steps)


def test_codes_carry_word_surface_and_roles(pancake):
    add = pancake.steps[0].tasks[0]
    codes = {c.word: c for c in add.codes}
    assert codes["ホットケーキミックス"].surface == "HM"  # the listed ingredient named by an abbreviation
    assert codes["ボウル"].surface == "ボール" and codes["ボウル"].role.value == "target"
    assert codes["水"].role.value == "object"
    mix = pancake.steps[0].tasks[1]
    assert {c.word: c.role.value for c in mix.codes}["泡立て器"] == "tool"


def test_step_with_no_japanese_or_no_cooking_is_excluded_not_an_error():
    analysis = analyze_text("テスト\n[steps]\n1. Mix well!\n2. 美味しくなるように念じる\n3. 鍋に水を入れる\n")
    assert analysis.steps[0].excluded == Exclusion.NO_COOKING
    assert analysis.steps[1].excluded == Exclusion.NO_COOKING
    assert analysis.steps[2].excluded is None and analysis.steps[2].tasks[0].operation == "add"


def test_default_vocabulary_is_loaded_once_per_process():
    from kitchen_planner.analysis.pipeline import load_default_vocabulary

    assert load_default_vocabulary() is load_default_vocabulary()


def test_hiragana_ingredient_fused_with_a_particle_is_still_found():
    """UniDic reads ずんだに as ずん + だに (a tick): the recipe's own list finds ずんだ in the text."""
    analysis = analyze_text("もち\n[ingredients]\nずんだ 50g\nにんじん 1本\n[steps]\n1. ずんだにもちを入れる\n"
                            "2. にんじんはいちょう切りにする\n")
    add = analysis.steps[0].tasks[0]
    assert add.operation == "add" and {c.word for c in add.codes} == {"ずんだ", "もち"}
    cut = analysis.steps[1].tasks
    assert [(t.operation, [c.word for c in t.codes]) for t in cut] == [("cut", ["にんじん"])]


def test_parallel_construction_with_an_elided_verb_gives_one_task_per_food():
    """Spec 3a rule 4: 鶏肉は一口大に、玉ねぎは薄切りにする -> one cut each; a group mark with は is one phrase."""
    analysis = analyze_text("テスト\n[ingredients]\n鶏肉 200g\n玉ねぎ 1個\n☆醤油 大さじ1\n☆砂糖 小さじ1\n[steps]\n"
                            "1. 鶏肉は一口大に、玉ねぎは薄切りにする。\n2. ☆は混ぜ合わせておく。\n")
    assert [(t.operation, [c.word for c in t.codes]) for t in analysis.steps[0].tasks] == \
        [("cut", ["鶏肉"]), ("cut", ["玉ねぎ"])]
    assert [(t.operation, [c.word for c in t.codes]) for t in analysis.steps[1].tasks] == \
        [("mix", ["醤油", "砂糖"])]


def test_a_misspelling_is_not_guessed_at():
    """No proofreading (issue 8 item 7): まふまし is no verb the tables know, so the sentence has no task."""
    analysis = analyze_text("x\n[ingredients]\n小麦粉 適量\n[steps]\n1. 小麦粉を両面にまふまし、余計な粉は落とします。\n")
    assert analysis.steps[0].tasks == ()


def test_fold_width_reads_negative_circled_numbers_as_digits():
    """❶..❿ (U+2776..U+277F, which NFKC keeps) are the step numbers 1..10; ～ and ~ stay the wave dash 〜."""
    from kitchen_planner.analysis.textnorm import fold_width

    assert fold_width("❶❷❸❹❺❻❼❽❾❿") == "12345678910"
    assert fold_width("❸のボウルに１００ｇ～２００ｇ") == "3のボウルに100g〜200g"
    assert fold_width("①ｶﾞ") == "1ガ"
