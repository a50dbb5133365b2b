"""Gold files: reading, checking, and the fair comparison of predicted codes and tasks."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kitchen_planner.errors import GoldError  # noqa: E402
from kitchen_planner.evaluation.gold import (  # noqa: E402
    GoldCode,
    GoldStep,
    GoldTask,
    code_matches,
    explain_step_mismatch,
    load_gold,
    normalise_word,
    parse_gold,
    step_matches,
    task_matches,
)
from kitchen_planner.types import (  # noqa: E402
    Code,
    CodeType,
    Exclusion,
    SentenceAnalysis,
    StepAnalysis,
    Task,
)

SHARED_GOLD = Path(__file__).resolve().parents[2] / "shared" / "recipes" / "gold"


def code(code_type: str, word: str, surface: str | None = None, *, ref: int | None = None) -> Code:
    return Code(type=CodeType(code_type), id=0, word=word, surface=surface if surface is not None else word, ref=ref)


def task(operation: str, *codes: Code) -> Task:
    return Task(operation=operation, codes=codes)


def sentence(*tasks: Task, excluded: Exclusion | None = None) -> SentenceAnalysis:
    return SentenceAnalysis(text="", morphemes=(), matches=(), tasks=tasks, excluded=excluded)


def gold_code(text: str) -> GoldCode:
    code_type, _, words = text.partition(":")
    return GoldCode(code_type, tuple(words.split("|")))


def gold_task(operation: str, *codes: str) -> GoldTask:
    return GoldTask(operation, tuple(gold_code(text) for text in codes))


PANCAKE_GOLD = """
id: pancake
recipe: pancake.txt
source: the paper
steps:
  - n: 1
    tasks:
      - [add, "U:ボール|ボウル", "A:水", "F:HM|ホットケーキミックス"]
      - [mix, "S:よく", "T:泡立て器"]
  - n: 2
    excluded: not-procedure
  - n: 3
    tasks:
      - [bake, "C:medium"]
    dropped: [comment, comment]
