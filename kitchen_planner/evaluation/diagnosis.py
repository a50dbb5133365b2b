"""Why a task came out wrong, read from the pipeline's own intermediate results.

For every mismatch between a gold step and its analysis the evaluation asks which stage
went wrong, using only what the pipeline recorded (morphemes, :class:`CodeMatch` records,
tasks, exclusions) and the vocabulary:

- the gold word is in neither the vocabulary nor the recipe's ingredient list
  -> *word missing from the database* (the paper's Fig. 13, cause 2);
- it is, and the sentence holds its characters but the morphemes split them differently
  -> *word segmentation failure* (cause 4);
- the code was produced but sits in another task -> *wrong role or attachment*;
- the sentence was excluded although gold keeps it -> *wrong exclusion*;
- a task was produced from a sentence that gold drops as a comment -> *redundant content* (cause 3);
- the same tasks came out in another order -> *ordering*;
- the verb or word is not in the table in the form written, or was read in another sense
  -> *unique or ambiguous expression* (cause 1).
"""

from __future__ import annotations

import unicodedata
from collections import Counter
from dataclasses import dataclass
from enum import Enum
from typing import Iterable, Protocol, Sequence

from kitchen_planner.analysis.textnorm import fold_width, katakana_to_hiragana
from kitchen_planner.evaluation.gold import (
    GoldCode,
    GoldStep,
    GoldTask,
    code_matches,
    format_code,
    normalise_word,
)
from kitchen_planner.types import Code, CodeMatch, CodeType, Morpheme, Recipe, SentenceAnalysis, StepAnalysis, VocabEntry


class Cause(str, Enum):
    """Failure causes: the paper's four (Fig. 13) and ours."""

    UNIQUE_EXPRESSION = "unique or ambiguous expression"
    MISSING_FROM_DATABASE = "word missing from the database"
    REDUNDANT_CONTENT = "redundant content"
    SEGMENTATION = "word segmentation failure"
    WRONG_ATTACHMENT = "wrong role or attachment"
    WRONG_EXCLUSION = "wrong exclusion"
    ORDERING = "ordering"


#: The paper's shares of failure causes (Fig. 13), percent.
PAPER_CAUSE_SHARES = {
    Cause.UNIQUE_EXPRESSION: 40.0,
    Cause.MISSING_FROM_DATABASE: 33.0,
    Cause.REDUNDANT_CONTENT: 13.0,
    Cause.SEGMENTATION: 13.0,
}

#: The order in which stages run; when a task has several faults, the earliest is its cause.
CAUSE_PRIORITY = (
    Cause.SEGMENTATION,
    Cause.MISSING_FROM_DATABASE,
    Cause.WRONG_EXCLUSION,
    Cause.REDUNDANT_CONTENT,
    Cause.UNIQUE_EXPRESSION,
    Cause.WRONG_ATTACHMENT,
    Cause.ORDERING,
)


@dataclass(frozen=True)
class Diagnosis:
    """One fault: its cause, the pipeline stage it was found in, and what was seen."""

    cause: Cause
    stage: str  # vocabulary, segmentation, verb table, task building, attachment, exclusion, ordering
    detail: str


class VocabularyLike(Protocol):
    def entries(self, type: CodeType) -> Iterable[VocabEntry]: ...


def primary(diagnoses: Sequence[Diagnosis]) -> Diagnosis | None:
    """The diagnosis of the earliest stage among several."""
    if not diagnoses:
        return None
    return min(diagnoses, key=lambda diagnosis: CAUSE_PRIORITY.index(diagnosis.cause))


# --------------------------------------------------------------------------
# Looking words up in the vocabulary, the ingredient list and the morphemes


def _fold(text: str) -> str:
    return katakana_to_hiragana(fold_width(text).casefold())


