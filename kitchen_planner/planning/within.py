"""Food moved within the container it is in (広げる, 寄せる: vocab/planning/transfer_senses.tsv ``within``).

For the verbs of vocab/planning/strokes.tsv (not 重ねる, food stacked on food: refused) no food changes container:
the robot works it where it is with a held tool (the recipe's, else the transfer's default tool, the turner:
default_tools.tsv), its tip drawn across the container's floor from the centre outwards in :data:`STROKE_COUNT`
strokes and lifted back between them (motion_library._mix_motion, work ``strokes``): the
food is spread over the surface, or pushed away from the centre.  Preconditions (:func:`within_unmet`): the
container holds food, a tool can work in it (not the flat plate), the tool is made for moving food (a transfer
tool), and what it holds is not a food body (a batter poured onto a flat surface, vocab/planning/food_bodies.tsv:
no motion reshapes a body) nor covered by a lid.  Otherwise the task is refused with the reason.  Drake-free.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from kitchen_planner.planning.preconditions import MIXING_ROLES, tool_can
from kitchen_planner.types import CodeType, ResolvedTask

if TYPE_CHECKING:  # pragma: no cover
    from kitchen_planner.planning.objects import ObjectDatabase

#: Strokes of the tool's tip from the container's centre outwards, spaced round it.
STROKE_COUNT = 4


@dataclass(frozen=True)
class WithinTask(ResolvedTask):
    """A transfer whose food stays in ``target`` (no ``sources``): ``tool`` is drawn across it in strokes."""

    moved_within: bool = True


def body_reason(database: "ObjectDatabase", container: str) -> str | None:
    """Why the food in ``container`` is a body the tool cannot work (a batter poured onto a flat surface becomes
    one: food_bodies.tsv), or None."""
    from kitchen_planner.planning.motion_library import food_model_for

    body = food_model_for("pour", database.model_of(container), database.object(container).contents)
    if body is None:
        return None
    return f"the batter in {container} is a food body ({body}: vocab/planning/food_bodies.tsv) no motion reshapes"


def within_unmet(database: "ObjectDatabase", task: ResolvedTask) -> str | None:
    """The first precondition of a move within ``task.target`` that does not hold, or None."""
    container = task.target
    if container is None or not database.object(container).contents:
        return f"{task.operation} within a container needs one holding food"
    if database.object(container).role not in MIXING_ROLES:
        return f"{container} is flat: no tool works food within it"
    if database.lid_covering(container) is not None:
        return f"{container} is covered"
    if task.tool is None or not tool_can(database, task.tool, "transfer"):
        return f"no tool made for moving food works within {container}"
    return body_reason(database, container)


def resolve_within(resolver, source: str, pairs) -> ResolvedTask:
    """「野菜を端に寄せる」, 「具を広げる」: the food in ``source`` worked where it is with the tool, or refused with the
    reason (the foods of ``pairs`` named)."""
    from kitchen_planner.planning.objects import planning_table

    foods = tuple(dict.fromkeys(f for f, _ in pairs))
    verb = resolver.task.verb.word if resolver.task.verb is not None else None
    refused = f"{verb or resolver.task.operation} moves {', '.join(foods)} within {source}, where it already is"
    if verb not in {row["verb"] for row in planning_table("strokes.tsv")}:  # 重ねる: food stacked on food
        return resolver.fail(f"{refused}: no motion of the library moves food inside a container that way "
                             f"(vocab/planning/strokes.tsv)")
    tool, reason = resolver.tool() if resolver.task.of_type(CodeType.T) else (None, None)
    if reason:
        return resolver.fail(f"{refused}: {reason}")
    if tool is None:
        tool = resolver.default_tool(on_heater=resolver.db.heater_for(source) is not None)
        if tool is not None:
            resolver.filled.append(f"tool = {tool.name}")
    resolved = WithinTask(resolver.step, resolver.index, resolver.task.operation, sources=(), foods=foods,
                          target=source, tool=tool.name if tool is not None else None,
                          heater=resolver._heater_name(source), modifiers=resolver.modifiers(),
                          filled=tuple(resolver.filled))
    reason = within_unmet(resolver.db, resolved)
    return resolver.fail(f"{refused}: {reason}") if reason else resolved

