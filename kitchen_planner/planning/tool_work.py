"""Operations without a spec motion that the robot does with a held tool in a container, as it mixes.

vocab/planning/tool_work.tsv names them and how the tool's tip works: ``circles`` (練る, こねる, 揉み込む: the mixing
motion's circles, more turns) or ``presses`` (つぶす: the tip lowered onto the food and raised again at points of the
mixing circle).  On food still raw in its ingredient container they stay a person's before starting (mise-en-place);
on food in cookware they are resolved as mixing tasks (objects.py: the container holding the food, the recipe's
tool when its model is made for the operation, else the default tool of default_tools.tsv, the turner) and
checked by the mixing preconditions (preconditions.py: food in a container a tool can work, a tool made for it);
the motion library builds their key poses (motion_library._mix_motion).  Drake-free.
"""

from __future__ import annotations

from dataclasses import dataclass

from kitchen_planner.planning.objects import planning_table


@dataclass(frozen=True)
class ToolWork:
    """How an operation works a container's contents: the tip's ``work`` (circles or presses, from the table; strokes
    for food moved within its container, planning/within.py) and its ``count`` (turns, presses or strokes)."""

    operation: str
    work: str
    count: int


def tool_work(operation: str) -> ToolWork | None:
    """The tool_work.tsv row of ``operation`` (checked on load: objects.TOOL_WORKS), or None."""
    for row in planning_table("tool_work.tsv"):
        if row["operation"] == operation:
            return ToolWork(operation, row["work"], int(row["count"]))
    return None
