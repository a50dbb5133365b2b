"""The analysis pipeline: recipe -> morphemes -> codes -> tasks (the paper's Fig. 1, upper half).

Only this module chains the stages; each stage knows nothing of the others'
internals.
"""

from __future__ import annotations

import dataclasses
import functools
import re
import time
from pathlib import Path

from kitchen_planner.analysis.extraction import Extractor
from kitchen_planner.analysis.morphology import tokenize
from kitchen_planner.analysis.phrases import default_phrases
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
    last_operation = ""  # the operation instructed last, across sentences and steps (spec 3a rule 13)
    for step in recipe.steps:
        sentences = []
        pieces = split_sentences(step.text)
        analysed = [(text, ended, extractor.extract(text)) for text, ended in pieces]
        results = [sequencer.sequence(codes) for _, _, codes in analysed]
        analysed, results, heading = split_heading(analysed, results, extractor, sequencer)
        quoted = _quoted_run(text for text, _, _ in analysed)
        for position, ((text, ended, codes), result) in enumerate(zip(analysed, results)):
            decision = decide_exclusion(codes.text, result)
            reason, note = decision.reason, decision.note
            if position == 0 and heading:
                reason, note = Exclusion.NOT_PROCEDURE, "a step heading written before the step's text"
            elif reason in (None, Exclusion.NO_COOKING, Exclusion.COMMENT) and position == 0 and len(analysed) > 1 \
                    and _is_step_title(text, ended, result, results[1:]):
                reason, note = Exclusion.NOT_PROCEDURE, "a step heading that the step's text then carries out"
            elif position in quoted:
                reason, note = Exclusion.COMMENT, "the cook's words in quotes"
            tasks = result.tasks
            if reason is None and result.opening_restatement and tasks and \
                    result.opening_restatement == last_operation and len(tasks) > 1:
                tasks = tasks[1:]  # 「…煮る。」「煮えたら器に盛る」: one simmer (spec 3a rule 13)
                result = dataclasses.replace(result, tasks=tasks, flat=sequencer.flat(tasks))
            if reason is None and tasks:
                last_operation = tasks[-1].operation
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
    return _carried_out_later(result, later_results)


def _carried_out_later(heading_result, later_results) -> bool:
    """Whether every operation of a heading is one the step's later text instructs."""
    later = {t.operation for other in later_results for t in other.tasks}
    return all(t.operation in later for t in heading_result.tasks)


# -- step headings (spec 3a rule 9) ---------------------------------------------

_ENUMERATOR = re.compile(r"^\s*(?:\d{1,2}[.．)）](?!\d)|[(（]\d{1,2}[)）]|[①-⑳])\s*(?![のをにへでとはもがや、])")
_SPACE = re.compile(r"[ \u3000\t]+")
_HEADING_MARKS = "：:】」』"


def split_heading(analysed, results, extractor, sequencer):
    """Split a heading off the step's first sentence (spec 3a rule 9), wherever it stands.

    A repeated step number (「4. 4. …」, 「(3)カリッと焼く」) is dropped.  A heading is then the text
    before the first space when it is a listed heading word (準備) or ends with a verb in its
    dictionary form (「野菜を炒める 鍋に…」), or, with no separator at all, the text up to such a verb
    followed by a word, when the rest of the step carries out every operation of the heading
    (「牛乳を加えて煮る牛乳を加えて…」).  Returns the new (text, ended, codes) list, its results,
    and whether the first sentence is now a heading by form.
    """
    if not analysed:
        return analysed, results, False
    text, ended, codes = analysed[0]
    stripped = _ENUMERATOR.sub("", text, count=1)
    if stripped != text and stripped:
        text, codes = stripped, extractor.extract(stripped)
        analysed = [(text, ended, codes)] + analysed[1:]
        results = [sequencer.sequence(codes)] + results[1:]
    for head, tail, by_form in _heading_candidates(text, codes):
        head_codes = extractor.extract(head)
        head_result = sequencer.sequence(head_codes)
        if not by_form and not head_result.tasks:
            continue  # a heading by content carries out operations: no need to read the rest
        tail_codes = extractor.extract(tail)
        tail_result = sequencer.sequence(tail_codes)
        if not by_form:
            if not head_result.tasks or not tail_result.tasks or \
                    not _carried_out_later(head_result, [tail_result] + results[1:]):
                continue
        return ([(head, False, head_codes), (tail, ended, tail_codes)] + analysed[1:],
                [head_result, tail_result] + results[1:], True)
    return analysed, results, False


