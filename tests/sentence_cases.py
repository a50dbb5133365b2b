"""Helpers for sentence-level analysis tests: a sentence analysed as the second of a recipe's first step."""

from __future__ import annotations

from kitchen_planner.analysis.pipeline import analyze_text
from kitchen_planner.types import Exclusion


def second_sentence(recipe_template: str, sentence: str):
    """``sentence`` as the pipeline leaves it, placed by ``recipe_template``'s ``{}`` after the step's first
    sentence (an instruction), so the exclusion decided is the sentence's own."""
    analysis = analyze_text(recipe_template.format(sentence))
    sentences = analysis.steps[0].sentences
    assert len(sentences) == 2, [s.text for s in sentences]
    return sentences[1]


def second_sentence_reason(recipe_template: str, sentence: str) -> Exclusion | None:
    """The exclusion of :func:`second_sentence` (None when it gives tasks)."""
    return second_sentence(recipe_template, sentence).excluded
