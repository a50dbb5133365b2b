"""The joint stream for b-CAP slave mode (CSV).

    ``t,J1,J2,J3,J4,J5,J6``: one row every ``period_s`` (default 0.008 s, what b-CAP slave mode takes) from the
    plan's first time to the first grid time at or after its last, by linear interpolation of the timed samples
    (the final configuration is held past the end).  t in s with 6 decimals, angles in controller degrees with 6
    decimals.  The stream carries joints only: grip and change events are not in it (use the JSON); a wait is
    in it as far as the plan's times leave a gap.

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
    held at the ends outside the plan's time span."""
    t, q = _timeline(plan)
    query = np.asarray(times_s, dtype=float)
    return np.column_stack([np.interp(query, t, q[:, j]) for j in range(6)])


def write_joint_stream(plan: Plan, path: str | os.PathLike, period_s: float = B_CAP_PERIOD_S, *,
                       joint_map: JointMap | str | os.PathLike | None = None) -> Path:
    """Write the plan resampled every ``period_s`` (s) as CSV ``t,J1..J6`` (s, controller deg); returns the path."""
    validate_plan(plan)
    if isinstance(period_s, bool) or not isinstance(period_s, (int, float)) or not math.isfinite(period_s) \
            or not 1e-4 <= period_s <= 1.0:
        raise ExportError(f"period_s must be between 0.0001 and 1 s, got {period_s!r}", code="E712")
    jm = _joint_map(joint_map)
    _check_limits(plan, jm)
    t, _ = _timeline(plan)
    count = max(0, math.ceil((t[-1] - t[0]) / period_s - 1e-9))
    grid = t[0] + period_s * np.arange(count + 1)
    degrees = jm.to_controller_deg(sample_plan(plan, grid), plan.joint_names)
    lines = ["t," + ",".join(CONTROLLER_AXES)]
    for time, row in zip(grid, degrees):
        lines.append(",".join([_number(time, STREAM_DECIMALS), *(_number(v, STREAM_DECIMALS) for v in row)]))
    return write_text_atomically(path, "".join(f"{line}\n" for line in lines))


