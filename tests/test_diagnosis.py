"""Failure causes diagnosed from the pipeline's intermediate results (morphemes, matches, exclusions)."""

from __future__ import annotations

import sys
from pathlib import Path

import fugashi
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kitchen_planner.evaluation.diagnosis import Cause, find_aligned_span, find_split, primary, Diagnosis  # noqa: E402
from kitchen_planner.evaluation.scoring import score_recipe  # noqa: E402
from kitchen_planner.evaluation.gold import GoldCode, GoldRecipe, GoldStep, GoldTask  # noqa: E402
from kitchen_planner.types import (  # noqa: E402
    Code,
    CodeMatch,
    CodeType,
    Exclusion,
    Ingredient,
    Morpheme,
    Recipe,
    RecipeAnalysis,
    SentenceAnalysis,
    StepAnalysis,
    Task,
    VocabEntry,
)

_TAGGER = fugashi.Tagger()


def morphemes(text: str) -> tuple[Morpheme, ...]:
    result, position = [], 0
    for node in _TAGGER(text):
        start = text.find(node.surface, position)
        position = start + len(node.surface)
        lemma = None if node.is_unk else node.feature.lemma
        key = (lemma or node.surface).split("-")[0]
        result.append(Morpheme(node.surface, key, lemma or "", node.feature.pos1 or "", "", "", "", "", "",
                               start, position))
    return tuple(result)


class FakeVocabulary:
    """The two methods diagnosis uses, over a handful of rows."""

    def __init__(self, rows: dict[CodeType, list[tuple[str, ...]]]):
        self.rows = {}
        for code_type, entries in rows.items():
            self.rows[code_type] = tuple(
                VocabEntry(code_type, index, entry[0], (),
                           (("operation", entry[1]),) if code_type is CodeType.V else
                           (("heat", entry[1]),) if code_type is CodeType.C else ())
                for index, entry in enumerate(entries))

    def entries(self, code_type: CodeType):
        return self.rows.get(code_type, ())


VOCABULARY = FakeVocabulary({
    CodeType.V: [("切る", "cut"), ("入れる", "add"), ("混ぜる", "mix"), ("焼く", "bake"), ("かける", "pour")],
    CodeType.F: [("むね肉",), ("卵",), ("玉ねぎ",)],
    CodeType.A: [("塩",), ("ごま",)],
    CodeType.C: [("弱火", "low")],
})


def code(code_type: str, word: str, **fields) -> Code:
    return Code(type=CodeType(code_type), id=fields.pop("id", 0), word=word, surface=fields.pop("surface", word),
                **fields)


def verb(word: str) -> Code:
    entry = next(entry for entry in VOCABULARY.entries(CodeType.V) if entry.word == word)
    return code("V", word, id=entry.id)


def sentence(text: str, *tasks: Task, excluded: Exclusion | None = None,
             matches: tuple[CodeMatch, ...] = ()) -> SentenceAnalysis:
    return SentenceAnalysis(text=text, morphemes=morphemes(text), matches=matches, tasks=tasks, excluded=excluded)


def run(gold_tasks: tuple[GoldTask, ...], sentences: tuple[SentenceAnalysis, ...], *, dropped=(),
        ingredients=("卵",)):
    gold = GoldRecipe("r", "r.txt", (GoldStep(1, gold_tasks, None, tuple(dropped)),), "r.yaml")
    recipe = Recipe("r", "", tuple(Ingredient(name, None) for name in ingredients), (), "r.txt")
    score = score_recipe(gold, RecipeAnalysis(recipe, (StepAnalysis(1, sentences),)), VOCABULARY)
    return [row for row in score.rows if row.status != "match"]


def gtask(operation: str, *codes: str) -> GoldTask:
    return GoldTask(operation, tuple(GoldCode(text[0], tuple(text[2:].split("|"))) for text in codes))


def test_word_in_neither_vocabulary_nor_ingredients_is_missing_from_database():
    rows = run((gtask("cut", "F:ズッキーニ"),), (sentence("ズッキーニを切る", Task("cut", (), verb=verb("切る"))),))
    assert [(row.status, row.cause) for row in rows] == [("partial", Cause.MISSING_FROM_DATABASE.value)]
    assert "neither the vocabulary nor the ingredient list" in rows[0].detail


