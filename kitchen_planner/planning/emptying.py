"""How a held container is emptied over a target (vocab/planning/emptying.tsv): over its spout, or slid off.

A bowl, a pot or a pan (way ``spout``) is tilted POUR_TILT_RAD (motion_library) with its ``spout`` frame over the
target's rim.  A flat container with no spout (way ``slide``) is tilted :data:`SLIDE_TILT_RAD` with its ``rim`` frame
(the centre of its top) over the target, high enough that its low edge stays :data:`SLIDE_EDGE_ABOVE_RIM_M` above the
target's rim, and its contents slide off that edge into the target.  A container of way ``none``, or of a model in no
row, is not poured from: preconditions._moving refuses the task with the reason, never a pour over a spout it does
not have (「溶き卵を回し入れる」 from the 器 the eggs were beaten in: the model plate is ``none`` until it has a grasp
the verifier accepts, the table's row says why).  Drake-free.
"""

from __future__ import annotations

import math

#: The ways of emptying a container (the table's ``way`` column; ``none``: not poured from).
WAYS = ("spout", "slide", "none")
#: A flat container is tilted this far to slide its contents off (rad): steeper than food lies on it, not so steep
#: that its far side swings up over the hand.
SLIDE_TILT_RAD = math.radians(50.0)
#: The tilted plate's low edge stays this far above the target's rim (m).
SLIDE_EDGE_ABOVE_RIM_M = 0.03
#: A flat container's radius when its frames do not give one (m): the model plate's (tools/generate_models.py).
DEFAULT_FLAT_RADIUS_M = 0.09


def emptying_way(model: str | None) -> str | None:
    """``spout`` or ``slide`` for a container model the robot pours from, None for one it does not (way ``none``, or
    in no row of the table)."""
    from kitchen_planner.planning.objects import planning_table

    way = next((row["way"] for row in planning_table("emptying.tsv") if row["model"] == model), None)
    return None if way == "none" else way


def why_not_poured(model: str) -> str:
    """Why the robot does not pour from a container of ``model`` (its row's source, or that it has none)."""
    from kitchen_planner.planning.objects import planning_table

    row = next((row for row in planning_table("emptying.tsv") if row["model"] == model), None)
    if row is None:
        return "no way to empty it in vocab/planning/emptying.tsv"
    return "it has no spout and no grasp the verifier accepts for sliding its contents off (vocab/planning/emptying.tsv)"


def pouring_frame(way: str | None) -> str:
    """The frame of the held container brought over the target: its spout, or its rim's centre when it slides."""
    return "rim" if way == "slide" else "spout"


def slide_height_m(frames, container: str) -> float:
    """How high (m) a sliding container's rim centre is held over the target's rim: its radius (the rim centre to
    its grasp on the edge, the plate's when unknown) times sin(SLIDE_TILT_RAD), plus SLIDE_EDGE_ABOVE_RIM_M."""
    radius = frames.horizontal_distance(container, "rim", "grasp") if frames is not None else None
    radius = radius if radius is not None and radius > 0.01 else DEFAULT_FLAT_RADIUS_M
    return radius * math.sin(SLIDE_TILT_RAD) + SLIDE_EDGE_ABOVE_RIM_M
