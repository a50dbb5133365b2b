"""The clearance the planner keeps between the arm (with what it holds) and everything else.

One setting, shared by inverse kinematics and trajectory optimisation, so the key poses and the paths
between them are solved against the same bound.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Clearance:
    """Collision bounds (m): the smallest distance allowed, and the distance beyond which pairs are ignored."""

    min_distance_m: float = 0.004
    influence_distance_m: float = 0.03


DEFAULT_CLEARANCE = Clearance()
