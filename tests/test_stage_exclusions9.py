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
    # gold lists each sentence of a step with no action; the analysis excludes the step (first reason shown once)
    gold_steps = [GoldStep(1, (), None, ("conditional", "conditional", "reference"))]
    predicted = [StepAnalysis(1, (_sentence(Exclusion.CONDITIONAL), _sentence(Exclusion.CONDITIONAL),
                                  _sentence(Exclusion.REFERENCE)))]
    assert predicted[0].excluded is Exclusion.CONDITIONAL and predicted[0].dropped == ()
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
