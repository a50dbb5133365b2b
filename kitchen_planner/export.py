"""Plan -> files a DENSO VP-6242 can run: the paper's job file, PacScript, an 8 ms joint stream, JSON.

Export reads only a :class:`~kitchen_planner.types.Plan` (Drake-free, numpy only).  Every writer checks the
plan first (:func:`validate_plan`), builds the whole text in memory, then writes it atomically: a temporary
file in the target's directory, flushed and fsync'ed, then ``os.replace``; on any error the temporary file is
removed and an existing target is left untouched.  Output is deterministic: fixed float formatting, no
timestamps, no absolute paths of this machine, so the same plan gives byte-identical files.

Joint map
    The plan's positions are the model's joints (rad).  The controller's axes J1..J6 (deg) are
    ``J_k = sign_k * degrees(q[joint_k]) + offset_k`` (:class:`JointMap`, loaded from
    ``models/controller/vp6242_joint_map.yaml`` by default; optional per-axis controller limits are checked
    before writing).  The job file, PacScript and stream are in controller degrees; the JSON stays in model
    radians.

The job file (the paper's Fig. 6 and Fig. 9), UTF-8, ``\\n`` line ends::

    process=N                                   N = the number of command lines that follow
    home,j1,j2,j3,j4,j5,j6,speed                always the first command: the plan's first configuration
    move,j1,j2,j3,j4,j5,j6,speed                one configuration of the checked path
    grip,1.000,F0,0.000,0.000,0.000,0.000,speed close; the hand now holds F0 (the plan's held_code)
    grip,0.000,,0.000,0.000,0.000,0.000,speed   open; the hand holds nothing, so the code slot is empty
    wait,2.000,0.000,0.000,0.000,0.000,0.000,speed          pause 2.000 s
    change,heater=low,0.000,0.000,0.000,0.000,0.000,speed   operate an instrument (instrument=value)

    Angles are controller degrees with 3 decimals, ``speed`` an integer percentage (Fig. 9 uses 30).

    Our reading of Fig. 9: every command has the same shape, a name, six value slots and the speed
    (``home``/``move``/``wait`` lines all show six numbers then ``30``).  ``grip`` puts the hand state in the
    first slot (1.000 closed, 0.000 open), the code of the object held after the command in the second (empty
    when open, as in Fig. 9's ``grip,0.000,,...``) and zeros in the rest; ``wait`` puts its seconds in the first
    slot (Fig. 9's ``wait,0.000,...`` is a zero-length pause); ``change`` (not shown in Fig. 9) puts
    ``instrument=value`` in the first slot.  Fig. 9's close line ``grip,1.000,F0,`` is followed by six zeros, two
    more than its open line: we read that as a misprint, write four, and accept both when parsing.  Fig. 9's
    ``home`` line is all zeros; we write the configuration the plan starts from, so that the file needs no
    outside knowledge of where home is.  Fig. 9 prints several commands on one line and spaces after commas:
    those are typesetting; we write one command a line and the parser strips spaces around fields.

    Dense moves: ``move`` lines follow every sample of every segment, and between two samples further apart
    than ``max_step_deg`` (largest axis change, deg; default 1.0, the verifier's resolution) evenly spaced
    points on the straight joint-space segment between them are inserted, so that no two consecutive
    configurations differ by more than ``max_step_deg`` after rounding.  A point that rounds to the previous
    one is not repeated.  A grip, wait or change event follows the moves to its sample.

PacScript (``.pcs``, ASCII, for the RC8 controller)
    ``'!TITLE``, comments naming the plan, then ``Sub Main``: ``TakeArm Keep = 0``, ``Motor On``, the same
    configurations as the job file as ``Move P, @0 J(j1, ..., j6), Speed = s`` (``@0``: an exact stop at each
    point, so the arm stays on the checked path), events as ``Call GripperClose("F0")`` / ``Call GripperOpen``
    (or ``Set IO[n]`` / ``Reset IO[n]`` plus a settle ``Delay`` when ``gripper_io`` is given), ``Delay ms`` for
    waits, ``Call ChangeInstrument("heater=low")`` for changes, ``GiveArm``, ``End Sub``.  What the user must
    set up on the controller is written at the top of the program (:data:`PACSCRIPT_SETUP`).  Non-ASCII text
    (the recipe's name) is written as ``\\uXXXX`` escapes in comments.  The controller takes the file name as
    the program name: give it a short alphanumeric name (``pancake.pcs``).  Points are exact stops, so the arm
    runs slowly through dense points; that is the price of staying on the checked path.

Joint stream (CSV)
    ``t,J1,J2,J3,J4,J5,J6``: one row every ``period_s`` (default 0.008 s, what b-CAP slave mode takes) from the
    plan's first time to the first grid time at or after its last, by linear interpolation of the timed samples
    (the final configuration is held past the end).  t in s with 6 decimals, angles in controller degrees with 6
    decimals.  The stream carries joints only: grip and change events are not in it (use the JSON); a wait is
    in it as far as the plan's times leave a gap.

Trajectory JSON
    ``{"format": "kitchen_planner.trajectory", "version": 1, "units": ..., "recipe", "layout",
    "joint_names", "segments": [{step, task, operation, primitive, times (s), positions (rad, N x 6), gripper,
    held_code, wait_s, change}, ...], "skipped": [{step, task, operation, reason}, ...]}``, one segment a line,
    floats as Python's shortest round-trip repr, so :func:`load_trajectory_json` gives the plan back exactly.

Error codes (ExportError): E710 joint map file, E711 malformed plan, E712 bad option, E713 controller limit,
E714 write failed, E720 job file syntax, E721 trajectory JSON syntax.
"""

