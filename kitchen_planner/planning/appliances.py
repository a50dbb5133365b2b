"""Appliances the robot loads (a microwave, an oven): the container goes in, the appliance heats, it comes out.

``vocab/planning/loaded_appliances.tsv`` names each appliance the robot loads (its E headword, its model, the
operations done in it, the containers that go in, the power when the recipe gives none).  A task in such an
appliance (「電子レンジ(600W)で3分加熱する」) resolves, when the kitchen has the appliance's model, to a
:class:`LoadedTask`: the container holding the food is carried in through the front opening and set on the
turntable, the appliance runs (a ``change`` to its power, a ``wait`` of the task's time, a ``change`` to off),
and the container is carried out and set down where it stood.  The tracked state is the container's: its
food stays in it, heated.

Assumptions, stated once: the door is opened and closed by a person or by the appliance itself (a powered
door); the model is the appliance with its door open and out of the arm's way, and the job's ``change``
commands mark when it is closed and run.  Only containers held from the side (a side handle: 耐熱容器, マグカップ,
プリンカップ) go in: a top grasp puts the wrist 0.17 m above the rim, which no cavity admits.

The oven (オーブン, オーブントースター) is loaded the same way, onto its rack, with the baking tray (天板, held by its
handle tab) or a side-handled dish.  Its row ``holds`` its setting: a preheat (「オーブンを200度に予熱する」: a verb of
the row's ``set_verbs``, naming no food) is a task of its own, the appliance set (a ``change`` to its temperature,
no wait: the robot goes on while it heats, as the recipe does), and a bake in it after that only waits (a
``change`` first when the bake names another temperature, none after: the oven stays at its setting for the next
bake).  The preheat is the robot's act, not a person's: the oven's setting is a job command (``change``), as the
hot plate's heat is; the dial is not turned by the hand.  The microwave's row does not hold: each load runs it
(``change`` to its power, ``wait``, ``change`` to off).  A sheet laid on the tray (アルミ箔, クッキングシート) is the
tray's lining (vocab/planning/models.tsv): food put on the sheet is on the tray, and goes in on it.

What must hold before a load (:func:`loading_unmet`, preconditions.py): the container holds food, is of a model
the row lets in (a top-grasped bowl is refused with the reason), stands on no heater.

Appliances in ``appliances.tsv`` that this table does not name (the fridge, the rice cooker), or a kitchen
without the model, stay a person's task (objects.py).  Drake-free.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from kitchen_planner.types import CodeType, ResolvedTask

#: The table (its columns in objects.PLANNING_TABLES; each row with an example and its source, validated on load: E225).
TABLE = "loaded_appliances.tsv"
#: A power (W) written among a task's modifiers (600W, 500Ｗ after normalisation).
POWER_PATTERN = re.compile(r"^(\d{3,4})\s*[WＷ]$")
#: A temperature (degrees Celsius) written among a task's modifiers (200度, 170℃, 180°C).
TEMPERATURE_PATTERN = re.compile(r"^(\d{2,3})\s*(?:度|℃|°C|°|ﾟC)$")
#: A container goes in this far above the turntable (m, its model frame over the turntable's top; its bottom then keeps the
#: 10 mm margin with the 3 mm tolerance of the key pose), is set down
#: from there; the carry through the opening keeps it at this height.
LOAD_HOVER_M = 0.025
#: The container waits in front of the opening with its wall this far (m) outside the opening's plane (the held
#: container keeps the 10 mm margin from the appliance while it is carried).
LOAD_FRONT_GAP_M = 0.02
#: The carry from the table ends this far (m) above the pose in front of the opening, in open space (an upright
#: carry straight to the opening's height ran out of RRT-Connect's budget on a loaded machine); the container then
#: goes down to it in a straight line.
LOAD_ABOVE_FRONT_M = 0.08
#: Used when the frames are not known (m from the turntable's centre, along the loading axis).
LOAD_FRONT_M = 0.22
#: Lift off the turntable before sliding out (m): the cavity leaves no room for the table's LIFT_M.
LOAD_LIFT_M = 0.025
#: The container is let go this far (m) above the turntable's top (its model frame; its collision shapes start 4 mm
#: above that).
LOAD_SET_DOWN_M = 0.003
#: A side grasp's approach below horizontal (rad): tools/generate_models.py SIDE_GRASP_DOWN, the angle of every
#: side-handled container's grasp frame and of an appliance's load_grasp frame.
LOAD_GRASP_DOWN_RAD = math.pi / 3


@dataclass(frozen=True)
class LoadedTask(ResolvedTask):
    """A task done in an appliance the robot loads: ``target`` (the container holding the food) goes into
    ``appliance``, which runs at ``heat`` (its power, e.g. ``600W``, or temperature, ``200C``) for ``duration_s``,
    then comes out.  ``set_before``: the appliance is at that setting already (preheated), so the job sets it not
    again; ``holds``: the appliance keeps its setting after the load (an oven), else it is switched off."""

    appliance: str = ""
    set_before: bool = False
    holds: bool = False


def loaded_row(word: str) -> dict[str, str] | None:
    """The row of the appliance with E headword ``word``, None when the robot does not load it."""
    return next((row for row in _rows() if row["word"] == word), None)


def _power(resolver, row: dict[str, str], appliance=None) -> str:
    """The setting the task names (a power, ``600W``, or a temperature, ``200C``), else the one an appliance that
    holds its setting is at (preheated), else the row's."""
    for word in resolver.modifiers():
        match = POWER_PATTERN.match(word.strip())
        if match:
            return f"{match.group(1)}W"
        match = TEMPERATURE_PATTERN.match(word.strip())
        if match:
            return f"{match.group(1)}C"
    if appliance is not None and row["holds"] == "yes" and appliance.heat not in (None, "off"):
        return appliance.heat
    return row["power"]


