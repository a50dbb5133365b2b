"""Gold annotations (spec/motion-codes.md section 5) and how predictions are compared with them.

A gold file lists, per step, the expected tasks as ``[operation, "TYPE:word|alt", ...]``,
or the step's exclusion, and the reasons of sentences dropped from a kept step.
Matching is fair to the way Japanese is written: a code matches when its word or surface
equals any ``|`` alternative after :func:`normalise_word` (NFKC, kana folding, and
script variants folded through the UniDic lemma).
"""

from __future__ import annotations

import functools
import re
import unicodedata
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Sequence

import yaml

from kitchen_planner.analysis.morphology import tokenize
from kitchen_planner.analysis.textnorm import fold_width, katakana_to_hiragana
from kitchen_planner.errors import GoldError
from kitchen_planner.files import check_yaml_limits
from kitchen_planner.types import Code, CodeType, Exclusion, StepAnalysis, Task

#: Canonical operation ids (spec section 3); a gold task naming anything else is a typo.
CANONICAL_OPERATIONS = frozenset(
    """add pour sprinkle mix whisk stir_fry bake flip transfer boil simmer parboil heat heat_off
    microwave steam deep_fry rest marinate cover drain skim cut trim wipe spread shape peel grate
    crush knead wash crack wrap season dissolve serve""".split()
)

#: Heat ids that ``C:`` codes use (spec section 3).
HEAT_IDS = frozenset({"high", "medium", "low", "simmer", "off", "heated", "preheat"})

EXCLUSION_REASONS = frozenset(reason.value for reason in Exclusion)
CODE_TYPES = frozenset(code_type.value for code_type in CodeType)

_STEP_REFERENCE = re.compile(r"^@(\d+)$")

#: Largest gold file read (a real one is a few kB).
MAX_GOLD_BYTES = 5 * 1024 * 1024


# --------------------------------------------------------------------------
# Values


@dataclass(frozen=True)
class GoldCode:
    """One expected code: its type and the forms that count as it (``word|alt``)."""

    type: str
    words: tuple[str, ...]

    def __str__(self) -> str:
        return f"{self.type}:{'|'.join(self.words)}"


@dataclass(frozen=True)
class GoldTask:
    """One expected task: operation id and codes (compared as a multiset)."""

    operation: str
    codes: tuple[GoldCode, ...]

    def __str__(self) -> str:
        return "[" + ", ".join([self.operation, *(str(code) for code in self.codes)]) + "]"


@dataclass(frozen=True)
class GoldStep:
    """A step's expected tasks, its exclusion reason (whole step) and its dropped sentences' reasons."""

    n: int
    tasks: tuple[GoldTask, ...]
    excluded: str | None
    dropped: tuple[str, ...]


@dataclass(frozen=True)
class GoldRecipe:
    """A gold file: ``recipe`` is the recipe data file name, ``source`` the gold file read."""

    id: str
    recipe: str
    steps: tuple[GoldStep, ...]
    source: str

    def step(self, n: int) -> GoldStep | None:
        for gold_step in self.steps:
            if gold_step.n == n:
                return gold_step
        return None


# --------------------------------------------------------------------------
# Reading


def load_gold(path: str | Path) -> GoldRecipe:
    """Read and check one gold YAML file; raises :class:`GoldError` (E401-E406, E409 over a limit)."""
    path = Path(path)
    try:
        with path.open("rb") as handle:
            data = handle.read(MAX_GOLD_BYTES + 1)
    except FileNotFoundError:
        raise GoldError("gold file not found", path=str(path), code="E401") from None
    except OSError as error:
        raise GoldError(f"cannot read gold file: {error.strerror or error}", path=str(path), code="E401") from None
    if len(data) > MAX_GOLD_BYTES:
        raise GoldError(f"the gold file is over {MAX_GOLD_BYTES // (1024 * 1024)} MiB", path=str(path), code="E409")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise GoldError(f"cannot read gold file: not UTF-8 (byte {error.start})", path=str(path),
                        code="E401") from None
    return parse_gold_text(text, str(path))