class VocabularyIndex:
    """Normalised words of a vocabulary, by code type, and the operation of each V id."""

    def __init__(self, vocabulary: VocabularyLike | None):
        self.words_by_type: dict[str, set[str]] = {}
        self.forms_by_type: dict[str, list[tuple[VocabEntry, tuple[str, ...]]]] = {}
        self.operation_of_v_id: dict[int, str] = {}
        self.heat_forms: dict[str, list[str]] = {}
        if vocabulary is None:
            return
        for code_type in CodeType:
            try:
                entries = tuple(vocabulary.entries(code_type))
            except Exception:  # a vocabulary without this table
                entries = ()
            words: set[str] = set()
            forms: list[tuple[VocabEntry, tuple[str, ...]]] = []
            for entry in entries:
                written = (entry.word, *entry.variants)
                forms.append((entry, written))
                words.update(normalise_word(form) for form in written)
                if code_type is CodeType.V:
                    self.operation_of_v_id[entry.id] = entry.attribute("operation")
                if code_type is CodeType.C:
                    self.heat_forms.setdefault(entry.attribute("heat"), []).extend(written)
            self.words_by_type[code_type.value] = words
            self.forms_by_type[code_type.value] = forms

    def types_of(self, word: str) -> set[str]:
        """Code types under which the vocabulary lists this word (after normalisation)."""
        key = normalise_word(word)
        return {code_type for code_type, words in self.words_by_type.items() if key in words}

    def verb_forms(self, operation: str) -> list[str]:
        return [form for entry, written in self.forms_by_type.get("V", []) if entry.attribute("operation") == operation
                for form in written]

    def operation_of(self, code: Code) -> str | None:
        return self.operation_of_v_id.get(code.id)


_vocabulary_indexes: dict[int, tuple[object, VocabularyIndex]] = {}


def vocabulary_index(vocabulary: VocabularyLike | None) -> VocabularyIndex:
    """A cached :class:`VocabularyIndex` for this vocabulary object."""
    cached = _vocabulary_indexes.get(id(vocabulary))
    if cached is not None and cached[0] is vocabulary:
        return cached[1]
    index = VocabularyIndex(vocabulary)
    _vocabulary_indexes[id(vocabulary)] = (vocabulary, index)
    return index


def _number_stripped(word: str) -> str:
    """``3分`` -> ``分``, ``7〜8分`` -> ``分``: S durations are a number and a unit row."""
    folded = unicodedata.normalize("NFKC", word)
    return folded.lstrip("0123456789.~〜～-・/ ").strip()


def in_ingredient_list(word: str, recipe: Recipe) -> bool:
    """Whether the word names a listed ingredient or group (as a whole name, after normalisation)."""
    key = normalise_word(word)
    for ingredient in recipe.ingredients:
        if normalise_word(ingredient.name) == key:
            return True
        if any(normalise_word(group) == key for group in ingredient.groups):
            return True
    return False


def written_forms(words: Sequence[str], analysis: StepAnalysis) -> list[str]:
    """The gold alternatives the step's text actually writes (the longest ones), else all of them.

    Gold lists the word as written and the ingredient it names (``卵黄|卵``); the
    database check is about the written one.
    """
    text = _fold("".join(sentence.text for sentence in analysis.sentences))
    present = [word for word in words if _fold(word) and _fold(word) in text]
    longest = [word for word in present
               if not any(other != word and _fold(word) in _fold(other) for other in present)]
    return longest or list(words)


def find_aligned_span(morphemes: Sequence[Morpheme], word: str) -> tuple[int, int] | None:
    """Morphemes ``[i, j)`` whose keys (or surfaces) join to the word, if any."""
    targets = {normalise_word(word), _fold(word)}
    keys = [_fold(morpheme.key) for morpheme in morphemes]
    surfaces = [_fold(morpheme.surface) for morpheme in morphemes]
    for pieces in (keys, surfaces):
        for first in range(len(pieces)):
            joined = ""
            for last in range(first, len(pieces)):
                joined += pieces[last]
                if joined in targets:
                    return first, last + 1
                if not any(target.startswith(joined) for target in targets):
                    break
    return None


def find_split(morphemes: Sequence[Morpheme], text: str, word: str) -> str | None:
    """If the word's characters are in the sentence but the morphemes do not join to it, the split seen."""
    folded_word = _fold(word)
    if not folded_word or folded_word not in _fold(text):
        return None
    if find_aligned_span(morphemes, word) is not None:
        return None
    start = _fold(text).index(folded_word)
    end = start + len(folded_word)
    covering = [morpheme.surface for morpheme in morphemes if morpheme.start < end and morpheme.end > start]
    return "|".join(covering) if covering else None


