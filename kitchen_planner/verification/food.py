"""The plan's food bodies as the verifier reads them: each track split into resting and carried intervals.

A :class:`~kitchen_planner.types.FoodTrack` (Plan.foods) gives a food body's poses at times and the surface it
rests on from each time on (``""`` while a held tool carries it).  :func:`food_intervals` reads it on its own
terms (nothing of the planner's food tracker or scenes): interval k runs from its surface entry's time to the next
one's; its samples are those strictly inside, plus, where several samples share a boundary time (the instant a
blade takes the body on or lets it go), the *last* sample at its start time (the new state) and the *first* at its
end time (the old state, as it ended); samples between those two at one instant are transitional and not used.

The verifier (:mod:`kitchen_planner.verification.verifier`) then places a resting body where its interval's first
sample puts it (and refuses one that moves while resting), and a carried one rigidly with the held object, at the
pose it had relative to it at the pick-up, comparing every carried sample with that.

Times s, poses 4 x 4 homogeneous (m).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform

from kitchen_planner.errors import ExportError

#: Two sample times closer than this (s) are one instant.
SAME_INSTANT_S = 1e-9


@dataclass(frozen=True)
class FoodInterval:
    """One stretch of a food body's track: from ``start_s`` to ``end_s`` (s; inf for the last) it rests on
    ``surface`` (a layout object) or, ``surface == ""``, is carried; ``samples`` index the track's poses."""

    start_s: float
    end_s: float
    surface: str
    samples: tuple[int, ...]

    @property
    def carried(self) -> bool:
        return self.surface == ""


@dataclass(frozen=True, eq=False)
class FoodBodyTrack:
    """A food body's track as read by the verifier: name, model, sample times and poses, intervals."""

    name: str
    model_url: str
    times: np.ndarray
    poses: np.ndarray
    intervals: tuple[FoodInterval, ...]

    @property
    def appears_s(self) -> float:
        return float(self.times[0])

    def pose(self, index: int) -> RigidTransform:
        return RigidTransform(self.poses[index])


def pose_deviation_m(a: RigidTransform, b: RigidTransform, radius_m: float) -> float:
    """A bound (m) on how far any point within ``radius_m`` of a body's origin lies apart at poses a and b: the
    origins' distance plus the rotation between them times the radius."""
    R = a.rotation().inverse() @ b.rotation()
    angle = float(R.ToAngleAxis().angle())
    return float(np.linalg.norm(a.translation() - b.translation())) + abs(angle) * radius_m


def food_intervals(track) -> FoodBodyTrack:
    """Read one FoodTrack; ExportError E730 naming the body when its arrays or surfaces are malformed."""
    name = track.name
    times = np.asarray(track.times, float)
    poses = np.asarray(track.poses, float)
    if times.ndim != 1 or len(times) == 0 or poses.shape != (len(times), 4, 4):
        raise ExportError(f"food body {name}: its track needs N times and N x 4 x 4 poses (got {times.shape}, "
                          f"{poses.shape})", code="E730")
    if not (np.all(np.isfinite(times)) and np.all(np.isfinite(poses))):
        raise ExportError(f"food body {name}: non-finite time or pose in its track", code="E730")
    if np.any(np.diff(times) < 0.0):
        raise ExportError(f"food body {name}: its track's times must not decrease", code="E730")
    for k, P in enumerate(poses):
        R = P[:3, :3]
        if np.max(np.abs(R.T @ R - np.eye(3))) > 1e-6 or abs(np.linalg.det(R) - 1.0) > 1e-6 or \
                np.max(np.abs(P[3] - [0.0, 0.0, 0.0, 1.0])) > 1e-9:
            raise ExportError(f"food body {name}: pose {k} (t={times[k]:.2f} s) is not a rigid transform",
                              code="E730")
    surfaces = tuple((float(t), str(s)) for t, s in track.surfaces)
    if not surfaces or abs(surfaces[0][0] - times[0]) > SAME_INSTANT_S or surfaces[0][1] == "":
        raise ExportError(f"food body {name}: its track must start resting on a surface at its first time",
                          code="E730")
    intervals = []
    for k, (start, surface) in enumerate(surfaces):
        end = surfaces[k + 1][0] if k + 1 < len(surfaces) else math.inf
        if end < start or end > times[-1] + SAME_INSTANT_S and k + 1 < len(surfaces):
            raise ExportError(f"food body {name}: surface entry {k + 1} at t={end:.2f} s is out of order or past "
                              "its last sample", code="E730")
        at_start = np.flatnonzero(np.abs(times - start) <= SAME_INSTANT_S)
        if len(at_start) == 0:
            raise ExportError(f"food body {name}: no sample at t={start:.2f} s, where it comes to "
                              f"{surface or 'be carried'}", code="E730")
        inside = np.flatnonzero((times > start + SAME_INSTANT_S) & (times < end - SAME_INSTANT_S))
        at_end = np.flatnonzero(np.abs(times - end) <= SAME_INSTANT_S) if math.isfinite(end) else np.array([], int)
        samples = [int(at_start[-1]), *map(int, inside)]
        if len(at_end) and int(at_end[0]) > samples[-1]:
            samples.append(int(at_end[0]))
        intervals.append(FoodInterval(start, end, surface, tuple(samples)))
    return FoodBodyTrack(name, track.model_url, times, poses, tuple(intervals))
