"""Plan -> files a DENSO VP-6242 can run: the paper's job file, PacScript, an 8 ms joint stream, JSON.

Export reads a :class:`~kitchen_planner.types.Plan` (numpy; the verified export imports Drake for the verifier,
the dense ``verify=False`` form and the JSON do not).  Every writer checks the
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

What the controller executes (``verify=True``, the default; :mod:`kitchen_planner.export.sparse`)
    The job file and PacScript command the fewest of the plan's timed samples for which the controller's own
    motion between consecutive points -- PTP, every joint linear from one point to the next (the job file's
    ``move``, PacScript's ``Move P, J(...)``) -- stays within ``corridor_deg`` (3 deg) of the planned samples it
    skips and passes the independent verifier (:mod:`kitchen_planner.verification`: its own model, a 10 mm
    clearance margin over the swept motion, held contents upright).  Each ``move`` carries the speed that
    reproduces the retimed trajectory's timing: DENSO's ``Speed``, the percentage of the joint speed limits at
    which the move's slowest axis covers its distance in the planned duration (``ceil(100 max_j(|dq_j| /
    v_max_j) / T)``).  PacScript blends through a point (``@P``) where the verifier finds room for the corner the
    controller may cut, and stops exactly (``@0``) at events, at the ends and everywhere else.  The exporter
    builds the whole text, parses it back, maps the parsed angles through the joint map and verifies that path
    (:func:`kitchen_planner.export.program.verify_written`) before writing: a violation is an ExportError
    (E731-E739) naming step, primitive and time, and nothing is written.  The verifier comes from
    :func:`~kitchen_planner.planning.verify.verify_plan` (which remembers it for the plan), from ``verify=`` (a
    Verifier), or from the layout file ``plan.layout``.  ``verify=False`` writes the older dense, unverified form
    (every sample, points at most ``max_step_deg`` apart, one speed) for plans whose kitchen is not at hand.

The job file (the paper's Fig. 6 and Fig. 9), UTF-8, ``\n`` line ends::

    process=N                                   N = the number of command lines that follow
    home,j1,j2,j3,j4,j5,j6,speed                always the first command: the plan's first configuration
    move,j1,j2,j3,j4,j5,j6,speed                one point; speed = the move's DENSO speed (%)
    grip,1.000,F0,w,0.000,0.000,0.000,speed     close on F0; w = the finger opening after closing (mm)
    grip,0.000,,w,0.000,0.000,0.000,speed       open to w mm; the hand holds nothing, so the code slot is empty
    wait,2.000,0.000,0.000,0.000,0.000,0.000,speed          pause 2.000 s
    change,heater=low,0.000,0.000,0.000,0.000,0.000,speed   operate an instrument (instrument=value)

    Angles are controller degrees with 3 decimals; ``speed`` an integer percentage (non-move lines and ``home``
    carry the ``speed`` option, Fig. 9's 30).  Our reading of Fig. 9: every command has the same shape, a name,
    six value slots and the speed.  ``grip`` puts the hand state in the first slot (1.000 closed, 0.000 open),
    the code of the object held after the command in the second (empty when open, as in Fig. 9's
    ``grip,0.000,,...``) and the finger opening in the third, mm (Fig. 9 has 0.000 there, read as "not given"; we
    write where the fingers stop on the grasped object in the verifier's articulated gripper, and the full open
    width, which the verifier checks as written: docs/clearance.md, "Fingers"); ``wait`` puts its
    seconds in the first slot; ``change`` puts ``instrument=value`` in the first slot.  Fig. 9's close line has
    six zeros after ``F0``, two more than its open line: we read that as a misprint, write four, and accept both.
    ``home`` is the configuration the plan starts from.  The job file's ``move`` is read as a PTP move that
    stops at each point (the paper's format has no blending), so its path is the verified polyline.

PacScript (``.pcs``, ASCII, for the RC8 controller)
    ``'!TITLE``, comments naming the plan, then ``Sub Main``: ``TakeArm Keep = 0``, ``Motor On``, the same points
    as the job file as ``Move P, @P J(j1, ..., j6), Speed = s`` or ``Move P, @0 J(...), Speed = s``, events as
    ``Call GripperClose("F0", w)`` / ``Call GripperOpen(w)`` (w mm; or ``Set IO[n]`` / ``Reset IO[n]`` plus a
    settle ``Delay`` when ``gripper_io`` is given), ``Delay ms`` for waits, ``Call ChangeInstrument("heater=low")``
    for changes, ``GiveArm``, ``End Sub``.  What the user must set up on the controller is written at the top of
    the program (:data:`PACSCRIPT_SETUP`).  Non-ASCII text is written as ``\\uXXXX`` escapes in comments.

Joint stream (CSV)
    ``t,J1,J2,J3,J4,J5,J6``: one row every ``period_s`` (default 0.008 s, what b-CAP slave mode takes), sampled
    from the timed trajectory rebuilt as clamped cubic splines through the plan's samples
    (:mod:`kitchen_planner.export.timing`), slowed where a spline would leave the velocity or acceleration
    limits, and checked (velocity, acceleration, jerk) before it is written.  t in s, angles in controller
    degrees, 6 decimals.  Joints only: grip and change events are in the JSON.

Trajectory JSON
    ``{"format": "kitchen_planner.trajectory", "version": 1, "units": ..., "recipe", "layout",
    "joint_names", "segments": [{step, task, operation, primitive, times (s), positions (rad, N x 6), gripper,
    held_code, wait_s, change}, ...], "skipped": [{step, task, operation, reason}, ...]}``, one segment a line,
    floats as Python's shortest round-trip repr, so :func:`load_trajectory_json` gives the plan back exactly.

Error codes (ExportError): E710 joint map file, E711 malformed plan, E712 bad option, E713 controller limit,
E714 write failed, E720 job file syntax, E721 trajectory JSON syntax; E731-E739 the verifier
(:mod:`kitchen_planner.verification`).
"""

from kitchen_planner.export.job_file import (JobCommand, JobFile, job_file_text, job_joint_path, parse_job_file,
    parse_job_text, write_job_file)
from kitchen_planner.export.joint_map import CONTROLLER_AXES, DEFAULT_JOINT_MAP_PATH, AxisMap, JointMap, load_joint_map
from kitchen_planner.export.joint_stream import B_CAP_PERIOD_S, sample_plan, stream_rows, write_joint_stream
from kitchen_planner.export.pacscript import PACSCRIPT_SETUP, pacscript_text, write_pacscript
from kitchen_planner.export.plan_path import DEFAULT_SPEED_PERCENT, VERIFIER_STEP_DEG, plan_joint_path, validate_plan
from kitchen_planner.export.trajectory_json import load_trajectory_json, write_trajectory_json

__all__ = [
    "AxisMap", "JointMap", "load_joint_map", "DEFAULT_JOINT_MAP_PATH", "CONTROLLER_AXES", "VERIFIER_STEP_DEG",
    "B_CAP_PERIOD_S", "DEFAULT_SPEED_PERCENT", "PACSCRIPT_SETUP", "validate_plan", "plan_joint_path",
    "JobCommand", "JobFile", "write_job_file", "parse_job_file", "job_joint_path", "write_pacscript",
    "sample_plan", "write_joint_stream", "write_trajectory_json", "load_trajectory_json",
    "job_file_text", "parse_job_text", "pacscript_text", "stream_rows",
]