def _sets_alone(resolver, row: dict[str, str]) -> bool:
    """Whether the task sets the appliance with no food (「オーブンを200度に予熱する」): its verb is one of the row's
    ``set_verbs``, or its heat is ``preheat`` (C 予熱, spec section 3), and it names no food and no container."""
    verb = resolver.task.verb.word if resolver.task.verb is not None else None
    preheat = any(code.word == "preheat" for code in resolver.task.of_type(CodeType.C))
    return (verb in row["set_verbs"].split("|") or preheat) \
        and not resolver.task.of_type(CodeType.A, CodeType.F, CodeType.U)


def _container(resolver):
    """(container holding the task's food, None) or (None, reason); (None, None) when the food is still in its
    ingredient containers (raw: a person does it before starting, objects.py)."""
    db = resolver.db
    for code in resolver.task.of_type(CodeType.U):
        obj = db.find_word("U", code.word)
        if obj is not None and obj.contents:
            return obj, None
    if resolver.task.of_type(CodeType.A, CodeType.F):
        saved = list(resolver.filled)
        pairs, reason = resolver.foods(media=False, parts=False)
        resolver.filled[:] = saved
        if reason:
            return None, reason
        holders = list(dict.fromkeys(source for _, source in pairs))
        if all(db.object(s).role == "ingredient_bowl" for s in holders):
            return None, None
        cooking = [s for s in holders if db.object(s).role != "ingredient_bowl"]
        return db.object(cooking[0]), None
    current = db.current_container
    if current is not None and db.object(current).contents and db.object(current).role != "ingredient_bowl":
        resolver.filled.append(f"container = {current} (current container)")
        return db.object(current), None
    return None, "it names no food and no container holds the food being cooked"