def parse_gold_text(text: str, source: str = "<gold>") -> GoldRecipe:
    """Parse the text of a gold file (limits first: nesting, aliases, long numbers are E409)."""
    check_yaml_limits(text, source, GoldError, "E409")
    path = source
    try:
        data = yaml.safe_load(text)
    except (ValueError, TypeError, OverflowError) as error:  # e.g. a date that does not exist
        raise GoldError(f"not valid YAML: {error}", path=path, code="E401") from None
    except yaml.YAMLError as error:
        line = None
        mark = getattr(error, "problem_mark", None)
        if mark is not None:
            line = mark.line + 1
        problem = getattr(error, "problem", None) or "invalid YAML"
        raise GoldError(f"not valid YAML: {problem}", path=path, line=line, code="E401") from None
    return parse_gold(data, path)


def _shown(value: object, limit: int = 60) -> str:
    """A value for a message, clipped: a bad value may be a large structure."""
    text = repr(value)
    return text if len(text) <= limit else text[:limit] + "..."


def parse_gold(data: dict, source: str) -> GoldRecipe:
    """Check the parsed YAML of a gold file and build a :class:`GoldRecipe`."""
    if not isinstance(data, dict):
        raise GoldError("a gold file must be a mapping with id, recipe and steps", path=source, code="E402")
    recipe_id = data.get("id")
    if not isinstance(recipe_id, str) or not recipe_id.strip():
        raise GoldError("missing or empty 'id'", path=source, code="E402")
    recipe_file = data.get("recipe", f"{recipe_id}.txt")
    if not isinstance(recipe_file, str) or not recipe_file.strip():
        raise GoldError("'recipe' must name the recipe data file", path=source, code="E402")
    raw_steps = data.get("steps")
    if not isinstance(raw_steps, list):
        raise GoldError("'steps' must be a list of steps", path=source, code="E402")
    steps: list[GoldStep] = []
    seen_numbers: set[int] = set()
    for position, raw_step in enumerate(raw_steps, start=1):
        step = _parse_step(raw_step, position, source)
        if step.n in seen_numbers:
            raise GoldError(f"step {step.n} is listed twice", path=source, code="E406")
        seen_numbers.add(step.n)
        steps.append(step)
    return GoldRecipe(id=recipe_id.strip(), recipe=recipe_file.strip(), steps=tuple(steps), source=source)


def _parse_step(raw_step: object, position: int, source: str) -> GoldStep:
    if not isinstance(raw_step, dict):
        raise GoldError(f"steps entry {position} must be a mapping with 'n'", path=source, code="E403")
    number = raw_step.get("n")
    if isinstance(number, bool) or not isinstance(number, int) or number < 1:
        raise GoldError(f"steps entry {position}: 'n' must be a positive step number", path=source, code="E403")
    where = f"step {number}"
    unknown_keys = set(raw_step) - {"n", "tasks", "excluded", "dropped"}
    if unknown_keys:
        raise GoldError(f"{where}: unknown key(s) {', '.join(sorted(map(str, unknown_keys)))}",
                        path=source, code="E403")
    raw_tasks = raw_step.get("tasks") or []
    if not isinstance(raw_tasks, list):
        raise GoldError(f"{where}: 'tasks' must be a list", path=source, code="E403")
    tasks = tuple(_parse_task(raw_task, f"{where}, task {index}", source)
                  for index, raw_task in enumerate(raw_tasks, start=1))
    excluded = raw_step.get("excluded")
    if excluded is not None:
        if not isinstance(excluded, str) or excluded not in EXCLUSION_REASONS:
            raise GoldError(f"{where}: unknown exclusion {_shown(excluded)} (one of {', '.join(sorted(EXCLUSION_REASONS))})",
                            path=source, code="E403")
        if tasks:
            raise GoldError(f"{where}: an excluded step cannot have tasks", path=source, code="E403")
    raw_dropped = raw_step.get("dropped") or []
    if not isinstance(raw_dropped, list):
        raise GoldError(f"{where}: 'dropped' must be a list of reasons", path=source, code="E403")
    for reason in raw_dropped:
        if not isinstance(reason, str) or reason not in EXCLUSION_REASONS:
            raise GoldError(f"{where}: unknown dropped reason {_shown(reason)}", path=source, code="E403")
    if excluded is not None and raw_dropped:
        raise GoldError(f"{where}: a step excluded as a whole has no 'dropped' sentences", path=source, code="E403")
    return GoldStep(n=number, tasks=tasks, excluded=excluded, dropped=tuple(raw_dropped))