from __future__ import annotations

import json
import math
import os
import re
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import yaml

from kitchen_planner.errors import ExportError
from kitchen_planner.types import Plan, PlanSegment, SkippedTask

DEFAULT_JOINT_MAP_PATH = Path(__file__).resolve().parents[1] / "models" / "controller" / "vp6242_joint_map.yaml"
CONTROLLER_AXES = ("J1", "J2", "J3", "J4", "J5", "J6")
VERIFIER_STEP_DEG = 1.0  # the verifier's largest joint motion between checked configurations, deg
DEFAULT_SPEED_PERCENT = 30  # Fig. 9
B_CAP_PERIOD_S = 0.008
JOB_ANGLE_DECIMALS = 3
STREAM_DECIMALS = 6
JSON_FORMAT = "kitchen_planner.trajectory"
JSON_VERSION = 1
GRIP_CLOSED_VALUE = 1.0
GRIP_OPEN_VALUE = 0.0

_ROUNDING_DEG = 0.5 * 10.0 ** -JOB_ANGLE_DECIMALS  # largest change rounding makes to one written angle
_TOKEN = re.compile(r"^[^\s,\"'=]+$")  # a held code: no whitespace, commas, quotes
_CHANGE = re.compile(r"^[^\s,\"'=]+=[^\s,\"'=]+$")  # instrument=value

PACSCRIPT_SETUP = (
    "Before running, on the controller:",
    "- check the joint map (models/controller/vp6242_joint_map.yaml) against the teach pendant, axis by axis;",
    "- provide the programs GripperOpen, GripperClose(code As String) and ChangeInstrument(command As String)",
    "  that drive the gripper and the instruments (heater), or export with gripper_io=n for Set/Reset IO[n];",
    "- start from a clear cell: the first Move goes straight from wherever the arm is to the plan's start;",
    "- run first at low external speed (ExtSpeed) and watch: Speed = s is the internal speed in percent.",
)


# --------------------------------------------------------------------------
# Joint map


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
            bad = np.nonzero((controller_deg[:, k] < a.lower_deg - 1e-9) | (controller_deg[:, k] > a.upper_deg + 1e-9))[0]
            if bad.size:
                return int(bad[0]), a.axis, float(controller_deg[bad[0], k])
        return None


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
            raise ExportError(
                f"{_segment_label(i, seg)} at t = {float(seg.times[row]):.3f} s: {axis} = {angle:.3f} deg is outside "
                f"the controller limits [{a.lower_deg:g}, {a.upper_deg:g}] deg; check the joint map",
                path=joint_map.source, code="E713")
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
                    max_step_deg: float = VERIFIER_STEP_DEG) -> np.ndarray:
    """The (N, 6) configurations (rad, ``plan.joint_names`` order) that the job file and PacScript command, in
    order: the home configuration then every move, after rounding to 0.001 controller deg."""
    validate_plan(plan)
    jm = _joint_map(joint_map)
    actions = _actions(plan, jm, _check_max_step(max_step_deg))
    degrees = np.array([a.joints_deg for a in actions if a.joints_deg is not None])
    return jm.to_model_rad(degrees, plan.joint_names)