# --------------------------------------------------------------------------
# Context of one step


@dataclass(frozen=True)
class StepContext:
    """What the diagnosis reads for one step: gold, analysis, recipe and vocabulary."""

    gold: GoldStep
    analysis: StepAnalysis
    recipe: Recipe
    index: VocabularyIndex
    aligned_gold: frozenset[int]  # gold task indices aligned to a predicted task of the same operation
    aligned_predicted: frozenset[int]

    @property
    def kept_sentences(self) -> tuple[SentenceAnalysis, ...]:
        return tuple(sentence for sentence in self.analysis.sentences if sentence.excluded is None)

    @property
    def excluded_sentences(self) -> tuple[SentenceAnalysis, ...]:
        return tuple(sentence for sentence in self.analysis.sentences if sentence.excluded is not None)

    def sentence_of_predicted(self, predicted_index: int) -> SentenceAnalysis | None:
        position = 0
        for sentence in self.kept_sentences:
            if predicted_index < position + len(sentence.tasks):
                return sentence
            position += len(sentence.tasks)
        return None

    def predicted_indices_of(self, sentence: SentenceAnalysis) -> range:
        position = 0
        for kept in self.kept_sentences:
            if kept is sentence:
                return range(position, position + len(kept.tasks))
            position += len(kept.tasks)
        return range(0)

    def unexplained_gold_drops(self) -> Counter:
        """Reasons gold drops more often than the analysis did (sentences we kept but gold left out)."""
        predicted = Counter(sentence.excluded.value for sentence in self.excluded_sentences)
        return Counter(self.gold.dropped) - predicted

    def extra_predicted_drops(self) -> int:
        """How many more sentences the analysis left out than gold did."""
        return len(self.excluded_sentences) - len(self.gold.dropped)


def _sentence_mentions(sentence: SentenceAnalysis, words: Iterable[str]) -> str | None:
    for word in words:
        if find_aligned_span(sentence.morphemes, word) is not None or _fold(word) in _fold(sentence.text):
            return word
    return None


def _task_verbs(sentence: SentenceAnalysis) -> list[Code]:
    return [task.verb for task in sentence.tasks if task.verb is not None]


def _unused_verb_matches(sentence: SentenceAnalysis) -> list[CodeMatch]:
    """V matches of a sentence that are not the verb of one of its tasks."""
    verbs = _task_verbs(sentence)
    unused = []
    for match in sentence.matches:
        if match.code.type is not CodeType.V:
            continue
        if match.code in verbs:
            verbs.remove(match.code)
        else:
            unused.append(match)
    return unused


def _used_verb_spans(sentence: SentenceAnalysis) -> list[tuple[int, int]]:
    unused = _unused_verb_matches(sentence)
    return [(match.first, match.last) for match in sentence.matches
            if match.code.type is CodeType.V and not any(match is other for other in unused)]


def _short(text: str, limit: int = 40) -> str:
    return text if len(text) <= limit else text[: limit - 1] + "…"


# --------------------------------------------------------------------------
# Missing gold tasks, extra predicted tasks, and code differences


