"""A plan checked and turned into the controller's command sequence, shared by the job file and PacScript.

:func:`validate_plan` refuses a malformed plan (E711); :func:`plan_joint_path` gives the dense joint path
the exporters write, in controller degrees, with grip, wait and change events in order.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from typing import Any

import numpy as np

from kitchen_planner.errors import ExportError
from kitchen_planner.types import Plan, PlanSegment, SkippedTask
from kitchen_planner.export.joint_map import CONTROLLER_AXES, JointMap, _joint_map
from kitchen_planner.verification.path import note_segment


VERIFIER_STEP_DEG = 1.0  # the verifier's largest joint motion between checked configurations, deg
DEFAULT_SPEED_PERCENT = 30  # Fig. 9
JOB_ANGLE_DECIMALS = 3
GRIP_CLOSED_VALUE = 1.0
GRIP_OPEN_VALUE = 0.0

_ROUNDING_DEG = 0.5 * 10.0 ** -JOB_ANGLE_DECIMALS  # largest change rounding makes to one written angle
_TOKEN = re.compile(r"^[^\s,\"'=]+$")  # a held code: no whitespace, commas, quotes
_CHANGE = re.compile(r"^[^\s,\"'=]+=[^\s,\"'=]+$")  # instrument=value


# --------------------------------------------------------------------------
# Plan validation


def validate_plan(plan: Plan, *, source: str = "plan", max_jump_deg: float = VERIFIER_STEP_DEG) -> None:
    """Refuse an empty or malformed plan with ExportError E711 naming the segment.

    Checks: at least one segment; six joint names; per segment 1-D finite times, strictly increasing, and
    finite positions of shape (len(times), 6); times never decreasing from one segment to the next; no jump of
    more than ``max_jump_deg`` (deg, any joint) between one segment's last sample and the next one's first;
    events well formed (gripper open/close, wait_s >= 0, change ``instrument=value``, codes without commas).
    """

    def fail(message: str) -> ExportError:
        return ExportError(message, path=source, code="E711")

    if not isinstance(plan, Plan):
        raise fail(f"expected a Plan, got {type(plan).__name__}")
    names = tuple(plan.joint_names)
    if len(names) != 6 or not all(isinstance(n, str) and n for n in names) or len(set(names)) != 6:
        raise fail(f"joint_names must be six distinct names, got {names!r}")
    if not plan.segments:
        raise fail("the plan has no segments: nothing to export")
    previous_time = -math.inf
    previous_end: np.ndarray | None = None
    for i, seg in enumerate(plan.segments):
        where = f"segment {i}"
        if isinstance(seg, PlanSegment):
            where = f"segment {i} (step {seg.step}, task {seg.task}, {seg.operation}/{seg.primitive})"
        else:
            raise fail(f"{where}: expected a PlanSegment, got {type(seg).__name__}")
        for name in ("step", "task"):
            value = getattr(seg, name)
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
                raise fail(f"{where}: {name} must be an integer, got {value!r}")
        for name in ("operation", "primitive"):
            value = getattr(seg, name)
            if not isinstance(value, str) or not value or "\n" in value:
                raise fail(f"{where}: {name} must be a one-line string, got {value!r}")
        try:
            times = np.asarray(seg.times, dtype=float)
            positions = np.asarray(seg.positions, dtype=float)
        except (TypeError, ValueError):
            raise fail(f"{where}: times and positions must be numeric arrays") from None
        if times.ndim != 1 or times.size == 0:
            raise fail(f"{where}: times must be a non-empty 1-D array, got shape {times.shape}")
        if positions.shape != (times.size, 6):
            raise fail(f"{where}: positions must have shape ({times.size}, 6), got {positions.shape}")
        if not np.all(np.isfinite(times)):
            raise fail(f"{where}: times contain NaN or infinity")
        bad = np.nonzero(~np.all(np.isfinite(positions), axis=1))[0]
        if bad.size:
            raise fail(f"{where}: positions contain NaN or infinity at sample {int(bad[0])} (t = {times[bad[0]]:.3f} s)")
        steps = np.diff(times)
        if np.any(steps <= 0):
            k = int(np.nonzero(steps <= 0)[0][0])
            raise fail(f"{where}: times must increase, but sample {k + 1} (t = {times[k + 1]:.6f} s) "
                       f"does not follow sample {k} (t = {times[k]:.6f} s)")
        if times[0] < previous_time:
            raise fail(f"{where}: starts at t = {times[0]:.6f} s, before the previous segment ends "
                       f"(t = {previous_time:.6f} s)")
        if previous_end is not None:
            jump = float(np.max(np.abs(np.degrees(positions[0] - previous_end))))
            if jump > max_jump_deg + 1e-9:
                raise fail(f"{where}: the path jumps {jump:.3f} deg from the previous segment's end "
                           f"(more than {max_jump_deg:g} deg, so it was not checked)")
        if seg.gripper not in (None, "open", "close"):
            raise fail(f"{where}: gripper must be 'open', 'close' or None, got {seg.gripper!r}")
        if seg.held_code is not None and (not isinstance(seg.held_code, str) or not _TOKEN.match(seg.held_code)):
            raise fail(f"{where}: held_code must be a code like 'F0' (no spaces, commas, quotes), got {seg.held_code!r}")
        wait = seg.wait_s
        if isinstance(wait, bool) or not isinstance(wait, (int, float, np.floating, np.integer)) \
                or not math.isfinite(wait) or wait < 0:
            raise fail(f"{where}: wait_s must be a finite number of seconds >= 0, got {wait!r}")
        if seg.change is not None and (not isinstance(seg.change, str) or not _CHANGE.match(seg.change)):
            raise fail(f"{where}: change must read 'instrument=value' (no spaces or commas), got {seg.change!r}")
        previous_time = float(times[-1])
        previous_end = positions[-1]
    for j, skipped in enumerate(plan.skipped):
        if not isinstance(skipped, SkippedTask):
            raise fail(f"skipped[{j}]: expected a SkippedTask, got {type(skipped).__name__}")


def _check_speed(speed: Any) -> int:
    if isinstance(speed, bool) or not isinstance(speed, (int, np.integer)) or not 1 <= speed <= 100:
        raise ExportError(f"speed must be an integer percentage 1..100, got {speed!r}", code="E712")
    return int(speed)


def _check_max_step(max_step_deg: Any) -> float:
    if isinstance(max_step_deg, bool) or not isinstance(max_step_deg, (int, float)) \
            or not math.isfinite(max_step_deg) or max_step_deg < 0.01:
        raise ExportError(f"max_step_deg must be a number >= 0.01 deg, got {max_step_deg!r}", code="E712")
    return float(max_step_deg)


def _segment_label(i: int, seg: PlanSegment) -> str:
    return f"segment {i} (step {seg.step}, task {seg.task}, {seg.operation}/{seg.primitive})"


def _check_limits(plan: Plan, joint_map: JointMap) -> list[np.ndarray]:
    """Each segment's positions in controller deg; ExportError E713 where one leaves the controller limits."""
    mapped = []
    for i, seg in enumerate(plan.segments):
        degrees = joint_map.to_controller_deg(np.asarray(seg.positions, dtype=float), plan.joint_names)
        violation = joint_map.limit_violation(degrees)
        if violation is not None:
            row, axis, angle = violation
            a = joint_map.axes[CONTROLLER_AXES.index(axis)]
            raise note_segment(ExportError(
                f"{_segment_label(i, seg)} at t = {float(seg.times[row]):.3f} s: {axis} = {angle:.3f} deg is outside "
                f"the controller limits [{a.lower_deg:g}, {a.upper_deg:g}] deg; check the joint map",
                path=joint_map.source, code="E713"), i)
        mapped.append(degrees)
    return mapped


