"""DENSO PacScript (``.pcs``, ASCII, for the RC8 controller).

    ``'!TITLE``, comments naming the plan, then ``Sub Main``: ``TakeArm Keep = 0``, ``Motor On``, the job file's
    points as ``Move P, @P J(j1, ..., j6), Speed = s`` (pass through: the verifier found room for the corner the
    controller may cut) or ``Move P, @0 J(...), Speed = s`` (exact stop: events, ends, and where there is no
    room), each with the speed that reproduces the plan's timing; events as ``Call GripperClose("F0", w)`` /
    ``Call GripperOpen(w)`` (finger opening w mm; or ``Set IO[n]`` / ``Reset IO[n]`` plus a settle ``Delay``
    when ``gripper_io`` is given), ``Delay ms`` for waits, ``Call ChangeInstrument("heater=low")`` for changes,
    ``GiveArm``, ``End Sub``.  The text is parsed back (``@P``/``@0``, angles, grips) and verified before it is
    written.  What the user must set up on the controller is written at the top of the program
    (:data:`PACSCRIPT_SETUP`).  Non-ASCII text (the recipe's name) is written as ``\\uXXXX`` escapes in comments.
    The controller takes the file name as the program name: give it a short alphanumeric name (``pancake.pcs``).
    ``verify=False``: the dense unverified form (every sample, ``@0``, one speed).

"""

from __future__ import annotations

import os
import re
from pathlib import Path


from kitchen_planner.errors import ExportError
from kitchen_planner.files import write_text_atomically
from kitchen_planner.types import Plan
from kitchen_planner.export.joint_map import JointMap, _joint_map
from kitchen_planner.export.program import controller_program, resolve_verifier, verify_written
from kitchen_planner.export.sparse import DEFAULT_CORRIDOR_DEG
from kitchen_planner.export.plan_path import (DEFAULT_SPEED_PERCENT, JOB_ANGLE_DECIMALS, VERIFIER_STEP_DEG,
    _actions, _check_max_step, _check_speed, _number, _segment_label, validate_plan)


PACSCRIPT_SETUP = (
    "Before running, on the controller:",
    "- check the joint map (models/controller/vp6242_joint_map.yaml) against the teach pendant, axis by axis;",
    "- provide the programs GripperOpen(width_mm As Single), GripperClose(code As String, width_mm As Single)",
    "  and ChangeInstrument(command As String) that drive the fingers to the given opening and the instruments",
    "  (heater), or export with gripper_io=n for Set/Reset IO[n];",
    "- start from a clear cell: the first Move goes straight from wherever the arm is to the plan's start;",
    "- run first at low external speed (ExtSpeed) and watch: Speed = s is the internal speed in percent.",
)




# --------------------------------------------------------------------------
# PacScript


def _ascii(text: str) -> str:
    return str(text).replace("\n", " ").encode("ascii", "backslashreplace").decode("ascii")


_MOVE = re.compile(r"^\s*Move P, @(0|P) J\(([^)]*)\), Speed = (\d+)")
_GRIP = re.compile(r"^\s*(?:Call GripperClose\(\"[^\"]*\"(?:, ([0-9.]+))?\)|Call GripperOpen(?:\(([0-9.]+)\))?|Set IO\[\d+\]|Reset IO\[\d+\])")