def diagnose_missing_task(context: StepContext, gold_index: int) -> Diagnosis:
    """A gold task with no predicted task of its operation in place."""
    gold_task = context.gold.tasks[gold_index]
    verb_forms = context.index.verb_forms(gold_task.operation)
    code_words = [word for code in gold_task.codes if code.type != "C" for word in code.words
                  if not word.startswith("@")]

    # 1. the sentence holding it was excluded
    if context.extra_predicted_drops() > 0:
        for sentence in context.excluded_sentences:
            mentioned = _sentence_mentions(sentence, [*verb_forms, *code_words])
            if mentioned is not None:
                return Diagnosis(Cause.WRONG_EXCLUSION, "exclusion",
                                 f"sentence 「{_short(sentence.text)}」 excluded as {sentence.excluded.value} "
                                 f"but gold keeps {gold_task} (it mentions {mentioned})")
        if not context.kept_sentences:
            return Diagnosis(Cause.WRONG_EXCLUSION, "exclusion",
                             f"the whole step was excluded as {context.analysis.excluded.value}; gold keeps it")

    # 2. a verb of this operation was matched in the step but gave no task
    for sentence in context.kept_sentences:
        for match in _unused_verb_matches(sentence):
            if context.index.operation_of(match.code) == gold_task.operation:
                return Diagnosis(Cause.UNIQUE_EXPRESSION, "task building",
                                 f"verb {match.code.surface} ({gold_task.operation}) was matched but gave no task "
                                 f"(read as a restatement, a state clause, or its row's conditions failed)")

    # 3. the verb's words are in the morphemes (and not the verb of a task already made), or split differently
    for sentence in context.analysis.sentences:
        used = _used_verb_spans(sentence)
        for form in verb_forms:
            span = find_aligned_span(sentence.morphemes, form)
            if span is not None and any(first < span[1] and span[0] < last for first, last in used):
                continue
            if span is not None:
                matched_there = [match for match in sentence.matches
                                 if match.code.type is CodeType.V and match.first < span[1] and match.last > span[0]]
                if matched_there:
                    other = context.index.operation_of(matched_there[0].code) or matched_there[0].code.word
                    return Diagnosis(Cause.UNIQUE_EXPRESSION, "verb table",
                                     f"verb {form} read as {other}, gold reads {gold_task.operation}")
                return Diagnosis(Cause.UNIQUE_EXPRESSION, "verb table",
                                 f"verb {form} ({gold_task.operation}) is in the tokens but was not matched "
                                 f"(a row condition or the context rejected it)")
        for form in verb_forms:
            split = find_split(sentence.morphemes, sentence.text, form)
            if split is not None:
                return Diagnosis(Cause.SEGMENTATION, "segmentation",
                                 f"verb {form} ({gold_task.operation}) is in the text but tokenised as {split}")

    # 4. the verb as written is not in the V table for this operation
    others = [context.analysis.tasks[index].operation for index in range(len(context.analysis.tasks))
              if index not in context.aligned_predicted]
    read_as = f"; the analysis has unmatched {', '.join(others)} here" if others else ""
    return Diagnosis(Cause.UNIQUE_EXPRESSION, "verb table",
                     f"no verb of {gold_task.operation} from the V table appears in the step{read_as}")


def diagnose_extra_task(context: StepContext, predicted_index: int) -> Diagnosis:
    """A predicted task that no gold task of its operation answers."""
    task = context.analysis.tasks[predicted_index]
    sentence = context.sentence_of_predicted(predicted_index)
    sentence_text = _short(sentence.text) if sentence is not None else "?"
    if context.gold.excluded is not None:
        cause = Cause.REDUNDANT_CONTENT if context.gold.excluded == "comment" else Cause.WRONG_EXCLUSION
        return Diagnosis(cause, "exclusion",
                         f"gold excludes the step as {context.gold.excluded}; 「{sentence_text}」 was kept")
    unexplained = context.unexplained_gold_drops()
    if sentence is not None and sum(unexplained.values()) > 0:
        sentence_aligned = any(index in context.aligned_predicted for index in context.predicted_indices_of(sentence))
        if not sentence_aligned:
            cause = Cause.REDUNDANT_CONTENT if unexplained.get("comment") else Cause.WRONG_EXCLUSION
            reasons = ", ".join(sorted(unexplained))
            return Diagnosis(cause, "exclusion",
                             f"gold drops a sentence as {reasons}; 「{sentence_text}」 was kept and gave {task.operation}")
    if task.complemented:
        return Diagnosis(Cause.UNIQUE_EXPRESSION, "task building",
                         f"operation {task.operation} was complemented (V') where gold has none")
    if task.verb is not None:
        verb_surface = _fold(task.verb.surface)
        for gold_task in context.gold.tasks:
            for code in gold_task.codes:
                if any(verb_surface and verb_surface in _fold(word) and verb_surface != _fold(word)
                       for word in code.words):
                    return _piece_of_a_longer_word(context, f"verb {task.verb.surface}", code)
        return Diagnosis(Cause.UNIQUE_EXPRESSION, "task building",
                         f"verb {task.verb.surface} gave {task.operation} where gold has no such task "
                         f"(restatement, state clause, or another sense)")
    return Diagnosis(Cause.UNIQUE_EXPRESSION, "task building", f"{task.operation} has no gold counterpart")


