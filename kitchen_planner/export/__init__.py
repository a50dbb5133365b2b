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

from kitchen_planner.export.job_file import JobCommand, JobFile, job_joint_path, parse_job_file, write_job_file
from kitchen_planner.export.joint_map import CONTROLLER_AXES, DEFAULT_JOINT_MAP_PATH, AxisMap, JointMap, load_joint_map
from kitchen_planner.export.joint_stream import B_CAP_PERIOD_S, sample_plan, write_joint_stream
from kitchen_planner.export.pacscript import PACSCRIPT_SETUP, write_pacscript
from kitchen_planner.export.plan_path import DEFAULT_SPEED_PERCENT, VERIFIER_STEP_DEG, plan_joint_path, validate_plan
from kitchen_planner.export.trajectory_json import load_trajectory_json, write_trajectory_json

__all__ = [
    "AxisMap", "JointMap", "load_joint_map", "DEFAULT_JOINT_MAP_PATH", "CONTROLLER_AXES", "VERIFIER_STEP_DEG",
    "B_CAP_PERIOD_S", "DEFAULT_SPEED_PERCENT", "PACSCRIPT_SETUP", "validate_plan", "plan_joint_path",
    "JobCommand", "JobFile", "write_job_file", "parse_job_file", "job_joint_path", "write_pacscript",
    "sample_plan", "write_joint_stream", "write_trajectory_json", "load_trajectory_json",
]