def resolve_loading(resolver, word: str) -> ResolvedTask | None:
    """The task of ``resolver`` in the appliance with E headword ``word`` as a :class:`LoadedTask` (its
    preconditions are :func:`loading_unmet`'s), the appliance set alone (a preheat: a heat task on it), a refusal
    with the reason, or None when the robot does not load it here (no row, no model in the kitchen, an operation not
    done in it, food still raw in its ingredient containers: objects.py's person's task)."""
    row = loaded_row(word)
    if row is None or resolver.task.operation not in row["operations"].split("|"):
        return None
    appliance = next((o for o in resolver.db.objects if o.role == "appliance"
                      and resolver.db.model_of(o.name) == row["model"]), None)
    if appliance is None:
        return None
    power = _power(resolver, row, appliance)
    if _sets_alone(resolver, row):
        resolver.filled.append(f"{appliance.name} set to {power} (no food: a preheat)")
        return ResolvedTask(resolver.step, resolver.index, "heat", heater=appliance.name,
                            heat=power, duration_s=0.0, modifiers=resolver.modifiers(), filled=tuple(resolver.filled))
    container, reason = _container(resolver)
    if container is None:
        return resolver.fail(f"{resolver.task.operation} in {word}: {reason}") if reason else None
    holds = row["holds"] == "yes"
    set_before = holds and appliance.heat == power
    resolver.filled.append(f"{container.name} into {appliance.name} at {power}"
                           + (" (set before)" if set_before else ""))
    return LoadedTask(resolver.step, resolver.index, resolver.task.operation, foods=container.contents,
                      target=container.name, heater=appliance.name, heat=power, duration_s=resolver.duration(),
                      modifiers=resolver.modifiers(), filled=tuple(resolver.filled), appliance=appliance.name,
                      set_before=set_before, holds=holds)


def implied_appliance(resolver) -> str | None:
    """The E headword of the appliance a task naming none is done in, or None: 「アルミ箔を被せてさらに7〜8分焼く」
    after a bake in the oven bakes on in it.  The task's operation is one of the row's, the appliance is in the
    kitchen, holds its setting and is on (set by an earlier task), and the container the task works (the one it
    names, else the one in use) is of a model that goes in, stands on no heater, holds food and was last baked
    (its last operation one of the row's: what came out of the oven goes back in, not a dish that never was in)."""
    if resolver.task.of_type(CodeType.E):
        return None
    db = resolver.db
    for row in _rows():
        if row["holds"] != "yes" or resolver.task.operation not in row["operations"].split("|"):
            continue
        appliance = next((o for o in db.objects if o.role == "appliance" and db.model_of(o.name) == row["model"]),
                         None)
        if appliance is None or appliance.heat in (None, "off"):
            continue
        named = next((db.find_word("U", code.word) for code in resolver.task.of_type(CodeType.U)), None)
        container = named if named is not None else \
            (db.object(db.current_container) if db.current_container is not None else None)
        if container is not None and db.model_of(container.name) in row["containers"].split("|") \
                and db.heater_for(container.name) is None and container.contents \
                and container.last_operation in row["operations"].split("|"):
            resolver.filled.append(f"in {appliance.name} (on at {appliance.heat}: the task names no heater)")
            return row["word"]
    return None


def loading_unmet(database, task: LoadedTask) -> str | None:
    """The first precondition of a load that ``database`` does not meet, or None: the container holds food, is of a
    model the appliance lets in (side-handled: a top grasp's wrist would not pass the opening), stands on no heater."""
    container, appliance = task.target, task.appliance
    if container is None or not database.object(container).contents:
        return f"{task.operation} in {appliance}: {container or 'no container'} holds no food to load"
    rows = [row for row in _rows() if row["model"] == database.model_of(appliance)]
    admitted = [model for row in rows for model in row["containers"].split("|")]
    obj = database.object(container)
    if database.model_of(container) not in admitted:
        return (f"{container} ({obj.vocab_word}) cannot go into {appliance}: the gripper holds it from above, and "
                f"the wrist would not pass the opening; a side-handled container goes in ({', '.join(admitted)})")
    if database.heater_for(container) is not None:
        return f"{container} is on a heater: it does not go into {appliance}"
    return None