def _parse_task(raw_task: object, where: str, source: str) -> GoldTask:
    if not isinstance(raw_task, list) or not raw_task:
        raise GoldError(f"{where}: a task is a list [operation, \"TYPE:word\", ...]", path=source, code="E404")
    operation, *raw_codes = raw_task
    if not isinstance(operation, str) or operation not in CANONICAL_OPERATIONS:
        raise GoldError(f"{where}: unknown operation {_shown(operation)}", path=source, code="E404")
    return GoldTask(operation=operation, codes=tuple(_parse_code(raw, where, source) for raw in raw_codes))


def _parse_code(raw_code: object, where: str, source: str) -> GoldCode:
    if not isinstance(raw_code, str) or ":" not in raw_code:
        raise GoldError(f"{where}: code {_shown(raw_code)} must be written \"TYPE:word\"", path=source, code="E405")
    code_type, _, written = raw_code.partition(":")
    code_type = code_type.strip()
    if code_type not in CODE_TYPES or code_type == "V":
        raise GoldError(f"{where}: code {raw_code!r}: type must be one of E U T A F C S", path=source, code="E405")
    words = tuple(word.strip() for word in written.split("|"))
    if not words or any(not word for word in words):
        raise GoldError(f"{where}: code {raw_code!r} has an empty word", path=source, code="E405")
    if code_type == "C":
        for word in words:
            if word not in HEAT_IDS:
                raise GoldError(f"{where}: C code {raw_code!r} must use a heat id ({', '.join(sorted(HEAT_IDS))})",
                                path=source, code="E405")
    return GoldCode(type=code_type, words=words)


# --------------------------------------------------------------------------
# Word normalisation

def _surface_form(word: str) -> str:
    return fold_width(word).strip().casefold()


@functools.lru_cache(maxsize=65536)
def normalise_word(word: str) -> str:
    """The comparison form of a word: width and wave dashes folded, UniDic lemmas joined, kana folded.

    玉ねぎ, たまねぎ, タマネギ and 玉葱 all give the same string; unknown words keep
    their (normalised) surface.  The analysis's own tokeniser and normaliser do the work.
    """
    surface = _surface_form(word)
    if not surface:
        return ""
    keys = "".join(morpheme.key for morpheme in tokenize(surface))
    return katakana_to_hiragana(fold_width(keys).casefold())


# --------------------------------------------------------------------------
# Matching


def _type_name(code_type: object) -> str:
    return code_type.value if isinstance(code_type, CodeType) else str(code_type)


def _step_reference(word: str) -> int | None:
    found = _STEP_REFERENCE.match(_surface_form(word))
    return int(found.group(1)) if found else None


def code_matches(gold: GoldCode, code: Code) -> bool:
    """Whether a predicted code is the gold code.

    Same type, and the code's word or surface equals any ``|`` alternative after
    :func:`normalise_word`.  C codes compare the heat id.  A bare reference
    (word ``@N``) matches a gold ``@N`` alternative as written; a food carrying a
    reference (``ref=2``, キャベツ) matches ``@2|キャベツ`` but not ``@3|キャベツ``.
    """
    if gold.type != _type_name(code.type):
        return False
    if gold.type == "C":
        return _surface_form(code.word) in {_surface_form(word) for word in gold.words}
    gold_references = {number for number in map(_step_reference, gold.words) if number is not None}
    gold_words = [word for word in gold.words if _step_reference(word) is None]
    predicted_reference = _step_reference(code.word)
    if predicted_reference is not None:  # a bare reference: "@N" as written
        return predicted_reference in gold_references
    if code.ref is not None and gold_references and code.ref not in gold_references:
        return False
    wanted = {normalise_word(word) for word in gold_words}
    return normalise_word(code.word) in wanted or normalise_word(code.surface) in wanted


