"""Scoring analyses against gold files: the paper's recipe exact match and finer measures.

:func:`score_recipe` compares one :class:`RecipeAnalysis` with its :class:`GoldRecipe` and
returns a small :class:`RecipeScore` (counts and one row per task problem, each with a
diagnosed cause); :func:`summarise` folds any stream of scores into an :class:`Evaluation`
of pandas DataFrames.  Nothing keeps the analyses, so memory stays flat over a corpus.

Measures (spec/motion-codes.md section 5):

- recipe exact match: every step's task sequence equal (the paper: 19 of 33, 57.6 %);
- the same ignoring S and C codes, and a strict form that also needs exclusions equal;
- task precision/recall/F1: tasks aligned in order (longest common subsequence of
  matching tasks); a task matches when its operation and its multiset of codes match;
- per code type precision/recall/F1 over tasks aligned by operation (V counts the operations);
- exclusion agreement per step (whole-step exclusion and dropped reasons), and exclusion precision/recall
  per sentence (each left-out sentence by its reason, in a step excluded as a whole too).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Callable, Iterable, Iterator, Sequence

import pandas as pd

from kitchen_planner.evaluation.diagnosis import (
    PAPER_CAUSE_SHARES,
    Cause,
    Diagnosis,
    StepContext,
    VocabularyLike,
    diagnose_exclusion,
    diagnose_extra_code,
    diagnose_extra_task,
    diagnose_missing_code,
    diagnose_missing_task,
    ordering_diagnosis,
    primary,
    vocabulary_index,
)
from kitchen_planner.errors import GoldError
from kitchen_planner.evaluation.gold import (
    GoldRecipe,
    align_tasks,
    GoldStep,
    GoldTask,
    explain_step_mismatch,
    format_task,
    load_gold,
    match_codes,
    task_matches,
)
from kitchen_planner.types import CodeType, RecipeAnalysis, StepAnalysis, Task

#: Code types in report order (V counts operations).
CODE_TYPES = ("E", "U", "T", "A", "F", "V", "C", "S")
IGNORED_FOR_RELAXED_MATCH = frozenset({"S", "C"})
#: Exclusion reasons the paper removed before its experiment (its prerequisites).
PAPER_PREREQUISITE_REASONS = frozenset({"no-cooking", "conditional", "not-procedure"})

#: Above this many recipes the steps table keeps only steps that differ from gold.
ALL_STEPS_LIMIT = 1000

#: The paper's own figures, for comparison.
PAPER_FIGURES = {
    "recipes collected": 50,
    "recipes after prerequisites": 33,
    "recipes correct": 19,
    "recipe exact match (%)": 57.6,
}


# --------------------------------------------------------------------------
# Alignment


def count_in_order_matches(gold_tasks: Sequence[GoldTask], predicted_tasks: Sequence[Task], *,
                           ignore_types: frozenset[str] = frozenset()) -> int:
    """The longest in-order sequence of fully matching tasks."""
    return sum(1 for _, _, full in align_tasks(gold_tasks, predicted_tasks, ignore_types=ignore_types) if full)


# --------------------------------------------------------------------------
# Per-recipe scores


@dataclass(frozen=True)
class TaskRow:
    """One task-level problem (or match) with its diagnosed cause."""

    recipe: str
    step: int
    status: str  # match, partial, missing, extra, misordered, exclusion
    gold: str
    predicted: str
    cause: str | None = None
    stage: str | None = None
    detail: str = ""


@dataclass(frozen=True)
class StepScore:
    recipe: str
    n: int
    gold_tasks: int
    predicted_tasks: int
    matched_tasks: int
    tasks_equal: bool
    tasks_equal_ignoring_s_c: bool
    gold_excluded: str | None
    predicted_excluded: str | None
    gold_dropped: tuple[str, ...]
    predicted_dropped: tuple[str, ...]
    explanation: str = ""
    predicted_left_out: tuple[str, ...] = ()  # the reason of every sentence the analysis left out, in order
    sentences: int = 0  # the sentences the analysis read in the step (spec 3a rule 1)

    @property
    def exclusion_agrees(self) -> bool:
        return self.gold_excluded == self.predicted_excluded

    @property
    def dropped_agrees(self) -> bool:
        return Counter(self.gold_dropped) == Counter(self.predicted_dropped)

    @property
    def exclusion_counts(self) -> tuple[int, int, int]:
        """Left-out sentences by reason: (agreeing, predicted, gold), counted per sentence (spec section 5).

        The analysis gives every sentence it leaves out its own reason, in a step excluded as a whole too.  A
        gold step excluded as a whole (``excluded: comment``: no sentence of it has an action) leaves out each of
        the step's sentences with that reason, as many as the analysis read in it (at least one); a gold step
        that lists ``dropped`` reasons leaves out one sentence a reason."""
        gold = Counter(self.gold_dropped)
        if self.gold_excluded:
            gold[self.gold_excluded] += max(1, self.sentences)
        predicted = Counter(self.predicted_left_out)
        return sum((gold & predicted).values()), sum(predicted.values()), sum(gold.values())


@dataclass(frozen=True)
class RecipeScore:
    """Everything the summary needs about one recipe; small, picklable, no analysis kept."""

    recipe: str
    source: str
    steps: tuple[StepScore, ...]
    rows: tuple[TaskRow, ...]
    code_counts: tuple[tuple[str, int, int, int], ...]  # (type, true positives, false positives, false negatives)
    meets_paper_prerequisites: bool
    elapsed_s: float = 0.0  # analysis wall time, s
    error: str | None = None  # the coded error when the recipe could not be analysed

    @property
    def gold_tasks(self) -> int:
        return sum(step.gold_tasks for step in self.steps)

    @property
    def predicted_tasks(self) -> int:
        return sum(step.predicted_tasks for step in self.steps)

    @property
    def matched_tasks(self) -> int:
        return sum(step.matched_tasks for step in self.steps)

    @property
    def exact(self) -> bool:
        return self.error is None and all(step.tasks_equal for step in self.steps)

    @property
    def exact_ignoring_s_c(self) -> bool:
        return self.error is None and all(step.tasks_equal_ignoring_s_c for step in self.steps)

    @property
    def exact_strict(self) -> bool:
        return self.exact and all(step.exclusion_agrees and step.dropped_agrees for step in self.steps)

    @property
    def causes(self) -> Counter:
        return Counter(row.cause for row in self.rows if row.cause is not None)

    @property
    def primary_cause(self) -> str | None:
        """The most frequent cause of a failed recipe (earliest stage on ties)."""
        causes = self.causes
        if self.exact or not causes:
            return None
        order = [cause.value for cause in Cause]
        return max(causes, key=lambda cause: (causes[cause], -order.index(cause)))


def score_recipe(gold: GoldRecipe, analysis: RecipeAnalysis, vocabulary: VocabularyLike | None = None) -> RecipeScore:
    """Compare one analysis with its gold file and diagnose every mismatching task."""
    index = vocabulary_index(vocabulary)
    predicted_steps = {step.n: step for step in analysis.steps}
    gold_steps = {step.n: step for step in gold.steps}
    numbers = sorted(set(predicted_steps) | set(gold_steps))
    step_scores: list[StepScore] = []
    rows: list[TaskRow] = []
    counts = {code_type: [0, 0, 0] for code_type in CODE_TYPES}
    pending_missing: list[tuple[int, int, StepContext]] = []
    pending_extra: list[tuple[int, int, StepContext]] = []
    for n in numbers:
        gold_step = gold_steps.get(n) or GoldStep(n, (), None, ())
        step = predicted_steps.get(n) or StepAnalysis(n, ())
        predicted = step.tasks
        alignment = align_tasks(gold_step.tasks, predicted)
        matched = sum(1 for _, _, full in alignment if full)
        relaxed = count_in_order_matches(gold_step.tasks, predicted, ignore_types=IGNORED_FOR_RELAXED_MATCH)
        tasks_equal = matched == len(gold_step.tasks) == len(predicted)
        tasks_equal_relaxed = relaxed == len(gold_step.tasks) == len(predicted)
        predicted_excluded = step.excluded.value if step.excluded is not None else None
        predicted_dropped = tuple(reason.value for reason in step.dropped)
        score = StepScore(
            recipe=gold.id, n=n, gold_tasks=len(gold_step.tasks), predicted_tasks=len(predicted),
            matched_tasks=matched, tasks_equal=tasks_equal, tasks_equal_ignoring_s_c=tasks_equal_relaxed,
            gold_excluded=gold_step.excluded, predicted_excluded=predicted_excluded,
            gold_dropped=gold_step.dropped, predicted_dropped=predicted_dropped,
            predicted_left_out=tuple(sentence.excluded.value for sentence in step.sentences
                                     if sentence.excluded is not None),
            sentences=len(step.sentences),
        )
        if not (score.tasks_equal and score.exclusion_agrees and score.dropped_agrees):
            score = replace(score, explanation=explain_step_mismatch(gold_step, step))
        step_scores.append(score)

        context = StepContext(gold=gold_step, analysis=step, recipe=analysis.recipe, index=index,
                              aligned_gold=frozenset(i for i, _, _ in alignment),
                              aligned_predicted=frozenset(j for _, j, _ in alignment))
        _count_codes(counts, gold_step.tasks, predicted, alignment)
        for gold_index, predicted_index, full in alignment:
            gold_task, task = gold_step.tasks[gold_index], predicted[predicted_index]
            if full:
                rows.append(TaskRow(gold.id, n, "match", str(gold_task), format_task(task)))
                continue
            fully_matched = {j for _, j, full in alignment if full}
            elsewhere = [k for k, other in enumerate(predicted)
                         if k not in fully_matched and k != predicted_index and task_matches(gold_task, other)]
            if elsewhere:  # the same task was produced, in another place of the step
                diagnoses = [ordering_diagnosis(gold_task, f"out of order (as task {elsewhere[0] + 1})")]
            else:
                diagnoses = _diagnose_codes(context, gold_task, task, gold_index, predicted_index)
            chosen = primary(diagnoses)
            rows.append(TaskRow(gold.id, n, "partial", str(gold_task), format_task(task),
                                chosen.cause.value if chosen else None, chosen.stage if chosen else None,
                                "; ".join(diagnosis.detail for diagnosis in diagnoses)))
        pending_missing += [(n, i, context) for i in range(len(gold_step.tasks)) if i not in context.aligned_gold]
        pending_extra += [(n, j, context) for j in range(len(predicted)) if j not in context.aligned_predicted]
        if tasks_equal and not (score.exclusion_agrees and score.dropped_agrees):
            diagnosis = diagnose_exclusion(context)
            rows.append(TaskRow(gold.id, n, "exclusion", "", "", diagnosis.cause.value, diagnosis.stage,
                                diagnosis.detail))

    rows += _pair_misordered(gold.id, pending_missing, pending_extra)
    for n, gold_index, context in pending_missing:
        diagnosis = diagnose_missing_task(context, gold_index)
        rows.append(_row(gold.id, n, "missing", str(context.gold.tasks[gold_index]), "-", diagnosis))
    for n, predicted_index, context in pending_extra:
        diagnosis = diagnose_extra_task(context, predicted_index)
        rows.append(_row(gold.id, n, "extra", "-", format_task(context.analysis.tasks[predicted_index]), diagnosis))

    rows.sort(key=lambda row: row.step)  # stable: within a step, partial, misordered, missing, extra
    prerequisites = not any(step.excluded in PAPER_PREREQUISITE_REASONS
                            or PAPER_PREREQUISITE_REASONS.intersection(step.dropped) for step in gold.steps)
    return RecipeScore(
        recipe=gold.id, source=analysis.recipe.source, steps=tuple(step_scores), rows=tuple(rows),
        code_counts=tuple((code_type, *counts[code_type]) for code_type in CODE_TYPES),
        meets_paper_prerequisites=prerequisites, elapsed_s=analysis.elapsed_s,
    )


def failed_recipe_score(gold: GoldRecipe, error: str, source: str = "") -> RecipeScore:
    """The score of a recipe that could not be analysed: every gold task missing."""
    steps = tuple(StepScore(gold.id, step.n, len(step.tasks), 0, 0, not step.tasks, not step.tasks,
                            step.excluded, None, step.dropped, ()) for step in gold.steps)
    counts = {code_type: [0, 0, 0] for code_type in CODE_TYPES}
    for step in gold.steps:
        _count_codes(counts, step.tasks, (), [])
    rows = tuple(TaskRow(gold.id, step.n, "missing", str(task), "-", None, "input", error)
                 for step in gold.steps for task in step.tasks)
    prerequisites = not any(step.excluded in PAPER_PREREQUISITE_REASONS
                            or PAPER_PREREQUISITE_REASONS.intersection(step.dropped) for step in gold.steps)
    return RecipeScore(gold.id, source, steps, rows, tuple((t, *counts[t]) for t in CODE_TYPES),
                       prerequisites, 0.0, error)


def _row(recipe: str, n: int, status: str, gold: str, predicted: str, diagnosis: Diagnosis) -> TaskRow:
    return TaskRow(recipe, n, status, gold, predicted, diagnosis.cause.value, diagnosis.stage, diagnosis.detail)


def _diagnose_codes(context: StepContext, gold_task: GoldTask, task: Task, gold_index: int,
                    predicted_index: int) -> list[Diagnosis]:
    pairs = match_codes(gold_task.codes, task.codes)
    matched_gold = {i for i, _ in pairs}
    matched_predicted = {j for _, j in pairs}
    diagnoses = [diagnose_missing_code(context, code, predicted_index)
                 for i, code in enumerate(gold_task.codes) if i not in matched_gold]
    diagnoses += [diagnose_extra_code(context, code, gold_index)
                  for j, code in enumerate(task.codes) if j not in matched_predicted]
    return diagnoses


def _pair_misordered(recipe: str, missing: list, extra: list) -> list[TaskRow]:
    """Unaligned gold tasks that a predicted task elsewhere fully matches: the order is wrong."""
    rows: list[TaskRow] = []
    for gold_entry in list(missing):
        n, gold_index, gold_context = gold_entry
        gold_task = gold_context.gold.tasks[gold_index]
        for extra_entry in extra:
            m, predicted_index, predicted_context = extra_entry
            task = predicted_context.analysis.tasks[predicted_index]
            if task_matches(gold_task, task):
                where = f"as task {predicted_index + 1} of step {m}" if m != n else \
                    f"out of order (as task {predicted_index + 1})"
                diagnosis = ordering_diagnosis(gold_task, where)
                rows.append(_row(recipe, n, "misordered", str(gold_task), format_task(task), diagnosis))
                missing.remove(gold_entry)
                extra.remove(extra_entry)
                break
    return rows


def _count_codes(counts: dict[str, list[int]], gold_tasks: Sequence[GoldTask], predicted: Sequence[Task],
                 alignment: Sequence[tuple[int, int, bool]]) -> None:
    aligned_gold = {i for i, _, _ in alignment}
    aligned_predicted = {j for _, j, _ in alignment}
    for i, j, _ in alignment:
        gold_task, task = gold_tasks[i], predicted[j]
        pairs = match_codes(gold_task.codes, task.codes)
        matched_gold = {a for a, _ in pairs}
        matched_predicted = {b for _, b in pairs}
        counts["V"][0] += 1
        for a, code in enumerate(gold_task.codes):
            counts[code.type][0 if a in matched_gold else 2] += 1
        for b, code in enumerate(task.codes):
            if b not in matched_predicted:
                counts[code.type.value if isinstance(code.type, CodeType) else str(code.type)][1] += 1
    for i, gold_task in enumerate(gold_tasks):
        if i not in aligned_gold:
            counts["V"][2] += 1
            for code in gold_task.codes:
                counts[code.type][2] += 1
    for j, task in enumerate(predicted):
        if j not in aligned_predicted:
            counts["V"][1] += 1
            for code in task.codes:
                counts[code.type.value if isinstance(code.type, CodeType) else str(code.type)][1] += 1


# --------------------------------------------------------------------------
# Summary over a corpus


def _ratio(numerator: float, denominator: float) -> float:
    return numerator / denominator if denominator else float("nan")


def _f1(precision: float, recall: float) -> float:
    if precision != precision or recall != recall or precision + recall == 0:
        return float("nan") if precision != precision or recall != recall else 0.0
    return 2 * precision * recall / (precision + recall)


@dataclass(frozen=True, eq=False)
class Evaluation:
    """The report as DataFrames: ``summary`` (measure, ours, paper), ``recipes``, ``steps``,
    ``failures`` (one row per task problem, with its cause), ``code_types``, ``causes``
    (per task problem and per failed recipe, beside the paper's Fig. 13)."""

    summary: pd.DataFrame
    recipes: pd.DataFrame
    steps: pd.DataFrame
    failures: pd.DataFrame
    code_types: pd.DataFrame
    causes: pd.DataFrame
    notes: tuple[str, ...] = field(default=())

    def measure(self, name: str) -> float:
        return float(self.summary.set_index("measure").loc[name, "ours"])


def summarise(scores: Iterable[RecipeScore], notes: Sequence[str] = (), *, all_steps: bool = True) -> Evaluation:
    """Fold recipe scores (any iterable, consumed once) into the report's tables.

    With ``all_steps=False`` the ``steps`` table keeps only steps that differ from gold
    (the measures still count every step), so memory grows with the problems, not the corpus.
    """
    recipe_rows, step_rows, task_rows = [], [], []
    code_totals = {code_type: [0, 0, 0] for code_type in CODE_TYPES}
    step_totals = Counter()
    for score in scores:
        recipe_rows.append({
            "recipe": score.recipe, "source": score.source, "steps": len(score.steps),
            "gold_tasks": score.gold_tasks, "predicted_tasks": score.predicted_tasks,
            "matched_tasks": score.matched_tasks, "exact": score.exact,
            "exact_ignoring_s_c": score.exact_ignoring_s_c, "exact_strict": score.exact_strict,
            "meets_paper_prerequisites": score.meets_paper_prerequisites,
            "primary_cause": score.primary_cause, "elapsed_s": score.elapsed_s, "error": score.error,
        })
        for step in score.steps:
            agreeing, predicted_left_out, gold_left_out = step.exclusion_counts
            step_totals.update(steps=1, exclusion_agrees=step.exclusion_agrees, dropped_agrees=step.dropped_agrees,
                               exclusions_agreeing=agreeing, exclusions_predicted=predicted_left_out,
                               exclusions_gold=gold_left_out)
            if not all_steps and not step.explanation:  # the step agrees with gold in every respect
                continue
            step_rows.append({
                "recipe": step.recipe, "step": step.n, "gold_tasks": step.gold_tasks,
                "predicted_tasks": step.predicted_tasks, "matched_tasks": step.matched_tasks,
                "tasks_equal": step.tasks_equal, "tasks_equal_ignoring_s_c": step.tasks_equal_ignoring_s_c,
                "gold_excluded": step.gold_excluded, "predicted_excluded": step.predicted_excluded,
                "gold_dropped": ",".join(step.gold_dropped), "predicted_dropped": ",".join(step.predicted_dropped),
                "exclusion_agrees": step.exclusion_agrees, "dropped_agrees": step.dropped_agrees,
                "exclusions_agreeing": step.exclusion_counts[0], "exclusions_predicted": step.exclusion_counts[1],
                "exclusions_gold": step.exclusion_counts[2], "explanation": step.explanation,
            })
        task_rows += [row.__dict__ for row in score.rows if row.status != "match"]
        for code_type, true_positive, false_positive, false_negative in score.code_counts:
            totals = code_totals[code_type]
            totals[0] += true_positive
            totals[1] += false_positive
            totals[2] += false_negative

    recipes = pd.DataFrame(recipe_rows, columns=[
        "recipe", "source", "steps", "gold_tasks", "predicted_tasks", "matched_tasks", "exact",
        "exact_ignoring_s_c", "exact_strict", "meets_paper_prerequisites", "primary_cause", "elapsed_s", "error"])
    steps = pd.DataFrame(step_rows, columns=[
        "recipe", "step", "gold_tasks", "predicted_tasks", "matched_tasks", "tasks_equal",
        "tasks_equal_ignoring_s_c", "gold_excluded", "predicted_excluded", "gold_dropped", "predicted_dropped",
        "exclusion_agrees", "dropped_agrees", "exclusions_agreeing", "exclusions_predicted", "exclusions_gold",
        "explanation"])
    failures = pd.DataFrame(task_rows, columns=["recipe", "step", "status", "gold", "predicted", "cause", "stage",
                                                "detail"])
    code_types = _code_type_table(code_totals)
    causes = _cause_table(failures, recipes)
    summary = _summary_table(recipes, step_totals, code_types)
    return Evaluation(summary, recipes, steps, failures, code_types, causes, tuple(notes))


def _code_type_table(totals: dict[str, list[int]]) -> pd.DataFrame:
    rows = []
    for code_type in CODE_TYPES:
        true_positive, false_positive, false_negative = totals[code_type]
        precision = _ratio(true_positive, true_positive + false_positive)
        recall = _ratio(true_positive, true_positive + false_negative)
        rows.append({"type": code_type, "gold": true_positive + false_negative,
                     "predicted": true_positive + false_positive, "matched": true_positive,
                     "precision": precision, "recall": recall, "f1": _f1(precision, recall)})
    return pd.DataFrame(rows)


def _cause_table(tasks: pd.DataFrame, recipes: pd.DataFrame) -> pd.DataFrame:
    problems = tasks[tasks["cause"].notna()]
    per_task = Counter(problems["cause"])
    per_recipe = Counter(recipes["primary_cause"].dropna())
    total_tasks = sum(per_task.values())
    total_recipes = sum(per_recipe.values())
    rows = []
    for cause in Cause:
        rows.append({
            "cause": cause.value,
            "paper_category": cause in PAPER_CAUSE_SHARES,
            "task_problems": per_task.get(cause.value, 0),
            "share_of_task_problems_pct": 100 * _ratio(per_task.get(cause.value, 0), total_tasks),
            "failed_recipes": per_recipe.get(cause.value, 0),
            "share_of_failed_recipes_pct": 100 * _ratio(per_recipe.get(cause.value, 0), total_recipes),
            "paper_share_pct": PAPER_CAUSE_SHARES.get(cause, float("nan")),
        })
    return pd.DataFrame(rows)


def _summary_table(recipes: pd.DataFrame, steps: Counter, code_types: pd.DataFrame) -> pd.DataFrame:
    count = len(recipes)
    exact = int(recipes["exact"].sum()) if count else 0
    relaxed = int(recipes["exact_ignoring_s_c"].sum()) if count else 0
    strict = int(recipes["exact_strict"].sum()) if count else 0
    eligible = recipes[recipes["meets_paper_prerequisites"]] if count else recipes
    gold_tasks = int(recipes["gold_tasks"].sum()) if count else 0
    predicted_tasks = int(recipes["predicted_tasks"].sum()) if count else 0
    matched_tasks = int(recipes["matched_tasks"].sum()) if count else 0
    precision = _ratio(matched_tasks, predicted_tasks)
    recall = _ratio(matched_tasks, gold_tasks)
    step_count = steps["steps"]
    exclusion_precision = _ratio(steps["exclusions_agreeing"], steps["exclusions_predicted"])
    exclusion_recall = _ratio(steps["exclusions_agreeing"], steps["exclusions_gold"])
    rows = [
        ("recipes evaluated", count, PAPER_FIGURES["recipes collected"]),
        ("recipes meeting the paper's prerequisites", len(eligible), PAPER_FIGURES["recipes after prerequisites"]),
        ("recipes correct (exact match)", exact, PAPER_FIGURES["recipes correct"]),
        ("recipe exact match (%)", 100 * _ratio(exact, count), PAPER_FIGURES["recipe exact match (%)"]),
        ("recipe exact match, paper's prerequisites (%)",
         100 * _ratio(int(eligible["exact"].sum()) if len(eligible) else 0, len(eligible)),
         PAPER_FIGURES["recipe exact match (%)"]),
        ("recipe exact match ignoring S and C (%)", 100 * _ratio(relaxed, count), float("nan")),
        ("recipe exact match with exclusions (%)", 100 * _ratio(strict, count), float("nan")),
        ("gold tasks", gold_tasks, float("nan")),
        ("predicted tasks", predicted_tasks, float("nan")),
        ("matched tasks", matched_tasks, float("nan")),
        ("task precision", precision, float("nan")),
        ("task recall", recall, float("nan")),
        ("task F1", _f1(precision, recall), float("nan")),
        ("step exclusion agreement (%)", 100 * _ratio(steps["exclusion_agrees"], step_count), float("nan")),
        ("step dropped-sentence agreement (%)", 100 * _ratio(steps["dropped_agrees"], step_count), float("nan")),
        ("exclusion precision (left-out sentences by reason)", exclusion_precision, float("nan")),
        ("exclusion recall (left-out sentences by reason)", exclusion_recall, float("nan")),
    ]
    for record in code_types.itertuples():
        rows.append((f"{record.type} F1", record.f1, float("nan")))
    return pd.DataFrame(rows, columns=["measure", "ours", "paper"], dtype=object)


# --------------------------------------------------------------------------
# A corpus on disk: gold files paired with recipe files


@dataclass(frozen=True)
class GoldPair:
    """A recipe file and its gold annotation."""

    recipe_path: str
    gold: GoldRecipe


def find_gold_pairs(recipes_dir: str | Path, gold_dir: str | Path, *,
                    ignore_missing: bool = False) -> tuple[tuple[GoldPair, ...], tuple[str, ...]]:
    """Read every ``*.yaml``/``*.yml`` in ``gold_dir`` and find its recipe in ``recipes_dir``.

    Returns the pairs and notes for the reader.  A gold file whose recipe is absent is an
    error (E407) unless ``ignore_missing``, when it is skipped with a note; a bad gold file
    is always an error (E401-E406).
    """
    recipes_dir, gold_dir = Path(recipes_dir), Path(gold_dir)
    notes: list[str] = []
    for directory, role in ((recipes_dir, "RECIPES_DIR"), (gold_dir, "GOLD_DIR")):
        if not directory.is_dir():
            if ignore_missing:
                return (), (f"{role} {directory} is absent: nothing to evaluate",)
            raise GoldError(f"{role} is not a directory", path=str(directory), code="E408")
    gold_files = sorted([*gold_dir.glob("*.yaml"), *gold_dir.glob("*.yml")])
    if not gold_files:
        if ignore_missing:
            return (), (f"no gold files (*.yaml) in {gold_dir}: nothing to evaluate",)
        raise GoldError("no gold files (*.yaml) in the directory", path=str(gold_dir), code="E408")
    pairs: list[GoldPair] = []
    skipped = 0
    for gold_file in gold_files:
        gold = load_gold(gold_file)
        recipe_path = recipes_dir / gold.recipe
        if not recipe_path.is_file():
            if ignore_missing:
                skipped += 1
                continue
            raise GoldError(f"the recipe file {gold.recipe} it names is not in {recipes_dir}",
                            path=str(gold_file), code="E407")
        pairs.append(GoldPair(str(recipe_path), gold))
    if skipped:
        notes.append(f"skipped {skipped} gold file(s) whose recipe is not in {recipes_dir}")
    return tuple(pairs), tuple(notes)


def score_pair(pair: GoldPair) -> RecipeScore:
    """Analyse a pair's recipe and score it (runs in a batch worker; the analysis is not kept)."""
    from kitchen_planner.analysis.batch import worker_vocabulary
    from kitchen_planner.errors import KitchenPlannerError
    from kitchen_planner.analysis.pipeline import analyze_file

    vocabulary = worker_vocabulary()
    try:
        analysis = analyze_file(Path(pair.recipe_path), vocabulary=vocabulary)
    except KitchenPlannerError as error:
        return failed_recipe_score(pair.gold, str(error), pair.recipe_path)
    return score_recipe(pair.gold, analysis, vocabulary)


def _pair_item(pair: GoldPair) -> tuple[str, GoldPair]:
    return (pair.recipe_path, pair)


def _score_item(item: tuple[str, GoldPair]) -> RecipeScore:
    return score_pair(item[1])


def iter_recipe_scores(pairs: Sequence[GoldPair], *, jobs: int = 1,
                       scheduler: str | None = None) -> Iterator[RecipeScore]:
    """Score pairs on ``jobs`` processes or a Dask scheduler, streaming, in input order."""
    from kitchen_planner.analysis.batch import iter_map, resolve_jobs

    jobs = resolve_jobs(jobs, len(pairs))
    for result in iter_map(_score_item, (_pair_item(pair) for pair in pairs), jobs=jobs, scheduler=scheduler):
        if result.error is not None:  # an internal error in the worker, already coded
            yield failed_recipe_score(pairs[result.index].gold, result.error, result.path)
        else:
            yield result.value


def evaluate_directory(recipes_dir: str | Path, gold_dir: str | Path, *, jobs: int = 1,
                       scheduler: str | None = None, ignore_missing: bool = False,
                       progress: Callable[[Iterable[RecipeScore], int], Iterable[RecipeScore]] | None = None,
                       all_steps: bool | None = None) -> Evaluation:
    """Evaluate every gold file of ``gold_dir`` against the analysis of its recipe.

    ``progress`` may wrap the stream of scores (e.g. a tqdm bar); it gets the stream and its length.
    ``all_steps`` (default: for up to :data:`ALL_STEPS_LIMIT` recipes) keeps agreeing steps in the steps table.
    """
    from kitchen_planner.analysis.batch import worker_vocabulary

    pairs, notes = find_gold_pairs(recipes_dir, gold_dir, ignore_missing=ignore_missing)
    if pairs:
        worker_vocabulary()  # a broken vocabulary stops here, once (E2xx), not once per recipe
    scores: Iterable[RecipeScore] = iter_recipe_scores(pairs, jobs=jobs, scheduler=scheduler)
    if progress is not None:
        scores = progress(scores, len(pairs))
    if all_steps is None:
        all_steps = len(pairs) <= ALL_STEPS_LIMIT
    return summarise(scores, notes, all_steps=all_steps)
