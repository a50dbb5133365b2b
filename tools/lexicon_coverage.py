"""Check the motion code tables against a checklist of Japanese home-cooking vocabulary (vocab/sources/coverage_checklist.tsv).

    python3 tools/lexicon_coverage.py                    # summary per family, then every item not covered
    python3 tools/lexicon_coverage.py --family heating   # only one family
    python3 tools/lexicon_coverage.py --status OUT.tsv   # also write every item's status (id, item, status, found)
    python3 tools/lexicon_coverage.py --checklist vocab/sources/construction_checklist.tsv   # another checklist

Each checklist item has an example sentence written for the checklist (not taken from a corpus) and what the
analysis should make of it (the ``expected`` column):

    V:op           a task of operation ``op`` whose verb is written at ``form`` in the example
    TYPE[:word]    a code of TYPE (E U T A F C S) written at ``form``, whose canonical word is ``word`` (C: the heat id)
    ops:a,b        the example's tasks have exactly these operations, in order
    task:op,T:w,…  one of the example's tasks has operation ``op`` and exactly these codes (as ``TYPE:word``, any
                   order): for constructions, where what matters is which codes a task gets
    no:TYPE        the example gives a task, and no code of TYPE is written at ``form`` (a number that is no S code)
    excluded:why   the example is left out for this reason (spec section 2)
    none           the spec gives no operation or code for it (the ``basis`` column says why); the item is listed
                   apart and flagged only if the analysis makes a task from the verb at ``form``

The example is analysed as the only step of a recipe with no ingredient list, so no other sentence decides it.
An item is *covered* when the analysis gives what it expects; coverage is covered / items with an expectation.
"""

from __future__ import annotations

import argparse
import csv
import sys
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kitchen_planner.analysis.pipeline import analyze_text  # noqa: E402
from kitchen_planner.types import SentenceAnalysis  # noqa: E402
from kitchen_planner.vocab_tables import read_table  # noqa: E402

CHECKLIST = ROOT / "vocab/sources/coverage_checklist.tsv"
COLUMNS = ("id", "family", "item", "form", "expected", "example", "source", "basis")
CODE_TYPES = frozenset("EUTAFCS")


@dataclass(frozen=True)
class ChecklistItem:
    """One row of the checklist; ``line`` is its line in the file, for messages."""

    id: int
    family: str
    item: str
    form: str
    expected: str
    example: str
    source: str
    basis: str
    line: int


@dataclass(frozen=True)
class ItemResult:
    """What the analysis made of one item: ``status`` is covered, missing or no-operation (flagged: the spec gives
    none, yet a task came from the verb); ``found`` describes the analysis in a few words."""

    item: ChecklistItem
    status: str
    found: str


def read_checklist(path: Path = CHECKLIST) -> list[ChecklistItem]:
    """The checklist rows, checked: a malformed table raises VocabularyError E202 (file, line, column), a malformed
    row ValueError naming its line."""
    items = []
    for table_row in read_table(path, COLUMNS).rows:
        number, row = table_row.line, dict(zip(COLUMNS, table_row.cells))
        expected = row["expected"]
        kind = expected.split(":", 1)[0]
        if not (expected == "none" or kind in ("V", "ops", "excluded", "task") or kind in CODE_TYPES
                or kind == "no" and expected[3:] in CODE_TYPES):
            raise ValueError(f"{path}:{number}: expected {expected!r} is none, V:op, TYPE[:word], ops:…, task:…, "
                             "no:TYPE or excluded:…")
        if expected not in ("none",) and kind not in ("ops", "excluded", "task") and row["form"] not in row["example"]:
            raise ValueError(f"{path}:{number}: form {row['form']!r} is not written in the example")
        items.append(ChecklistItem(id=int(row["id"]), family=row["family"], item=row["item"], form=row["form"],
                                   expected=expected, example=row["example"], source=row["source"],
                                   basis=row["basis"], line=number))
    return items


def analyse_example(example: str) -> tuple[SentenceAnalysis, ...]:
    """The sentences of ``example`` analysed as the only step of a recipe with no ingredient list."""
    analysis = analyze_text(f"checklist\n\n[ingredients]\n\n[steps]\n1. {example}\n", source="<checklist>")
    return tuple(sentence for step in analysis.steps for sentence in step.sentences)


def _span(sentence: SentenceAnalysis, form: str) -> tuple[int, int] | None:
    """Where ``form`` is written in the analysed sentence (None when normalisation rewrote it)."""
    start = sentence.text.find(form)
    return None if start < 0 else (start, start + len(form))


