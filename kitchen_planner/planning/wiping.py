"""A container wiped with folded kitchen paper held by the gripper (拭き取る, 拭く: spec section 3 wipe, motion none).

「サラダ油を薄くひいてキッチンペーパーで余分な油を拭き取る」, 「フライパンの余分な脂を拭き取り」: the robot picks up the
folded paper (models/sdf/paper_towel.sdf: the recipe's キッチンペーパー, or default_tools.tsv ``wipe``; a cloth with no
model is replaced by it, as objects._Resolver.tool does for any tool), holds its pad level on the container's floor,
draws it from the centre outwards in :data:`STROKE_COUNT` strokes (motion_library._stroke_keys, as 広げる draws the
turner), lifts it out and lays it back where it lay (where a person takes the used paper away).  The oil stays tracked
in the container: a thin film is what the wipe leaves.

Preconditions (:func:`wipe_unmet`): cookware or a cooking surface (not an ingredient's container, not the plate),
uncovered, holding no food pieces and no water (only A codes that are not drained liquids: oil, fat; strokes through
food would push it about, and a bowl of water is poured out), a tool
made for wiping.  A wipe naming a food (「えびの水気を拭き取る」: patting food dry) or of a container holding food
pieces stays a person's (objects._Resolver.resolve_prerequisite), with the reason.  Drake-free.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from kitchen_planner.planning.preconditions import tool_can
from kitchen_planner.types import CodeType, ResolvedTask

if TYPE_CHECKING:  # pragma: no cover
    from kitchen_planner.planning.objects import ObjectDatabase

#: Operations the paper wipes a container with (spec section 3: wipe).
WIPE_OPERATIONS = frozenset({"wipe"})
#: Roles of what the robot wipes: cookware and a cooking surface (a plate is served on; an ingredient's container
#: holds its ingredient).
WIPED_ROLES = frozenset({"cookware", "heater"})
#: Strokes of the pad from the centre outwards, spaced round the floor.
STROKE_COUNT = 4
#: The pad's underside above the floor's centre frame during the strokes (m): the folded paper's 10 mm model pad
#: tilted WIPE_TILT_RAD keeps its lowest corner about 2 mm off the floor (the real wad is soft and presses flat).
WIPE_HEIGHT_M = 0.004
#: How far the pad may tilt from level while it wipes (rad).
WIPE_TILT_RAD = math.radians(3.0)
#: How far a stroke's key pose may be from where it is asked for (m): tighter than a mixing tool's, as the pad works
#: this close to the floor.
WIPE_TOLERANCE_M = 0.002


@dataclass(frozen=True)
class WipeTask(ResolvedTask):
    """A wipe the robot does: ``target`` is the container, ``tool`` the paper held flat on its floor."""

    wiped: bool = True


def named_food(resolver) -> bool:
    """Whether the wipe names a food (F; not an @N code naming a container, 「5のフライパン」): food patted dry."""
    refs = resolver.db.container_refs
    return any((resolver.step, resolver.index, code.start) not in refs for code in resolver.task.of_type(CodeType.F))


def resolve_wipe(resolver) -> ResolvedTask:
    """The wipe of ``resolver`` (objects._Resolver) as the paper drawn over the container's floor, or the task left
    to a person with the reason the robot does not do it."""
    db = resolver.db
    saved = list(resolver.filled)

    def persons(why: str) -> ResolvedTask:
        resolver.filled[:] = saved
        return resolver.resolve_prerequisite(f"wipe {why}")

    if named_food(resolver):
        return persons("of a food (patting it dry) is a person's: the robot wipes only a container")
    named, reason = resolver.cookware((CodeType.E, CodeType.U))
    if reason:
        return persons(f"finds no container the robot could wipe: {reason}")
    container = named.name if named is not None else db.current_container
    if container is None:
        return persons("names no container and none is in use")
    if named is None:
        resolver.filled.append(f"container = {container} (current container)")
    pieces = food_pieces(db, container)
    if db.object(container).role not in WIPED_ROLES or pieces:
        why = f"holding {', '.join(pieces)}" if pieces else f"({db.object(container).role})"
        return persons(f"of {container} {why}: the robot wipes only cookware holding no food pieces "
                       f"(planning/wiping.py)")
    tool, reason = resolver.tool() if resolver.task.of_type(CodeType.T) else (resolver.default_tool(), None)
    if reason:
        return resolver.fail(reason)
    if tool is not None and not resolver.task.of_type(CodeType.T):
        resolver.filled.append(f"tool = {tool.name}")
    return WipeTask(resolver.step, resolver.index, resolver.task.operation, foods=db.object(container).contents,
                    target=container, tool=tool.name if tool is not None else None,
                    heater=resolver._heater_name(container), modifiers=resolver.modifiers(),
                    filled=tuple(resolver.filled))


def food_pieces(database: "ObjectDatabase", container: str) -> tuple[str, ...]:
    """The foods in ``container`` paper does not wipe up: those not A-coded (pieces) and the liquids draining pours
    away (湯, 水: vocab/planning/drained_liquids.tsv; a bowl of water is poured out, not wiped), leaving oil and fat."""
    from kitchen_planner.planning.objects import drained_liquid

    return tuple(f for f in database.object(container).contents if not database.is_a_coded(f) or drained_liquid(f))


def wipe_unmet(database: "ObjectDatabase", task: ResolvedTask) -> str | None:
    """The first precondition of a wipe that does not hold, or None."""
    container = task.target
    if container is None:
        return "wipe needs a container and none is known"
    if database.object(container).role not in WIPED_ROLES:
        return f"{container} is not cookware the robot wipes"
    if database.lid_covering(container) is not None:
        return f"{container} is covered"
    pieces = food_pieces(database, container)
    if pieces:
        return f"{container} holds {', '.join(pieces)}: the paper wipes up only oil and fat"
    if task.tool is None:
        return "wipe needs kitchen paper and the kitchen has none"
    if not tool_can(database, task.tool, "wipe"):
        return f"{task.tool} is not made for wiping"
    return None


def wipe_motion(resolved: ResolvedTask, frames) -> list:
    """Pick the paper, bring its pad level over the container, lower it onto the floor, draw it out in strokes,
    lift it out, lay it back where it lay (motion_library primitives; the strokes a ``wipe`` primitive: the pad on
    the floor is a task contact, clearance.py)."""
    from kitchen_planner.planning import motion_library as lib

    tool, container = resolved.tool, resolved.target
    radius = lib.mix_circle_radius_m(frames, container, stirring=False)
    primitives = [*lib._pick(tool), lib._lift(tool, upright=False)]
    primitives.append(lib.Primitive("move", (
        lib.KeyPose(f"{tool} above {container}", container, "rim", offset_m=(0.0, 0.0, lib.TIP_ABOVE_RIM_M),
                    moving="tip", orientation="flat", angle_rad=WIPE_TILT_RAD),), held=tool))
    keys = [lib.KeyPose(f"{tool} onto the floor of {container}", container, "centre",
                        offset_m=(0.0, 0.0, WIPE_HEIGHT_M), moving="tip", orientation="flat",
                        angle_rad=WIPE_TILT_RAD, fine=True, position_tolerance_m=WIPE_TOLERANCE_M)]
    keys += lib._stroke_keys(container, "centre", radius, WIPE_HEIGHT_M, STROKE_COUNT, "flat", WIPE_TILT_RAD,
                             tolerance_m=WIPE_TOLERANCE_M)
    keys.append(lib.KeyPose(f"{tool} out of {container}", container, "rim", offset_m=(0.0, 0.0, lib.TIP_ABOVE_RIM_M),
                            moving="tip", orientation="flat", angle_rad=WIPE_TILT_RAD, fine=True))
    primitives.append(lib.Primitive("wipe", tuple(keys), held=tool))
    primitives.extend(lib._put_back(tool))
    return primitives
