"""Skimming the scum off a simmering pot (アクを取る): a ladle dipped at the liquid's surface, emptied into a bowl.

Spec section 3 gives ``skim`` no motion; the paper's primitives make one where the kitchen has what it needs
(vocab/planning/skimming.tsv): the container is of a model the table lists (the pot, deep enough for the ladle's
cup to dip in), its tool (お玉) and a bowl for the scum (``discard_bowl``, placed in the composed kitchen, a role of
its own so that no other task puts food in it).  Preconditions (preconditions.py ``_skim``): the container stands on
a heater that is on, holds food with the liquid it cooks in (an A-coded ingredient: water, stock, seasonings), is
not covered, and the tool is one that scoops.  The skimmed scum is not tracked food: the container's contents stay.

The resolved task (:class:`SkimTask`) names the container as its target (the food there stays the one in use), the
ladle as its tool and the bowl as ``discard``.  Drake-free.
"""

from __future__ import annotations

from dataclasses import dataclass

from kitchen_planner.types import CodeType, ResolvedTask

#: Operations that skim a container's surface (spec section 3: skim).
SKIM_OPERATIONS = frozenset({"skim"})
#: Role of the bowl skimmed scum is emptied into (planning/layout.py MODEL_ROLES).
DISCARD_ROLE = "discard"


@dataclass(frozen=True)
class SkimTask(ResolvedTask):
    """A skim: ``target`` is the container skimmed, ``tool`` the ladle, ``discard`` the bowl the scum goes into."""

    discard: str | None = None


def task_uses(task: ResolvedTask) -> tuple[str, ...]:
    """Objects a resolved task uses beyond its target, tool, heater and sources (a skim's discard bowl)."""
    discard = getattr(task, "discard", None)
    return (discard,) if discard else ()


def skimming_row(container_model: str) -> dict[str, str] | None:
    """The skimming.tsv row of a container model, None when the robot does not skim that model."""
    return next((row for row in _rows() if row["container"] == container_model), None)


def resolve_skim(resolver) -> ResolvedTask:
    """The skim task of ``resolver`` (objects._Resolver) with its container, ladle and discard bowl, or the task left
    to a person with the reason (a container the robot does not skim, no ladle, no discard bowl)."""
    db = resolver.db
    target, reason = resolver.cookware((CodeType.E, CodeType.U))
    if reason:
        return resolver.fail(reason)
    if target is None:
        name, reason = resolver.food_on_heater()
        if name is None:
            return resolver.resolve_prerequisite(f"skim has nothing to skim: {reason}")
        target = db.object(name)
        resolver.filled.append(f"container = {name} (the food cooking)")
    row = skimming_row(db.model_of(target.name))
    if row is None:
        return resolver.resolve_prerequisite(
            f"skim in {target.name} ({db.model_of(target.name)}): the robot skims only "
            f"{', '.join(r['container'] for r in _rows())} (vocab/planning/skimming.tsv)")
    tool, reason = resolver.tool() if resolver.task.of_type(CodeType.T) else (db.find_word("T", row["tool"]), None)
    if reason:
        return resolver.fail(reason)
    if tool is None:
        return resolver.fail(f"skim needs {row['tool']} and the kitchen has none")
    discard = next((o for o in db.objects if o.role == DISCARD_ROLE and db.model_of(o.name) == row["discard"]), None)
    if discard is None:
        return resolver.fail(f"skim needs a bowl for the scum ({row['discard']}) and the kitchen has none")
    resolver.filled.append(f"scum into {discard.name}")
    heater = resolver._heater_name(target.name)
    return SkimTask(resolver.step, resolver.index, resolver.task.operation, foods=target.contents,
                    target=target.name, tool=tool.name, heat=resolver.heat(heater), heater=heater,
                    modifiers=resolver.modifiers(), filled=tuple(resolver.filled), discard=discard.name)


def _rows():
    from kitchen_planner.planning.objects import planning_table

    return planning_table("skimming.tsv")