#: Waits when the recipe gives no time (s): a microwave task names its time almost always.
DEFAULT_RUN_S = 60.0


def loading_motion(resolved: LoadedTask, frames) -> list:
    """Pick the container by its side handle, carry it in through the opening onto the turntable (the rack), let go
    and back out; the appliance runs at its setting for the task's time (set first unless it is set already; off
    after unless it holds its setting); pick the container again, slide it out,
    set it down where it stood.

    Every pose in and at the appliance is the gripper's at the appliance's ``load_grasp`` frame (a side grasp's
    axes over the turntable), moved out along the loading axis and up: the container keeps its handle towards the
    opening and its axes through the slide.  The appliance's frame gives the direction; the container's own frames
    give where its grasp is (``grasp`` from ``centre`` along the table, from ``body`` up).  The full container is
    carried upright the whole way, at the planner's limit for held food, back to the table too (the library's
    put-back carries a container it has emptied: without the constraint the verifier refused it at 16.0 deg, E735)."""
    from kitchen_planner.planning.motion_library import APPROACH_M, KeyPose, Primitive, _lift, _pick, _put_back

    container, appliance = resolved.target, resolved.appliance
    reach = frames.horizontal_distance(container, "centre", "grasp") if frames is not None else None
    height = frames.vertical_distance(container, "body", "grasp") if frames is not None else None
    depth = frames.horizontal_distance(appliance, "centre", "opening") if frames is not None else None
    if reach is None or height is None:
        raise ValueError(f"{container} has no side grasp the appliance's frames can place")
    front = LOAD_FRONT_M if depth is None else depth + _extent_m(frames, container, reach) + LOAD_FRONT_GAP_M
    down = LOAD_GRASP_DOWN_RAD

    def at(label: str, out_m: float, up_m: float, fine: bool = True) -> KeyPose:
        # along the frame's z (into the cavity, ``down`` below horizontal) back by ``along``, then straight up so
        # that the tcp is (reach + out_m) out of the turntable's centre and (height + up_m) above its top
        along = (reach + out_m) / math.cos(down)
        return KeyPose(label, appliance, "load_grasp", offset_m=(0.0, 0.0, height + up_m - along * math.sin(down)),
                       approach_m=along, orientation="frame", fine=fine, position_tolerance_m=0.003)

    primitives = [*_pick(container), _lift(container, upright=True)]
    # in front of the opening, then in: each pose solved afresh and joined by a planned path (a straight joint
    # line from the pose in front rarely stays clear of the opening's edges)
    primitives.append(Primitive("move", (at(f"{container} above the front of {appliance}", front,
                                            LOAD_HOVER_M + LOAD_ABOVE_FRONT_M, False),), held=container,
                                keep_upright=True))
    primitives.append(Primitive("move", (at(f"{container} in front of {appliance}", front, LOAD_HOVER_M),),
                                held=container, keep_upright=True))
    primitives.append(Primitive("move", (at(f"{container} into {appliance}", 0.0, LOAD_HOVER_M, False),),
                                held=container, keep_upright=True))
    primitives.append(Primitive("place", (at(f"{container} on the turntable", 0.0, LOAD_SET_DOWN_M),), held=container))
    primitives.append(Primitive("release", grip="open", grasp_object=container))
    primitives.append(Primitive("leave", (KeyPose(f"leave {container}", container, "grasp", approach_m=APPROACH_M,
                                                  fine=True),)))
    if not resolved.set_before:  # a preheated oven is at its setting already
        primitives.append(Primitive("change", change=f"{appliance}={resolved.heat}"))
    wait = resolved.duration_s if resolved.duration_s is not None else DEFAULT_RUN_S
    primitives.append(Primitive("wait", wait_s=wait))
    if not resolved.holds:  # the microwave stops; the oven keeps its setting for the next bake
        primitives.append(Primitive("change", change=f"{appliance}=off"))
    primitives.extend(_pick(container))
    # off the turntable: relative to the appliance (a held object's own frames are where it stood on the table)
    primitives.append(Primitive("lift", (at(f"lift {container} off the turntable", 0.0, LOAD_SET_DOWN_M + LOAD_LIFT_M),),
                                held=container, keep_upright=True))
    primitives.append(Primitive("move", (at(f"{container} out of {appliance}", front, LOAD_SET_DOWN_M + LOAD_LIFT_M,
                                            False),), held=container, keep_upright=True))
    # up in open space before the carry back, as on the way in (the oven's tray, carried from in front of the
    # opening straight to the table, found no upright path: E602)
    primitives.append(Primitive("move", (at(f"{container} above the front of {appliance} again", front,
                                            LOAD_SET_DOWN_M + LOAD_LIFT_M + LOAD_ABOVE_FRONT_M, False),),
                                held=container, keep_upright=True))
    # back where it stood, full: carried upright (motion_library's put-back carries a container it has emptied)
    back = list(_put_back(container))
    back[0] = Primitive("move", back[0].key_poses, held=container, keep_upright=True)
    primitives.extend(back)
    return primitives