def _overlaps(start: int, length: int, span: tuple[int, int] | None) -> bool:
    return span is None or (start < span[1] and start + max(length, 1) > span[0])


def _describe(sentences: tuple[SentenceAnalysis, ...]) -> str:
    parts = []
    for sentence in sentences:
        if sentence.excluded is not None:
            parts.append(f"excluded:{sentence.excluded.value}")
            continue
        for task in sentence.tasks:
            codes = " ".join(f"{c.type.value}:{c.word}" for c in task.codes)
            verb = f"<{task.verb.surface}>" if task.verb is not None else "<V'>"
            parts.append(f"[{task.operation}{verb} {codes}]".replace(" ]", "]"))
    return " ".join(parts) or "no task"


def check_item(item: ChecklistItem) -> ItemResult:
    """Analyse the item's example and compare it with what the item expects."""
    sentences = analyse_example(item.example)
    found = _describe(sentences)
    kind, _, value = item.expected.partition(":")
    kept = [s for s in sentences if s.excluded is None]
    if item.expected == "none":
        spurious = any(task.verb is not None and _overlaps(task.verb.start, len(task.verb.surface), _span(s, item.form))
                       and _span(s, item.form) is not None for s in kept for task in s.tasks)
        return ItemResult(item, "no-operation (flagged: a task came from it)" if spurious else "no-operation", found)
    if kind == "ops":
        operations = [task.operation for s in kept for task in s.tasks]
        return ItemResult(item, "covered" if operations == value.split(",") else "missing", found)
    if kind == "task":
        operation, *codes = value.split(",")
        wanted = sorted(codes)
        match = any(task.operation == operation and sorted(f"{c.type.value}:{c.word}" for c in task.codes) == wanted
                    for s in kept for task in s.tasks)
        return ItemResult(item, "covered" if match else "missing", found)
    if kind == "no":
        tasks = [(s, task) for s in kept for task in s.tasks]
        coded = any(code.type.value == value and _overlaps(code.start, len(code.surface), _span(s, item.form))
                    for s, task in tasks for code in task.codes)
        return ItemResult(item, "covered" if tasks and not coded else "missing", found)
    if kind == "excluded":
        reasons = {s.excluded.value if s.excluded else None for s in sentences}
        return ItemResult(item, "covered" if reasons == {value} else "missing", found)
    for sentence in kept:
        span = _span(sentence, item.form)
        for task in sentence.tasks:
            if kind == "V":
                if task.operation == value and task.verb is not None \
                        and _overlaps(task.verb.start, len(task.verb.surface), span):
                    return ItemResult(item, "covered", found)
                continue
            for code in task.codes:
                if code.type.value == kind and _overlaps(code.start, len(code.surface), span) \
                        and (not value or code.word == value):
                    return ItemResult(item, "covered", found)
    return ItemResult(item, "missing", found)


def coverage(results: list[ItemResult]) -> tuple[int, int]:
    """(covered, items with an expectation)."""
    counted = [r for r in results if not r.status.startswith("no-operation")]
    return sum(r.status == "covered" for r in counted), len(counted)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--checklist", type=Path, default=CHECKLIST)
    parser.add_argument("--family", help="only the items of this family")
    parser.add_argument("--status", type=Path, metavar="OUT", help="write every item's status to this TSV file")
    arguments = parser.parse_args()
    try:
        items = read_checklist(arguments.checklist)
    except ValueError as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    if arguments.family:
        items = [i for i in items if i.family == arguments.family]
    results = [check_item(item) for item in items]
    families = Counter(r.item.family for r in results)
    print(f"{'family':<12} {'covered':>7} {'items':>5} {'no-op':>5}")
    for family in families:
        chosen = [r for r in results if r.item.family == family]
        covered, total = coverage(chosen)
        print(f"{family:<12} {covered:>7} {total:>5} {len(chosen) - total:>5}")
    covered, total = coverage(results)
    print(f"{'all':<12} {covered:>7} {total:>5} {len(results) - total:>5}   coverage {covered / max(total, 1):.1%}")
    for result in results:
        if result.status != "covered":
            print(f"{result.status:<12} {result.item.id:>4} {result.item.family:<10} {result.item.item}  "
                  f"expected {result.item.expected}; found {result.found}  ({result.item.example})")
    if arguments.status:
        with arguments.status.open("w", encoding="utf-8", newline="") as handle:
            writer = csv.writer(handle, delimiter="\t", lineterminator="\n")
            writer.writerow(("id", "item", "expected", "status", "found"))
            for result in results:
                writer.writerow((result.item.id, result.item.item, result.item.expected, result.status, result.found))
    return 0


if __name__ == "__main__":
    sys.exit(main())
