"""Seasoning the food that is cooking with the seasonings the recipe names (「塩、こしょうで味を調える」).

Spec section 3 gives ``season`` no motion: 味を調える alone means tasting and adjusting, which a person does.
When the task names its seasonings (A codes: 塩, こしょう, しょうゆ…), the robot can do what the sentence says
with them: each is sprinkled from its container into the container of the food it seasons, the same motion as
``sprinkle`` (motion_library: picked, tilted over the target's rim, shaken to and fro, put back).

Preconditions (checked against the object database, preconditions.py ``_season``): every moved food is a
seasoning (an A-coded ingredient) held in a container of its own; the target is cookware or a plate that
already holds the food being seasoned (seasoning an empty pan is not seasoning).  Which food:

- the container the task names (E/U), else the container holding the food it names (F: 「スープに塩を加えて味を調える」),
  else the food in use now (the current container, as for 「アクを取る」);
- a named food still in its ingredient container, or no food in cookware at all, is seasoned as its preparation
  (下味: 「鶏肉に塩、こしょうで下味をつける」): a prerequisite a person does before cooking, as before;
- naming no seasoning, the task stays a person's (:data:`NAMES_NO_SEASONING`).

Drake-free; called by objects.py's resolver for the operations in ``objects.SEASONING_OPERATIONS``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from kitchen_planner.types import CodeType, ResolvedTask

if TYPE_CHECKING:  # pragma: no cover
    from kitchen_planner.planning.objects import _Resolver

#: Why a season task naming no seasoning is not the robot's (the start of its skip or prerequisite reason).
NAMES_NO_SEASONING = "season names no seasoning to put in (味を調える alone: a person tastes and adjusts)"
#: Why a season task on food not yet in cookware is its preparation (the start of its reason).
SEASONED_AS_PREPARATION = "season of food still in its ingredient container is part of its preparation"


def resolve_season(resolver: "_Resolver") -> ResolvedTask:
    """The season task of ``resolver`` as the seasonings it names sprinkled into the food's container, or a
    prerequisite or a person's task with the reason (module docstring)."""
    db = resolver.db
    if not resolver.task.of_type(CodeType.A):
        return resolver.resolve_prerequisite(NAMES_NO_SEASONING)
    named = resolver.named_parts()
    if isinstance(named, ResolvedTask):
        return named
    target, tool, pairs = named
    seasonings = [(f, s) for f, s in pairs if db.is_a_coded(f)]  # 塩, こしょう, しょうゆ: A codes
    if not seasonings:
        return resolver.resolve_prerequisite(NAMES_NO_SEASONING)
    seasoned = [(f, s) for f, s in pairs if not db.is_a_coded(f)]
    if target is None:
        holders = tuple(dict.fromkeys(s for _, s in seasoned))
        if any(db.object(s).role == "ingredient_bowl" for s in holders):
            return resolver.resolve_prerequisite(SEASONED_AS_PREPARATION)
        if len(holders) > 1:
            return resolver.fail(f"season names food in {', '.join(holders)}: more than one container to season")
        if holders:
            target = db.object(holders[0])
            resolver.filled.append(f"target = {target.name} (holds {', '.join(f for f, _ in seasoned)})")
        else:
            current = db.current_container
            if current is None or db.object(current).role == "ingredient_bowl" or not db.object(current).contents:
                return resolver.resolve_prerequisite(SEASONED_AS_PREPARATION)
            target = db.object(current)
            resolver.filled.append(f"target = {current} (the food in use: {', '.join(target.contents)})")
    moving = [(f, s) for f, s in seasonings if s != target.name]
    if not moving:
        return resolver.fail(f"{', '.join(f for f, _ in seasonings)}: already in {target.name}, none left in a "
                             "container to season with")
    if tool is not None:
        resolver.filled.append(f"tool {tool.name} not used: the seasonings are shaken from their containers")
    heater = resolver._heater_name(target.name)
    return ResolvedTask(resolver.step, resolver.index, resolver.task.operation,
                        sources=tuple(dict.fromkeys(s for _, s in moving)), foods=tuple(f for f, _ in moving),
                        target=target.name, heat=resolver.heat(heater), heater=heater,
                        duration_s=resolver.duration(), modifiers=resolver.modifiers(),
                        filled=tuple(resolver.filled))
