"""The exception hierarchy.  Every error carries a code and says where and what to do.

Codes by stage (documented in the README):

    E1xx  reading recipes          E2xx  the vocabulary (vocab/*.tsv)
    E3xx  analysis                 E4xx  gold files and evaluation
    E5xx  scenes, layouts, models  E6xx  planning
    E7xx  export                   E9xx  the command line / environment

Limits on input size (E109-E115, E409, E520) and the output set (E714-E716) are listed in the README's
bad-input table; an interrupted run (Ctrl-C) is E903 with exit code 130.

Messages are one line: :func:`printable` escapes control characters, line breaks and the undecodable
bytes of a file name, so a name such as ``b"\\xff\\n.txt"`` cannot split or corrupt the line.
"""

from __future__ import annotations

import os
import unicodedata


def printable(text: object) -> str:
    """``text`` as one printable line: control characters, line separators and lone surrogates escaped.

    Undecodable bytes of a POSIX file name (``surrogateescape``: U+DC80-U+DCFF) are written ``\\xNN``.
    """
    text = os.fspath(text) if isinstance(text, os.PathLike) else str(text)
    if text.isprintable():
        return text
    pieces = []
    for character in text:
        category = unicodedata.category(character)
        point = ord(character)
        if category == "Cs":
            pieces.append(f"\\x{point - 0xDC00:02x}" if 0xDC80 <= point <= 0xDCFF else f"\\u{point:04x}")
        elif category in ("Cc", "Zl", "Zp"):
            pieces.append(repr(character)[1:-1] if point < 0x80 else f"\\u{point:04x}")
        else:
            pieces.append(character)
    return "".join(pieces)


class KitchenPlannerError(Exception):
    """Base class: ``[E101] pancake.txt:7: step 3 is empty``."""

    code = "E000"

    def __init__(self, message: str, *, path: str | None = None, line: int | None = None,
                 code: str | None = None):
        self.message = message
        self.path = path
        self.line = line
        if code is not None:
            self.code = code
        super().__init__(str(self))

    def __str__(self) -> str:
        where = ""
        if self.path:
            shown = printable(self.path)
            where = f"{shown}:{self.line}: " if self.line else f"{shown}: "
        return f"[{self.code}] {where}{printable(self.message)}"


class RecipeError(KitchenPlannerError):
    """A recipe file could not be read (E1xx)."""

    code = "E100"


class VocabularyError(KitchenPlannerError):
    """The motion code database is malformed (E2xx)."""

    code = "E200"


class AnalysisError(KitchenPlannerError):
    """Analysis could not proceed (E3xx)."""

    code = "E300"


class GoldError(KitchenPlannerError):
    """A gold annotation file is malformed (E4xx)."""

    code = "E400"


class SceneError(KitchenPlannerError):
    """A layout, model or scene is invalid: bad file, colliding layout, unreachable object (E5xx)."""

    code = "E500"


class PlanningError(KitchenPlannerError):
    """A primitive could not be planned (E6xx); names the task, primitive and constraints."""

    code = "E600"


class ExportError(KitchenPlannerError):
    """A trajectory failed verification or could not be written (E7xx)."""

    code = "E700"


class InterruptedRun(KitchenPlannerError):
    """The user pressed Ctrl-C (E903): the command exits 130 and leaves no partial file."""

    code = "E903"
