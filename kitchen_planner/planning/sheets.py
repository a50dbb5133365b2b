"""Sheets that line a container (アルミ箔, クッキングシート: spec section 1, U when they line or cover).

A sheet has no body of its own: laid on a tray it is the tray's lining, a surface food is put on.
``vocab/planning/sheets.tsv`` names each sheet (its U headword) and the container model it lines when the recipe
names none (the baking tray); the sheet word is realised by that container (``objects.planned_model``), so 「サラダ
油をアルミ箔に引く」 and 「アルミ箔に生地をのせる」 resolve to the tray the sheet lines, and a bake of 「アルミ箔ごと」
puts the tray in the oven.

Laying the sheet (「天板にクッキングシートを敷く」, 「アルミ箔を広げる」: a transfer naming a sheet and no food) is no
motion of the library: the robot does not unroll or cut foil.  It needs no food, so a person does it before
starting (a prerequisite, :func:`resolve_laying`); the lined container is the one in use after it (objects.py
``apply``), so an add naming no container (「サラダ油を引く」) goes onto the sheet, not into the pot.  A sheet laid over
food (「アルミ箔をかぶせる」) is a cover with no model (:func:`covers_with_sheet`): a person's, as film is; a sheet word
alone does not bring its tray into the composed kitchen (kitchen.needed_pieces), only a task the robot does on it.
Drake-free.
"""

from __future__ import annotations

from dataclasses import dataclass

from kitchen_planner.planning.objects import PrerequisiteTask  # imported by objects.py's functions only, once loaded
from kitchen_planner.types import CodeType, ResolvedTask

TABLE = "sheets.tsv"


@dataclass(frozen=True)
class SheetLaid(PrerequisiteTask):
    """A sheet laid in ``lined`` before starting: the container in use after it."""

    lined: str = ""

#: Operations that lay a sheet when they name a sheet and no food (spec section 3: 敷く, 広げる are transfer).
LAYING_OPERATIONS = frozenset({"transfer"})


def sheet_row(word: str) -> dict[str, str] | None:
    """The sheets.tsv row of the U headword ``word``, None when it is no sheet."""
    return next((row for row in _rows() if row["word"] == word), None)


def is_laying(resolver) -> bool:
    """Whether the task of ``resolver`` lays a sheet: a transfer naming a sheet (U) and no food (A, F)."""
    task = resolver.task
    if task.operation not in LAYING_OPERATIONS or task.of_type(CodeType.A, CodeType.F):
        return False
    return any(_headword(resolver, code.word) is not None for code in task.of_type(CodeType.U))


def _headword(resolver, word: str) -> dict[str, str] | None:
    return sheet_of(resolver.db, word)


def sheet_of(database, word: str) -> dict[str, str] | None:
    """The sheets.tsv row of the U word ``word`` (a headword or a variant: アルミホイル), None when it is no sheet."""
    row = database._row("U", word)
    return sheet_row(row.word if row is not None else word)


def covers_with_sheet(resolver) -> bool:
    """Whether a cover task's cover is a sheet (「アルミ箔を被せる」): no lid, no model; the task is a person's."""
    return any(sheet_of(resolver.db, code.word) is not None for code in resolver.task.of_type(CodeType.U))


def resolve_laying(resolver) -> ResolvedTask:
    """The sheet laid in the container the task names (「天板に」), else in the one the sheet stands for: a person's
    task before starting (:class:`SheetLaid`), or refused when the kitchen has no such container."""
    db = resolver.db
    sheet = next(code.word for code in resolver.task.of_type(CodeType.U) if _headword(resolver, code.word))
    named = [code for code in resolver.task.of_type(CodeType.E, CodeType.U) if _headword(resolver, code.word) is None]
    if named:  # 「ダッチオーブンの底にアルミホイルを敷く」: the sheet lines that container, or none the kitchen has
        lined = db.find_word(named[0].type.value, named[0].word)
        if lined is None:
            row = db._row(named[0].type.value, named[0].word)
            return resolver.fail(f"{sheet} is laid in {named[0].word}, and the kitchen has none"
                                 + ("" if row is not None and row.model else " (no model)"))
    else:
        lined = db.find_word("U", sheet)
    if lined is None or lined.role not in ("cookware", "plate"):
        return resolver.fail(f"{sheet} lines {_headword(resolver, sheet)['lines']} and the kitchen has none")
    line = f"before starting: {sheet} laid in {lined.name} ({lined.vocab_word}), the sheet its lining"
    return SheetLaid(resolver.step, resolver.index, resolver.task.operation, target=lined.name,
                     modifiers=resolver.modifiers(), executable=False, reason=line, lined=lined.name)


def _rows():
    from kitchen_planner.planning.objects import planning_table

    return planning_table(TABLE)