def match_codes(gold_codes: Sequence[GoldCode], predicted_codes: Sequence[Code]) -> list[tuple[int, int]]:
    """A maximum one-to-one matching of gold codes to predicted codes, as (gold index, predicted index) pairs."""
    candidates = [[j for j, code in enumerate(predicted_codes) if code_matches(gold, code)] for gold in gold_codes]
    owner_of_predicted: dict[int, int] = {}

    def augment(gold_index: int, visited: set[int]) -> bool:
        for predicted_index in candidates[gold_index]:
            if predicted_index in visited:
                continue
            visited.add(predicted_index)
            current = owner_of_predicted.get(predicted_index)
            if current is None or augment(current, visited):
                owner_of_predicted[predicted_index] = gold_index
                return True
        return False

    for gold_index in range(len(gold_codes)):
        augment(gold_index, set())
    return sorted((gold_index, predicted_index) for predicted_index, gold_index in owner_of_predicted.items())


def _ignored(ignore_types: Iterable[object]) -> frozenset[str]:
    return frozenset(_type_name(code_type) for code_type in ignore_types)


def task_matches(gold: GoldTask, task: Task, *, ignore_types: Iterable[object] = frozenset()) -> bool:
    """Operation equal and codes equal as multisets (codes of ``ignore_types`` left out on both sides)."""
    if gold.operation != task.operation:
        return False
    ignored = _ignored(ignore_types)
    gold_codes = [code for code in gold.codes if code.type not in ignored]
    predicted_codes = [code for code in task.codes if _type_name(code.type) not in ignored]
    if len(gold_codes) != len(predicted_codes):
        return False
    return len(match_codes(gold_codes, predicted_codes)) == len(gold_codes)


def align_tasks(gold_tasks: Sequence[GoldTask], predicted_tasks: Sequence[Task], *,
                ignore_types: Iterable[object] = frozenset()) -> list[tuple[int, int, bool]]:
    """In-order alignment of gold and predicted tasks as (gold index, predicted index, full match).

    Pairs need the same operation.  The alignment maximises, in order of priority, the
    number of full matches, then the number of operation pairs, then the codes they share.
    """
    rows, columns = len(gold_tasks), len(predicted_tasks)
    full_weight, pair_weight = 1_000_000, 1_000
    pair_score: dict[tuple[int, int], tuple[int, bool]] = {}
    for i, gold in enumerate(gold_tasks):
        for j, task in enumerate(predicted_tasks):
            if gold.operation != task.operation:
                continue
            full = task_matches(gold, task, ignore_types=ignore_types)
            shared = len(match_codes(gold.codes, task.codes))
            pair_score[i, j] = (pair_weight + shared + (full_weight if full else 0), full)
    best = [[0] * (columns + 1) for _ in range(rows + 1)]
    for i in range(rows - 1, -1, -1):
        for j in range(columns - 1, -1, -1):
            value = max(best[i + 1][j], best[i][j + 1])
            if (i, j) in pair_score:
                value = max(value, pair_score[i, j][0] + best[i + 1][j + 1])
            best[i][j] = value
    pairs: list[tuple[int, int, bool]] = []
    i = j = 0
    while i < rows and j < columns:
        if (i, j) in pair_score and best[i][j] == pair_score[i, j][0] + best[i + 1][j + 1]:
            pairs.append((i, j, pair_score[i, j][1]))
            i, j = i + 1, j + 1
        elif best[i][j] == best[i + 1][j]:
            i += 1
        else:
            j += 1
    return pairs