# --------------------------------------------------------------------------
# The command sequence shared by the job file and PacScript


@dataclass(frozen=True)
class _Action:
    kind: str  # home, move, grip, wait, change
    joints_deg: tuple[float, ...] | None = None  # rounded to JOB_ANGLE_DECIMALS
    segment: int = 0
    gripper: str | None = None
    held_code: str | None = None
    wait_s: float = 0.0
    change: str | None = None


def _rounded(values: np.ndarray) -> tuple[float, ...]:
    return tuple(round(float(v), JOB_ANGLE_DECIMALS) + 0.0 for v in values)


def _actions(plan: Plan, joint_map: JointMap, max_step_deg: float) -> list[_Action]:
    """home at the first sample, dense moves through every sample, then each segment's events."""
    mapped = _check_limits(plan, joint_map)
    # Rounding each written angle moves it by up to _ROUNDING_DEG: plan steps with that margin on both ends.
    planned_step = max_step_deg - 2.0 * _ROUNDING_DEG
    current = mapped[0][0]
    actions = [_Action("home", _rounded(current), 0)]
    last_written = actions[0].joints_deg
    for i, (seg, degrees) in enumerate(zip(plan.segments, mapped)):
        for target in degrees:
            delta = float(np.max(np.abs(target - current)))
            pieces = max(1, math.ceil(delta / planned_step - 1e-12))
            for k in range(1, pieces + 1):
                point = current + (target - current) * (k / pieces)
                written = _rounded(point)
                if written != last_written:
                    actions.append(_Action("move", written, i))
                    last_written = written
            current = target
        if seg.gripper is not None:
            code = seg.held_code if seg.gripper == "close" else None
            actions.append(_Action("grip", segment=i, gripper=seg.gripper, held_code=code))
        if seg.change is not None:
            actions.append(_Action("change", segment=i, change=seg.change))
        if seg.primitive == "wait" or seg.wait_s > 0:
            actions.append(_Action("wait", segment=i, wait_s=float(seg.wait_s)))
    return actions


def plan_joint_path(plan: Plan, joint_map: JointMap | str | os.PathLike | None = None, *,
                    max_step_deg: float = VERIFIER_STEP_DEG, verify=True) -> np.ndarray:
    """The (N, 6) configurations (rad, ``plan.joint_names`` order) that the job file and PacScript command, in
    order: the home configuration then every move, after rounding to 0.001 controller deg (``verify`` as for
    :func:`~kitchen_planner.export.write_job_file`: the sparse verified points, or False: the dense form)."""
    validate_plan(plan)
    jm = _joint_map(joint_map)
    if verify is False:
        actions = _actions(plan, jm, _check_max_step(max_step_deg))
    else:
        from kitchen_planner.export.program import controller_program, resolve_verifier

        actions = controller_program(plan, jm, resolve_verifier(plan, verify)).actions
    degrees = np.array([a.joints_deg for a in actions if a.joints_deg is not None])
    return jm.to_model_rad(degrees, plan.joint_names)


# --------------------------------------------------------------------------
# Formatting and atomic writing


def _number(value: float, decimals: int) -> str:
    text = f"{value:.{decimals}f}"
    if text.startswith("-") and float(text) == 0.0:
        text = text[1:]
    return text