def _piece_of_a_longer_word(context: StepContext, what: str, gold_code: GoldCode) -> Diagnosis:
    """A code read from part of a gold word: the longer word is unknown (database) or was split (segmentation)."""
    words = [word for word in gold_code.words if not word.startswith("@")]
    known = any(gold_code.type in context.index.types_of(word) for word in words) or (
        gold_code.type in ("A", "F") and any(in_ingredient_list(word, context.recipe) for word in words))
    if known:
        return Diagnosis(Cause.SEGMENTATION, "segmentation",
                         f"{what} was read from inside the word {gold_code}, which the database has")
    return Diagnosis(Cause.MISSING_FROM_DATABASE, "vocabulary",
                     f"{what} was read from inside {gold_code}, a word the database lacks")


def _code_located_elsewhere(context: StepContext, gold_code: GoldCode, except_index: int) -> str | None:
    for index, task in enumerate(context.analysis.tasks):
        if index == except_index:
            continue
        for code in task.codes:
            if code_matches(gold_code, code):
                return f"task {index + 1} ({task.operation})"
    return None


def diagnose_missing_code(context: StepContext, gold_code: GoldCode, predicted_index: int | None) -> Diagnosis:
    """A gold code that the task aligned to it (or no task) lacks."""
    # 1. produced, but attached to another task
    elsewhere = _code_located_elsewhere(context, gold_code, -1 if predicted_index is None else predicted_index)
    if elsewhere is not None:
        return Diagnosis(Cause.WRONG_ATTACHMENT, "attachment", f"{gold_code} was coded but attached to {elsewhere}")
    for sentence in context.analysis.sentences:
        for match in sentence.matches:
            if code_matches(gold_code, match.code):
                if sentence.excluded is not None:
                    return Diagnosis(Cause.WRONG_EXCLUSION, "exclusion",
                                     f"{gold_code} was matched in a sentence excluded as {sentence.excluded.value}")
                return Diagnosis(Cause.WRONG_ATTACHMENT, "attachment",
                                 f"{gold_code} was matched ({match.via}) but attached to no task")

    # 2. a longer span was matched over it (the word and what follows read as another word)
    if gold_code.type != "C":
        for sentence in context.analysis.sentences:
            for match in sentence.matches:
                surface = _fold(match.code.surface)
                for word in gold_code.words:
                    folded = _fold(word)
                    if folded and folded in surface and folded != surface and not word.startswith("@"):
                        return Diagnosis(Cause.SEGMENTATION, "segmentation",
                                         f"{word} was matched as part of the longer span {match.code.surface} "
                                         f"({format_code(match.code)})")

    # 3. heat codes: gold holds the heat id, the C table holds the words
    if gold_code.type == "C":
        forms = [form for heat in gold_code.words for form in context.index.heat_forms.get(heat, [])]
        for sentence in context.analysis.sentences:
            for form in forms:
                if find_aligned_span(sentence.morphemes, form) is not None:
                    return Diagnosis(Cause.UNIQUE_EXPRESSION, "attachment",
                                     f"{form} ({gold_code}) is in the tokens and the C table but was not coded")
                split = find_split(sentence.morphemes, sentence.text, form)
                if split is not None:
                    return Diagnosis(Cause.SEGMENTATION, "segmentation", f"{form} ({gold_code}) tokenised as {split}")
        return Diagnosis(Cause.MISSING_FROM_DATABASE, "vocabulary",
                         f"no C table word for heat {'|'.join(gold_code.words)} appears in the step")

    words = [word for word in gold_code.words if not word.startswith("@")]
    if not words:  # a bare step reference
        return Diagnosis(Cause.UNIQUE_EXPRESSION, "attachment", f"the step reference {gold_code} was not found")
    words = written_forms(words, context.analysis)

    # the word was coded, under another type: the database's typing
    for task in context.analysis.tasks:
        for code in task.codes:
            if code.type.value != gold_code.type and code_matches(GoldCode(code.type.value, tuple(words)), code):
                return Diagnosis(Cause.MISSING_FROM_DATABASE, "vocabulary",
                                 f"{gold_code} was coded as {format_code(code)}: the database types it "
                                 f"{code.type.value}")

    # 4. in neither the vocabulary nor the recipe's list
    known_types: set[str] = set()
    for word in words:
        known_types |= context.index.types_of(word)
        if gold_code.type == "S":
            known_types |= context.index.types_of(_number_stripped(word))
    in_list = gold_code.type in ("A", "F") and any(in_ingredient_list(word, context.recipe) for word in words)
    if gold_code.type not in known_types and not in_list:
        written = "|".join(words)
        if known_types:
            return Diagnosis(Cause.MISSING_FROM_DATABASE, "vocabulary",
                             f"{written} (gold {gold_code}) is in the database only as "
                             f"{', '.join(sorted(known_types))}")
        return Diagnosis(Cause.MISSING_FROM_DATABASE, "vocabulary",
                         f"{written} (gold {gold_code}) is in neither the vocabulary nor the ingredient list")

    # 5. known: are its tokens in the sentence, and with the same boundaries?
    for sentence in context.analysis.sentences:
        for word in words:
            split = find_split(sentence.morphemes, sentence.text, word)
            if split is not None:
                return Diagnosis(Cause.SEGMENTATION, "segmentation", f"{word} ({gold_code.type}) tokenised as {split}")
    for sentence in context.analysis.sentences:
        for word in words:
            if find_aligned_span(sentence.morphemes, word) is not None:
                return Diagnosis(Cause.UNIQUE_EXPRESSION, "attachment",
                                 f"{word} is known ({gold_code.type}) and its tokens are intact, but the matcher "
                                 f"did not code it here (a context rule or another reading)")
    return Diagnosis(Cause.UNIQUE_EXPRESSION, "attachment",
                     f"{gold_code} is not written as such in the step (the text names it another way)")