def test_a_listed_ingredient_is_not_missing_from_database():
    rows = run((gtask("cut", "F:ズッキーニ"),), (sentence("ズッキーニを切る", Task("cut", ())),),
               ingredients=("ズッキーニ",))
    assert rows[0].cause == Cause.UNIQUE_EXPRESSION.value  # known, tokens aligned, yet not coded


def test_known_word_split_by_the_tokeniser_is_a_segmentation_failure():
    # UniDic splits 鶏むね肉 as 鶏むね|肉: no token boundary before むね
    rows = run((gtask("cut", "F:むね肉"),), (sentence("鶏むね肉を切る", Task("cut", ())),), ingredients=())
    assert rows[0].cause == Cause.SEGMENTATION.value
    assert "鶏むね|肉" in rows[0].detail


def test_code_read_from_inside_a_longer_word():
    # F:卵 read out of 卵黄: 卵黄 is not in the database (the fake one lacks it) -> database
    rows = run((gtask("spread", "F:卵黄"),), (sentence("卵黄を塗る", Task("spread", (code("F", "卵"),))),),
               ingredients=())
    assert rows[0].cause == Cause.MISSING_FROM_DATABASE.value
    assert "F:卵 was read from inside F:卵黄, a word the database lacks" in rows[0].detail
    # with 卵黄 listed as an ingredient, the shorter match is a segmentation problem
    rows = run((gtask("spread", "F:卵黄"),), (sentence("卵黄を塗る", Task("spread", (code("F", "卵"),))),),
               ingredients=("卵黄",))
    assert rows[0].cause == Cause.SEGMENTATION.value


def test_a_match_over_a_longer_span_is_a_segmentation_failure():
    # the word and the particle after it (スパゲッティ|に) read as another listed ingredient
    wrong = code("F", "スパゲッティーニ", surface="スパゲッティに")
    rows = run((gtask("sprinkle", "F:スパゲッティ"),),
               (sentence("スパゲッティにふる", Task("sprinkle", (wrong,)), matches=(CodeMatch(wrong, 0, 2, "ingredient"),)),),
               ingredients=("スパゲッティ", "スパゲッティーニ"))
    assert [row.cause for row in rows] == [Cause.SEGMENTATION.value]
    assert "longer span スパゲッティに" in rows[0].detail


def test_code_attached_to_another_task_is_wrong_attachment():
    rows = run((gtask("add", "F:卵"), gtask("mix")),
               (sentence("卵を入れて混ぜる", Task("add", ()), Task("mix", (code("F", "卵"),))),))
    assert {row.cause for row in rows} == {Cause.WRONG_ATTACHMENT.value}
    assert len(rows) == 2  # the add that lacks it, the mix that has it


def test_sentence_excluded_that_gold_keeps_is_wrong_exclusion():
    rows = run((gtask("add", "A:塩"),), (sentence("塩を入れる", excluded=Exclusion.CONDITIONAL),))
    assert [(row.status, row.cause) for row in rows] == [("missing", Cause.WRONG_EXCLUSION.value)]
    assert "conditional" in rows[0].detail


def test_task_from_a_sentence_gold_drops_as_comment_is_redundant_content():
    rows = run((gtask("bake"),),
               (sentence("焼く", Task("bake", (), verb=verb("焼く"))),
                sentence("食べる時にごまをかけても美味しい", Task("pour", (code("A", "ごま"),), verb=verb("かける")))),
               dropped=("comment",))
    assert [(row.status, row.cause) for row in rows] == [("extra", Cause.REDUNDANT_CONTENT.value)]


def test_verb_absent_from_the_v_table_is_unique_expression():
    rows = run((gtask("boil"),), (sentence("ぐつぐつさせる"),))
    assert [(row.status, row.cause) for row in rows] == [("missing", Cause.UNIQUE_EXPRESSION.value)]
    assert rows[0].stage == "verb table"


def test_verb_matched_but_no_task_is_found_at_task_building():
    matches = (CodeMatch(verb("焼く"), 0, 1, "vocab"),)
    rows = run((gtask("bake"), gtask("bake")), (sentence("焼く", Task("bake", ()), matches=matches),))
    assert [(row.status, row.stage) for row in rows] == [("missing", "task building")]


