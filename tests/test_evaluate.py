"""The scorer on hand-made gold/prediction pairs: exact matches, partial matches, extra and missing tasks."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pandas as pd
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kitchen_planner.evaluation.scoring import align_tasks, failed_recipe_score, score_recipe, summarise  # noqa: E402
from kitchen_planner.evaluation.gold import GoldCode, GoldRecipe, GoldStep, GoldTask  # noqa: E402
from kitchen_planner.types import (  # noqa: E402
    Code,
    CodeType,
    Exclusion,
    Ingredient,
    Recipe,
    RecipeAnalysis,
    SentenceAnalysis,
    StepAnalysis,
    Task,
)


def code(text: str, *, ref: int | None = None) -> Code:
    code_type, _, word = text.partition(":")
    word, _, surface = word.partition("/")
    return Code(type=CodeType(code_type), id=0, word=word, surface=surface or word, ref=ref)


def task(operation: str, *codes: str) -> Task:
    return Task(operation=operation, codes=tuple(code(text) for text in codes))


def gold_task(operation: str, *codes: str) -> GoldTask:
    return GoldTask(operation, tuple(GoldCode(text.split(":")[0], tuple(text.split(":", 1)[1].split("|")))
                                     for text in codes))


def sentence(*tasks: Task, excluded: Exclusion | None = None, text: str = "") -> SentenceAnalysis:
    return SentenceAnalysis(text=text, morphemes=(), matches=(), tasks=tasks, excluded=excluded)


def analysis(*steps: StepAnalysis, name: str = "r") -> RecipeAnalysis:
    recipe = Recipe(name=name, description="", ingredients=(Ingredient("ホットケーキミックス", None),),
                    steps=(), source=f"{name}.txt")
    return RecipeAnalysis(recipe=recipe, steps=steps)


def gold(*steps: GoldStep, recipe_id: str = "r") -> GoldRecipe:
    return GoldRecipe(id=recipe_id, recipe=f"{recipe_id}.txt", steps=steps, source=f"{recipe_id}.yaml")


PANCAKE_GOLD = gold(
    GoldStep(1, (gold_task("add", "U:ボール|ボウル", "A:水", "F:HM|ホットケーキミックス"),
                 gold_task("mix", "S:よく", "T:泡立て器")), None, ()),
    GoldStep(2, (gold_task("bake", "C:low", "S:2分"), gold_task("transfer", "U:皿")), None, ("not-procedure",)),
)


def perfect_pancake() -> RecipeAnalysis:
    return analysis(
        StepAnalysis(1, (sentence(task("add", "F:ホットケーキミックス/HM", "A:水", "U:ボウル/ボール"),
                                  task("mix", "T:泡立て器", "S:よく")),)),
        StepAnalysis(2, (sentence(task("bake", "C:low/弱火", "S:2分"), task("transfer", "U:皿")),
                         sentence(excluded=Exclusion.NOT_PROCEDURE, text="出来上がり"))),
    )


def test_a_perfect_analysis_scores_full_marks():
    score = score_recipe(PANCAKE_GOLD, perfect_pancake())
    assert score.exact and score.exact_ignoring_s_c and score.exact_strict
    assert (score.gold_tasks, score.predicted_tasks, score.matched_tasks) == (4, 4, 4)
    assert all(row.status == "match" for row in score.rows)
    counts = {row[0]: row[1:] for row in score.code_counts}
    assert counts["V"] == (4, 0, 0) and counts["U"] == (2, 0, 0) and counts["C"] == (1, 0, 0)
    evaluation = summarise([score])
    assert evaluation.measure("recipe exact match (%)") == 100.0
    assert evaluation.measure("task F1") == 1.0
    assert evaluation.failures.empty


def test_partial_match_counts_codes_but_not_the_task():
    predicted = analysis(
        StepAnalysis(1, (sentence(task("add", "F:ホットケーキミックス/HM", "A:水", "U:ボウル/ボール"),
                                  task("mix", "T:泡立て器")),)),  # S:よく missing
        StepAnalysis(2, (sentence(task("bake", "C:medium/中火", "S:2分"), task("transfer", "U:皿")),
                         sentence(excluded=Exclusion.NOT_PROCEDURE))),  # wrong heat
    )
    score = score_recipe(PANCAKE_GOLD, predicted)
    assert not score.exact
    assert score.exact_ignoring_s_c  # S and C are the only differences
    assert score.matched_tasks == 2
    counts = {row[0]: row[1:] for row in score.code_counts}
    assert counts["S"] == (1, 0, 1)  # 2分 matched, よく missed
    assert counts["C"] == (0, 1, 1)  # medium predicted, low missed
    assert counts["V"] == (4, 0, 0)  # every operation aligned
    partial = [row for row in score.rows if row.status == "partial"]
    assert len(partial) == 2 and all(row.cause for row in partial)

    evaluation = summarise([score])
    assert evaluation.measure("task precision") == pytest.approx(0.5)
    assert evaluation.measure("task recall") == pytest.approx(0.5)
    assert evaluation.measure("recipe exact match ignoring S and C (%)") == 100.0
    table = evaluation.code_types.set_index("type")
    assert table.loc["S", "precision"] == 1.0 and table.loc["S", "recall"] == 0.5
    assert table.loc["C", "f1"] == 0.0
    assert math.isnan(table.loc["E", "precision"])  # no E anywhere


def test_missing_and_extra_tasks_change_recall_and_precision():
    predicted = analysis(
        StepAnalysis(1, (sentence(task("add", "F:ホットケーキミックス", "A:水", "U:ボウル")),)),  # mix missing
        StepAnalysis(2, (sentence(task("bake", "C:low", "S:2分"), task("flip"), task("transfer", "U:皿")),
                         sentence(excluded=Exclusion.NOT_PROCEDURE))),  # flip extra
    )
    score = score_recipe(PANCAKE_GOLD, predicted)
    statuses = sorted(row.status for row in score.rows)
    assert statuses == ["extra", "match", "match", "match", "missing"]
    assert score.matched_tasks == 3
    evaluation = summarise([score])
    assert evaluation.measure("task precision") == pytest.approx(3 / 4)
    assert evaluation.measure("task recall") == pytest.approx(3 / 4)
    counts = {row[0]: row[1:] for row in score.code_counts}
    assert counts["V"] == (3, 1, 1)
    assert counts["T"] == (0, 0, 1) and counts["S"] == (1, 0, 1)


def test_alignment_is_in_order_and_prefers_full_matches():
    gold_tasks = (gold_task("bake", "S:3分"), gold_task("flip"), gold_task("bake"))
    predicted = (task("bake"), task("flip"), task("bake", "S:3分"))
    pairs = align_tasks(gold_tasks, predicted)
    # in order, only one full match is possible: flip (bake+3分 comes after it on one side, before on the other)
    assert sum(full for _, _, full in pairs) == 1
    assert [(i, j) for i, j, _ in pairs] == [(0, 0), (1, 1), (2, 2)]
    assert align_tasks((), predicted) == [] and align_tasks(gold_tasks, ()) == []


def test_reordered_tasks_are_diagnosed_as_ordering():
    gold_recipe = gold(GoldStep(1, (gold_task("cut", "F:人参"), gold_task("cut", "F:大根"), gold_task("boil")),
                                None, ()))
    predicted = analysis(StepAnalysis(1, (sentence(task("boil"), task("cut", "F:人参"), task("cut", "F:大根")),)))
    score = score_recipe(gold_recipe, predicted)
    assert not score.exact
    misordered = [row for row in score.rows if row.status == "misordered"]
    assert len(misordered) == 1 and misordered[0].cause == "ordering"
    assert score.primary_cause == "ordering"


def test_exclusion_disagreement_without_task_difference():
    gold_recipe = gold(GoldStep(1, (gold_task("flip"),), None, ("comment",)))
    predicted = analysis(StepAnalysis(1, (sentence(task("flip")), sentence(excluded=Exclusion.CONDITIONAL))))
    score = score_recipe(gold_recipe, predicted)
    assert score.exact and not score.exact_strict
    assert [row.cause for row in score.rows if row.status == "exclusion"] == ["wrong exclusion"]
    evaluation = summarise([score])
    assert evaluation.measure("step dropped-sentence agreement (%)") == 0.0
    assert evaluation.measure("step exclusion agreement (%)") == 100.0
    assert evaluation.measure("exclusion precision (left-out sentences by reason)") == 0.0
    assert evaluation.measure("exclusion recall (left-out sentences by reason)") == 0.0


def test_exclusion_counts_by_reason():
    gold_recipe = gold(GoldStep(1, (gold_task("flip"),), None, ("comment", "conditional")),
                       GoldStep(2, (), "not-procedure", ()))
    predicted = analysis(StepAnalysis(1, (sentence(task("flip")), sentence(excluded=Exclusion.COMMENT))),
                         StepAnalysis(2, (sentence(excluded=Exclusion.NOT_PROCEDURE),
                                          sentence(excluded=Exclusion.NOT_PROCEDURE))))
    evaluation = summarise([score_recipe(gold_recipe, predicted)])
    # per sentence (spec section 5): comment and both not-procedure sentences agree; gold's conditional is missed
    assert evaluation.measure("exclusion precision (left-out sentences by reason)") == 1.0
    assert evaluation.measure("exclusion recall (left-out sentences by reason)") == pytest.approx(3 / 4)
    assert evaluation.measure("step exclusion agreement (%)") == 100.0


def test_step_missing_from_gold_counts_its_tasks_as_extra():
    gold_recipe = gold(GoldStep(1, (gold_task("flip"),), None, ()))
    predicted = analysis(StepAnalysis(1, (sentence(task("flip")),)), StepAnalysis(2, (sentence(task("bake")),)))
    score = score_recipe(gold_recipe, predicted)
    assert not score.exact and [row.status for row in score.rows].count("extra") == 1


def test_summary_counts_recipes_and_paper_prerequisites():
    good = score_recipe(PANCAKE_GOLD, perfect_pancake())  # gold drops a not-procedure sentence
    plain_gold = gold(GoldStep(1, (gold_task("flip"),), None, ()), recipe_id="p")
    plain = score_recipe(plain_gold, analysis(StepAnalysis(1, (sentence(task("flip")),)), name="p"))
    conditional_gold = gold(GoldStep(1, (gold_task("flip"),), None, ("conditional",)), recipe_id="c")
    conditional = score_recipe(conditional_gold, analysis(StepAnalysis(1, (sentence(task("bake")),)), name="c"))
    failed = failed_recipe_score(gold(GoldStep(1, (gold_task("flip"),), None, ()), recipe_id="x"),
                                 "[E101] x.txt: empty")
    evaluation = summarise(iter([good, plain, conditional, failed]))
    assert evaluation.measure("recipes evaluated") == 4
    assert evaluation.measure("recipes correct (exact match)") == 2
    assert evaluation.measure("recipe exact match (%)") == 50.0
    assert evaluation.measure("recipes meeting the paper's prerequisites") == 2  # plain and failed
    assert evaluation.measure("recipe exact match, paper's prerequisites (%)") == 50.0
    summary = evaluation.summary.set_index("measure")
    assert summary.loc["recipe exact match (%)", "paper"] == 57.6
    assert summary.loc["recipes meeting the paper's prerequisites", "paper"] == 33
    assert list(evaluation.recipes["error"].notna()) == [False, False, False, True]
    causes = evaluation.causes.set_index("cause")
    assert causes.loc["unique or ambiguous expression", "paper_share_pct"] == 40.0
    assert causes["task_problems"].sum() == int(evaluation.failures["cause"].notna().sum())


def test_summary_of_no_recipes_is_empty_not_an_error():
    evaluation = summarise([])
    assert evaluation.measure("recipes evaluated") == 0
    assert math.isnan(evaluation.measure("recipe exact match (%)"))


# --------------------------------------------------------------------------
# Reports and the command line

from click.testing import CliRunner  # noqa: E402

from kitchen_planner.cli.evaluation import evaluate_command  # noqa: E402
from kitchen_planner.evaluation.report import format_terminal, write_report  # noqa: E402

PANCAKE_RECIPE = ("ホットケーキ\n\n[ingredients]\nホットケーキミックス 100g\n水 100cc\n\n[steps]\n"
                  "1. HMと水をボールに入れ、泡立て器でよくかき混ぜる\n2. 3分焼き、ひっくり返します\n")
PANCAKE_GOLD_YAML = """id: cake
recipe: cake.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボール|ボウル", "A:水", "F:HM|ホットケーキミックス"]
      - [mix, "S:よく", "T:泡立て器"]
  - n: 2
    tasks:
      - [bake, "S:3分"]
      - [flip]