def diagnose_extra_code(context: StepContext, code: Code, gold_index: int | None) -> Diagnosis:
    """A predicted code that the gold task aligned to it (or no gold task) lacks."""
    for index, gold_task in enumerate(context.gold.tasks):
        if index == gold_index:
            continue
        if any(code_matches(gold_code, code) for gold_code in gold_task.codes):
            return Diagnosis(Cause.WRONG_ATTACHMENT, "attachment",
                             f"{format_code(code)} belongs to gold task {index + 1} ({gold_task.operation})")
    if gold_index is not None:
        for gold_code in context.gold.tasks[gold_index].codes:
            relabelled = GoldCode(code.type.value, gold_code.words)
            if gold_code.type != code.type.value and code_matches(relabelled, code):
                return Diagnosis(Cause.MISSING_FROM_DATABASE, "vocabulary",
                                 f"{format_code(code)} has the database type {code.type.value}, gold {gold_code}")
    surface = _fold(code.surface)
    for gold_task in context.gold.tasks:
        for gold_code in gold_task.codes:
            if any(surface and surface in _fold(word) and surface != _fold(word) for word in gold_code.words):
                return _piece_of_a_longer_word(context, format_code(code), gold_code)
            for word in gold_code.words:
                if _fold(word) and _fold(word) in surface and _fold(word) != surface and not word.startswith("@"):
                    return Diagnosis(Cause.SEGMENTATION, "segmentation",
                                     f"{format_code(code)} was matched over {code.surface}, a longer span than "
                                     f"the word {word}")
    return Diagnosis(Cause.UNIQUE_EXPRESSION, "attachment",
                     f"{format_code(code)} ({code.role.value}) was coded where gold codes nothing")


def diagnose_exclusion(context: StepContext) -> Diagnosis:
    """Exclusion or dropped reasons differ though the tasks agree."""
    predicted = context.analysis.excluded.value if context.analysis.excluded is not None else None
    predicted_dropped = [reason.value for reason in context.analysis.dropped]
    return Diagnosis(Cause.WRONG_EXCLUSION, "exclusion",
                     f"gold excluded={context.gold.excluded or '-'} dropped=[{', '.join(context.gold.dropped)}]; "
                     f"analysis excluded={predicted or '-'} dropped=[{', '.join(predicted_dropped)}]")


def ordering_diagnosis(gold_task: GoldTask, where: str) -> Diagnosis:
    return Diagnosis(Cause.ORDERING, "ordering", f"{gold_task} was produced, but {where}")
