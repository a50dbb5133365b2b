"""The joint stream for b-CAP slave mode (CSV), sampled from the timed trajectory itself.

    ``t,J1,J2,J3,J4,J5,J6``: one row every ``period_s`` (default 0.008 s, what b-CAP slave mode takes) from the
    plan's first time to the first grid time at or after its end.  The rows sample the plan's timed trajectory
    rebuilt as clamped cubic splines through its samples (:mod:`kitchen_planner.export.timing`; monotone cubics
    where a spline would bulge past a joint limit), so velocity is continuous and acceleration bounded; a primitive whose spline would exceed the joint velocity or
    acceleration limits is slowed uniformly until it does not (later rows shift by the time added).  Before
    writing, the rows themselves are checked: finite-difference velocity, acceleration and jerk within the limits
    (E732-E734, naming step, primitive and time).  t in s with 6 decimals, angles in controller degrees with 6
    decimals.  The stream carries joints only: grip and change events are not in it (use the JSON); a wait is
    in it as far as the plan's times leave a gap.  ``verify=False`` (no layout at hand) samples the same way with
    the limits given as ``v_max``/``a_max`` (default: the VP-6242 model's placeholders, 1 rad/s, 2 rad/s^2).
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from kitchen_planner.errors import ExportError
from kitchen_planner.files import write_text_atomically
from kitchen_planner.types import Plan
from kitchen_planner.export.joint_map import CONTROLLER_AXES, JointMap, _joint_map
from kitchen_planner.export.plan_path import _check_limits, _number, validate_plan
from kitchen_planner.export.timing import timed_trajectory


B_CAP_PERIOD_S = 0.008
STREAM_DECIMALS = 6


# --------------------------------------------------------------------------
# The 8 ms joint stream


def _timeline(plan: Plan) -> tuple[np.ndarray, np.ndarray]:
    """All samples in time order (s, rad); where two share a time, the later one is kept."""
    times = np.concatenate([np.asarray(s.times, dtype=float) for s in plan.segments])
    positions = np.concatenate([np.asarray(s.positions, dtype=float) for s in plan.segments])
    keep = np.append(np.diff(times) > 0, True)
    return times[keep], positions[keep]


def sample_plan(plan: Plan, times_s: Any) -> np.ndarray:
    """Model joint positions (rad, (len(times_s), 6)) by linear interpolation of the plan's timed samples;
    held at the ends outside the plan's time span (the planner's samples as they are, for comparisons)."""
    t, q = _timeline(plan)
    query = np.asarray(times_s, dtype=float)
    return np.column_stack([np.interp(query, t, q[:, j]) for j in range(6)])


#: The VP-6242 model's joint limits (models/sdf/vp6242.sdf): placeholders until the controller's are known.
MODEL_V_MAX = np.full(6, 1.0)
MODEL_A_MAX = np.full(6, 2.0)


def stream_rows(plan: Plan, period_s: float = B_CAP_PERIOD_S, *, v_max=None, a_max=None, q_lower=None,
                q_upper=None):
    """(times s, model positions rad) of the stream: the timed trajectory sampled every ``period_s`` (kept in
    the joint range [q_lower, q_upper] rad when given)."""
    v = MODEL_V_MAX if v_max is None else np.asarray(v_max, float)
    a = MODEL_A_MAX if a_max is None else np.asarray(a_max, float)
    trajectory = timed_trajectory(plan, v, a, q_lower=q_lower, q_upper=q_upper)
    count = max(0, math.ceil((trajectory.end_s - trajectory.start_s) / period_s - 1e-9))
    grid = trajectory.start_s + period_s * np.arange(count + 1)
    return grid, trajectory.positions(grid), trajectory


def write_joint_stream(plan: Plan, path: str | os.PathLike, period_s: float = B_CAP_PERIOD_S, *,
                       joint_map: JointMap | str | os.PathLike | None = None, verify=True) -> Path:
    """Write the timed trajectory sampled every ``period_s`` (s) as CSV ``t,J1..J6`` (s, controller deg), after
    checking the rows against the joint limits; returns the path."""
    validate_plan(plan)
    if isinstance(period_s, bool) or not isinstance(period_s, (int, float)) or not math.isfinite(period_s) \
            or not 1e-4 <= period_s <= 1.0:
        raise ExportError(f"period_s must be between 0.0001 and 1 s, got {period_s!r}", code="E712")
    jm = _joint_map(joint_map)
    _check_limits(plan, jm)
    v_max = a_max = q_lower = q_upper = None
    settings = verifier = None
    if verify is not False:
        from kitchen_planner.export.program import resolve_verifier

        verifier = resolve_verifier(plan, verify)
        v_max, a_max, settings = verifier.model.v_max, verifier.model.a_max, verifier.settings
        q_lower, q_upper = verifier.model.q_lower, verifier.model.q_upper
    grid, positions, trajectory = stream_rows(plan, period_s, v_max=v_max, a_max=a_max, q_lower=q_lower,
                                              q_upper=q_upper)
    from kitchen_planner.verification.timing import check_timed_samples

    starts = np.array(trajectory.segment_starts)
    check_timed_samples(grid, positions, MODEL_V_MAX if v_max is None else v_max,
                        MODEL_A_MAX if a_max is None else a_max, settings=settings,
                        label=lambda t: _label(plan, t, starts), what="the 8 ms stream")
    degrees = jm.to_controller_deg(positions, plan.joint_names)
    violation = jm.limit_violation(degrees)
    if violation is not None:
        row, axis, angle = violation
        raise ExportError(f"the stream at t = {grid[row]:.3f} s: {axis} = {angle:.3f} deg is outside the controller "
                          "limits; check the joint map", path=jm.source, code="E713")
    if verify is not False:
        # the rows as written (rounded), mapped back, are the path the arm follows in slave mode: verify it
        written = np.array([[float(_number(v, STREAM_DECIMALS)) for v in row] for row in degrees])
        verifier.verify_path(_stream_path(plan, grid, jm.to_model_rad(written, plan.joint_names), starts))
    lines = ["t," + ",".join(CONTROLLER_AXES)]
    for time, row in zip(grid, degrees):
        lines.append(",".join([_number(time, STREAM_DECIMALS), *(_number(v, STREAM_DECIMALS) for v in row)]))
    return write_text_atomically(path, "".join(f"{line}\n" for line in lines))


def _segment_at(starts: np.ndarray, t: float) -> int:
    return int(max(0, np.searchsorted(starts, t + 1e-9, side="right") - 1))


def _label(plan: Plan, t: float, starts: np.ndarray) -> str:
    """The primitive running at stream time t (s), for error messages."""
    from kitchen_planner.verification.verifier import where
    from kitchen_planner.verification.path import SegmentLabel

    seg = plan.segments[_segment_at(starts, t)]
    return where(SegmentLabel(seg.step, seg.operation, seg.primitive), t)


def _stream_path(plan: Plan, grid: np.ndarray, q: np.ndarray, starts: np.ndarray):
    """The stream's rows as the verifier's executed path (repeated rows dropped), with the grip events at the
    row where their segment starts."""
    from kitchen_planner.verification.path import ExecutedPath, GripEvent, PathPoint, segment_labels

    points, events = [], []
    grips = {i: seg for i, seg in enumerate(plan.segments) if seg.gripper is not None}
    grip_rows = {}
    for i in grips:
        grip_rows.setdefault(int(min(len(grid) - 1, np.searchsorted(grid, starts[i] - 1e-9))), []).append(i)
    for k, (t, row) in enumerate(zip(grid, q)):
        if not points or not np.array_equal(points[-1].q, row):
            points.append(PathPoint(row, float(t), _segment_at(starts, float(t))))
        for i in grip_rows.get(k, []):
            events.append(GripEvent(len(points) - 1, grips[i].gripper, i, float(t)))
    return ExecutedPath(tuple(points), tuple(events), segment_labels(plan))
