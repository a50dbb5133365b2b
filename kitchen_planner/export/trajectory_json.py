"""The trajectory as JSON, in model radians, read back exactly.

    ``{"format": "kitchen_planner.trajectory", "version": 1, "units": ..., "recipe", "layout",
    "joint_names", "segments": [{step, task, operation, primitive, times (s), positions (rad, N x 6), gripper,
    held_code, wait_s, change}, ...], "skipped": [{step, task, operation, reason}, ...]}``, one segment a line,
    floats as Python's shortest round-trip repr, so :func:`load_trajectory_json` gives the plan back exactly.

"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from kitchen_planner.errors import ExportError
from kitchen_planner.files import write_text_atomically
from kitchen_planner.types import Plan, PlanSegment, SkippedTask
from kitchen_planner.export.plan_path import validate_plan


JSON_FORMAT = "kitchen_planner.trajectory"
JSON_VERSION = 1


# --------------------------------------------------------------------------
# Trajectory JSON


def _json_segment(seg: PlanSegment) -> dict:
    return {
        "step": int(seg.step), "task": int(seg.task), "operation": seg.operation, "primitive": seg.primitive,
        "times": [float(v) for v in np.asarray(seg.times, dtype=float)],
        "positions": [[float(v) for v in row] for row in np.asarray(seg.positions, dtype=float)],
        "gripper": seg.gripper, "held_code": seg.held_code, "wait_s": float(seg.wait_s), "change": seg.change,
    }


def write_trajectory_json(plan: Plan, path: str | os.PathLike) -> Path:
    """Write the plan as JSON (module docstring), model joints in rad; returns the path."""
    validate_plan(plan)

    def dump(value: Any) -> str:
        return json.dumps(value, ensure_ascii=False, allow_nan=False)

    head = {
        "format": JSON_FORMAT, "version": JSON_VERSION, "units": {"time": "s", "position": "rad"},
        "recipe": plan.recipe, "layout": plan.layout, "joint_names": list(plan.joint_names),
    }
    lines = ["{"]
    lines += [f" {dump(k)}: {dump(v)}," for k, v in head.items()]
    lines.append(' "segments": [')
    segments = [f"  {dump(_json_segment(s))}" for s in plan.segments]
    lines.append(",\n".join(segments))
    lines.append(" ],")
    skipped = [f"  {dump({'step': int(s.step), 'task': int(s.task), 'operation': s.operation, 'reason': s.reason})}"
               for s in plan.skipped]
    if skipped:
        lines += [' "skipped": [', ",\n".join(skipped), " ]"]
    else:
        lines.append(' "skipped": []')
    lines.append("}")
    return write_text_atomically(path, "\n".join(lines) + "\n")


def _read_only(array: np.ndarray) -> np.ndarray:
    array = np.array(array, dtype=float)
    array.setflags(write=False)
    return array


def load_trajectory_json(path: str | os.PathLike) -> Plan:
    """Read a trajectory JSON back into a Plan (read-only arrays); ExportError E721 naming the file and key."""
    source = str(path)

    def fail(key: str, message: str) -> ExportError:
        return ExportError(f"{key}: {message}", path=source, code="E721")

    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except OSError as error:
        raise ExportError(f"cannot read: {error.strerror or error}", path=source, code="E721") from None
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        line = getattr(error, "lineno", None)
        raise ExportError(f"not valid JSON: {getattr(error, 'msg', error)}", path=source, line=line,
                          code="E721") from None
    if not isinstance(data, dict):
        raise fail("(top level)", "expected an object")
    if data.get("format") != JSON_FORMAT or data.get("version") != JSON_VERSION:
        raise fail("format", f"expected format {JSON_FORMAT!r} version {JSON_VERSION}, "
                             f"got {data.get('format')!r} version {data.get('version')!r}")

    def get(obj: dict, key: str, kinds: type | tuple, where: str, optional: bool = False):
        if key not in obj:
            if optional:
                return None
            raise fail(f"{where}{key}", "missing")
        value = obj[key]
        if value is None and optional:
            return None
        if isinstance(value, bool) and bool not in (kinds if isinstance(kinds, tuple) else (kinds,)) \
                or not isinstance(value, kinds):
            raise fail(f"{where}{key}", f"expected {getattr(kinds, '__name__', kinds)}, got {value!r}")
        return value

    recipe = get(data, "recipe", str, "")
    layout = get(data, "layout", str, "")
    names = get(data, "joint_names", list, "")
    if not all(isinstance(n, str) for n in names):
        raise fail("joint_names", "expected a list of strings")
    segments = []
    for i, entry in enumerate(get(data, "segments", list, "")):
        where = f"segments[{i}]."
        if not isinstance(entry, dict):
            raise fail(f"segments[{i}]", "expected an object")
        try:
            times = np.array(get(entry, "times", list, where), dtype=float)
            positions = np.array(get(entry, "positions", list, where), dtype=float)
        except (TypeError, ValueError):
            raise fail(f"{where}times/positions", "expected numbers (positions: rows of six)") from None
        if positions.size == 0:
            positions = positions.reshape(0, 6)
        segments.append(PlanSegment(
            step=get(entry, "step", int, where), task=get(entry, "task", int, where),
            operation=get(entry, "operation", str, where), primitive=get(entry, "primitive", str, where),
            times=_read_only(times), positions=_read_only(positions),
            gripper=get(entry, "gripper", str, where, optional=True),
            held_code=get(entry, "held_code", str, where, optional=True),
            wait_s=float(get(entry, "wait_s", (int, float), where)),
            change=get(entry, "change", str, where, optional=True)))
    skipped = []
    for j, entry in enumerate(get(data, "skipped", list, "")):
        where = f"skipped[{j}]."
        if not isinstance(entry, dict):
            raise fail(f"skipped[{j}]", "expected an object")
        skipped.append(SkippedTask(get(entry, "step", int, where), get(entry, "task", int, where),
                                   get(entry, "operation", str, where), get(entry, "reason", str, where)))
    plan = Plan(recipe=recipe, layout=layout, joint_names=tuple(names), segments=tuple(segments),
                skipped=tuple(skipped))
    validate_plan(plan, source=source)
    return plan