def _heading_candidates(text: str, codes):
    """(head, tail, by_form) splits of a first sentence, most certain first."""
    headings = _heading_words()
    space = _SPACE.search(text)
    if space and 0 < space.start() <= _TITLE_MAX_CHARS and text[space.end():].strip():
        head, tail = text[:space.start()].strip(), text[space.end():].strip()
        if "、" not in head and "。" not in head and \
                (head.rstrip(_HEADING_MARKS) in headings or _ends_like_a_heading(head)):
            yield head, tail, True
    for separator in "：:":
        head, found, tail = text.partition(separator)
        if found and head.strip() in headings and tail.strip():
            yield head.strip(), tail.strip(), True
    for index, morpheme in enumerate(codes.morphemes[:-1]):
        if morpheme.end > _TITLE_MAX_CHARS:
            break
        following = codes.morphemes[index + 1]
        if _is_plain_verb(morpheme) and following.pos1 in ("名詞", "接頭辞", "代名詞") and \
                following.pos2 not in ("数詞",) and following.start == morpheme.end:
            yield text[:morpheme.end], text[morpheme.end:], False


@functools.lru_cache(maxsize=1)
def _heading_words() -> frozenset[str]:
    return frozenset(default_phrases()["headings"].patterns())


def _is_plain_verb(morpheme) -> bool:
    return morpheme.pos1 == "動詞" and morpheme.conj_form.startswith(("終止形", "連体形"))


def _ends_like_a_heading(head: str) -> bool:
    """「野菜を炒める」, 「カリッと焼く」: a verb in its dictionary form; 「焼き加減を確認」, 「鶏肉の下ごしらえ」:
    a noun phrase with a particle in it (a bare noun before a space, 「塩 こしょう」, is a list)."""
    morphemes = [m for m in tokenize(head) if m.pos1 not in ("補助記号", "空白")]
    if not morphemes:
        return False
    if _is_plain_verb(morphemes[-1]):
        return True
    return morphemes[-1].pos1 == "名詞" and any(m.pos1 == "助詞" and m.surface in ("を", "の", "に", "で")
                                               for m in morphemes[1:-1])


# -- quotations over several sentences --------------------------------------------


def _quoted_run(texts) -> set[int]:
    """Positions of sentences inside a quotation opened in an earlier sentence and not yet closed."""
    inside, positions = False, set()
    for position, text in enumerate(texts):
        if inside:
            positions.add(position)
        opened = sum(text.count(c) for c in "「『") - sum(text.count(c) for c in "」』")
        if not inside and opened > 0 and text.lstrip().startswith(("「", "『")):
            inside = True
        elif inside and opened < 0:
            inside = False
    return positions


def analyze_text(text: str, source: str = "<text>", vocabulary: Vocabulary | None = None) -> RecipeAnalysis:
    """Analyse recipe text in any supported format."""
    return analyze_recipe(parse_recipe_text(text, source), vocabulary)


def analyze_file(path: str | Path, vocabulary: Vocabulary | None = None) -> RecipeAnalysis:
    """Read and analyse one recipe file (recipe data, JSON-LD or HTML; UTF-8, Shift_JIS or EUC-JP)."""
    return analyze_recipe(read_recipe(path), vocabulary)
