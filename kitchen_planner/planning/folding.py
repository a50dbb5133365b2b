"""Food rolled over onto itself where it cooks (巻く of a wrap task: vocab/planning/folds.tsv), done with the flip.

Spec section 3 gives wrap no motion.  Rolling a half-set omelette in the pan (卵焼き: 奥から手前に巻く) is turning it
over onto itself: the robot does it with the flip motion (motion_library._flip_motion: the tool goes under the food,
lifts it and turns over), checked as a flip (:func:`fold_unmet`: food on a switched-on heater, a tool made for turning
food over).  A wrap naming a sheet (ラップで巻く), or of food not on a heater, or with another verb (包む, 挟む),
stays a person's task, with the reason.  Drake-free.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from kitchen_planner.planning.preconditions import flip_unmet, tool_can
from kitchen_planner.types import CodeType, ResolvedTask

if TYPE_CHECKING:  # pragma: no cover
    from kitchen_planner.planning.objects import ObjectDatabase


@dataclass(frozen=True)
class FoldTask(ResolvedTask):
    """A wrap the robot does as a flip of the food in ``target`` with ``tool``."""

    folded: bool = True


def fold_verbs() -> frozenset[str]:
    """The verbs of folds.tsv."""
    from kitchen_planner.planning.objects import planning_table

    return frozenset(row["verb"] for row in planning_table("folds.tsv"))


def is_fold(resolver) -> bool:
    """Whether ``resolver``'s task rolls food over where it cooks: a wrap with a folds.tsv verb, naming no sheet or
    container (U), while food cooks on a heater."""
    verb = resolver.task.verb.word if resolver.task.verb is not None else None
    if resolver.op != "wrap" or verb not in fold_verbs() or resolver.task.of_type(CodeType.U):
        return False
    container, reason = resolver.food_on_heater()
    return reason is None and resolver.db.heater_for(container) is not None


def resolve_fold(resolver) -> ResolvedTask:
    """The food on the heater rolled over with the tool (the recipe's when it can turn food over, else the
    default: default_tools.tsv wrap on a heater, the turner)."""
    container, _ = resolver.food_on_heater()
    resolver.filled.append(f"food = contents of {container} (on the heater; rolled over with the flip motion)")
    tool, reason = resolver.tool() if resolver.task.of_type(CodeType.T) else (None, None)
    if reason:
        return resolver.fail(reason)
    if tool is None or not tool_can(resolver.db, tool.name, "flip"):
        tool = resolver.default_tool(on_heater=True)  # none in the kitchen: the preconditions say so
        if tool is not None:
            resolver.filled.append(f"tool = {tool.name}")
    return FoldTask(resolver.step, resolver.index, resolver.task.operation,
                    foods=resolver.db.object(container).contents, target=container,
                    tool=tool.name if tool is not None else None, heater=resolver._heater_name(container),
                    modifiers=resolver.modifiers(), filled=tuple(resolver.filled))


def fold_unmet(database: "ObjectDatabase", task: ResolvedTask) -> str | None:
    """A fold's preconditions: those of the flip it is done with."""
    return flip_unmet(database, task, "flip")
