"""Verification of a finished plan before anything is exported: the independent verifier on the plan's samples.

:func:`verify_plan` reads only the :class:`~kitchen_planner.types.Plan` and the layout.  It runs
:mod:`kitchen_planner.verification` (its own Drake plant, its own interpolation and swept-motion bound, held
objects taken from where the gripper was when it closed, clearance margin, tilt of held containers and of held
tools whose contents spill, grasp widths) on the plan's stored samples joined by straight joint moves, and the
timing checks (velocity, acceleration, jerk) on each primitive's timed samples.  The exporters verify again what
they write (the sparse points the controller executes).  The first violation raises ExportError (E73x) naming
step, primitive and time, and carries the index of the plan segment it refuses (verification.path.refused_segment); E705 is
a malformed plan.

:func:`held_object_tracks` (for the viewer) follows held objects with the planner's own scene.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform

from kitchen_planner.errors import ExportError
from kitchen_planner.types import Plan, PlanSegment
from kitchen_planner.planning.layout import Layout
from kitchen_planner.planning.scene import build_scene

#: The TCP must be this close to an object's grasp frame for a closing gripper to take it (m).
GRASP_CAPTURE_M = 0.02


@dataclass(frozen=True)
class VerificationReport:
    """What was checked: configurations, the true minimum clearance over every one of them (m, task contacts
    included), the minimum outside task contacts (m), the margin demanded (m), timing peaks, the settings."""

    checked_configurations: int
    min_clearance_m: float
    segments: int
    margin_m: float = 0.0
    min_margin_clearance_m: float = 0.0
    closest: str = ""
    peak_velocity_fraction: float = 0.0
    peak_acceleration_fraction: float = 0.0
    peak_jerk: float = 0.0
    settings_text: str = ""
    binding: str = ""  # the closest pair outside task contacts, in a task contact, between the robot's own bodies
    bounded_configurations: int = 0  # path points not measured: within the swept bound of a measured configuration

    def describe(self) -> str:
        """One line for a report: the margin demanded, the true minima, what came closest."""
        from kitchen_planner.planning.clearance import KITCHEN_MARGIN_TARGET_M

        below = (f" (below the kitchen's {KITCHEN_MARGIN_TARGET_M * 1000:g} mm target, which the planner does not "
                 "meet yet)" if self.margin_m < KITCHEN_MARGIN_TARGET_M else "")
        bounded = (f" (and {self.bounded_configurations} path points within the swept bound of a measured one)"
                   if self.bounded_configurations else "")
        return (f"verified {self.checked_configurations} configurations{bounded} against a {self.margin_m * 1000:g} mm "
                f"margin{below}: minimum clearance {self.min_clearance_m * 1000:.2f} mm over everything checked, "
                f"{self.min_margin_clearance_m * 1000:.2f} mm between moving bodies and the kitchen outside task "
                f"contacts ({self.closest}); "
                f"peak velocity {self.peak_velocity_fraction * 100:.0f} %, acceleration "
                f"{self.peak_acceleration_fraction * 100:.0f} % of the limits"
                + (f"\nclosest pairs: {self.binding}" if self.binding else ""))


def _where(segment: PlanSegment, t: float) -> str:
    return f"step {segment.step}, {segment.operation}, primitive {segment.primitive}, t={t:.2f} s"


def _check_segment(segment: PlanSegment, previous: list, v) -> dict:
    """One primitive's samples well formed (E705: N x 6, finite, times increasing, joined to ``previous`` = [the
    previous primitive's last configuration rad, its last time s], updated here) and within the timing limits;
    the velocity, acceleration and jerk peaks found."""
    from kitchen_planner.verification import check_timed_samples
    from kitchen_planner.verification.path import SegmentLabel
    from kitchen_planner.verification.verifier import where

    times = np.asarray(segment.times, float)
    positions = np.asarray(segment.positions, float)
    previous_end, previous_time = previous
    if positions.ndim != 2 or positions.shape[1] != 6 or len(times) != len(positions) or len(times) == 0:
        raise ExportError(f"{_where(segment, float(times[0]) if len(times) else 0.0)}: positions must be N x 6 "
                          f"with one time each (got {positions.shape}, {len(times)} times)", code="E705")
    if not (np.all(np.isfinite(times)) and np.all(np.isfinite(positions))):
        raise ExportError(f"{_where(segment, float(times[0]))}: non-finite time or joint value", code="E705")
    if np.any(np.diff(times) <= 0.0) or times[0] < previous_time - 1e-9:
        bad = int(np.argmax(np.diff(times) <= 0.0)) if np.any(np.diff(times) <= 0.0) else 0
        raise ExportError(f"{_where(segment, float(times[bad]))}: times must increase", code="E705")
    if previous_end is not None:
        jump = float(np.max(np.abs(positions[0] - previous_end)))
        if jump > 1e-6:
            raise ExportError(f"{_where(segment, float(times[0]))}: the path jumps {math.degrees(jump):.2f} deg "
                              "from the end of the previous primitive", code="E705")
    label = SegmentLabel(segment.step, segment.operation, segment.primitive)
    found = check_timed_samples(times, positions, v.model.v_max, v.model.a_max, settings=v.settings,
                                label=lambda t: where(label, t))
    previous[:] = [positions[-1], float(times[-1])]
    return found


def verify_plan(plan: Plan, layout: Layout, *, settings=None, verifier=None) -> VerificationReport:
    """Check ``plan`` in ``layout`` independently of the planner; ExportError (E70x/E73x) at the first violation.

    ``settings``: :class:`~kitchen_planner.verification.VerifierSettings` (default: clearance.KITCHEN_MARGIN_M);
    ``verifier``: a :class:`~kitchen_planner.verification.Verifier` already built for ``layout``.
    """
    from kitchen_planner.verification import Verifier, VerifierSettings, plan_polyline
    from kitchen_planner.verification.path import note_segment

    v = verifier
    if v is None:
        try:  # the model with the plan's food bodies at once (not a model without them first, then another)
            v = Verifier(layout, settings or VerifierSettings(), foods=plan.foods)
        except (ExportError, AttributeError, TypeError):  # a food body it cannot hold: refused where the tracks are
            # read, as before
            v = Verifier(layout, settings or VerifierSettings())
    if tuple(plan.joint_names) != ("joint1", "joint2", "joint3", "joint4", "joint5", "joint6"):
        raise ExportError(f"plan joints {plan.joint_names} do not match the robot's joint1..joint6", code="E705")
    peaks = {"velocity": 0.0, "acceleration": 0.0, "jerk": 0.0}
    previous: list = [None, -math.inf]  # the previous primitive's last configuration (rad) and time (s)
    for index, segment in enumerate(plan.segments):
        try:
            found = _check_segment(segment, previous, v)
        except ExportError as error:
            raise note_segment(error, index)
        peaks = {k: max(peaks[k], found[k]) for k in peaks}
    report = v.verify_path(plan_polyline(plan), measure_blends=True)
    from kitchen_planner.export.program import remember_verifier

    remember_verifier(plan, v)  # the exporters verify what they write in the same model
    closest = report.closest_margin_pair
    binding = report.describe_pairs()
    return VerificationReport(
        checked_configurations=report.checked_configurations, min_clearance_m=float(report.min_clearance_m),
        segments=len(plan.segments), margin_m=v.settings.margin_m,
        min_margin_clearance_m=float(report.min_margin_clearance_m),
        closest=f"{closest.moving} and {closest.other} at {closest.where}" if closest else "nothing within "
                f"{v.settings.measure_within_m * 1000:.0f} mm",
        peak_velocity_fraction=peaks["velocity"], peak_acceleration_fraction=peaks["acceleration"],
        peak_jerk=peaks["jerk"], settings_text=v.settings.describe(), binding=binding,
        bounded_configurations=report.bounded_configurations)


class _Scenes:
    """The planner's scene with held objects, for the viewer's object tracks."""

    def __init__(self, layout: Layout):
        self.layout = layout
        self.base = build_scene(layout)
        self._X_TO = {}

    def graspable(self) -> list[str]:
        names = []
        plant = self.base.plant
        for obj in self.layout.objects:
            if obj.role in ("robot", "table", "heater"):
                continue
            if plant.HasFrameNamed("grasp", plant.GetModelInstanceByName(obj.name)):
                names.append(obj.name)
        return names

    def X_TO(self, name: str) -> RigidTransform:
        return self._X_TO[name]

    def grasp(self, name: str, q, X_WO: RigidTransform) -> None:
        """The object held from now on where the TCP is at the grasp q (as the planner and verifier hold it)."""
        self._X_TO[name] = self.base.tcp_pose(q).inverse() @ X_WO

    def held_at(self, q) -> str | None:
        p_WT = self.base.tcp_pose(q).translation()
        best, best_distance = None, GRASP_CAPTURE_M
        for name in self.graspable():
            distance = float(np.linalg.norm(self.base.frame_pose(name, "grasp").translation() - p_WT))
            if distance < best_distance:
                best, best_distance = name, distance
        return best


def held_object_tracks(plan: Plan, layout: Layout, *, period_s: float = 0.1) -> dict[str, list]:
    """Poses of every object the plan picks up, for the viewer: name -> [(time s, 4x4 X_WO)].

    Held objects follow the TCP (found from the grip events as in :func:`verify_plan`), sampled
    about every ``period_s``; before their first grasp and after each release they stay put.
    """
    scenes = _Scenes(layout)
    plant = scenes.base.plant
    tracks: dict[str, list] = {}
    held: str | None = None
    last_t = -math.inf

    def rest_pose(name: str) -> np.ndarray:
        body = plant.GetBodyByName("body", plant.GetModelInstanceByName(name))
        return body.EvalPoseInWorld(scenes.base.plant_context()).GetAsMatrix4()

    for segment in plan.segments:
        times = np.asarray(segment.times, float)
        positions = np.asarray(segment.positions, float)
        if segment.primitive == "grab" or segment.gripper == "close":
            held = scenes.held_at(positions[0])
            if held is not None and held not in tracks:
                tracks[held] = [(0.0, rest_pose(held))] if times[0] > 0.0 else []
            if held is not None:
                X_WO = RigidTransform(tracks[held][-1][1]) if tracks[held] else RigidTransform(rest_pose(held))
                scenes.grasp(held, positions[0], X_WO)
        elif segment.primitive == "release" or segment.gripper == "open":
            held = None
            continue
        if held is None:
            continue
        for k, (t, q) in enumerate(zip(times, positions)):
            if k not in (0, len(times) - 1) and t - last_t < period_s:
                continue
            if tracks[held] and t <= tracks[held][-1][0]:
                continue
            X_WO = scenes.base.tcp_pose(q) @ scenes.X_TO(held)
            tracks[held].append((float(t), X_WO.GetAsMatrix4()))
            last_t = t
    return tracks
