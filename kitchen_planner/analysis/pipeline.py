"""The analysis pipeline: recipe -> morphemes -> codes -> tasks (the paper's Fig. 1, upper half).

Only this module chains the stages; each stage knows nothing of the others'
internals.
"""

from __future__ import annotations

import functools
import time
from pathlib import Path

from kitchen_planner.analysis.extraction import Extractor
from kitchen_planner.analysis.reader import parse_recipe_text, read_recipe
from kitchen_planner.analysis.sequencing import Sequencer, decide_exclusion
from kitchen_planner.analysis.textnorm import fold_width, split_sentences
from kitchen_planner.types import CodeMatch, CodeType, Exclusion, Recipe, RecipeAnalysis, SentenceAnalysis, StepAnalysis
from kitchen_planner.analysis.vocabulary import Vocabulary, load_vocabulary

_TITLE_MAX_CHARS = 20  # a step heading is short


@functools.lru_cache(maxsize=4)
def _cached_vocabulary(directory: str | None) -> Vocabulary:
    return load_vocabulary(directory)


@functools.lru_cache(maxsize=4)
def _sequencer(vocabulary: Vocabulary) -> Sequencer:
    return Sequencer(vocabulary)


def load_default_vocabulary() -> Vocabulary:
    """The bundled motion code database (loaded once per process)."""
    return _cached_vocabulary(None)


def analyze_recipe(recipe: Recipe, vocabulary: Vocabulary | None = None) -> RecipeAnalysis:
    """Analyse a parsed recipe into tasks, step by step and sentence by sentence."""
    started = time.perf_counter()
    vocabulary = vocabulary or load_default_vocabulary()
    extractor = Extractor(vocabulary, recipe)
    sequencer = _sequencer(vocabulary)
    steps = []
    for step in recipe.steps:
        sentences = []
        pieces = split_sentences(step.text)
        analysed = [(text, ended, extractor.extract(text)) for text, ended in pieces]
        results = [sequencer.sequence(codes) for _, _, codes in analysed]
        for position, ((text, ended, codes), result) in enumerate(zip(analysed, results)):
            decision = decide_exclusion(codes.text, result)
            reason, note = decision.reason, decision.note
            if reason in (None, Exclusion.NO_COOKING, Exclusion.COMMENT) and position == 0 and len(pieces) > 1 and \
                    _is_step_title(text, ended, result, results[1:]):
                reason, note = Exclusion.NOT_PROCEDURE, "a step heading that the step's text then carries out"
            sentences.append(SentenceAnalysis(text=text, morphemes=codes.morphemes,
                                              matches=_with_task_verbs(codes.matches, result.tasks),
                                              tasks=result.tasks, excluded=reason,
                                              flat=result.flat if reason is None else (), note=note))
        steps.append(StepAnalysis(n=step.n, sentences=tuple(sentences)))
    return RecipeAnalysis(recipe=recipe, steps=tuple(steps), elapsed_s=time.perf_counter() - started)


def _with_task_verbs(matches, tasks):
    """V matches carry the row each task resolved to (取る is trim or skim by its object)."""
    verbs = {(t.verb.start, t.verb.surface): t.verb for t in tasks if t.verb is not None}
    return tuple(CodeMatch(verbs.get((m.code.start, m.code.surface), m.code), m.first, m.last, m.via)
                 if m.code.type == CodeType.V else m for m in matches)


def _is_step_title(text, ended, result, later_results) -> bool:
    """Spec 3a rule 9: a short heading (no closing punctuation) whose operations the step then carries out."""
    if ended or len(fold_width(text)) > _TITLE_MAX_CHARS:
        return False
    if not result.tasks:
        return not result.had_verbs and not result.codes_found  # 下ごしらえ, 仕上げ: a heading with no action
    later = {t.operation for other in later_results for t in other.tasks}
    return all(t.operation in later for t in result.tasks)


def analyze_text(text: str, source: str = "<text>", vocabulary: Vocabulary | None = None) -> RecipeAnalysis:
    """Analyse recipe text in any supported format."""
    return analyze_recipe(parse_recipe_text(text, source), vocabulary)


def analyze_file(path: str | Path, vocabulary: Vocabulary | None = None) -> RecipeAnalysis:
    """Read and analyse one recipe file (recipe data, JSON-LD or HTML; UTF-8, Shift_JIS or EUC-JP)."""
    return analyze_recipe(read_recipe(path), vocabulary)
