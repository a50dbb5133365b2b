"""How a held container is emptied over a target (vocab/planning/emptying.tsv): over its spout, or slid off.

A bowl, a pot or a pan is tilted POUR_TILT_RAD (motion_library) with its ``spout`` frame over the target's rim.  A
plate or a tray has no spout: it is tilted :data:`SLIDE_TILT_RAD` with its ``rim`` frame (the centre of its top)
over the target, high enough that its low edge stays :data:`SLIDE_EDGE_ABOVE_RIM_M` above the target's rim, and
its contents slide off that edge into the target (「溶き卵を回し入れる」 from the 器 the eggs were beaten in).  A
container model in no row of the table is not poured from (preconditions._moving refuses the task with the reason).
Drake-free.
"""

from __future__ import annotations

import math

#: The ways of emptying a container (the table's ``way`` column).
WAYS = ("spout", "slide")
#: A plate is tilted this far to slide its contents off (rad): steeper than food lies on it, not so steep that
#: its far side swings up over the hand.
SLIDE_TILT_RAD = math.radians(50.0)
#: The tilted plate's low edge stays this far above the target's rim (m).
SLIDE_EDGE_ABOVE_RIM_M = 0.03
#: A plate's radius when its frames do not give one (m): the model plate's (tools/generate_models.py).
DEFAULT_PLATE_RADIUS_M = 0.09


def emptying_way(model: str | None) -> str | None:
    """``spout`` or ``slide`` for a container model of the table, None for one the robot does not pour from."""
    from kitchen_planner.planning.objects import planning_table

    return next((row["way"] for row in planning_table("emptying.tsv") if row["model"] == model), None)


def pouring_frame(way: str | None) -> str:
    """The frame of the held container brought over the target: its spout, or its rim's centre when it slides."""
    return "rim" if way == "slide" else "spout"


def slide_height_m(frames, container: str) -> float:
    """How high (m) a sliding container's rim centre is held over the target's rim: its radius (the rim centre to
    its grasp on the edge, the plate's when unknown) times sin(SLIDE_TILT_RAD), plus SLIDE_EDGE_ABOVE_RIM_M."""
    radius = frames.horizontal_distance(container, "rim", "grasp") if frames is not None else None
    radius = radius if radius is not None and radius > 0.01 else DEFAULT_PLATE_RADIUS_M
    return radius * math.sin(SLIDE_TILT_RAD) + SLIDE_EDGE_ABOVE_RIM_M