def _extent_m(frames, container: str, reach: float) -> float:
    """How far (m) the container reaches beyond its centre away from its handle: its rim radius where it has a spout
    opposite the handle (a dish, a mug), else (a tray, no spout) its centre-to-grasp distance, the grasp being on
    its edge."""
    from kitchen_planner.planning.motion_library import rim_radius_m

    if frames is not None and frames.has_frame(container, "spout"):
        return rim_radius_m(frames, container)
    return reach


def loading_reach_targets(layout, scene) -> list:
    """The TCP poses (scene.ReachTarget) inside and in front of each appliance the robot loads, for every container
    in ``layout`` that goes into it: the poses of :func:`loading_motion` at the appliance (the container set on the
    turntable, in front of the opening), for ``scene.validate_layout``'s reach and collision check with the container
    held, at the pair bounds of the primitive that reaches each pose (the tray waiting in front of the oven's opening
    met the pot on the burner beside it, and the bake was skipped during planning, E601).  An appliance placed where
    the arm reaches its outside but not into it, or where the held container meets a neighbour, is refused before
    planning, naming it."""
    import numpy as np
    from pydrake.math import RigidTransform

    from kitchen_planner.planning.planner import _FrameQuery
    from kitchen_planner.planning.scene import ReachTarget

    frames = _FrameQuery(scene)
    targets = []
    for appliance in (o for o in layout.objects if o.role == "appliance"):
        rows = [row for row in _rows() if row["model"] == appliance.model_name]
        if not rows or not frames.has_frame(appliance.name, "load_grasp"):
            continue
        models = {model for row in rows for model in row["containers"].split("|")}
        for container in (o for o in layout.objects if o.model_name in models):
            if not (frames.has_frame(container.name, "grasp") and frames.has_frame(container.name, "centre")):
                continue
            task = LoadedTask(0, 0, "microwave", target=container.name, heater=appliance.name, heat="on",
                              appliance=appliance.name)
            X_WF = scene.frame_pose(appliance.name, "load_grasp")
            seen = set()
            for primitive in loading_motion(task, frames):
                for key in primitive.key_poses:
                    if key.reference != appliance.name or key.label in seen:
                        continue
                    seen.add(key.label)
                    p = X_WF.translation() + np.asarray(key.offset_m) - key.approach_m * X_WF.rotation().matrix()[:, 2]
                    targets.append(ReachTarget(appliance.name, f"loading pose '{key.label}'",
                                               RigidTransform(X_WF.rotation(), p), True, held=container.name,
                                               primitive=primitive))
    return targets


def _rows():
    from kitchen_planner.planning.objects import planning_table

    return planning_table(TABLE)
