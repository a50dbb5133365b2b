"""Draining food boiled in a pot (湯を切る, 水気を切る, ザルにあげる): the pot poured out into a colander in a bowl.

Spec section 3 gives ``drain`` no motion; the paper's primitives make one where the kitchen has what it needs
(vocab/planning/draining.tsv): the food cooks in a container of a model the table lists (the pot, carried by its
handle, standing on a heater: the row's ``where`` is ``heater``; the side-handled heatproof dish out of the microwave,
anywhere, when the task names the colander: ``any``, 「耐熱ボウルに入れて…電子レンジで2分加熱する。ザルにあげて」; 「重しを
して…水気を切る」 in it is pressed out, a person's), and the kitchen has a colander of the row's model standing in its stand, the bowl that catches the liquid
(``drain_bowl``, role ``discard``: no task puts food in it; both placed in the composed kitchen).  The robot switches
the heater under the pot off when it is on (a pot is not lifted off a burner left on), grabs the pot by its handle,
carries it upright over the colander, tilts it there (its spout over the colander's rim), rights it and puts it back.
The solid food is then in the colander (the food in use: the next task takes it from there, 「ザルで湯を切り、
フライパンに加える」), the liquids of vocab/planning/drained_liquids.tsv are gone (down with the water into the bowl:
not tracked food), and so is every other A-coded ingredient dissolved in them (塩 in the boiling water).

Otherwise the drain stays a person's (objects.py ``resolve_prerequisite``: raw food in its ingredient container is a
mise-en-place step, 「もやしを洗ってザルにあげる」; food cooking elsewhere a task during cooking, the tracked liquid poured
away), with the reason the robot does not do it.  Preconditions (preconditions.py ``_drain``): the pot holds solid
food, the colander is empty and uncovered.

The resolved task (:class:`DrainTask`) names the pot as its source, the colander as its target, the solid foods as
its foods and the bowl under the colander as ``discard`` (the procedure's SET line, the kitchen's piece).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from kitchen_planner.planning.objects import LiddedTask, planning_table
from kitchen_planner.types import CodeType, ResolvedTask

#: Operations that drain food boiled in cookware (spec section 3: drain).
DRAIN_OPERATIONS = frozenset({"drain"})
#: Role of the bowl a colander stands in (planning/layout.py MODEL_ROLES): the liquid goes there, no task's food.
STAND_ROLE = "discard"
#: A colander stands in its stand when their model frames are this close on the table (m; the composed kitchen
#: centres it there: kitchen._on_burner).
STANDS_IN_M = 0.02


@dataclass(frozen=True)
class DrainTask(LiddedTask):
    """A drain the robot does: ``sources`` is the pot, ``target`` the colander, ``foods`` the solid foods that stay in
    it, ``drained`` the (container, food) pairs poured away with the liquid, ``discard`` the bowl under the colander;
    ``lid_off`` the pot's lid, taken off first when it is covered."""

    drained: tuple[tuple[str, str], ...] = ()
    discard: str | None = None


def draining_row(container_model: str) -> dict[str, str] | None:
    """The draining.tsv row of a container model, None when the robot does not drain that model."""
    return next((row for row in _rows() if row["container"] == container_model), None)