"""


def test_load_gold_reads_tasks_exclusions_and_alternatives(tmp_path):
    path = tmp_path / "pancake.yaml"
    path.write_text(PANCAKE_GOLD, encoding="utf-8")
    gold = load_gold(path)
    assert gold.id == "pancake" and gold.recipe == "pancake.txt" and gold.source == str(path)
    assert [step.n for step in gold.steps] == [1, 2, 3]
    first = gold.steps[0].tasks[0]
    assert first.operation == "add"
    assert first.codes[0] == GoldCode("U", ("ボール", "ボウル"))
    assert gold.steps[1] == GoldStep(2, (), "not-procedure", ())
    assert gold.steps[2].dropped == ("comment", "comment")
    assert gold.step(3) is gold.steps[2] and gold.step(9) is None


@pytest.mark.parametrize(
    "text, code, fragment",
    [
        ("id: x\nsteps:\n  - n: 1\n    tasks:\n      - [fry_up, \"F:卵\"]\n", "E404", "step 1, task 1"),
        ("id: x\nsteps:\n  - n: 1\n    tasks:\n      - [add, \"卵\"]\n", "E405", "step 1"),
        ("id: x\nsteps:\n  - n: 2\n    tasks:\n      - [add, \"Q:卵\"]\n", "E405", "step 2"),
        ("id: x\nsteps:\n  - n: 1\n    tasks:\n      - [heat, \"C:強火\"]\n", "E405", "heat id"),
        ("id: x\nsteps:\n  - n: 1\n    excluded: boring\n", "E403", "step 1"),
        ("id: x\nsteps:\n  - n: 1\n    dropped: [silly]\n", "E403", "step 1"),
        ("id: x\nsteps:\n  - n: 1\n    excluded: comment\n    tasks:\n      - [add]\n", "E403", "step 1"),
        ("id: x\nsteps:\n  - n: 1\n  - n: 1\n", "E406", "twice"),
        ("id: x\nsteps:\n  - n: zero\n", "E403", "entry 1"),
        ("steps: []\n", "E402", "id"),
        ("id: x\nsteps: {}\n", "E402", "steps"),
        ("id: x\nsteps: [\n", "E401", "YAML"),
        ("- just a list\n", "E402", "mapping"),
    ],
)
def test_bad_gold_files_raise_coded_errors_naming_file_and_step(tmp_path, text, code, fragment):
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(GoldError) as raised:
        load_gold(path)
    message = str(raised.value)
    assert message.startswith(f"[{code}] {path}")
    assert fragment in message


def test_missing_gold_file_is_a_coded_error(tmp_path):
    with pytest.raises(GoldError, match=r"^\[E401\]"):
        load_gold(tmp_path / "absent.yaml")


def test_parse_gold_takes_parsed_data():
    gold = parse_gold({"id": "a", "steps": [{"n": 1, "tasks": [["flip"]]}]}, "memory")
    assert gold.recipe == "a.txt" and gold.steps[0].tasks == (GoldTask("flip", ()),)


@pytest.mark.parametrize(
    "variants",
    [
        ("玉ねぎ", "たまねぎ", "タマネギ", "玉葱"),
        ("ひき肉", "挽肉", "挽き肉"),
        ("ごま", "ゴマ", "胡麻"),
        ("３分", "3分"),
        ("ＨＭ", "HM", "hm"),
    ],
)
def test_normalise_word_folds_script_and_width_variants(variants):
    assert len({normalise_word(word) for word in variants}) == 1


def test_normalise_word_keeps_different_words_apart():
    assert normalise_word("玉ねぎ") != normalise_word("人参")
    assert normalise_word("強火") != normalise_word("弱火")
    assert normalise_word("ボウル") != normalise_word("ボール")


def test_code_matches_alternatives_type_and_script_variants():
    bowl = GoldCode("U", ("ボール", "ボウル"))
    assert code_matches(bowl, code("U", "ボウル", "ボール"))
    assert code_matches(bowl, code("U", "ボウル"))
    assert not code_matches(bowl, code("E", "ボウル"))
    assert not code_matches(bowl, code("U", "皿"))
    onion = GoldCode("F", ("玉ねぎ",))
    assert code_matches(onion, code("F", "たまねぎ"))
    # the listed ingredient name or the surface: either counts
    assert code_matches(GoldCode("F", ("HM", "ホットケーキミックス")), code("F", "ホットケーキミックス", "HM"))
    assert code_matches(GoldCode("F", ("ホットケーキミックス",)), code("F", "ホットケーキミックス", "HM"))


def test_heat_codes_compare_the_heat_id():
    assert code_matches(GoldCode("C", ("low",)), code("C", "low", "弱火"))
    assert not code_matches(GoldCode("C", ("low",)), code("C", "medium", "弱火"))


def test_step_references_compare_as_written():
    bare = GoldCode("F", ("@2",))
    assert code_matches(bare, code("F", "@2", "2"))
    assert not code_matches(bare, code("F", "@3", "3"))
    named = GoldCode("F", ("@2", "キャベツ"))
    assert code_matches(named, code("F", "キャベツ", "キャベツ", ref=2))
    assert code_matches(named, code("F", "@2", "②"))
    assert not code_matches(named, code("F", "キャベツ", ref=3))
    assert not code_matches(named, code("F", "玉ねぎ", ref=2))
    assert not code_matches(GoldCode("F", ("@3",)), code("F", "@2"))


def test_task_matches_codes_as_multisets_in_any_order():
    gold = gold_task("add", "U:ボール|ボウル", "A:水", "F:HM|ホットケーキミックス")
    predicted = task("add", code("F", "ホットケーキミックス", "HM"), code("A", "水"), code("U", "ボウル", "ボール"))
    assert task_matches(gold, predicted)
    assert not task_matches(gold, task("pour", *predicted.codes))
    assert not task_matches(gold, task("add", *predicted.codes[:2]))  # a code missing
    assert not task_matches(gold, task("add", *predicted.codes, code("S", "よく")))  # an extra code


def test_task_matches_counts_repeated_codes_and_matches_one_to_one():
    gold = gold_task("add", "F:卵", "F:白身|卵")
    assert task_matches(gold, task("add", code("F", "卵"), code("F", "卵")))
    # one-to-one: 白身 can only be the 白身|卵 code, so 卵 must be the other (order does not matter)
    assert task_matches(gold, task("add", code("F", "白身"), code("F", "卵")))
    assert task_matches(gold, task("add", code("F", "卵"), code("F", "白身")))
    assert not task_matches(gold_task("add", "F:卵", "F:卵"), task("add", code("F", "卵"), code("F", "白身")))
    assert not task_matches(gold, task("add", code("F", "白身"), code("F", "白身")))


def test_task_matches_can_ignore_code_types():
    gold = gold_task("bake", "C:low", "S:2分")
    predicted = task("bake", code("C", "medium"))
    assert not task_matches(gold, predicted)
    assert task_matches(gold, predicted, ignore_types={"S", "C"})
    assert task_matches(gold, predicted, ignore_types={CodeType.S, CodeType.C})


def test_step_matches_sequence_exclusion_and_dropped():
    gold = GoldStep(3, (gold_task("bake", "S:3分"), gold_task("flip")), None, ("comment",))
    good = StepAnalysis(3, (sentence(task("bake", code("S", "3分")), task("flip")),
                            sentence(excluded=Exclusion.COMMENT)))
    assert step_matches(gold, good)
    reordered = StepAnalysis(3, (sentence(task("flip"), task("bake", code("S", "3分"))),
                                 sentence(excluded=Exclusion.COMMENT)))
    assert not step_matches(gold, reordered)
    wrong_reason = StepAnalysis(3, (sentence(task("bake", code("S", "3分")), task("flip")),
                                    sentence(excluded=Exclusion.CONDITIONAL)))
    assert not step_matches(gold, wrong_reason)
    extra_task = StepAnalysis(3, (sentence(task("bake", code("S", "3分")), task("flip"), task("flip")),
                                  sentence(excluded=Exclusion.COMMENT)))
    assert not step_matches(gold, extra_task)


def test_step_matches_whole_step_exclusion():
    gold = GoldStep(5, (), "not-procedure", ())
    assert step_matches(gold, StepAnalysis(5, (sentence(excluded=Exclusion.NOT_PROCEDURE),)))
    assert not step_matches(gold, StepAnalysis(5, (sentence(excluded=Exclusion.COMMENT),)))
    assert not step_matches(gold, StepAnalysis(5, (sentence(task("add")),)))


def test_explain_step_mismatch_shows_both_sides_and_marks_differences():
    gold = GoldStep(4, (gold_task("bake", "C:low", "S:2分"), gold_task("transfer", "U:皿")), None, ())
    predicted = StepAnalysis(4, (sentence(task("bake", code("C", "low"), code("S", "2分"))),
                                 sentence(excluded=Exclusion.COMMENT)))
    text = explain_step_mismatch(gold, predicted)
    lines = text.splitlines()
    assert lines[0] == "step 4:"
    assert "[bake, C:low, S:2分]" in lines[2] and lines[2].startswith("   ")
    assert "[transfer, U:皿]" in lines[3] and lines[3].lstrip().startswith("!")
    assert "dropped: gold [], predicted [comment]" in text


@pytest.mark.shared
@pytest.mark.skipif(not SHARED_GOLD.is_dir(), reason="../shared/recipes/gold is absent")
def test_every_shared_gold_file_loads():
    files = sorted(SHARED_GOLD.glob("*.yaml"))
    assert files
    for path in files:
        gold = load_gold(path)
        assert gold.id == path.stem
        assert (SHARED_GOLD.parent / gold.recipe).is_file()


def test_explain_step_mismatch_aligns_tasks_in_order():
    gold = GoldStep(2, (gold_task("heat", "F:牛乳"), gold_task("pour", "F:牛乳"), gold_task("mix", "S:よく")), None, ())
    predicted = StepAnalysis(2, (sentence(task("pour", code("F", "牛乳")), task("mix", code("S", "よく"))),))
    lines = explain_step_mismatch(gold, predicted).splitlines()
    assert lines[2].startswith("  !") and "[heat, F:牛乳]" in lines[2] and lines[2].rstrip().endswith("-")
    assert lines[3].startswith("   ") and lines[3].count("[pour, F:牛乳]") == 2
    assert lines[4].startswith("   ") and lines[4].count("[mix, S:よく]") == 2


def test_align_tasks_pairs_by_operation_in_order():
    from kitchen_planner.evaluation.gold import align_tasks

    gold_tasks = (gold_task("cut", "F:人参"), gold_task("boil"), gold_task("add", "F:人参"))
    predicted = (task("boil"), task("add"), task("flip"))
    assert align_tasks(gold_tasks, predicted) == [(1, 0, True), (2, 1, False)]