def pacscript_text(plan: Plan, *, joint_map: JointMap | str | os.PathLike | None = None,
                   speed: int = DEFAULT_SPEED_PERCENT, max_step_deg: float = VERIFIER_STEP_DEG,
                   gripper_io: int | None = None, gripper_settle_ms: int = 500, verify=True,
                   corridor_deg: float = DEFAULT_CORRIDOR_DEG):
    """The program's text and the verifier's report of the path parsed back from it (None when unverified)."""
    validate_plan(plan)
    speed = _check_speed(speed)
    if gripper_io is not None and (isinstance(gripper_io, bool) or not isinstance(gripper_io, int) or gripper_io < 0):
        raise ExportError(f"gripper_io must be an output number >= 0, got {gripper_io!r}", code="E712")
    if isinstance(gripper_settle_ms, bool) or not isinstance(gripper_settle_ms, int) or gripper_settle_ms < 0:
        raise ExportError(f"gripper_settle_ms must be an integer >= 0, got {gripper_settle_ms!r}", code="E712")
    jm = _joint_map(joint_map)
    step = _check_max_step(max_step_deg)
    if verify is False:
        actions = _actions(plan, jm, step)
        program = None
        summary = f"' {sum(1 for a in actions if a.joints_deg is not None)} exact-stop points (@0), at most " \
                  f"{step:.3f} deg of any axis apart, on the checked path (unverified dense export)."
    else:
        verifier = resolve_verifier(plan, verify)
        program = controller_program(plan, jm, verifier, corridor_deg=corridor_deg)
        actions = list(program.actions)
        moves = [a for a in actions if a.joints_deg is not None]
        blends = sum(1 for a in moves if a.blend)
        summary = (f"' {len(moves)} points, PTP (joint-linear) between them: {blends} pass-through (@P) where the "
                   f"verifier found room for the corner, {len(moves) - blends} exact stops (@0); Speed = the "
                   "percentage of the joint speed limits that reproduces the retimed trajectory's timing.")
    out = [
        f"'!TITLE \"kitchen_planner {_ascii(plan.recipe).replace(chr(34), chr(39))}\"",
        "' Generated by kitchen_planner.export.write_pacscript from a verified plan; do not edit by hand.",
        f"' Recipe: {_ascii(plan.recipe)}",
        f"' Layout: {_ascii(Path(plan.layout).name)}",
        summary,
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
            move_speed = speed if (action.kind == "home" or program is None) else action.speed
            mode = "P" if getattr(action, "blend", False) else "0"
            out.append(f"    Move P, @{mode} J({joints}), Speed = {move_speed}{note}")
        elif action.kind == "grip":
            width = getattr(action, "width_m", None)
            if gripper_io is None:
                if width is None:
                    out.append(f"    Call GripperClose(\"{action.held_code or ''}\")" if action.gripper == "close"
                               else "    Call GripperOpen")
                else:
                    out.append(f"    Call GripperClose(\"{action.held_code or ''}\", {width * 1000.0:.1f})"
                               if action.gripper == "close" else f"    Call GripperOpen({width * 1000.0:.1f})")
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
    text = "".join(f"{line}\n" for line in out)
    if program is None:
        return text, None
    moves_deg, blends, grips = [], [], []
    for line in text.splitlines():
        move = _MOVE.match(line)
        if move:
            moves_deg.append(tuple(float(v) for v in move.group(2).split(",")))
            blends.append(move.group(1) == "P")
            continue
        grip = _GRIP.match(line)
        if grip:
            closing = "GripperClose" in line or line.strip().startswith("Set IO")
            width = grip.group(1) if closing else grip.group(2)
            grips.append(("close" if closing else "open", float(width) / 1000.0 if width else None))
    report = verify_written(program, moves_deg, blends, grips, jm, plan.joint_names, verifier)
    return text, report


def write_pacscript(plan: Plan, path: str | os.PathLike, *, joint_map: JointMap | str | os.PathLike | None = None,
                    speed: int = DEFAULT_SPEED_PERCENT, max_step_deg: float = VERIFIER_STEP_DEG,
                    gripper_io: int | None = None, gripper_settle_ms: int = 500, verify=True,
                    corridor_deg: float = DEFAULT_CORRIDOR_DEG) -> Path:
    """Write a DENSO PacScript program (module docstring), verified as written; returns the path.

    ``gripper_io``: None calls the user programs GripperOpen(width) / GripperClose(code, width); an output number
    n sets IO[n] to close and resets it to open, then waits ``gripper_settle_ms`` (ms).
    """
    text, _ = pacscript_text(plan, joint_map=joint_map, speed=speed, max_step_deg=max_step_deg, gripper_io=gripper_io,
                             gripper_settle_ms=gripper_settle_ms, verify=verify, corridor_deg=corridor_deg)
    return write_text_atomically(path, text, encoding="ascii")
