"""Food already in a colander shaken dry over the bowl it stands in (水気を切る: spec section 3 drain, motion none).

「ザルにあげて冷まします。…水気をよく切ったブロッコリーを加えて」: after the pot was poured out into the colander
(planning/drain.py), a later drain of the food now in the colander is no pour: the cook lifts the colander out of
its bowl and shakes it.  The robot does the same with the paper's primitives: it grabs the colander at its rim,
lifts it straight up out of the bowl (upright: it holds food), moves it to and fro above the bowl
(:data:`SHAKE_COUNT` times, :data:`SHAKE_AMPLITUDE_M`; what drips falls into the bowl), and sets it back where it
stood.  ``vocab/planning/shaking.tsv`` names the drain verbs done so (水気を切る, 湯を切る); another verb on food in the
colander (絞る: squeezed by hand) stays a person's, with the reason (drain.py).

The state update: the food stays in the colander (the container in use), any liquid of drained_liquids.tsv still
tracked in it is gone.  The resolved task is a :class:`drain.DrainTask` whose source and target are the colander.
Drake-free.
"""

from __future__ import annotations

from dataclasses import dataclass

from kitchen_planner.planning.drain import DrainTask
from kitchen_planner.planning.objects import drained_liquid, planning_table
from kitchen_planner.types import ResolvedTask

TABLE = "shaking.tsv"
#: To-and-fro moves of the lifted colander above its bowl, and their amplitude (m).
SHAKE_COUNT = 4
SHAKE_AMPLITUDE_M = 0.02
#: The colander is lifted this high above where it stands before it is shaken (m): its 0.06 m deep body then clears
#: the bowl's rim (models/sdf colander.sdf, drain_bowl.sdf).
SHAKE_LIFT_M = 0.10


@dataclass(frozen=True)
class ShakeTask(DrainTask):
    """The colander (``sources`` and ``target``) shaken dry over the bowl it stands in (``discard``)."""


def shakes_out(verb: str | None) -> bool:
    """Whether the drain verb ``verb`` (a V headword) is done by shaking the colander dry (shaking.tsv)."""
    return verb is not None and any(row["verb"] == verb for row in planning_table(TABLE))


def resolve_shake(resolver, colander, stand) -> ResolvedTask:
    """The drain of ``resolver`` (objects._Resolver) as the colander ``colander`` holding the food shaken over the bowl
    ``stand`` it stands in: its foods stay, the tracked liquids among them (drained_liquids.tsv) go."""
    drained = tuple((colander.name, f) for f in colander.contents if drained_liquid(f))
    foods = tuple(f for f in colander.contents if not drained_liquid(f))
    resolver.filled.append(f"{colander.name} shaken dry over {stand.name} (the food stays in it)")
    return ShakeTask(resolver.step, resolver.index, resolver.task.operation, sources=(colander.name,), foods=foods,
                     target=colander.name, modifiers=resolver.modifiers(), filled=tuple(resolver.filled),
                     drained=drained, discard=stand.name)


def shake_motion(resolved: ShakeTask) -> list:
    """Grab the colander at its rim, lift it upright out of its bowl, shake it to and fro above the bowl, set it
    back where it stood (motion_library primitives, key poses relative to the colander's own grasp frame)."""
    from kitchen_planner.planning import motion_library as lib

    colander = resolved.target
    primitives = list(lib._pick(colander))
    primitives.append(lib.Primitive("lift", (
        lib.KeyPose(f"lift {colander} out of {resolved.discard}", colander, "grasp", offset_m=(0.0, 0.0, SHAKE_LIFT_M),
                    orientation="upright", fine=True),), held=colander, keep_upright=True))
    keys = []
    for k in range(SHAKE_COUNT):
        dx = SHAKE_AMPLITUDE_M if k % 2 == 0 else -SHAKE_AMPLITUDE_M
        keys.append(lib.KeyPose(f"shake {colander} over {resolved.discard} {k + 1}", colander, "grasp",
                                offset_m=(dx, 0.0, SHAKE_LIFT_M), orientation="upright", fine=True,
                                position_tolerance_m=0.005))
    keys.append(lib.KeyPose(f"{colander} still over {resolved.discard}", colander, "grasp",
                            offset_m=(0.0, 0.0, SHAKE_LIFT_M), orientation="upright", fine=True))
    primitives.append(lib.Primitive("drain", tuple(keys), held=colander, keep_upright=True))
    primitives.extend(lib._put_back(colander))
    return primitives
