"""The map from the model's joints (rad) to the controller's axes J1..J6 (deg): sign, offset, limits.

``J_k = sign_k * degrees(q[joint_k]) + offset_k``, loaded from ``models/controller/vp6242_joint_map.yaml``
by default; optional per-axis controller limits are checked before anything is written.  E710.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import yaml

from kitchen_planner.errors import ExportError
from kitchen_planner.paths import CONTROLLER_DIR


DEFAULT_JOINT_MAP_PATH = CONTROLLER_DIR / "vp6242_joint_map.yaml"
CONTROLLER_AXES = ("J1", "J2", "J3", "J4", "J5", "J6")


@dataclass(frozen=True)
class AxisMap:
    """One controller axis: ``angle_deg = sign * degrees(q[joint]) + offset_deg``; limits in controller deg."""

    axis: str
    joint: str
    sign: int
    offset_deg: float
    lower_deg: float | None = None
    upper_deg: float | None = None


@dataclass(frozen=True)
class JointMap:
    """The explicit map between the model's joints (rad) and the controller's J1..J6 (deg)."""

    axes: tuple[AxisMap, ...]
    source: str = "<joint map>"

    @property
    def joint_names(self) -> tuple[str, ...]:
        """The model joint behind each of J1..J6."""
        return tuple(a.joint for a in self.axes)

    @classmethod
    def from_dict(cls, data: Any, source: str = "<joint map>") -> "JointMap":
        """Build from the YAML document's value; ExportError E710 naming ``source`` and the key on bad input."""

        def fail(key: str, message: str) -> ExportError:
            return ExportError(f"{key}: {message}", path=source, code="E710")

        if not isinstance(data, Mapping):
            raise fail("(top level)", "expected a mapping with an 'axes' key")
        unknown = sorted(set(map(str, data)) - {"axes", "controller"})
        if unknown:
            raise fail(unknown[0], "unknown key (allowed: axes, controller)")
        axes_data = data.get("axes")
        if not isinstance(axes_data, Mapping):
            raise fail("axes", "expected a mapping J1..J6 -> {joint, sign, offset_deg}")
        names = [str(k) for k in axes_data]
        if sorted(names) != sorted(CONTROLLER_AXES) or len(names) != len(CONTROLLER_AXES):
            missing = [a for a in CONTROLLER_AXES if a not in names]
            extra = [n for n in names if n not in CONTROLLER_AXES]
            raise fail("axes", f"must list exactly J1..J6 (missing {missing}, unexpected {extra})")
        axes = []
        for axis in CONTROLLER_AXES:
            entry = axes_data[axis]
            key = f"axes.{axis}"
            if not isinstance(entry, Mapping):
                raise fail(key, "expected a mapping {joint, sign, offset_deg[, lower_deg, upper_deg]}")
            allowed = {"joint", "sign", "offset_deg", "lower_deg", "upper_deg"}
            for k in entry:
                if k not in allowed:
                    raise fail(f"{key}.{k}", f"unknown key (allowed: {', '.join(sorted(allowed))})")
            for k in ("joint", "sign", "offset_deg"):
                if k not in entry:
                    raise fail(f"{key}.{k}", "missing")
            joint = entry["joint"]
            if not isinstance(joint, str) or not joint.strip():
                raise fail(f"{key}.joint", f"expected a model joint name, got {joint!r}")
            sign = entry["sign"]
            if isinstance(sign, bool) or sign not in (1, -1):
                raise fail(f"{key}.sign", f"must be 1 or -1, got {sign!r}")
            offset = _yaml_number(entry["offset_deg"], lambda m: fail(f"{key}.offset_deg", m))
            lower = entry.get("lower_deg")
            upper = entry.get("upper_deg")
            if (lower is None) != (upper is None):
                raise fail(f"{key}.{'upper_deg' if upper is None else 'lower_deg'}",
                           "give both lower_deg and upper_deg, or neither")
            if lower is not None:
                lower = _yaml_number(lower, lambda m: fail(f"{key}.lower_deg", m))
                upper = _yaml_number(upper, lambda m: fail(f"{key}.upper_deg", m))
                if not lower < upper:
                    raise fail(f"{key}.lower_deg", f"must be below upper_deg ({lower} >= {upper})")
            axes.append(AxisMap(axis, joint.strip(), int(sign), offset, lower, upper))
        joints = [a.joint for a in axes]
        for a in axes:
            if joints.count(a.joint) > 1:
                raise fail(f"axes.{a.axis}.joint", f"joint {a.joint!r} drives more than one axis")
        return cls(tuple(axes), source)

    def columns(self, joint_names: Sequence[str]) -> tuple[int, ...]:
        """For J1..J6, the column of its model joint in ``joint_names`` (exact name, else the name after '::' or '/')."""
        names = [str(n) for n in joint_names]
        short = [re.split(r"::|/", n)[-1] for n in names]
        columns = []
        for a in self.axes:
            if a.joint in names:
                columns.append(names.index(a.joint))
                continue
            hits = [i for i, s in enumerate(short) if s == a.joint]
            if len(hits) != 1:
                raise ExportError(
                    f"the plan's joints {tuple(names)} {'lack' if not hits else 'repeat'} the joint map's "
                    f"{a.axis} joint {a.joint!r}; set axes.{a.axis}.joint in the joint map",
                    path=self.source, code="E711")
            columns.append(hits[0])
        if len(set(columns)) != len(columns) or len(names) != len(columns):
            raise ExportError(f"the plan's joints {tuple(names)} do not match the joint map's "
                              f"{self.joint_names} one to one", path=self.source, code="E711")
        return tuple(columns)

    def to_controller_deg(self, positions_rad: Any, joint_names: Sequence[str] | None = None) -> np.ndarray:
        """Model joint positions (rad, (N, 6) or (6,), columns in ``joint_names`` order) -> J1..J6 (deg)."""
        q = np.asarray(positions_rad, dtype=float)
        columns = self.columns(joint_names) if joint_names is not None else tuple(range(6))
        q2 = np.atleast_2d(q)
        out = np.empty((q2.shape[0], 6))
        for k, (a, c) in enumerate(zip(self.axes, columns)):
            out[:, k] = a.sign * np.degrees(q2[:, c]) + a.offset_deg
        return out if q.ndim == 2 else out[0]

    def to_model_rad(self, controller_deg: Any, joint_names: Sequence[str] | None = None) -> np.ndarray:
        """The inverse: J1..J6 (deg, (N, 6) or (6,)) -> model joints (rad) in ``joint_names`` order."""
        d = np.asarray(controller_deg, dtype=float)
        columns = self.columns(joint_names) if joint_names is not None else tuple(range(6))
        d2 = np.atleast_2d(d)
        out = np.empty((d2.shape[0], 6))
        for k, (a, c) in enumerate(zip(self.axes, columns)):
            out[:, c] = np.radians((d2[:, k] - a.offset_deg) / a.sign)
        return out if d.ndim == 2 else out[0]

    def limit_violation(self, controller_deg: np.ndarray) -> tuple[int, str, float] | None:
        """The first (row, axis, angle deg) outside the controller limits of an (N, 6) array, or None."""
        for k, a in enumerate(self.axes):
            if a.lower_deg is None:
                continue
            tolerance = LIMIT_TOLERANCE_DEG
            bad = np.nonzero((controller_deg[:, k] < a.lower_deg - tolerance) |
                             (controller_deg[:, k] > a.upper_deg + tolerance))[0]
            if bad.size:
                return int(bad[0]), a.axis, float(controller_deg[bad[0], k])
        return None


