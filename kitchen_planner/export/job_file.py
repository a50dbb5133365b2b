"""The paper's job file (Fig. 6, Fig. 9): write, parse back, and the joint path it holds.

UTF-8, ``\n`` line ends::

    process=N                                   N = the number of command lines that follow
    home,j1,j2,j3,j4,j5,j6,speed                always the first command: the plan's first configuration
    move,j1,j2,j3,j4,j5,j6,speed                one configuration of the checked path
    grip,1.000,F0,w,0.000,0.000,0.000,speed     close to w mm; the hand now holds F0 (the plan's held_code)
    grip,0.000,,w,0.000,0.000,0.000,speed       open to w mm; the hand holds nothing, so the code slot is empty
    wait,2.000,0.000,0.000,0.000,0.000,0.000,speed          pause 2.000 s
    change,heater=low,0.000,0.000,0.000,0.000,0.000,speed   operate an instrument (instrument=value)

    Angles are controller degrees with 3 decimals, ``speed`` an integer percentage (Fig. 9 uses 30).

    Our reading of Fig. 9: every command has the same shape, a name, six value slots and the speed
    (``home``/``move``/``wait`` lines all show six numbers then ``30``).  ``grip`` puts the hand state in the
    first slot (1.000 closed, 0.000 open), the code of the object held after the command in the second (empty
    when open, as in Fig. 9's ``grip,0.000,,...``), the finger opening (mm; Fig. 9's 0.000 reads as not given) in
    the third and zeros in the rest; ``wait`` puts its seconds in the first
    slot (Fig. 9's ``wait,0.000,...`` is a zero-length pause); ``change`` (not shown in Fig. 9) puts
    ``instrument=value`` in the first slot.  Fig. 9's close line ``grip,1.000,F0,`` is followed by six zeros, two
    more than its open line: we read that as a misprint, write four, and accept both when parsing.  Fig. 9's
    ``home`` line is all zeros; we write the configuration the plan starts from, so that the file needs no
    outside knowledge of where home is.  Fig. 9 prints several commands on one line and spaces after commas:
    those are typesetting; we write one command a line and the parser strips spaces around fields.

    Sparse timed moves (the default, ``verify=True``): the points of :mod:`kitchen_planner.export.sparse`, each
    ``move`` with its own speed, verified as parsed back from the text (:mod:`kitchen_planner.export`).
    Dense moves (``verify=False``): ``move`` lines follow every sample of every segment, with points inserted so
    that no two consecutive configurations differ by more than ``max_step_deg`` after rounding, all at ``speed``.
    A grip, wait or change event follows the move to its configuration.

"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from kitchen_planner.errors import ExportError
from kitchen_planner.files import write_text_atomically
from kitchen_planner.types import Plan
from kitchen_planner.export.joint_map import JointMap, _joint_map
from kitchen_planner.export.program import controller_program, resolve_verifier, verify_written
from kitchen_planner.export.sparse import DEFAULT_CORRIDOR_DEG
from kitchen_planner.export.plan_path import (DEFAULT_SPEED_PERCENT, GRIP_CLOSED_VALUE, GRIP_OPEN_VALUE,
    JOB_ANGLE_DECIMALS, VERIFIER_STEP_DEG, _CHANGE, _TOKEN, _Action, _actions, _check_max_step, _check_speed,
    _number, validate_plan)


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
    width_mm: float | None = None  # grip: the finger opening after the command (mm); 0.0 in old files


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
        move_speed = getattr(action, "speed", speed) if action.kind == "move" else speed
        return f"{action.kind},{','.join(fields)},{move_speed}"
    if action.kind == "grip":
        value = GRIP_CLOSED_VALUE if action.gripper == "close" else GRIP_OPEN_VALUE
        width = getattr(action, "width_m", None)
        if width is not None:
            return f"grip,{value:.3f},{action.held_code or ''},{width * 1000.0:.3f},0.000,0.000,0.000,{speed}"
        return f"grip,{value:.3f},{action.held_code or ''},{zeros},{speed}"
    if action.kind == "wait":
        return f"wait,{_number(action.wait_s, 3)},0.000,{zeros},{speed}"
    if action.kind == "change":
        return f"change,{action.change},0.000,{zeros},{speed}"
    raise AssertionError(action.kind)  # pragma: no cover


def job_file_text(plan: Plan, *, joint_map: JointMap | str | os.PathLike | None = None,
                  speed: int = DEFAULT_SPEED_PERCENT, max_step_deg: float = VERIFIER_STEP_DEG,
                  verify=True, corridor_deg: float = DEFAULT_CORRIDOR_DEG, source: str = "<job file>"):
    """The job file's text and the verifier's report of the path parsed back from that text (None unverified).

    ``verify``: a :class:`~kitchen_planner.verification.Verifier` or True (built from ``plan.layout``): sparse
    timed moves, verified as written; False: the dense unverified form (every sample, at most ``max_step_deg``
    apart, all at ``speed``), for plans whose layout is not at hand.
    """
    validate_plan(plan)
    speed = _check_speed(speed)
    jm = _joint_map(joint_map)
    if verify is False:
        actions = _actions(plan, jm, _check_max_step(max_step_deg))
        lines = [_job_line(a, speed) for a in actions]
        return "".join(f"{line}\n" for line in [f"process={len(lines)}", *lines]), None
    verifier = resolve_verifier(plan, verify)
    program = controller_program(plan, jm, verifier, corridor_deg=corridor_deg)
    lines = [_job_line(a, speed) for a in program.actions]
    text = "".join(f"{line}\n" for line in [f"process={len(lines)}", *lines])
    parsed = parse_job_text(text, source)
    moves = [c.joints_deg for c in parsed.commands if c.joints_deg is not None]
    grips = [(c.gripper, None if c.width_mm is None else c.width_mm / 1000.0) for c in parsed.of_kind("grip")]
    # PTP moves in the job file: the path between points is the straight joint segment, stopping at each point
    report = verify_written(program, moves, [False] * len(moves), grips, jm, plan.joint_names, verifier)
    return text, report


def write_job_file(plan: Plan, path: str | os.PathLike, *, joint_map: JointMap | str | os.PathLike | None = None,
                   speed: int = DEFAULT_SPEED_PERCENT, max_step_deg: float = VERIFIER_STEP_DEG,
                   verify=True, corridor_deg: float = DEFAULT_CORRIDOR_DEG) -> Path:
    """Write the paper's job file (module docstring) for ``plan``, verified as written; returns the path."""
    text, _ = job_file_text(plan, joint_map=joint_map, speed=speed, max_step_deg=max_step_deg, verify=verify,
                            corridor_deg=corridor_deg, source=str(path))
    return write_text_atomically(path, text)


def parse_job_file(path: str | os.PathLike) -> JobFile:
    """Read a job file back; ExportError E720 naming the file and line on any malformed line."""
    source = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as error:
        raise ExportError(f"cannot read the job file: {error.strerror or error}", path=source, code="E720") from None
    except UnicodeDecodeError:
        raise ExportError("the job file is not UTF-8 text", path=source, code="E720") from None
    return parse_job_text(text, source)


def parse_job_text(text: str, source: str = "<job file>") -> JobFile:
    """Parse a job file's text; ExportError E720 naming ``source`` and the line on any malformed line."""

    def fail(line: int | None, message: str) -> ExportError:
        return ExportError(message, path=source, line=line, code="E720")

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
            width = number(slots[2], number_of_line, "the finger opening (mm)") if len(slots) > 2 else None
            if width is not None and width < 0:
                raise fail(number_of_line, f"the finger opening must be >= 0 mm, got {slots[2]!r}")
            gripper = "close" if value == GRIP_CLOSED_VALUE else "open"
            commands.append(JobCommand(kind, number_of_line, speed, gripper=gripper, held_code=code,
                                       width_mm=width))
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