def _reason(exclusion: object) -> str | None:
    if exclusion is None:
        return None
    return exclusion.value if isinstance(exclusion, Exclusion) else str(exclusion)


def step_matches(gold_step: GoldStep, step_analysis: StepAnalysis, *,
                 ignore_types: Iterable[object] = frozenset()) -> bool:
    """Task sequence equal, exclusion equal and dropped reasons equal as multisets."""
    predicted_tasks = step_analysis.tasks
    if len(predicted_tasks) != len(gold_step.tasks):
        return False
    if not all(task_matches(gold, task, ignore_types=ignore_types)
               for gold, task in zip(gold_step.tasks, predicted_tasks)):
        return False
    if gold_step.excluded != _reason(step_analysis.excluded):
        return False
    return Counter(gold_step.dropped) == Counter(_reason(reason) for reason in step_analysis.dropped)


def format_code(code: Code) -> str:
    """A predicted code in gold notation, e.g. ``F:@2|キャベツ`` or ``U:ボウル``."""
    word = code.word
    if code.ref is not None and _step_reference(word) is None:
        word = f"@{code.ref}|{word}"
    return f"{_type_name(code.type)}:{word}"


def format_task(task: Task) -> str:
    """A predicted task in gold notation: ``[add, U:ボウル, A:水]``."""
    return "[" + ", ".join([task.operation, *(format_code(code) for code in task.codes)]) + "]"


def display_width(text: str) -> int:
    """Terminal columns of a string (wide and full-width characters take two)."""
    return sum(2 if unicodedata.east_asian_width(character) in "WF" else 1 for character in text)


def _pad(text: str, width: int) -> str:
    return text + " " * max(0, width - display_width(text))


def explain_step_mismatch(gold_step: GoldStep, step_analysis: StepAnalysis) -> str:
    """A side-by-side of gold and predicted tasks of one step, aligned in order; ``!`` marks differences."""
    predicted_tasks = step_analysis.tasks
    rows: list[tuple[str, str, bool]] = []  # gold text, predicted text, same
    gold_index = predicted_index = 0
    for aligned_gold, aligned_predicted, full in [*align_tasks(gold_step.tasks, predicted_tasks),
                                                  (len(gold_step.tasks), len(predicted_tasks), False)]:
        # unpaired tasks before the next pair: side by side where both sides have some
        gold_only = [str(task) for task in gold_step.tasks[gold_index:aligned_gold]]
        predicted_only = [format_task(task) for task in predicted_tasks[predicted_index:aligned_predicted]]
        for index in range(max(len(gold_only), len(predicted_only))):
            rows.append((gold_only[index] if index < len(gold_only) else "-",
                         predicted_only[index] if index < len(predicted_only) else "-", False))
        if aligned_gold < len(gold_step.tasks):
            rows.append((str(gold_step.tasks[aligned_gold]), format_task(predicted_tasks[aligned_predicted]), full))
        gold_index, predicted_index = aligned_gold + 1, aligned_predicted + 1
    width = max([len("gold"), *(display_width(gold_text) for gold_text, _, _ in rows)]) + 2
    lines = [f"step {gold_step.n}:", f"    {_pad('gold', width)}predicted"]
    lines += [f"  {' ' if same else '!'} {_pad(gold_text, width)}{predicted_text}" for gold_text, predicted_text, same
              in rows]
    predicted_excluded = _reason(step_analysis.excluded)
    if gold_step.excluded != predicted_excluded:
        lines.append(f"  ! excluded: gold {gold_step.excluded or '-'}, predicted {predicted_excluded or '-'}")
    predicted_dropped = tuple(_reason(reason) for reason in step_analysis.dropped)
    if Counter(gold_step.dropped) != Counter(predicted_dropped):
        lines.append(f"  ! dropped: gold [{', '.join(gold_step.dropped)}], predicted [{', '.join(predicted_dropped)}]")
    return "\n".join(lines)
