"""The frozen values of motion planning: the object database, resolved tasks and the plan.

Drake-free: what planning produces and export and the command line read.  Also importable from
:mod:`kitchen_planner.types` (``from kitchen_planner.types import Plan``); kept apart so that recipe
analysis, which never builds them, does not pay for creating their classes.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # pragma: no cover
    import numpy as np


# --------------------------------------------------------------------------
# The object database (paper Table 3)

Pose = tuple[float, float, float, float]  # x, y, z (m), yaw (rad)


@dataclass(frozen=True)
class ObjectState:
    """One row of the object database (paper Table 3).

    ``code`` is the motion code the job file names it by (``U0``, ``T1``; an
    ingredient bowl carries its ingredient's code, ``F0``/``A0``).  ``pose`` is
    x, y, z (m) and yaw (rad) of its model frame in the world.  ``grasp``
    names the frame it is held by when ``held``.  ``contents`` lists the
    ingredients and intermediate products in it, ``heat`` the heat id of a
    heater (None when it is not a heater or was never switched on),
    ``support`` the object it stands on.
    """

    name: str
    code: str
    code_type: str
    vocab_word: str | None
    pose: Pose
    role: str
    held: bool = False
    grasp: str | None = None
    contents: tuple[str, ...] = ()
    heat: str | None = None
    last_operation: str | None = None
    support: str | None = None


@dataclass(frozen=True)
class ResolvedTask:
    """A task with every object named: what the database filled in is in ``filled``.

    ``sources`` are the objects whose contents move (ingredient bowls or a
    container holding an intermediate product), ``foods`` what moves, ``target``
    where it goes or where the operation happens, ``tool`` the hand tool,
    ``heater`` the heater involved, ``heat`` the heat id to set (None: keep),
    ``duration_s`` the wait (s, None when the recipe gives none).
    ``executable`` is False with a ``reason`` when the robot cannot do it.
    """

    step: int
    index: int
    operation: str
    sources: tuple[str, ...] = ()
    foods: tuple[str, ...] = ()
    target: str | None = None
    tool: str | None = None
    heater: str | None = None
    heat: str | None = None
    duration_s: float | None = None
    modifiers: tuple[str, ...] = ()
    filled: tuple[str, ...] = ()
    executable: bool = True
    reason: str = ""


@dataclass(frozen=True)
class SkippedTask:
    """A task the robot cannot carry out, with the reason (spec section 3: motion `none`)."""

    step: int
    task: int
    operation: str
    reason: str


@dataclass(frozen=True, eq=False)
class PlanSegment:
    """One primitive of the plan: a stretch of joint motion or an event.

    ``times`` (s, from the start of the plan, increasing) and ``positions``
    (rad, shape (N, 6), model joint order) sample the checked path; an event
    (grip, wait, change) has a single sample.  Arrays are read-only.
    """

    step: int  # the recipe step the primitive serves
    task: int  # index of the task within its step
    operation: str  # canonical operation id
    primitive: str  # home, move, grab, release, pour, add, mix, flip, wait, change
    times: "np.ndarray"
    positions: "np.ndarray"
    gripper: str | None = None  # "open" / "close" for grip events
    held_code: str | None = None  # the held object's code, e.g. "U0", "T1", "F0"
    wait_s: float = 0.0  # pause length for wait events, s
    change: str | None = None  # instrument command for change events, e.g. "heater=low"


@dataclass(frozen=True, eq=False)
class FoodTrack:
    """A food body's poses over the plan (a pancake poured, turned over, served): ``name`` (its model instance),
    ``model_url``, ``surfaces`` (time s, object it rests on, or "" while carried), and ``times`` (s, increasing,
    from its appearance) with ``poses`` (N x 4 x 4, its model frame in the world).  Arrays are read-only."""

    name: str
    model_url: str
    times: "np.ndarray"
    poses: "np.ndarray"
    surfaces: tuple[tuple[float, str], ...] = ()


@dataclass(frozen=True, eq=False)
class Plan:
    recipe: str
    layout: str
    joint_names: tuple[str, ...]
    segments: tuple[PlanSegment, ...]
    skipped: tuple[SkippedTask, ...] = ()
    foods: tuple[FoodTrack, ...] = ()  # food bodies (planning/food.py); exporters ignore them