"""


def _mixed_evaluation():
    good = score_recipe(PANCAKE_GOLD, perfect_pancake())
    worse = score_recipe(gold(GoldStep(1, (gold_task("flip"), gold_task("bake", "C:low")), None, ()), recipe_id="w"),
                         analysis(StepAnalysis(1, (sentence(task("bake")),)), name="w"))
    return summarise([good, worse], notes=["a note"])


def test_terminal_report_shows_measures_beside_the_paper_and_every_failure():
    evaluation = _mixed_evaluation()
    text = format_terminal(evaluation)
    for measure in ("recipe exact match (%)", "recipe exact match ignoring S and C (%)", "task precision",
                    "task recall", "task F1", "step exclusion agreement (%)", "S F1"):
        assert measure in text
    assert "57.6" in text and "a note" in text
    for row in evaluation.failures.itertuples():
        assert row.cause  # every failure has a diagnosed cause
    assert "missing" in text and "[flip]" in text


def test_write_report_writes_tables_plots_and_summaries(tmp_path):
    evaluation = _mixed_evaluation()
    written = write_report(evaluation, tmp_path / "report")
    names = {path.name for path in written}
    assert {"summary.csv", "recipes.csv", "steps.csv", "failures.csv", "code_types.csv", "causes.csv",
            "causes.png", "code_type_f1.png", "recipes.png", "summary.md", "summary.html"} <= names
    for path in written:
        assert path.stat().st_size > 0
    assert (tmp_path / "report" / "causes.png").read_bytes().startswith(b"\x89PNG")
    html_text = (tmp_path / "report" / "summary.html").read_text(encoding="utf-8")
    assert html_text.count("data:image/png;base64,") == 3  # self-contained: opens from disk
    assert "](causes.png)" in (tmp_path / "report" / "summary.md").read_text(encoding="utf-8")
    summary = pd.read_csv(tmp_path / "report" / "summary.csv")
    assert float(summary.set_index("measure").loc["recipe exact match (%)", "ours"]) == 50.0
    assert not [path for path in (tmp_path / "report").iterdir() if path.name.startswith(".")]  # no temp files


def test_write_report_into_a_file_path_is_a_coded_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    from kitchen_planner.errors import ExportError

    with pytest.raises(ExportError, match=r"^\[E71"):
        write_report(_mixed_evaluation(), blocker)


def _corpus(tmp_path, gold_text=PANCAKE_GOLD_YAML, recipe=True):
    recipes = tmp_path / "recipes"
    gold_dir = recipes / "gold"
    gold_dir.mkdir(parents=True)
    if recipe:
        (recipes / "cake.txt").write_text(PANCAKE_RECIPE, encoding="utf-8")
    (gold_dir / "cake.yaml").write_text(gold_text, encoding="utf-8")
    return recipes, gold_dir


def test_cli_bad_gold_file_exits_1_with_a_coded_message(tmp_path):
    recipes, gold_dir = _corpus(tmp_path, gold_text="id: cake\nsteps:\n  - n: 1\n    tasks:\n      - [fry_up]\n")
    result = CliRunner().invoke(evaluate_command, [str(recipes), str(gold_dir)])
    assert result.exit_code == 1
    assert "[E404]" in result.output and "cake.yaml" in result.output and "step 1" in result.output
    assert "Traceback" not in result.output


def test_cli_missing_recipe_is_an_error_unless_ignored(tmp_path):
    recipes, gold_dir = _corpus(tmp_path, recipe=False)
    result = CliRunner().invoke(evaluate_command, [str(recipes), str(gold_dir)])
    assert result.exit_code == 1 and "[E407]" in result.output
    result = CliRunner().invoke(evaluate_command, [str(recipes), str(gold_dir), "--ignore-shared-missing"])
    assert result.exit_code == 0, result.output
    assert "skipped 1 gold file" in result.output


def test_cli_absent_folders(tmp_path):
    result = CliRunner().invoke(evaluate_command, [str(tmp_path / "no"), str(tmp_path / "nope")])
    assert result.exit_code == 1 and "[E408]" in result.output
    result = CliRunner().invoke(evaluate_command, [str(tmp_path / "no"), str(tmp_path / "nope"),
                                                   "--ignore-shared-missing"])
    assert result.exit_code == 0 and "nothing to evaluate" in result.output


def test_cli_evaluates_a_corpus_and_writes_a_report(tmp_path):
    recipes, gold_dir = _corpus(tmp_path)
    report = tmp_path / "out"
    result = CliRunner().invoke(evaluate_command, [str(recipes), str(gold_dir), "--report", str(report)])
    assert result.exit_code == 0, result.output
    assert "recipe exact match (%)" in result.output and "task F1" in result.output
    assert (report / "summary.html").is_file() and (report / "failures.csv").is_file()
    recipes_table = pd.read_csv(report / "recipes.csv")
    assert list(recipes_table["recipe"]) == ["cake"] and recipes_table["error"].isna().all()
    assert int(recipes_table["gold_tasks"][0]) == 4


SHARED_RECIPES = Path(__file__).resolve().parents[2] / "shared" / "recipes"


@pytest.mark.shared
@pytest.mark.skipif(not (SHARED_RECIPES / "gold").is_dir(), reason="../shared/recipes is absent")
def test_shared_corpus_report_has_every_measure_and_a_cause_for_every_failure(tmp_path):
    from kitchen_planner.evaluation.scoring import evaluate_directory

    evaluation = evaluate_directory(SHARED_RECIPES, SHARED_RECIPES / "gold", jobs=1)
    measures = set(evaluation.summary["measure"])
    for measure in ("recipe exact match (%)", "recipe exact match ignoring S and C (%)", "task precision",
                    "task recall", "task F1", "step exclusion agreement (%)", "E F1", "V F1", "S F1"):
        assert measure in measures
    assert evaluation.measure("recipes evaluated") == len(list((SHARED_RECIPES / "gold").glob("*.yaml")))
    analysed = set(evaluation.recipes.loc[evaluation.recipes["error"].isna(), "recipe"])
    for row in evaluation.failures.itertuples():
        if row.recipe in analysed:
            assert row.cause and row.stage and row.detail
    written = write_report(evaluation, tmp_path / "report")
    assert len(written) == 11


def test_cli_unreachable_scheduler_exits_1(tmp_path, monkeypatch):
    import distributed  # noqa: F401  (declared dependency: fail, never skip)
    monkeypatch.setattr("kitchen_planner.analysis.batch.DASK_CONNECT_TIMEOUT_S", 1.0)
    recipes, gold_dir = _corpus(tmp_path)
    result = CliRunner().invoke(evaluate_command, [str(recipes), str(gold_dir), "--scheduler", "tcp://127.0.0.1:9"])
    assert result.exit_code == 1 and "[E913]" in result.output and "Traceback" not in result.output


def test_swapped_tasks_of_one_operation_are_ordering_not_attachment():
    gold_recipe = gold(GoldStep(1, (gold_task("cut", "F:人参"), gold_task("cut", "F:大根")), None, ()))
    predicted = analysis(StepAnalysis(1, (sentence(task("cut", "F:大根"), task("cut", "F:人参")),)))
    score = score_recipe(gold_recipe, predicted)
    problems = [row for row in score.rows if row.status != "match"]
    assert problems and {row.cause for row in problems} == {"ordering"}
    assert not score.exact


def test_partial_pair_whose_task_appears_elsewhere_in_the_step_is_ordering():
    # in order, flip is the one full match; the cuts pair up partially, each matching the other's place
    gold_recipe = gold(GoldStep(1, (gold_task("cut", "F:人参"), gold_task("flip"), gold_task("cut", "F:大根")),
                                None, ()))
    predicted = analysis(StepAnalysis(1, (sentence(task("cut", "F:大根"), task("flip"), task("cut", "F:人参")),)))
    score = score_recipe(gold_recipe, predicted)
    problems = [row for row in score.rows if row.status != "match"]
    assert [row.status for row in problems] == ["partial", "partial"]
    assert {row.cause for row in problems} == {"ordering"}
    assert "out of order (as task 3)" in problems[0].detail


def test_summary_without_agreeing_steps_keeps_the_measures():
    scores = [score_recipe(PANCAKE_GOLD, perfect_pancake()),
              score_recipe(gold(GoldStep(1, (gold_task("flip"),), None, ("comment",)), recipe_id="s"),
                           analysis(StepAnalysis(1, (sentence(task("flip")),)), name="s"))]
    full = summarise(scores)
    compact = summarise(scores, all_steps=False)
    assert len(full.steps) == 3 and len(compact.steps) == 1
    assert compact.steps["recipe"].tolist() == ["s"] and compact.steps["step"].tolist() == [1]
    assert compact.summary.equals(full.summary)