# --------------------------------------------------------------------------
# Formatting and atomic writing


def _number(value: float, decimals: int) -> str:
    text = f"{value:.{decimals}f}"
    if text.startswith("-") and float(text) == 0.0:
        text = text[1:]
    return text


def _write_atomically(path: str | os.PathLike, text: str, *, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` through a temporary file in the same directory, fsync, os.replace."""
    target = Path(path)
    data = text.encode(encoding)
    directory = target.parent if str(target.parent) else Path(".")
    if not directory.is_dir():
        raise ExportError(f"the directory {str(directory)!r} does not exist", path=str(target), code="E714")
    if target.is_dir():
        raise ExportError("is a directory", path=str(target), code="E714")
    try:
        mode = target.stat().st_mode & 0o777
    except OSError:
        mode = 0o644
    temporary = None
    try:
        handle, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(temporary, mode)
        os.replace(temporary, target)
        temporary = None
    except OSError as error:
        raise ExportError(f"could not write: {error.strerror or error}", path=str(target), code="E714") from None
    finally:
        if temporary is not None:
            try:
                os.unlink(temporary)
            except OSError:
                pass
    try:  # make the rename itself durable; not every platform can open a directory
        directory_handle = os.open(directory, os.O_RDONLY)
    except OSError:
        return target
    try:
        os.fsync(directory_handle)
    except OSError:
        pass
    finally:
        os.close(directory_handle)
    return target


# --------------------------------------------------------------------------
# The job file


@dataclass(frozen=True)
class JobCommand:
    """One command line of a job file; ``line`` is its line number in the file (the header is line 1)."""

    kind: str  # home, move, grip, wait, change
    line: int
    speed: int
    joints_deg: tuple[float, ...] | None = None  # home/move: J1..J6 (controller deg)
    gripper: str | None = None  # grip: "open" / "close"
    held_code: str | None = None  # grip close: the object now held
    wait_s: float = 0.0  # wait: pause (s)
    change: str | None = None  # change: "instrument=value"


@dataclass(frozen=True)
class JobFile:
    path: str
    commands: tuple[JobCommand, ...]

    def of_kind(self, *kinds: str) -> tuple[JobCommand, ...]:
        return tuple(c for c in self.commands if c.kind in kinds)


def _job_line(action: _Action, speed: int) -> str:
    zeros = ",".join(["0.000"] * 4)
    if action.kind in ("home", "move"):
        fields = [_number(v, JOB_ANGLE_DECIMALS) for v in action.joints_deg]
        return f"{action.kind},{','.join(fields)},{speed}"
    if action.kind == "grip":
        value = GRIP_CLOSED_VALUE if action.gripper == "close" else GRIP_OPEN_VALUE
        return f"grip,{value:.3f},{action.held_code or ''},{zeros},{speed}"
    if action.kind == "wait":
        return f"wait,{_number(action.wait_s, 3)},0.000,{zeros},{speed}"
    if action.kind == "change":
        return f"change,{action.change},0.000,{zeros},{speed}"
    raise AssertionError(action.kind)  # pragma: no cover


def write_job_file(plan: Plan, path: str | os.PathLike, *, joint_map: JointMap | str | os.PathLike | None = None,
                   speed: int = DEFAULT_SPEED_PERCENT, max_step_deg: float = VERIFIER_STEP_DEG) -> Path:
    """Write the paper's job file (module docstring) for ``plan``; returns the path."""
    validate_plan(plan)
    speed = _check_speed(speed)
    jm = _joint_map(joint_map)
    actions = _actions(plan, jm, _check_max_step(max_step_deg))
    lines = [_job_line(a, speed) for a in actions]
    return _write_atomically(path, "".join(f"{line}\n" for line in [f"process={len(lines)}", *lines]))


def parse_job_file(path: str | os.PathLike) -> JobFile:
    """Read a job file back; ExportError E720 naming the file and line on any malformed line."""
    source = str(path)

    def fail(line: int | None, message: str) -> ExportError:
        return ExportError(message, path=source, line=line, code="E720")

    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as error:
        raise fail(None, f"cannot read the job file: {error.strerror or error}") from None
    except UnicodeDecodeError:
        raise fail(None, "the job file is not UTF-8 text") from None
    lines = text.splitlines()
    if not lines or not re.fullmatch(r"\s*process\s*=\s*\d+\s*", lines[0]):
        raise fail(1, "the first line must be 'process=N' (N = the number of commands)")
    declared = int(lines[0].split("=", 1)[1])

    def number(text: str, line: int, what: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise fail(line, f"{what} must be a number, got {text!r}") from None
        if not math.isfinite(value):
            raise fail(line, f"{what} must be finite, got {text!r}")
        return value

    commands = []
    for number_of_line, raw in enumerate(lines[1:], start=2):
        if not raw.strip():
            continue
        fields = [f.strip() for f in raw.split(",")]
        kind = fields[0]
        expected = {"home": (8,), "move": (8,), "grip": (8, 10), "wait": (8,), "change": (8,)}.get(kind)
        if expected is None:
            raise fail(number_of_line, f"unknown command {kind!r} (expected home, move, grip, wait or change)")
        if len(fields) not in expected:
            raise fail(number_of_line, f"{kind} takes {' or '.join(str(n - 1) for n in expected)} fields after "
                                       f"the name, got {len(fields) - 1}")
        speed_text = fields[-1]
        if not re.fullmatch(r"\d+", speed_text) or not 1 <= int(speed_text) <= 100:
            raise fail(number_of_line, f"the speed (last field) must be an integer 1..100, got {speed_text!r}")
        speed = int(speed_text)
        slots = fields[1:-1]
        if kind in ("home", "move"):
            joints = tuple(number(s, number_of_line, f"J{k + 1}") for k, s in enumerate(slots))
            commands.append(JobCommand(kind, number_of_line, speed, joints_deg=joints))
        elif kind == "grip":
            value = number(slots[0], number_of_line, "the grip value")
            if value not in (GRIP_OPEN_VALUE, GRIP_CLOSED_VALUE):
                raise fail(number_of_line, f"the grip value must be 1.000 (close) or 0.000 (open), got {slots[0]!r}")
            code = slots[1] or None
            if code is not None and not _TOKEN.match(code):
                raise fail(number_of_line, f"bad held object code {code!r}")
            for s in slots[2:]:
                number(s, number_of_line, "a grip slot")
            gripper = "close" if value == GRIP_CLOSED_VALUE else "open"
            commands.append(JobCommand(kind, number_of_line, speed, gripper=gripper, held_code=code))
        elif kind == "wait":
            seconds = number(slots[0], number_of_line, "the wait time")
            if seconds < 0:
                raise fail(number_of_line, f"the wait time must be >= 0 s, got {slots[0]!r}")
            for s in slots[1:]:
                number(s, number_of_line, "a wait slot")
            commands.append(JobCommand(kind, number_of_line, speed, wait_s=seconds))
        else:
            if not _CHANGE.match(slots[0]):
                raise fail(number_of_line, f"change needs 'instrument=value' in its first field, got {slots[0]!r}")
            for s in slots[1:]:
                number(s, number_of_line, "a change slot")
            commands.append(JobCommand(kind, number_of_line, speed, change=slots[0]))
    if declared != len(commands):
        raise fail(1, f"process={declared} but the file has {len(commands)} commands")
    if not commands or commands[0].kind != "home":
        raise fail(commands[0].line if commands else 1, "the first command must be home")
    return JobFile(source, tuple(commands))


def job_joint_path(jobfile: JobFile, joint_map: JointMap | str | os.PathLike | None = None,
                   joint_names: Sequence[str] | None = None) -> np.ndarray:
    """The (N, 6) configurations (rad) the job file's home and move commands go through, in order; columns in
    ``joint_names`` order (default: the joint map's model joints for J1..J6)."""
    jm = _joint_map(joint_map)
    degrees = [c.joints_deg for c in jobfile.commands if c.joints_deg is not None]
    if not degrees:
        return np.zeros((0, 6))
    return jm.to_model_rad(np.array(degrees), joint_names if joint_names is not None else jm.joint_names)


# --------------------------------------------------------------------------
# PacScript


def _ascii(text: str) -> str:
    return str(text).replace("\n", " ").encode("ascii", "backslashreplace").decode("ascii")


def write_pacscript(plan: Plan, path: str | os.PathLike, *, joint_map: JointMap | str | os.PathLike | None = None,
                    speed: int = DEFAULT_SPEED_PERCENT, max_step_deg: float = VERIFIER_STEP_DEG,
                    gripper_io: int | None = None, gripper_settle_ms: int = 500) -> Path:
    """Write a DENSO PacScript program (module docstring); returns the path.

    ``gripper_io``: None calls the user programs GripperOpen / GripperClose(code); an output number n sets
    IO[n] to close and resets it to open, then waits ``gripper_settle_ms`` (ms).
    """
    validate_plan(plan)
    speed = _check_speed(speed)
    if gripper_io is not None and (isinstance(gripper_io, bool) or not isinstance(gripper_io, int) or gripper_io < 0):
        raise ExportError(f"gripper_io must be an output number >= 0, got {gripper_io!r}", code="E712")
    if isinstance(gripper_settle_ms, bool) or not isinstance(gripper_settle_ms, int) or gripper_settle_ms < 0:
        raise ExportError(f"gripper_settle_ms must be an integer >= 0, got {gripper_settle_ms!r}", code="E712")
    jm = _joint_map(joint_map)
    step = _check_max_step(max_step_deg)
    actions = _actions(plan, jm, step)
    moves = sum(1 for a in actions if a.joints_deg is not None)
    out = [
        f"'!TITLE \"kitchen_planner {_ascii(plan.recipe).replace(chr(34), chr(39))}\"",
        "' Generated by kitchen_planner.export.write_pacscript from a verified plan; do not edit by hand.",
        f"' Recipe: {_ascii(plan.recipe)}",
        f"' Layout: {_ascii(plan.layout)}",
        f"' {moves} exact-stop points (@0), at most {step:.3f} deg of any axis apart, on the checked path.",
        f"' Angles: controller axes J1..J6 in degrees through the joint map {_ascii(Path(jm.source).name)}.",
        *(f"' {_ascii(line)}" for line in PACSCRIPT_SETUP),
        "",
        "Sub Main",
        "    TakeArm Keep = 0",
        "    Motor On",
    ]
    previous_segment = None
    for action in actions:
        if action.segment != previous_segment:
            seg = plan.segments[action.segment]
            out.append(f"    ' {_ascii(_segment_label(action.segment, seg))}")
            previous_segment = action.segment
        if action.joints_deg is not None:
            joints = ", ".join(_number(v, JOB_ANGLE_DECIMALS) for v in action.joints_deg)
            note = "  ' home" if action.kind == "home" else ""
            out.append(f"    Move P, @0 J({joints}), Speed = {speed}{note}")
        elif action.kind == "grip":
            if gripper_io is None:
                out.append(f"    Call GripperClose(\"{action.held_code or ''}\")" if action.gripper == "close"
                           else "    Call GripperOpen")
            else:
                held = f"  ' hold {action.held_code}" if action.held_code else ""
                out.append(f"    Set IO[{gripper_io}]{held}" if action.gripper == "close"
                           else f"    Reset IO[{gripper_io}]")
                out.append(f"    Delay {gripper_settle_ms}")
        elif action.kind == "wait":
            out.append(f"    Delay {int(round(action.wait_s * 1000.0))}")
        elif action.kind == "change":
            out.append(f"    Call ChangeInstrument(\"{action.change}\")")
    out += ["    GiveArm", "End Sub"]
    return _write_atomically(path, "".join(f"{line}\n" for line in out), encoding="ascii")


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
    return _write_atomically(path, "".join(f"{line}\n" for line in lines))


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
    return _write_atomically(path, "\n".join(lines) + "\n")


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


__all__ = [
    "AxisMap", "JointMap", "load_joint_map", "DEFAULT_JOINT_MAP_PATH", "CONTROLLER_AXES", "VERIFIER_STEP_DEG",
    "B_CAP_PERIOD_S", "DEFAULT_SPEED_PERCENT", "PACSCRIPT_SETUP", "validate_plan", "plan_joint_path",
    "JobCommand", "JobFile", "write_job_file", "parse_job_file", "job_joint_path", "write_pacscript",
    "sample_plan", "write_joint_stream", "write_trajectory_json", "load_trajectory_json",
]