def test_a_verb_that_made_a_task_does_not_explain_a_second_missing_one():
    bake = verb("焼く")
    matches = (CodeMatch(bake, 1, 2, "vocab"),)  # こんがり|焼く
    rows = run((gtask("bake"), gtask("bake")),
               (sentence("こんがり焼く", Task("bake", (), verb=bake), matches=matches),))
    assert [(row.status, row.stage) for row in rows] == [("missing", "verb table")]
    assert "no verb of bake" in rows[0].detail  # 焼く is the first task's verb, not this one's


def test_database_type_differs_from_gold():
    rows = run((gtask("sprinkle", "F:ごま"),), (sentence("ごまを振る", Task("sprinkle", (code("A", "ごま"),))),))
    causes = [row.cause for row in rows]
    assert causes == [Cause.MISSING_FROM_DATABASE.value]
    assert "database" in rows[0].detail


def test_extra_code_gold_does_not_have_is_unique_expression():
    rows = run((gtask("cut"),), (sentence("一口大に切る", Task("cut", (code("S", "一口大"),))),))
    assert [row.cause for row in rows] == [Cause.UNIQUE_EXPRESSION.value]


def test_missing_heat_code_without_a_c_table_word_is_missing_from_database():
    rows = run((gtask("bake", "C:medium"),), (sentence("ほどよい火で焼く", Task("bake", ())),))
    assert [row.cause for row in rows] == [Cause.MISSING_FROM_DATABASE.value]


def test_span_helpers():
    tokens = morphemes("鶏むね肉を切る")
    assert find_aligned_span(tokens, "肉") == (1, 2)
    assert find_aligned_span(tokens, "切る") == (3, 4)
    assert find_split(tokens, "鶏むね肉を切る", "むね肉") == "鶏むね|肉"
    assert find_split(tokens, "鶏むね肉を切る", "肉") is None  # aligned: no split
    assert find_split(tokens, "鶏むね肉を切る", "豚") is None  # absent: no split


def test_primary_takes_the_earliest_stage():
    late = Diagnosis(Cause.WRONG_ATTACHMENT, "attachment", "")
    early = Diagnosis(Cause.SEGMENTATION, "segmentation", "")
    assert primary([late, early]) is early
    assert primary([]) is None


@pytest.mark.parametrize("cause", list(Cause))
def test_every_cause_has_a_priority(cause):
    from kitchen_planner.evaluation.diagnosis import CAUSE_PRIORITY

    assert cause in CAUSE_PRIORITY


# --------------------------------------------------------------------------
# With the real pipeline: take a word out of the database and see the diagnosis name it

PANCAKE = ("ホットケーキ\n\n[ingredients]\nホットケーキミックス 100g\n水 100cc\n\n[steps]\n"
           "1. HMと水をボールに入れ、泡立て器でよくかき混ぜる\n")
PANCAKE_GOLD = GoldRecipe("cake", "cake.txt", (GoldStep(1, (
    gtask("add", "U:ボール|ボウル", "A:水", "F:HM|ホットケーキミックス"), gtask("mix", "S:よく", "T:泡立て器")), None, ()),),
    "cake.yaml")


def _vocabulary_without(tmp_path, table: str, word: str):
    from kitchen_planner.analysis.vocabulary import default_vocab_dir, load_vocabulary

    folder = tmp_path / "vocab"
    folder.mkdir()
    for source in default_vocab_dir().glob("*.tsv"):
        lines = source.read_text(encoding="utf-8").splitlines(keepends=True)
        if source.stem == table:
            lines = [line for line in lines if line.split("\t")[1:2] != [word]]
        (folder / source.name).write_text("".join(lines), encoding="utf-8")
    return load_vocabulary(folder)


def test_a_tool_taken_out_of_the_database_is_diagnosed_as_missing_from_it(tmp_path):
    import kitchen_planner.analysis.pipeline as pipeline
    full = pipeline.load_default_vocabulary()
    assert any(entry.word == "泡立て器" for entry in full.entries(CodeType.T)), "the T table lost its 泡立て器 row"
    reduced = _vocabulary_without(tmp_path, "T", "泡立て器")
    analysis = pipeline.analyze_text(PANCAKE, source="cake.txt", vocabulary=reduced)
    score = score_recipe(PANCAKE_GOLD, analysis, reduced)
    whisk_rows = [row for row in score.rows if "泡立て器" in row.gold and row.status != "match"]
    assert whisk_rows, "without its row the whisk cannot be coded"
    assert whisk_rows[0].cause == Cause.MISSING_FROM_DATABASE.value
    assert "泡立て器" in whisk_rows[0].detail
