"""What the controller will execute: points in order, where it stops or blends, and the grip events.

:class:`ExecutedPath` is the verifier's input.  The exporter builds it from the very text it is about to write
(job file or PacScript), and :func:`plan_polyline` builds it from a plan's stored samples.  Between two
consecutive points the controller moves joint-linearly (PTP ``move``); at a ``blend`` point it passes through
(PacScript ``@P``), cutting the corner inside the region described in :mod:`kitchen_planner.verification.verifier`.
Joint positions are model radians, times s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kitchen_planner.types import Plan


@dataclass(frozen=True)
class SegmentLabel:
    """Which primitive of the plan a point serves (for error messages and the per-primitive rules)."""

    step: int
    operation: str
    primitive: str


@dataclass(frozen=True, eq=False)
class PathPoint:
    """A commanded configuration (rad), the time (s) the plan reaches it, its primitive, and whether the
    controller blends through it (True) or stops exactly on it (False)."""

    q: np.ndarray
    time_s: float
    segment: int
    blend: bool = False


@dataclass(frozen=True)
class GripEvent:
    """The gripper closes or opens once the arm has reached point ``at_point``."""

    at_point: int
    action: str  # "close" / "open"
    segment: int
    time_s: float
    width_m: float | None = None  # the commanded finger opening, when the file carries one


@dataclass(frozen=True, eq=False)
class ExecutedPath:
    """The points, grip events and primitives; ``foods`` the plan's food bodies (Plan.foods: FoodTracks, on the
    path's times) that the verifier places itself (:mod:`kitchen_planner.verification.food`)."""

    points: tuple[PathPoint, ...]
    events: tuple[GripEvent, ...]
    segments: tuple[SegmentLabel, ...]
    foods: tuple = ()


def note_segment(error: Exception, segment: int) -> Exception:
    """``error`` (a refusal) marked as refusing primitive ``segment`` of the path (:func:`refused_segment`); a mark
    already there is kept (the innermost place that raised)."""
    if getattr(error, "segment", None) is None:
        error.segment = segment
    return error


def refused_segment(error: Exception) -> int | None:
    """The index of the primitive (plan segment) a verifier refusal names, None when it names none."""
    return getattr(error, "segment", None)


def segment_labels(plan: Plan) -> tuple[SegmentLabel, ...]:
    return tuple(SegmentLabel(s.step, s.operation, s.primitive) for s in plan.segments)


def plan_polyline(plan: Plan) -> ExecutedPath:
    """The plan's stored samples as exact-stop points joined by straight joint moves, with its grip events and
    food bodies."""
    points: list[PathPoint] = []
    events: list[GripEvent] = []
    for i, seg in enumerate(plan.segments):
        times = np.asarray(seg.times, float)
        positions = np.asarray(seg.positions, float)
        for t, q in zip(times, positions):
            if points and np.array_equal(points[-1].q, q):
                continue
            points.append(PathPoint(np.array(q, float), float(t), i))
        if seg.gripper in ("open", "close"):
            events.append(GripEvent(len(points) - 1, seg.gripper, i, float(times[0])))
    return ExecutedPath(tuple(points), tuple(events), segment_labels(plan), tuple(plan.foods))
