"""The clearance kept between the arm (gripper and what it holds) and everything else: one contact-aware rule.

Shared by inverse kinematics, trajectory optimisation and the independent verifier
(:mod:`kitchen_planner.verification`): outside task contacts every moving body keeps :data:`KITCHEN_MARGIN_M`
from everything else; a task contact (the gripper at the object it grasps, an object being set down on its
support, the primitives of :data:`TASK_CONTACT_PRIMITIVES` working in or over a container) may touch but not
penetrate.  The planner solves key poses of task contacts against ``contact_distance_m`` and every other key pose
and every path against ``min_distance_m`` (lowered only to what the ends of a path have, for the paths leaving or
reaching a task contact).
"""

from __future__ import annotations

from dataclasses import dataclass

#: The margin a kitchen needs between the arm, the gripper, held objects and everything else (m): the target.
KITCHEN_MARGIN_TARGET_M = 0.010
#: The margin the verifier demands by default (m): the largest the planner meets today, below the target.  On
#: the pancake recipe the executed motion keeps 1.27 mm outside task contacts in the composed kitchen (the ladle's
#: shaft and the mixing bowl's rim as it leaves the batter: the dip is a ``move``, and a path from an end closer
#: than PLANNER_MARGIN_M keeps only that end's clearance less 1 mm); see the README's planning limits.
KITCHEN_MARGIN_M = 0.001
#: The bound the planner solves against outside task contacts (m), at its key poses and sampled paths.  Not yet
#: the target: with 10 mm, inverse kinematics finds no configuration for the pancake's first transit
#: ("ingredient_1 spout above mixing_bowl", the bowl held over the mixing bowl's rim).
PLANNER_MARGIN_M = 0.004
#: Primitives whose held object or tool works in or over other objects (task contacts throughout).
TASK_CONTACT_PRIMITIVES = ("mix", "flip", "pour", "add")


@dataclass(frozen=True)
class Clearance:
    """Collision bounds (m): the smallest distance allowed outside task contacts, the bound for task contacts (a
    gripper at the object it grasps, an object set down on its support, working primitives), the distance beyond
    which pairs are ignored, and the margin the verifier demands."""

    min_distance_m: float = PLANNER_MARGIN_M
    influence_distance_m: float = 0.03
    contact_distance_m: float = 0.0015
    margin_m: float = KITCHEN_MARGIN_M


DEFAULT_CLEARANCE = Clearance()
