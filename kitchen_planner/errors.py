"""The exception hierarchy.  Every error carries a code and says where and what to do.

Codes by stage (documented in the README):

    E1xx  reading recipes          E2xx  the vocabulary (vocab/*.tsv)
    E3xx  analysis                 E4xx  gold files and evaluation
    E5xx  scenes, layouts, models  E6xx  planning
    E7xx  export                   E9xx  the command line / environment
"""

from __future__ import annotations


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
            where = f"{self.path}:{self.line}: " if self.line else f"{self.path}: "
        return f"[{self.code}] {where}{self.message}"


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