def resolve_drain(resolver) -> ResolvedTask:
    """The drain task of ``resolver`` (objects._Resolver) as the pot poured out into the colander in its bowl, or the
    task left to a person (``resolver.resolve_prerequisite``) with the reason the robot does not do it."""
    db = resolver.db
    saved = list(resolver.filled)

    def persons(why: str) -> ResolvedTask:
        resolver.filled[:] = saved
        task = resolver.resolve_prerequisite(f"drain {why}")
        if task.target is not None and db.model_of(task.target) in {r["colander"] for r in _rows()}:
            task = replace(task, target=None)  # a colander a person drains into is not the container in use
        return task

    named, _ = resolver.cookware((CodeType.E, CodeType.U))
    pot = named if named is not None and draining_row(db.model_of(named.name)) is not None else None
    colander = named if named is not None and named is not pot else None
    if pot is None:
        pairs, reason = resolver.foods(media=False)
        holders = tuple(dict.fromkeys(s for _, s in pairs))
        if reason:
            return persons("finds no food the robot could pour out")
        if any(db.object(h).role == "ingredient_bowl" for h in holders):
            return persons(f"of food still in its ingredient container ({', '.join(holders)}) is a person's")
        if len(holders) > 1:
            return persons(f"of food in {', '.join(holders)}: more than one container to drain")
        if holders:
            pot = db.object(holders[0])
            shaken = _shaken_colander(resolver, pot)
            if shaken is not None:  # 「水気をよく切った」 food already in the colander: shaken dry (planning/shaking.py)
                return shaken
        else:
            name, reason = resolver.food_on_heater()
            if name is None:
                return persons(f"has nothing to drain: {reason}")
            pot = db.object(name)
    row = draining_row(db.model_of(pot.name))
    if row is None or (row["where"] == "heater" and db.heater_for(pot.name) is None):
        return persons(f"of food in {pot.name} ({db.model_of(pot.name) or 'no model'}): the robot drains only "
                       + ", ".join(r["container"] + (" standing on a heater" if r["where"] == "heater" else "")
                                   for r in _rows()) + " (vocab/planning/draining.tsv)")
    if row["where"] == "any" and (colander is None or db.model_of(colander.name) != row["colander"]):
        # 「重しをして…水気を切る」 in the dish: pressed out, not poured; a dish is poured only into the colander named
        return persons(f"of food in {pot.name} ({db.model_of(pot.name)}): the robot pours it out only into the "
                       f"colander the task names (ザルにあげる: vocab/planning/draining.tsv)")
    if colander is None or db.model_of(colander.name) != row["colander"]:
        colander = next((o for o in db.objects if db.model_of(o.name) == row["colander"]), None)
    stand = _stand_under(db, colander, row["stand"]) if colander is not None else None
    if colander is None or stand is None:
        return persons(f"needs a colander ({row['colander']}) standing in a bowl ({row['stand']}) and the kitchen "
                       "has none")
    solids = tuple(f for f in pot.contents if resolver.is_solid(f))
    if not solids:  # nothing the robot would leave in the colander: as a person's (the food may be elsewhere)
        return persons(f"finds no solid food in {pot.name} to pour out into {colander.name} "
                       f"(only {', '.join(pot.contents) or 'nothing'})")
    resolver.filled.append(f"poured from {pot.name} into {colander.name} (standing in {stand.name})")
    drained = tuple((pot.name, f) for f in pot.contents if f not in solids)
    heater = db.heater_for(pot.name)
    from kitchen_planner.planning.preconditions import HEAT_ON

    lid = db.lid_covering(pot.name)
    if lid is not None:
        resolver.filled.append(f"first takes {lid} off {pot.name}")
    heat = resolver.heat(heater.name) if heater is not None else None
    if heat is None and heater is not None and heater.heat in HEAT_ON:
        heat = "off"
        resolver.filled.append(f"{heater.name} off (the pot is lifted off it)")
    return DrainTask(resolver.step, resolver.index, resolver.task.operation, sources=(pot.name,), foods=solids,
                     target=colander.name, heater=heater.name if heater is not None else None, heat=heat, modifiers=resolver.modifiers(),
                     filled=tuple(resolver.filled), lid_off=((lid, pot.name),) if lid is not None else (),
                     drained=drained, discard=stand.name)


def _shaken_colander(resolver, holder) -> ResolvedTask | None:
    """The drain of food already in ``holder`` as the colander shaken dry over its bowl (planning/shaking.py), when
    ``holder`` is a colander of a draining.tsv row standing in that row's stand and the verb is one of shaking.tsv;
    else None."""
    from kitchen_planner.planning.shaking import resolve_shake, shakes_out

    db = resolver.db
    row = next((r for r in _rows() if r["colander"] == db.model_of(holder.name)), None)
    verb = resolver.task.verb.word if resolver.task.verb is not None else None
    if row is None or not shakes_out(verb):
        return None
    stand = _stand_under(db, holder, row["stand"])
    return resolve_shake(resolver, holder, stand) if stand is not None else None


def _stand_under(db, colander, stand_model: str):
    """The object of model ``stand_model`` the colander stands in (their model frames within STANDS_IN_M), or None."""
    x, y = colander.pose[:2]
    return next((o for o in db.objects if o.role == STAND_ROLE and db.model_of(o.name) == stand_model
                 and math.hypot(o.pose[0] - x, o.pose[1] - y) <= STANDS_IN_M), None)


def applied(database, resolved: DrainTask):
    """The object database after the drain ``resolved`` (objects.ObjectDatabase): the solid foods in the colander, the
    poured-away ones in no container, the colander the container in use."""
    pot = resolved.sources[0]
    if resolved.foods and pot != resolved.target:  # shaken in the colander (planning/shaking.py): the food stays
        database = database.move_contents((pot,), resolved.target, resolved.foods, resolved.operation)
    gone = {f for c, f in resolved.drained if c == pot}
    left = tuple(f for f in database.object(pot).contents if f not in gone)
    database = database._replace_object(pot, contents=left, last_operation=resolved.operation)
    database = replace(database, drained_out=None)
    if pot == resolved.target:  # shaken dry in the colander: the food waits there, the container in use stays
        return database
    return database.with_current(resolved.target, resolved.step)


def drain_motion(resolved: ResolvedTask, frames) -> list:
    """The pot grabbed by its handle, carried upright over the colander, tilted (its spout over the colander's rim)
    and righted, carried back and put down where it stood (motion_library primitives)."""
    from kitchen_planner.planning import motion_library as lib

    from kitchen_planner.planning.shaking import ShakeTask, shake_motion

    if isinstance(resolved, ShakeTask):  # food already in the colander, shaken dry over its bowl
        return shake_motion(resolved)
    pot, colander = resolved.sources[0], resolved.target
    primitives = []
    if resolved.heat is not None and resolved.heater is not None:
        primitives.append(lib.Primitive("change", change=f"{resolved.heater}={resolved.heat}"))
    primitives.extend(lib.poured_over(pot, colander, frames, "pour", bodies_ride=False))
    return primitives


def _rows():
    return planning_table("draining.tsv")