#: How far past a controller limit a joint may lie and still count as at it (deg): half the job file's written
#: resolution (3 decimals), so an angle the planner's solver left a few micro-degrees beyond its bound is written as
#: the limit itself, and anything the controller would see as beyond it is refused.
LIMIT_TOLERANCE_DEG = 0.0005


def _yaml_number(value: Any, fail) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise fail(f"expected a number, got {value!r}")
    if not math.isfinite(value):
        raise fail(f"must be finite, got {value!r}")
    return float(value)


def load_joint_map(path: str | os.PathLike | None = None) -> JointMap:
    """Read a joint map YAML file (None: the VP-6242 default); ExportError E710 naming the file and key."""
    file = Path(path) if path is not None else DEFAULT_JOINT_MAP_PATH
    try:
        text = file.read_text(encoding="utf-8")
    except OSError as error:
        raise ExportError(f"cannot read the joint map: {error.strerror or error}", path=str(file), code="E710") from None
    except UnicodeDecodeError:
        raise ExportError("the joint map is not UTF-8 text", path=str(file), code="E710") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        raise ExportError(f"not valid YAML: {getattr(error, 'problem', None) or error}", path=str(file),
                          line=mark.line + 1 if mark is not None else None, code="E710") from None
    return JointMap.from_dict(data, source=str(file))


def _joint_map(joint_map: JointMap | str | os.PathLike | None) -> JointMap:
    return joint_map if isinstance(joint_map, JointMap) else load_joint_map(joint_map)


