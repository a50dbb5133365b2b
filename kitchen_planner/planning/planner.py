"""Plan a whole recipe: analysis + layout -> :class:`kitchen_planner.types.Plan`.

Pipeline: validate the layout (SceneError before any planning), fill in the
object database and resolve every task (kitchen_planner.planning.objects), turn tasks
into primitives (motion_library), then for each motion primitive solve IK for
its key poses (ik) and join them: the straight joint line with a trapezoidal
time-optimal profile wherever it passes the checks (collision at the dense step,
clearance, upright), else a sampled path (RRT-Connect's simplified polyline,
at rest at each vertex; trajectory optimisation first for an upright held container), then the
straight moves inside a primitive blended into one where that passes the same
checks and the verifier's timing bounds.  A held object is welded to the
gripper in its own scene (scene.build_scene(held=...)), so it is part of every
collision check.

Deterministic: every random choice comes from one generator seeded with
``PlannerOptions.seed`` and every budget is a count (solver iterations,
RRT-Connect iterations, seeds, retries), never a time: the same analysis,
layout and options give identical arrays on a quiet or a loaded machine.  One exception bounds the rare search
that would run for many minutes: a budget per move, per task and per plan (``PlannerOptions.move_budget_s``,
``task_budget_s``, ``plan_budget_s``) in CPU seconds of the planning thread (ik.budget_clock), which the machine's
load does not stretch; a move that runs out of it fails with E607 and its reason.

:func:`plan_verified` plans and verifies; with ``skip_unplannable`` a task the verifier refuses is skipped with the
refusal's coded reason and the tasks after it planned again from where it began (:class:`_RecipeRun`).
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from pydrake.math import RigidTransform
from pydrake.trajectories import PiecewisePolynomial
from pydrake.multibody.inverse_kinematics import AngleBetweenVectorsConstraint

from kitchen_planner.errors import ExportError, PlanningError
from kitchen_planner.planning.objects import ObjectDatabase, is_prerequisite, resolve_recipe
from kitchen_planner.planning.procedure import TaskStatus, task_statuses
from kitchen_planner.verification.timing import check_timed_samples
from kitchen_planner.types import Plan, PlanSegment, RecipeAnalysis, SkippedTask
from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.clearance import TASK_CONTACT_PRIMITIVES, apply_pair_bounds
from kitchen_planner.planning.food import FoodTracker, onto_blade
from kitchen_planner.planning.ik import (BUDGET_CODE, AngleConstraint, IkOptions, IkTarget, budget_clock,
                                         cartesian_chain, past, solve_ik)
from kitchen_planner.planning.layout import Layout
from kitchen_planner.planning.scene import KitchenScene, build_scene, validate_layout
from kitchen_planner.planning.trajectory import (TrajectoryOptions, check_polyline, clearance_bound,
                                                 clearance_influence_m, collision_free, densify,
                                                 optimise_path, retime_toppra, straight_segment)

#: Key poses and free transits keep a held container this much more upright than the verified limit (rad).
UPRIGHT_PLANNING_MARGIN_RAD = library.UPRIGHT_MARGIN_RAD
#: The re-check of a path refuses it past the limit itself (rad): it is planned UPRIGHT_PLANNING_MARGIN_RAD inside.
UPRIGHT_CHECK_TOLERANCE_RAD = 0.0
#: Toppra's grid on a blended move (at least): its curvature changes quickly between key poses.
BLEND_GRID_POINTS = 400
#: Fractions of the acceleration limit a curved path is retimed at, in turn, until its samples keep the limit.
BLEND_ACCELERATION_SCALES = (1.0, 0.8, 0.6)
#: Time the gripper takes to open or close (s).
GRIP_TIME_S = 0.5
#: Objects are set down this far above where they stood, so that IK tolerance never presses them into
#: their support (m).
PLACE_CLEARANCE_M = 0.003
#: Scenes with nothing held kept for kitchen states met again (RecipePlanner._rebuild_scenes; cleared when full).
BASE_SCENES_KEPT = 8
#: Poses a second of a carried food body's track (Plan.foods, drawn by the viewer).
FOOD_SAMPLES_PER_S = 10
#: Heights (m) above the higher end of an upright carry at which :meth:`RecipePlanner._raised_turn` tries to turn the
#: arm round the base, lowest first: above a pot's rim (0.135 m on its burner) with a held cup hanging below the TCP,
#: up to over the oven's top (0.38 m) with its tray held by the handle (puripuri-6's tray, carried from behind the
#: robot the long way round to the oven's opening: clear at 0.24 m above the lift, not at 0.18 m).
RAISED_TURN_HEIGHTS_M = (0.06, 0.12, 0.18, 0.24)
#: Position (m) and orientation (rad, tightest first) tolerances of the raised poses: waypoints in open space, not
#: contacts, but a carry's start is often at the planner's upright limit less its margin (14.5 deg): at 0.02 rad the
#: raised pose tilted the cup 15.6 deg, past the limit (puripuri-4's cups to over the pot), at 0.002 rad 14.6-14.7
#: deg; the tray raised 0.24 m over the oven has a pose at 0.02 rad only.
RAISED_TURN_TOLERANCE_M = 0.004
RAISED_TURN_THETAS_RAD = (0.002, 0.02)
#: ... and of the goal's TCP pose solved again on the raised route's branch (m, rad): the same pose as the key
#: pose's own solution to well inside a key pose's tolerance (4 mm at a free transit's end).
RAISED_TURN_END_TOLERANCE_M = 0.0005
RAISED_TURN_END_THETA_RAD = 0.002
#: ... which is another branch of the arm, not the goal's configuration with a joint turned a whole turn, when some
#: joint differs by more than this modulo 2 pi (rad).
RAISED_TURN_SAME_ARM_RAD = 0.05
#: A held object is set down within this rotation of where it stood (rad).
SET_DOWN_ORIENTATION_TOLERANCE_RAD = 0.003

Progress = Callable[[int, int, str], None]


@dataclass(frozen=True)
class PlannerOptions:
    """Planner settings; ``seed`` seeds every random choice (IK seeds, perturbed guesses, RRT-Connect)."""

    seed: int = 0
    ik: IkOptions = field(default_factory=IkOptions)
    trajectory: TrajectoryOptions = field(default_factory=TrajectoryOptions)
    upright_limit_rad: float = library.UPRIGHT_LIMIT_RAD
    validate: bool = True
    collision_padding_m: float = 0.001  # the planner's checks keep this margin; verification uses none
    skip_unplannable: bool = False  # a task that cannot be planned is skipped (its reason given), not fatal
    blend_key_poses: bool = True  # a primitive's straight moves joined into one, at rest only at its ends, if it checks
    #: Budget of one move (a key pose's IK and the path to it) (CPU s of the planning thread, ik.budget_clock, as
    #: every budget below; None: none).  The count budgets (seeds, solver and RRT-Connect iterations) decide every
    #: move of a normal plan, the same under any load; this one bounds the rare search that would run for many
    #: minutes (a collision solve that cannot succeed from any seed): past it the move fails with E607 and its reason,
    #: and with ``skip_unplannable`` its task is skipped.
    move_budget_s: float | None = 90.0
    #: ... and of one task, all its moves together (s; None: none): a stir of a dozen key poses, each just inside the
    #: move budget, would otherwise run for a quarter of an hour.
    task_budget_s: float | None = 240.0
    #: ... and of the whole plan (s; None: none): a recipe of many tasks, each just inside its budget, would otherwise
    #: run for hours.  Past it the move being planned fails with E607 naming its step, task, primitive and key pose:
    #: without ``skip_unplannable`` the plan ends with that error; with it, that task and every later executable task
    #: are skipped with that reason and the plan so far is kept (the robot does the recipe's first part).
    plan_budget_s: float | None = 1200.0


@dataclass(frozen=True, eq=False)
class Transit:
    """One free transit (for benchmarks): held object, ends (rad), planning wall time including retiming (s),
    retimed duration (s), method (straight, rrt-smooth, rrt-path, kto, ...)."""

    held: str | None
    q0: np.ndarray
    q1: np.ndarray
    planning_time_s: float
    duration_s: float
    method: str


@dataclass(frozen=True)
class _Placement:
    """A held object's fixed relation to the TCP, computed when it is grasped."""

    X_TO: RigidTransform  # object model frame in the TCP frame
    R_TO: np.ndarray  # its rotation, 3x3
    frames_T: dict  # frame name -> X_T<frame>
    role: str


class _FrameQuery(library.FrameQuery):
    def __init__(self, scene: KitchenScene, planner: "RecipePlanner | None" = None):
        self.scene = scene
        self.planner = planner

    def model_name(self, obj: str) -> str | None:
        names = {o.name: o.model_name for o in self.scene.layout.objects}
        return names.get(obj)

    def food_on(self, surface: str) -> str | None:
        return self.planner.food.on(surface) if self.planner is not None else None

    def has_frame(self, obj: str, frame: str) -> bool:
        instance = self.scene.plant.GetModelInstanceByName(obj)
        return self.scene.plant.HasFrameNamed(frame, instance)

    def vertical_distance(self, obj: str, frame_a: str, frame_b: str) -> float | None:
        if not (self.has_frame(obj, frame_a) and self.has_frame(obj, frame_b)):
            return None
        return float(self.scene.frame_pose(obj, frame_b).translation()[2]
                     - self.scene.frame_pose(obj, frame_a).translation()[2])

    def height(self, obj: str, frame: str) -> float | None:
        return float(self.scene.frame_pose(obj, frame).translation()[2]) if self.has_frame(obj, frame) else None

    def horizontal_distance(self, obj: str, frame_a: str, frame_b: str) -> float | None:
        if not (self.has_frame(obj, frame_a) and self.has_frame(obj, frame_b)):
            return None
        a = self.scene.frame_pose(obj, frame_a).translation()
        b = self.scene.frame_pose(obj, frame_b).translation()
        return float(np.hypot(*(b - a)[:2]))


_UP = np.array([0.0, 0.0, 1.0])
#: Tolerance round a held tool's tilted pose (ladle or turner pouring) (rad).
TOOL_TILT_TOLERANCE_RAD = math.radians(10.0)


@dataclass(frozen=True, eq=False)
class _OrientationQuery:
    """What an orientation rule reads: the key pose, the held object's placement, the reference frame."""

    key: library.KeyPose
    held: str | None
    placement: "_Placement | None"
    X_WF: RigidTransform
    planner: "RecipePlanner"
    q_previous: np.ndarray

    def tip_z_T(self) -> np.ndarray:
        return self.placement.frames_T["tip"].rotation().matrix()[:, 2]

    def degrees(self) -> str:
        return f"{math.degrees(self.key.angle_rad):.0f} deg"


def _frame_orientation(q: _OrientationQuery):
    """The TCP along the reference frame; for the held object's own frame (setting it down where it stood), the
    TCP where it holds the object when that frame is back in place (the grasp as it actually closed)."""
    if q.held is not None and q.key.reference == q.held and q.key.frame in q.placement.frames_T:
        return q.X_WF.rotation() @ q.placement.frames_T[q.key.frame].rotation().inverse(), []
    return q.X_WF.rotation(), []


def _keep_orientation(q: _OrientationQuery):
    return q.planner.base.tcp_pose(q.q_previous).rotation(), []


def _upright(q: _OrientationQuery):
    limit = q.planner.options.upright_limit_rad - UPRIGHT_PLANNING_MARGIN_RAD  # the paths' limit: see _path
    return None, [AngleConstraint(_UP, q.placement.R_TO[:, 2], 0.0, limit,
                                  f"{q.held} upright within {math.degrees(limit):.0f} deg")]


def _tilt(q: _OrientationQuery):
    """The container tilted by ``angle_rad``, its spout the lowest point of the rim."""
    z_T = q.placement.R_TO[:, 2]
    tol = library.POUR_TILT_TOLERANCE_RAD
    angles = [AngleConstraint(_UP, z_T, q.key.angle_rad - tol, q.key.angle_rad + tol,
                              f"{q.held} tilted {q.degrees()}")]
    spout = q.placement.frames_T.get("spout")
    centre = q.placement.frames_T.get("rim") or q.placement.frames_T.get("centre")
    if spout is not None and centre is not None:
        d_T = spout.translation() - centre.translation()
        d_T = d_T - z_T * float(d_T @ z_T)
        if np.linalg.norm(d_T) > 1e-6:
            off = abs(math.pi / 2 - q.key.angle_rad)
            angles.append(AngleConstraint(-_UP, d_T, max(0.0, off - tol), off + tol, f"{q.held} spout lowest"))
    return None, angles


def _tip_down(q: _OrientationQuery):
    tip = q.placement.frames_T["tip"].translation()
    return None, [AngleConstraint(-_UP, tip / np.linalg.norm(tip), 0.0, q.key.angle_rad,
                                  f"{q.held} tip down within {q.degrees()}")]


def _lean(q: _OrientationQuery):
    """The held tool leaning ``angle_rad`` from vertical (tip below the hand), its blade's width level."""
    tip = q.placement.frames_T["tip"]
    axis = tip.translation() / np.linalg.norm(tip.translation())
    lean, roll = library.STIR_LEAN_TOLERANCE_RAD, library.STIR_BLADE_ROLL_RAD
    return None, [AngleConstraint(-_UP, axis, max(0.0, q.key.angle_rad - lean), q.key.angle_rad + lean,
                                  f"{q.held} leaning {q.degrees()}"),
                  AngleConstraint(_UP, tip.rotation().matrix()[:, 1], math.pi / 2 - roll, math.pi / 2 + roll,
                                  f"{q.held} blade width level")]


def _flat(q: _OrientationQuery):
    return None, [AngleConstraint(_UP, q.tip_z_T(), 0.0, q.key.angle_rad, f"{q.held} blade/cup level")]


def _flipped(q: _OrientationQuery):
    return None, [AngleConstraint(-_UP, q.tip_z_T(), 0.0, q.key.angle_rad, f"{q.held} turned over")]


def _tool_tilt(q: _OrientationQuery):
    tol = TOOL_TILT_TOLERANCE_RAD
    return None, [AngleConstraint(_UP, q.tip_z_T(), q.key.angle_rad - tol, q.key.angle_rad + tol,
                                  f"{q.held} tilted {q.degrees()}")]


def _free(q: _OrientationQuery):
    return None, []


#: KeyPose.orientation -> rule giving (TCP rotation or None, angle constraints); one per library.ORIENTATIONS.
_ORIENTATION_RULES = {
    "frame": _frame_orientation, "keep": _keep_orientation, "upright": _upright, "tilt": _tilt,
    "tip_down": _tip_down, "lean": _lean, "flat": _flat, "flipped": _flipped, "tool_tilt": _tool_tilt, "free": _free,
}


class RecipePlanner:
    """Plans primitives one after another, keeping the current configuration and time."""

    def __init__(self, layout: Layout, options: PlannerOptions):
        self.layout = layout
        self.options = options
        self.rng = np.random.default_rng(options.seed)
        self.base = build_scene(layout, collision_padding=options.collision_padding_m)  # objects where they are now
        self.reference = self.base  # objects where the layout puts them (where they are set down again)
        self.current_layout = layout
        self.food = FoodTracker()  # food bodies: a pancake poured on the hot plate, turned over, served
        self.frames = _FrameQuery(self.reference, planner=self)
        self._held_scenes: dict[str, KitchenScene] = {}
        self._base_scenes: dict[tuple, KitchenScene] = {}  # kitchen state -> its scene with nothing held
        self._placements: dict[str, _Placement] = {}
        self._released: dict[str, RigidTransform] = {}  # object -> X_WO where the gripper last let go of it
        self.task_deadline: float | None = None  # budget_clock() at which the task being planned runs out
        self.plan_deadline: float | None = None  # ... and the whole plan
        self.q = np.asarray(self.base.q_home, float).copy()
        self.t = 0.0
        self.segments: list[PlanSegment] = []
        self.primitive_times: list[tuple[str, float]] = []  # (primitive name, planning wall time s)
        self.grasp_configurations: dict[str, np.ndarray] = {}  # object -> q at its last grasp
        self.methods: list[str] = []  # how each joint path was found: straight, rrt-smooth, rrt-path, kto, kto-rrt
        self.transits: list[Transit] = []

    # ------------------------------------------------------------ scenes and frames

    def placement(self, name: str) -> _Placement:
        """``name`` relative to the TCP: as grasped (:meth:`grasp`), else with its grasp frame at the TCP."""
        if name not in self._placements:
            self._placements[name] = self._placement_from(name, self.reference.frame_pose(name, "grasp"))
        return self._placements[name]

    def _placement_from(self, name: str, X_WT: RigidTransform) -> _Placement:
        """The object's frames relative to a TCP at X_WT, the object standing where the layout puts it."""
        plant = self.reference.plant
        instance = plant.GetModelInstanceByName(name)
        body = plant.GetBodyByName("body", instance)
        X_WO_layout = body.EvalPoseInWorld(self.reference.plant_context())
        X_WO = self._released.get(name, X_WO_layout)  # where it was last set down, else where the layout has it
        X_TW = X_WT.inverse() @ X_WO @ X_WO_layout.inverse()  # frames move with the body
        X_TO = X_TW @ X_WO_layout
        frames = {frame_name: X_TW @ self.reference.frame_pose(name, frame_name)
                  for frame_name in ("grasp", "rim", "spout", "centre", "handle", "tip", "body")
                  if plant.HasFrameNamed(frame_name, instance)}
        return _Placement(X_TO, X_TO.rotation().matrix(), frames, self.layout.object(name).role)

    def grasp(self, name: str, q: np.ndarray) -> None:
        """The gripper closes on ``name`` at q: from now on it is held where the TCP actually is at q (IK leaves
        the TCP up to its tolerance from the grasp frame), the pose the verifier derives from the same grasp."""
        self.grasp_configurations[name] = np.asarray(q, float).copy()
        self._placements[name] = self._placement_from(name, self.base.tcp_pose(q))
        self._held_scenes.pop(name, None)
        resting = self.food.resting_on(name)  # a food body in a container lifted with it rides in it
        if resting:
            X_WH = self.base.frame_pose(name, "body")
            for food in resting:
                self.food.load(food, name, X_WH, self.food.pose(food), self.t)
            self._rebuild_scenes()

    def release(self, name: str, q: np.ndarray) -> None:
        """The gripper opens at q: ``name`` stays where the TCP holds it (for its next grasp, and in the collision
        scenes from now on: the set-down leaves it up to PLACE_CLEARANCE_M above where it stood)."""
        X_WO = self.base.tcp_pose(q) @ self.placement(name).X_TO
        carried = self.food.carried_by(name)
        if carried:  # what rode in the container rests in it where it is set down
            X_WH = self.scene_for(name).frame_pose(name, "body", q)
            for food in carried:
                self.food.put_down(food, X_WH, self.t)
        self._released[name] = X_WO
        R = X_WO.rotation().matrix()
        pose = (*X_WO.translation(), math.atan2(R[1, 0], R[0, 0]))  # upright within the set-down tolerance
        self._use_layout(self.current_layout.with_poses({name: pose}))

    def _use_layout(self, layout: Layout) -> None:
        """Collision scenes with the objects where ``layout`` has them (rebuilt only when that changes)."""
        if layout is self.current_layout and self.base is not None:
            return
        self.current_layout = layout
        self._rebuild_scenes()

    def _rebuild_scenes(self) -> None:
        """The collision scenes again, with the food bodies where they are now.  The scene with nothing held is
        kept for each state of the kitchen (objects and food bodies where they are): a state met again (a task
        abandoned at its checkpoint, a food body taken up and set back) takes the scene built for it."""
        foods = self.food.scene_bodies(None)
        key = (self.current_layout, tuple((f.name, f.model_url, _pose_bytes(f.X_WF), f.carried_by, _pose_bytes(f.X_HF))
                                          for f in foods))
        kept = self._base_scenes
        scene = kept.get(key)
        if scene is None:
            scene = build_scene(self.current_layout, collision_padding=self.options.collision_padding_m, foods=foods)
            if len(kept) >= BASE_SCENES_KEPT:
                kept.clear()
            kept[key] = scene
        self.base = scene
        self._held_scenes.clear()

    def scene_for(self, held: str | None) -> KitchenScene:
        if held is None:
            return self.base
        if held not in self._held_scenes:
            self._held_scenes[held] = build_scene(self.current_layout, held=(held, self.placement(held).X_TO),
                                                  collision_padding=self.options.collision_padding_m,
                                                  foods=self.food.scene_bodies(held))
        return self._held_scenes[held]

    # ------------------------------------------------------------ key poses

    def ik_target(self, key: library.KeyPose, held: str | None, q_previous: np.ndarray) -> IkTarget:
        # targets at other objects where they are now; the held object's own frames where it is set down again
        X_WF = (self.reference if key.reference == held else self.base).frame_pose(key.reference, key.frame)
        p_WQ = X_WF.translation() + np.asarray(key.offset_m) - key.approach_m * X_WF.rotation().matrix()[:, 2]
        if key.frame == "grasp" and key.approach_m == 0.0 and key.orientation == "frame":
            p_WQ = p_WQ + np.array([0.0, 0.0, PLACE_CLEARANCE_M])
        label = key.label
        if (key.moving == "tcp" and held is not None and key.reference == held and key.orientation == "frame"
                and key.frame in self.placement(held).frames_T):
            p_TQ = self.placement(held).frames_T[key.frame].translation()  # the held object's frame goes back
        elif key.moving == "tcp":
            p_TQ = np.zeros(3)
        else:
            if held is None:
                raise PlanningError(f"{label}: key pose moves frame {key.moving!r} of a held object, but nothing "
                                    "is held", code="E605")
            frames = self.placement(held).frames_T
            if key.moving not in frames:
                raise PlanningError(f"{label}: {held} has no frame {key.moving!r}", code="E605")
            p_TQ = frames[key.moving].translation()
        placement = self.placement(held) if held else None
        orient = _ORIENTATION_RULES[key.orientation]
        R_WT, angles = orient(_OrientationQuery(key, held, placement, X_WF, self, q_previous))
        tolerance = key.position_tolerance_m
        if key.frame == "grasp" and key.approach_m == 0.0:
            tolerance = min(tolerance, 0.001)
        theta = 0.03
        if held is not None and key.reference == held and key.orientation == "frame":
            # setting it down where it stood: the scenes keep it there, so the release must put it there closely
            # (a 0.03 rad error moves the far end of a 0.3 m ladle by 9 mm)
            theta = SET_DOWN_ORIENTATION_TOLERANCE_RAD
        return IkTarget(label, p_WQ, p_TQ, tolerance, R_WT, theta, tuple(angles))

    def up_axis_T(self, held: str) -> np.ndarray:
        """The held object's "up" in the TCP frame: a container's z axis, a tool's tip-frame z axis."""
        placement = self.placement(held)
        if placement.role == "tool" and "tip" in placement.frames_T:
            return placement.frames_T["tip"].rotation().matrix()[:, 2]
        return placement.R_TO[:, 2]

    def upright_path_constraints(self, scene: KitchenScene, held: str, limit_rad: float):
        """Constraints on every path point that keep ``held`` within ``limit_rad`` of upright (for KTO)."""
        context = scene.plant.GetMyMutableContextFromRoot(scene.diagram.CreateDefaultContext())
        constraint = AngleBetweenVectorsConstraint(scene.plant, scene.plant.world_frame(), np.array([0.0, 0.0, 1.0]),
                                                   scene.tcp, self.up_axis_T(held), 0.0, limit_rad, context)
        constraint.set_description(f"{held} upright within {math.degrees(limit_rad):.0f} deg")
        return constraint, context

    def tilt_along(self, held: str, positions: np.ndarray) -> float:
        """Largest tilt (rad) of ``held`` from upright along ``positions``."""
        z_T = self.up_axis_T(held)
        worst = 0.0
        for q in positions:
            z_W = self.base.tcp_pose(q).rotation().matrix() @ z_T
            worst = max(worst, math.acos(max(-1.0, min(1.0, float(z_W[2])))))
        return worst

    # ------------------------------------------------------------ checkpoints

    def checkpoint(self):
        """The planner's state between tasks (nothing held), to return to when a task cannot be planned."""
        return (self.q.copy(), self.t, len(self.segments), dict(self.grasp_configurations), dict(self._released),
                dict(self._placements), self.current_layout, self.food.copy())

    def restore(self, checkpoint) -> None:
        """Return to ``checkpoint``; it stays as it was, so it can be restored again (a task's first motion and its
        contents-only fallback both fail, a task refused after others were planned from it)."""
        q, t, segments, grasps, released, placements, layout, food = checkpoint
        had_food = bool(self.food.names())
        self.food = food.copy()  # planning on mutates the tracker: the checkpoint's own must not follow it
        self._use_layout(layout)
        if had_food or food.names():
            self._rebuild_scenes()
        self.q, self.t = q.copy(), t
        del self.segments[segments:]
        self.grasp_configurations = dict(grasps)
        self._released = dict(released)
        for name in set(self._placements) | set(placements):
            if self._placements.get(name) is not placements.get(name):
                self._held_scenes.pop(name, None)
        self._placements = dict(placements)

    # ------------------------------------------------------------ food bodies

    def food_event(self, primitive: library.Primitive) -> None:
        """A food body appears where a batter was poured, is taken on by the held tool's blade, or lands
        (planning/food.py); the collision scenes are rebuilt with it where it is now."""
        event = primitive.food_event
        if event.action == "appear":
            X_WS = self.base.frame_pose(event.surface, "centre")
            self.food.appear(event.food, event.model, event.surface, X_WS, self.t)
            self._rebuild_scenes()
            rim = self.base.frame_pose(event.food, "rim").translation()
            self.food.set_thickness(event.food, float(np.linalg.norm(rim - self.base.frame_pose(event.food, "centre")
                                                                     .translation())))
            return
        held = primitive.held
        if held is None:
            raise PlanningError(f"{event.action} of {event.food}: nothing is held", code="E605")
        scene = self.scene_for(held)
        X_WH = scene.frame_pose(held, "body", self.q)
        if event.action == "load":
            X_WF = onto_blade(self.food.pose(event.food), self.food.thickness(event.food),
                              scene.frame_pose(held, "tip", self.q), library.TURNER_BLADE_THICKNESS_M / 2)
            self.food.load(event.food, held, X_WH, X_WF, self.t)
        else:
            self.food.land(event.food, event.surface, self.base.frame_pose(event.surface, "centre"), X_WH, self.t)
        self._rebuild_scenes()

    def _follow_food(self, scene: KitchenScene, held: str | None, times: np.ndarray, positions: np.ndarray) -> None:
        """Poses of the food the held object carries along a motion (for Plan.foods), about every 0.1 s."""
        if not scene.carried_foods or len(times) == 0:
            return
        count = max(1, int(FOOD_SAMPLES_PER_S * (times[-1] - times[0])))
        picks = sorted(set(range(0, len(times), max(1, len(times) // count))) | {len(times) - 1})
        X_WHs = [scene.frame_pose(held, "body", positions[k]) for k in picks]
        for food in scene.carried_foods:
            self.food.follow(food, times[picks], X_WHs)

    # ------------------------------------------------------------ primitives

    def _event(self, step, task, operation, primitive: library.Primitive, held_code):
        segment = PlanSegment(step=step, task=task, operation=operation, primitive=primitive.name,
                              times=_readonly(np.array([self.t])), positions=_readonly(self.q[None, :].copy()),
                              gripper=primitive.grip, held_code=held_code, wait_s=primitive.wait_s,
                              change=primitive.change)
        self.segments.append(segment)
        if primitive.name in ("grab", "release"):
            self.t += GRIP_TIME_S
        elif primitive.name == "wait":
            self.t += primitive.wait_s

    def _check_upright(self, held: str | None, positions: np.ndarray, upright_limit: float | None, label: str) -> None:
        """The held object within ``upright_limit`` (rad) at every configuration 1 deg apart (as verified)."""
        if upright_limit is None or held is None:
            return
        tilt = self.tilt_along(held, densify(positions, math.radians(1.0)))
        if tilt > upright_limit + UPRIGHT_CHECK_TOLERANCE_RAD:
            raise PlanningError(f"{label}: the path tilts {held} {math.degrees(tilt):.1f} deg "
                                f"(limit {math.degrees(upright_limit):.0f} deg)", code="E602")

    def _passes_path_checks(self, scene, positions: np.ndarray, held: str | None, upright_limit: float | None,
                            reference: list[np.ndarray]) -> bool:
        """The acceptance test of a straight or blended move: free at the dense check step (batched checks),
        ``held`` within ``upright_limit`` (rad) and the clearance bound at every configuration 1 deg apart; the
        bound is the kitchen margin lowered to what the ``reference`` configurations (its ends, or the key
        configurations it passes through) have less 1 mm, as optimised paths are (:func:`clearance_bound`).

        A bound at or below 0 (the default: every pair at its own bound, the checker's padding) holds wherever
        the padded collision check passes (the checker's distances are net of padding), so the configurations
        1 deg apart are collision-checked with the rest (every one of them is in the dense set) instead of
        measured one by one."""
        options = self.options.trajectory
        dense = densify(positions, math.radians(1.0))
        if not collision_free(scene.collision_checker(), dense, options.check_step_rad):
            return False
        if upright_limit is not None and held is not None and self.tilt_along(held, dense) > upright_limit:
            return False
        if options.clearance.min_distance_m <= 0.0:
            return True  # clearance_bound() is at most min_distance_m: implied by the padded check above
        influence = clearance_influence_m(options.clearance)
        bound = clearance_bound(options, min(scene.min_distance(q, influence) for q in reference))
        return all(scene.min_distance(q, influence) >= bound for q in dense)

    def _samples_ok(self, scene, timed: tuple[np.ndarray, np.ndarray], check) -> bool:
        """Timed samples as exported (joined straight): within the verifier's velocity, acceleration and jerk
        bounds, free at the dense check step, ``check`` true at 1 deg."""
        times, positions = timed
        try:
            check_timed_samples(times, positions, scene.v_max, scene.a_max)
        except ExportError:
            return False
        if not collision_free(scene.collision_checker(), positions, self.options.trajectory.check_step_rad):
            return False
        return check is None or check(densify(positions, math.radians(1.0)))

    def _timed_result(self, scene, result, check, label: str):
        """(method, timed samples or None for the polyline joined straight) of :func:`optimise_path`'s result: the
        path retimed by Toppra, its samples checked as exported, else the polyline it follows, checked; E602 when
        neither passes."""
        options = self.options.trajectory
        method, timed = result.method, None
        if result.path is None:
            return method, None
        if result.method == "rrt-smooth":
            timed = _retime_within_limits(scene, result.path, options)
        else:
            timed = retime_toppra(scene, result.path, options, label=label)
        if timed is not None and not self._samples_ok(scene, timed, check):
            if result.waypoints is None:
                raise PlanningError(f"{label}: the retimed path's samples collide", code="E602")  # as exported
            timed = None
        if timed is None:  # the smoothed path fails: the polyline it follows, checked
            problem = check_polyline(scene.collision_checker(), result.waypoints, options, check)
            if problem is not None:
                raise PlanningError(f"{label}: no collision-free path ({problem})", code="E602")
            method = "rrt-path"
        return method, timed

    def _deadline(self) -> float | None:
        """The :func:`budget_clock` value at which a move started now runs out of its budget (None: no budget)."""
        budget = self.options.move_budget_s
        deadline = None if budget is None else budget_clock() + budget
        for limit in (self.task_deadline, self.plan_deadline):
            if limit is not None:
                deadline = limit if deadline is None else min(deadline, limit)
        return deadline

    def _path(self, scene, q0, q1, fine: bool, held: str | None, upright_limit: float | None, label: str,
              deadline: float | None = None):
        """(times from 0, positions) from q0 to q1; ``upright_limit`` (rad) keeps ``held`` upright.

        The straight joint line first (every path, fine or free; time-optimal trapezoidal profile), else
        :func:`optimise_path`'s retry policy (RRT-Connect's checked polyline joined by straight moves at rest;
        RRT-Connect explores at ``rrt_step_rad``, and again at ``check_step_rad`` when the polyline does not pass;
        an optimised path retimed by Toppra, its samples checked as exported)."""
        options = self.options.trajectory
        started = time.perf_counter()
        times, positions = straight_segment(q0, q1, scene.v_max, scene.a_max, options)
        if self._passes_path_checks(scene, positions, held, upright_limit, [positions[0], positions[-1]]):
            self.methods.append("straight")
            if not fine:
                self.transits.append(Transit(held, np.array(q0), np.array(q1), time.perf_counter() - started,
                                             float(times[-1]), "straight"))
            return times, positions
        if upright_limit is not None and held is not None:
            raised = self._raised_turn(scene, q0, q1, held, upright_limit, label, deadline, free_end=not fine)
            if raised is not None:
                self.methods.append("raised-turn")
                if not fine:
                    self.transits.append(Transit(held, np.array(q0), np.array(q1), time.perf_counter() - started,
                                                 float(raised[0][-1]), "raised-turn"))
                return raised
        extra = check = valid = None
        if upright_limit is not None and held is not None:
            planned_limit = max(0.0, upright_limit - UPRIGHT_PLANNING_MARGIN_RAD)  # as the key poses
            # an end already tilted closer to the limit (a grasp as it closed) must still be a valid sampled state
            ends = self.tilt_along(held, np.array([q0, q1]))
            planned_limit = min(upright_limit, max(planned_limit, ends + 1e-4))
            extra = self.upright_path_constraints(scene, held, planned_limit)
            check = lambda positions: self.tilt_along(held, positions) <= planned_limit + 1e-3  # noqa: E731
            valid = lambda q: self.tilt_along(held, q[None, :]) <= planned_limit  # noqa: E731
        result = optimise_path(scene, q0, q1, self.rng, options, checker=scene.collision_checker(), label=label,
                               extra_path_constraint=extra, extra_check=check, extra_valid=valid, deadline=deadline)
        method, timed = self._timed_result(scene, result, check, label)
        times, positions = timed if timed is not None else _join_straight(result.waypoints, scene, options)
        self._check_upright(held, positions, upright_limit, label)
        self.methods.append(method)
        self.transits.append(Transit(held, np.array(q0), np.array(q1), time.perf_counter() - started,
                                     float(times[-1]), method))
        return times, positions

    def _raised_turn(self, scene, q0: np.ndarray, q1: np.ndarray, held: str, upright_limit: float, label: str,
                     deadline: float | None, free_end: bool = False):
        """(times, positions) of an upright carry whose straight joint line is not clear, by way of open space above
        the kitchen, or None.  The TCP is lifted RAISED_TURN_HEIGHTS_M (each in turn) above the higher end with its
        orientation kept; the arm turns there about joint1 alone to the goal's side (joint1's axis is vertical: the
        held container stays exactly as upright as it was, on a circle round the base); then the TCP goes over the
        goal at the same height, with the goal's orientation, solved from the turned arm (its branch), and down onto
        the goal: ``q1``, or, with ``free_end`` (a free transit's end, not a contact), the goal's TCP pose solved
        from the pose above it when ``q1`` is on another branch of the arm (a wrist turned over: no upright joint
        line joins them; not ``q1`` itself with a joint a whole turn away, RAISED_TURN_SAME_ARM_RAD).  Each leg is a
        straight joint line passing the checks of a straight move, or, but the turn, the TCP's straight line
        (:meth:`_line_leg`).

        A long carry round the base (a tray from behind the robot to the oven's opening, a cup from beside the base
        to over the pot with the wrist on its other branch) otherwise leaves RRT-Connect and trajectory optimisation
        a thin upright set round the base, and ran out of the move's safety stop (E607).  The inverse kinematics here
        draws nothing from the planner's generator (plans where the route is not taken stay as they were)."""
        X0, X1 = scene.tcp_pose(q0), scene.tcp_pose(q1)
        top = max(X0.translation()[2], X1.translation()[2])
        options = dataclasses.replace(self.options.ik, extra_seeds=0, wide_seeds=0, retry_wide_seeds=0)
        rng = np.random.default_rng(0)  # solve_ik draws from it only for random seeds: there are none
        turn = math.remainder(math.atan2(X1.translation()[1], X1.translation()[0])
                              - math.atan2(X0.translation()[1], X0.translation()[0]), 2 * math.pi)

        def reach(X, p, seed, tolerance, theta):
            target = IkTarget(f"{label} (by way of open space)", p, np.zeros(3), tolerance, X.rotation(), theta)
            return solve_ik(scene, target, seed, rng, options, deadline=deadline)

        for rise, theta in ((r, t) for r in RAISED_TURN_HEIGHTS_M for t in RAISED_TURN_THETAS_RAD):
            if past(deadline):
                return None
            try:
                up = reach(X0, X0.translation() + [0.0, 0.0, top + rise - X0.translation()[2]], q0,
                           RAISED_TURN_TOLERANCE_M, theta)
                lift = self._line_leg(scene, np.asarray(q0, float), up, held, upright_limit, label, deadline,
                                      exact=False)
                if lift is None:
                    continue
                up = lift[-1]  # on the lift's own branch when it went by the TCP's line
                turned = up.copy()
                for whole in (0.0, -2 * math.pi, 2 * math.pi):  # joint1 turns the short way round, within its range
                    turned[0] = up[0] + turn + whole
                    if scene.q_lower[0] <= turned[0] <= scene.q_upper[0]:
                        break
                else:
                    return None
                above = X1.translation() + [0.0, 0.0, top + rise - X1.translation()[2]]
                over = reach(X1, above, turned, RAISED_TURN_TOLERANCE_M, theta)
            except PlanningError as error:
                if error.code == BUDGET_CODE:
                    return None
                continue
            if not self._straight_legs_pass(scene, [up, turned], held, upright_limit):
                continue
            across = self._line_leg(scene, turned, over, held, upright_limit, label, deadline, exact=False)
            if across is None:
                continue
            over = across[-1]
            route = [np.asarray(q0, float)] + lift + [turned] + across
            ends = [np.asarray(q1, float)]
            if free_end:
                try:
                    end = reach(X1, X1.translation(), over, RAISED_TURN_END_TOLERANCE_M, RAISED_TURN_END_THETA_RAD)
                except PlanningError:
                    end = None
                # not ``q1`` with a joint a whole turn away (joint6's +-360 deg): the same arm, which the next key
                # poses, solved from the grasp's configuration, would turn back (a dish set down from it spun
                # through a full turn, 16 deg tilted: E735)
                if end is not None and np.max(np.abs(np.remainder(end - q1 + math.pi, 2 * math.pi) - math.pi)) \
                        > RAISED_TURN_SAME_ARM_RAD:
                    ends.append(end)
            for end in ends:
                down = self._line_leg(scene, over, end, held, upright_limit, label, deadline, exact=not free_end)
                if down is not None:
                    waypoints = [route[0]]
                    for q in route[1:] + down:
                        if np.max(np.abs(q - waypoints[-1])) > 1e-9:  # a leg of no length (no turn) left out
                            waypoints.append(q)
                    return _join_straight(np.array(waypoints), scene, self.options.trajectory)
        return None

    def _line_leg(self, scene, start: np.ndarray, end: np.ndarray, held: str, upright_limit: float, label: str,
                  deadline: float | None, exact: bool) -> list[np.ndarray] | None:
        """A raised turn's leg from ``start`` to ``end`` (rad: up from the carry's start, across to above the goal
        after the turn, down onto its key pose) as configurations after ``start``: the straight joint line when it passes the checks of a straight
        move, else the TCP's straight line (:func:`~kitchen_planner.planning.ik.cartesian_chain` to ``end``'s TCP
        pose) when each of its steps passes them, ending on ``end`` itself when ``exact`` (a fine move's end) or on
        the chain's branch otherwise; None when neither passes.  Near the wrist singularity the joint line between
        two configurations of one vertical TCP line swings joints 4 and 6 against each other (a full ladle lowered
        onto its pour over the frying pan tilted 23 deg, a cup onto the pot 66 deg)."""
        if self._straight_legs_pass(scene, [start, end], held, upright_limit):
            return [end]
        chain = cartesian_chain(scene, start, scene.tcp_pose(end), label, deadline)
        if chain is None:
            return None
        chain = list(chain)
        if exact:
            if np.max(np.abs(chain[-1] - end)) > RAISED_TURN_SAME_ARM_RAD:
                return None
            chain[-1] = np.asarray(end, float)
        return chain[1:] if self._straight_legs_pass(scene, chain, held, upright_limit) else None

    def _straight_legs_pass(self, scene, route, held: str | None, upright_limit: float | None) -> bool:
        """Whether the straight joint lines through ``route`` (rad) each pass the checks of a straight move."""
        for a, b in zip(route, route[1:]):
            if np.max(np.abs(b - a)) > 1e-9:
                _, positions = straight_segment(a, b, scene.v_max, scene.a_max, self.options.trajectory)
                if not self._passes_path_checks(scene, positions, held, upright_limit, [positions[0], positions[-1]]):
                    return False
        return True

    def _ik_options(self, primitive: library.Primitive, key: library.KeyPose) -> IkOptions:
        """The key pose's clearance: the contact bound for a task contact (the grasp frame itself: grasping or
        setting down; a working primitive), else the kitchen margin (clearance.py's one rule)."""
        options = self.options.ik
        contact = (key.frame == "grasp" and key.approach_m == 0.0 and all(o == 0.0 for o in key.offset_m)) \
            or primitive.name in TASK_CONTACT_PRIMITIVES
        if not contact:
            return options
        clearance = options.clearance
        return dataclasses.replace(options, clearance=dataclasses.replace(
            clearance, min_distance_m=min(clearance.min_distance_m, clearance.contact_distance_m)))

    def motion(self, step, task, operation, primitive: library.Primitive, held_code, context: str,
               then: library.Primitive | None = None):
        """Plan ``primitive``'s key poses and paths; ``then`` is the primitive after it (its end is where that starts)."""
        scene = self.scene_for(primitive.held)
        if primitive.under_food is None:
            return self._motion(scene, step, task, operation, primitive, held_code, context, then)
        scene.filter_food_contact(primitive.under_food, True)  # the blade slides in under it: a task contact
        try:
            return self._motion(scene, step, task, operation, primitive, held_code, context, then)
        finally:
            scene.filter_food_contact(primitive.under_food, False)

    def _clear_for(self, scene, primitive: library.Primitive, then: library.Primitive | None, target: IkTarget,
                   q_next: np.ndarray, hints, where: str, deadline) -> np.ndarray:
        """``q_next``, the last key pose of a primitive with task contacts, or the same key pose solved again at the
        bounds of the free transit ``then`` that starts there (its margin), when ``q_next`` does not keep them and
        such a pose exists: a task contact lasts during its primitive only, and a transit that starts inside the
        margin has no valid start (the pour's end 7 mm from the bowl poured into, E602 putting the bowl back)."""
        if then is None or then.name != "move" or then.held != primitive.held \
                or primitive.name not in TASK_CONTACT_PRIMITIVES:
            return q_next
        clearance = self.options.trajectory.clearance
        apply_pair_bounds(scene, then, clearance)
        try:
            if scene.checker.CheckConfigCollisionFree(q_next):
                return q_next
            options = dataclasses.replace(self.options.ik, extra_seeds=2, wide_seeds=0, retry_wide_seeds=0)
            try:
                return solve_ik(scene, target, q_next, self.rng, options, context=where, hints=hints,
                                deadline=deadline)
            except PlanningError as error:
                if error.code == BUDGET_CODE:
                    raise
                return q_next  # none keeps the margin: the transit's own retries decide
        finally:
            apply_pair_bounds(scene, primitive, clearance)

    def _motion(self, scene, step, task, operation, primitive: library.Primitive, held_code, context: str,
                then: library.Primitive | None = None):
        apply_pair_bounds(scene, primitive, self.options.trajectory.clearance)  # margin and this primitive's contacts
        times_all: list[np.ndarray] = []
        pieces: list[tuple[np.ndarray, np.ndarray, bool]] = []  # (times from 0, positions, a straight line)
        q = self.q
        upright_limit = None
        if primitive.keep_upright and primitive.held is not None:
            upright_limit = min(primitive.upright_limit_rad, self.options.upright_limit_rad) \
                if self.placement(primitive.held).role != "tool" else primitive.upright_limit_rad
        for key in primitive.key_poses:
            where = f"{context}, primitive {primitive.name}, key pose '{key.label}'"
            target = self.ik_target(key, primitive.held, q)
            hints = tuple(self.grasp_configurations[n] for n in (key.reference, primitive.held)
                          if n in self.grasp_configurations)
            deadline = self._deadline()
            q_next = solve_ik(scene, target, q, self.rng, self._ik_options(primitive, key), context=where, hints=hints,
                              prefer_hints=primitive.held is not None and key.reference == primitive.held,
                              deadline=deadline)
            if key is primitive.key_poses[-1]:
                q_next = self._clear_for(scene, primitive, then, target, q_next, hints, where, deadline)
            try:
                times, positions = self._path(scene, q, q_next, key.fine, primitive.held, upright_limit, where,
                                              deadline=deadline)
            except PlanningError as error:
                raise PlanningError(error.message if error.message.startswith(context) else f"{where}: {error.message}",
                                    code=error.code) from None
            pieces.append((times, positions, self.methods[-1] == "straight"))
            # a raised turn may end on the arm's other branch at the same key pose (_raised_turn's free end)
            q = positions[-1].copy() if self.methods[-1] == "raised-turn" else q_next
        if self.options.blend_key_poses:
            pieces = self._blend_straight_runs(scene, pieces, primitive.held, upright_limit)
        times_all: list[np.ndarray] = []
        positions_all: list[np.ndarray] = []
        t_local = 0.0
        for times, positions, _ in pieces:
            if positions_all:
                times, positions = times[1:], positions[1:]
            times_all.append(times + t_local)
            positions_all.append(positions)
            if len(times):
                t_local = float(times_all[-1][-1])
        if not positions_all:
            return
        times = np.concatenate(times_all)
        positions = np.concatenate(positions_all)
        if len(times) == 0:
            return
        segment = PlanSegment(step=step, task=task, operation=operation, primitive=primitive.name,
                              times=_readonly(times + self.t), positions=_readonly(positions), held_code=held_code)
        self.segments.append(segment)
        self._follow_food(scene, primitive.held, times + self.t, positions)
        self.t += float(times[-1])
        self.q = positions[-1].copy()

    def _blend_straight_runs(self, scene, pieces, held: str | None, upright_limit: float | None):
        """Consecutive straight moves of one primitive (at rest at each key pose) replaced, where that passes every
        check, by one move through the same key configurations (:meth:`_blend`), at rest only at its ends."""
        out, run = [], []

        def flush():
            if len(run) >= 2:
                blended = self._blend(scene, [run[0][1][0]] + [piece[1][-1] for piece in run], held, upright_limit,
                                      sum(float(piece[0][-1]) for piece in run))
                if blended is not None:
                    out.append((*blended, True))
                    run.clear()
                    return
            out.extend(run)
            run.clear()

        for piece in pieces:
            if piece[2]:
                run.append(piece)
            else:
                flush()
                out.append(piece)
        flush()
        return out

    def _blend(self, scene, configs: list[np.ndarray], held: str | None, upright_limit: float | None,
               at_rest_s: float):
        """(times, positions) through ``configs`` (rad) on a cubic spline with continuous second derivatives
        (chord-length breaks), retimed by Toppra; None unless it is faster than ``at_rest_s`` (s), its samples pass
        the verifier's timing check (velocity, acceleration, jerk) and it keeps every check of a straight move:
        joint limits, free at the dense check step, ``held`` within ``upright_limit`` (rad), and the clearance bound
        lowered to what the key configurations have less 1 mm."""
        kept = [np.asarray(configs[0], float)]
        for q in configs[1:]:
            if np.max(np.abs(np.asarray(q) - kept[-1])) > 1e-6:
                kept.append(np.asarray(q, float))
        if len(kept) < 3:
            return None
        samples = np.array(kept).T
        chords = np.linalg.norm(np.diff(samples, axis=1), axis=0)
        breaks = np.r_[0.0, np.cumsum(chords)] / float(np.sum(chords))
        start = (samples[:, 1] - samples[:, 0]) / breaks[1]
        end = (samples[:, -1] - samples[:, -2]) / (1.0 - breaks[-2])
        options = self.options.trajectory
        try:
            spline = PiecewisePolynomial.CubicWithContinuousSecondDerivatives(
                list(breaks), samples, start[:, None], end[:, None])
        except RuntimeError:
            return None
        timed = _retime_within_limits(scene, spline, options)
        if timed is None:
            return None
        times, positions = timed
        if times[-1] >= at_rest_s or np.any(positions < scene.q_lower) or np.any(positions > scene.q_upper):
            return None
        if not self._passes_path_checks(scene, positions, held, upright_limit, kept):
            return None
        return times, positions

    def home(self, step: int, task: int, label: str):
        q_home = np.asarray(self.base.q_home, float)
        if np.max(np.abs(self.q - q_home)) < 1e-9:
            return
        apply_pair_bounds(self.base, "home", self.options.trajectory.clearance)
        times, positions = self._path(self.base, self.q, q_home, False, None, None, label, deadline=self._deadline())
        self.segments.append(PlanSegment(step=step, task=task, operation="home", primitive="home",
                                         times=_readonly(times + self.t), positions=_readonly(positions)))
        self.t += float(times[-1])
        self.q = positions[-1].copy()


def _join_straight(waypoints: np.ndarray, scene, options: TrajectoryOptions) -> tuple[np.ndarray, np.ndarray]:
    """Straight time-optimal moves through ``waypoints``, at rest at each one."""
    times_all, positions_all, t = [np.array([0.0])], [np.asarray(waypoints[:1], float)], 0.0
    for a, b in zip(waypoints[:-1], waypoints[1:]):
        times, positions = straight_segment(a, b, scene.v_max, scene.a_max, options)
        times_all.append(times[1:] + t)
        positions_all.append(positions[1:])
        t += float(times[-1])
    return np.concatenate(times_all), np.concatenate(positions_all)


def _retime_within_limits(scene, path, options: TrajectoryOptions) -> tuple[np.ndarray, np.ndarray] | None:
    """Toppra on a curved path (a dense grid), its samples within the verifier's velocity, acceleration and jerk
    bounds: Toppra meets the acceleration limit at its grid points only, so where the samples between exceed it
    the path is retimed again at a lower acceleration (BLEND_ACCELERATION_SCALES); None when none passes."""
    for scale in BLEND_ACCELERATION_SCALES:
        retime_options = dataclasses.replace(options, acceleration_scale=options.acceleration_scale * scale)
        try:
            times, positions = retime_toppra(scene, path, retime_options, min_grid_points=BLEND_GRID_POINTS)
            check_timed_samples(times, positions, scene.v_max, scene.a_max)
        except (PlanningError, ExportError, RuntimeError):
            continue
        return times, positions
    return None


def _pose_bytes(X: RigidTransform | None) -> bytes | None:
    """A pose's 4 x 4 matrix as bytes (a key: equal exactly when the poses are), None for None."""
    return None if X is None else X.GetAsMatrix4().tobytes()


def _readonly(array: np.ndarray) -> np.ndarray:
    array = np.ascontiguousarray(array, dtype=float)
    array.setflags(write=False)
    return array


def prepare(analysis: RecipeAnalysis, layout: Layout, *, validate: bool = True):
    """Check the layout and resolve the recipe: (database, resolved tasks) before any motion is planned."""
    if validate:
        validate_layout(layout)
    database = ObjectDatabase.from_layout(layout, analysis)
    resolved, _ = resolve_recipe(database, analysis)
    return database, resolved


@dataclass(frozen=True)
class PlanningStats:
    """How planning went: wall time per primitive (name, s), how each joint path was found, total (s),
    and each task's status (planned, prerequisite, skipped with the reason)."""

    primitive_times_s: tuple[tuple[str, float], ...]
    path_methods: tuple[str, ...]
    wall_time_s: float
    transits: tuple[Transit, ...] = ()
    statuses: tuple[TaskStatus, ...] = ()
    food_fallbacks: tuple[str, ...] = ()  # tasks whose blade could not go under a food body (planned over contents)


def plan_recipe(analysis: RecipeAnalysis, layout: Layout, options: PlannerOptions = PlannerOptions(),
                progress: Progress | None = None) -> Plan:
    """Plan every executable task of ``analysis`` in ``layout``.

    Not executable tasks (motion ``none``, cookware the layout lacks, unmet preconditions) are in
    ``Plan.skipped``; prerequisites (done by a person before cooking) are in neither.  A primitive
    that cannot be planned raises PlanningError naming the step, the task, the primitive and the
    violated constraints, unless ``options.skip_unplannable``: then that task is skipped with the
    error as its reason, the arm stays where the task began, and the later tasks are resolved as if
    it had not happened.  ``progress(done, total, label)`` is called after each primitive.
    """
    return plan_recipe_with_stats(analysis, layout, options, progress)[0]


class _TaskFailed(Exception):
    def __init__(self, error: PlanningError):
        super().__init__(error.message)
        self.error = error


def plan_recipe_with_stats(analysis: RecipeAnalysis, layout: Layout, options: PlannerOptions = PlannerOptions(),
                           progress: Progress | None = None) -> tuple[Plan, PlanningStats]:
    """:func:`plan_recipe` plus timings and task statuses (for reports and benchmarks)."""
    run = _RecipeRun(analysis, layout, options, progress)
    run.plan_from(0)
    return run.finish()


def plan_verified(analysis: RecipeAnalysis, layout: Layout, options: PlannerOptions = PlannerOptions(), *,
                  settings=None, progress: Progress | None = None, exports=()):
    """(plan, stats, verification report): :func:`plan_recipe_with_stats`, then
    :func:`~kitchen_planner.planning.verify.verify_plan` (``settings``: its VerifierSettings), then each of
    ``exports`` (name, check): ``check(plan)`` re-checks what an exporter would write (the job file's or PacScript's
    sparse points as written: ``job_file_text``), raising its ExportError when it refuses.

    With ``options.skip_unplannable`` a refusal of the verifier or of an export's check does not lose the plan: the
    task whose primitive it names is skipped with the refusal as its reason (``refused by the verifier: [E7xx] ...``,
    ``refused by the job file's check: [E7xx] ...``), the plan planned again from where that task began (the tasks
    before it as they were), and verified and checked again, until all accept it.  A refusal of the way home skips the
    last planned task (which left the arm where that way began) the same way.  A refusal naming no primitive and any
    refusal without ``skip_unplannable`` raise the ExportError."""
    from kitchen_planner.planning.verify import verify_plan
    from kitchen_planner.verification.path import refused_segment

    run = _RecipeRun(analysis, layout, options, progress)
    run.plan_from(0)
    while True:
        plan, stats = run.finish()
        who = "the verifier"
        try:
            report = verify_plan(plan, layout, settings=settings)
            for name, check in exports:
                who = f"the {name}'s check"
                check(plan)
            return plan, stats, report
        except ExportError as error:
            index = refused_segment(error)
            key = None if index is None else (plan.segments[index].step, plan.segments[index].task)
            if not options.skip_unplannable:
                raise
            reason = f"refused by {who}: {error}"
            if key not in run.marks and index is not None and plan.segments[index].operation == "home":
                key = run.last_planned()  # the way home: the task that left the arm where it began goes
                reason = f"planned, but the way home from where it left the arm was refused by {who}: {error}"
            if key not in run.marks:
                raise
            run.refuse(key, reason)


@dataclass(frozen=True, eq=False)
class _TaskMark:
    """A run's state just before one executable task was planned: the task's place in the run's list, the object
    database, the planner's checkpoint and generator state, and the lengths of the lists the run appends to."""

    position: int
    database: ObjectDatabase
    checkpoint: tuple
    rng_state: dict
    lengths: tuple[int, ...]


class _RecipeRun:
    """A recipe planned task after task, which can go back to the start of any executable task it planned
    (:meth:`refuse`) and plan on from there without it."""

    def __init__(self, analysis: RecipeAnalysis, layout: Layout, options: PlannerOptions, progress: Progress | None):
        self.started = time.perf_counter()
        self.analysis, self.layout, self.options, self.progress = analysis, layout, options, progress
        self.database, first_pass = prepare(analysis, layout, validate=options.validate)
        self.planner = planner = RecipePlanner(layout, options)
        if options.plan_budget_s is not None:
            planner.plan_deadline = budget_clock() + options.plan_budget_s
        self.total = sum(len(library.task_motion(r, planner.frames).primitives) for r in first_pass if r.executable) + 2
        self.done = 0
        self.codes = {obj.name: obj.code for obj in self.database.objects}
        self.tasks = [(step.n, index, task) for step in analysis.steps for index, task in enumerate(step.tasks)]
        self.resolved: list = []
        self.food_fallbacks: list[str] = []
        self.skipped: list[SkippedTask] = []
        self.failed: list[SkippedTask] = []
        self.marks: dict[tuple[int, int], _TaskMark] = {}  # (step, task index) -> the state before it was planned
        self.spent: PlanningError | None = None  # the E607 of the move that found the whole plan's budget spent
        planner._event(0, 0, "home", library.Primitive("home"), None)
        self.report("home")

    def report(self, label: str) -> None:
        self.done += 1
        if self.progress:
            self.progress(self.done, max(self.total, self.done), label)

    def _lengths(self) -> tuple[int, ...]:
        p = self.planner
        return (len(self.resolved), len(self.food_fallbacks), len(self.skipped), len(self.failed),
                len(p.primitive_times), len(p.methods), len(p.transits))

    def plan_from(self, position: int) -> None:
        """Resolve and plan the tasks from ``position`` in the run's list on."""
        planner, options = self.planner, self.options
        for offset, (step, index, task) in enumerate(self.tasks[position:]):
            resolved = self.database.resolve(step, index, task)
            if not resolved.executable:
                self.resolved.append(resolved)
                if not is_prerequisite(resolved):
                    self.skipped.append(library.skipped_task(resolved))
                self.database = self.database.apply(resolved)
                continue
            if self.spent is not None:  # no time left for any task: skipped, the plan so far kept
                self.resolved.append(resolved)
                self._skip(resolved, f"not planned: the plan's time budget was spent ({self.spent})")
                continue
            checkpoint = planner.checkpoint()  # restored when the task fails, and by refuse: restore leaves it as it is
            self.marks[(step, index)] = _TaskMark(position + offset, self.database, checkpoint,
                                                  planner.rng.bit_generator.state, self._lengths())
            self.resolved.append(resolved)
            motion = library.task_motion(resolved, planner.frames)
            try:
                try:
                    _plan_task(planner, motion, self.codes, self.report)
                except _TaskFailed as failure:
                    fallback = _contents_only(resolved, motion, planner)
                    if fallback is None:
                        raise
                    planner.restore(checkpoint)
                    _plan_task(planner, fallback, self.codes, self.report)
                    self.food_fallbacks.append(
                        f"step {resolved.step} {resolved.operation}: the blade could not go under the food body "
                        f"({failure.error.message}); planned over its contents, the body left as it lay")
            except _TaskFailed as failure:
                if not options.skip_unplannable:
                    raise failure.error from None
                planner.restore(checkpoint)
                if _plan_out_of_time(planner, failure.error):
                    self.spent = failure.error
                self._skip(resolved, f"could not be planned: {failure.error}")
                continue
            self.database = self.database.apply(resolved)

    def _skip(self, resolved, reason: str) -> None:
        entry = SkippedTask(resolved.step, resolved.index, resolved.operation, reason)
        self.skipped.append(entry)
        self.failed.append(entry)

    def refuse(self, key: tuple[int, int], reason: str) -> None:
        """Go back to where task ``key`` (step, task index) began, skip it with ``reason`` and plan the rest again."""
        mark = self.marks[key]
        self.marks = {k: m for k, m in self.marks.items() if m.position < mark.position}
        planner = self.planner
        planner.restore(mark.checkpoint)
        planner.rng.bit_generator.state = mark.rng_state
        resolved_n, fallbacks_n, skipped_n, failed_n, times_n, methods_n, transits_n = mark.lengths
        del self.resolved[resolved_n:], self.food_fallbacks[fallbacks_n:], self.skipped[skipped_n:]
        del self.failed[failed_n:], planner.primitive_times[times_n:], planner.methods[methods_n:]
        del planner.transits[transits_n:]
        self.database = mark.database
        self.spent = None  # planned again from here: the budget decides again (it runs on from where it stood)
        step, index, task = self.tasks[mark.position]
        resolved = self.database.resolve(step, index, task)
        self.resolved.append(resolved)
        self._skip(resolved, reason)
        self.plan_from(mark.position + 1)

    def last_planned(self) -> tuple[int, int] | None:
        """(step, task index) of the last task planned (not failed) so far, None when there is none."""
        failed = {(entry.step, entry.task) for entry in self.failed}
        planned = [key for key in self.marks if key not in failed]
        return max(planned, key=lambda key: self.marks[key].position) if planned else None

    def finish(self) -> tuple[Plan, PlanningStats]:
        """The plan so far with the return home (planned again after a :meth:`refuse`), and its statistics.

        The way home has its move's budget even when the plan's is spent (the plan so far is kept, so it must end at
        home).  With ``skip_unplannable``, when no way home is found from where the last planned task left the arm,
        that task is refused (skipped with the reason, the rest planned again from where it began: :meth:`refuse`)
        and the way home sought again, so a kitchen where one pose strands the arm loses that task, not the plan."""
        planner = self.planner
        while True:
            started = time.perf_counter()
            plan_deadline, planner.plan_deadline = planner.plan_deadline, None
            try:
                planner.home(0, 0, "return home")
                break
            except PlanningError as error:
                last = self.last_planned()
                if not self.options.skip_unplannable or last is None:
                    raise
                failure = error
            finally:
                planner.plan_deadline = plan_deadline
            self.refuse(last, f"planned, but then no way home was found from where it left the arm: {failure}")
        planner.primitive_times.append(("home", time.perf_counter() - started))
        self.report("home")
        plan = Plan(recipe=self.analysis.recipe.name, layout=self.layout.path,
                    joint_names=tuple(planner.base.joint_names), segments=tuple(planner.segments),
                    skipped=tuple(self.skipped), foods=planner.food.tracks())
        stats = PlanningStats(tuple(planner.primitive_times), tuple(planner.methods), time.perf_counter() - self.started,
                              tuple(planner.transits), task_statuses(tuple(self.resolved), tuple(self.failed)),
                              tuple(self.food_fallbacks))
        return plan, stats


def _plan_out_of_time(planner: RecipePlanner, error: PlanningError) -> bool:
    """Whether ``error`` is a move that ran out of time because the whole plan's budget is spent."""
    from kitchen_planner.planning.ik import BUDGET_CODE, past

    return error.code == BUDGET_CODE and planner.plan_deadline is not None and past(planner.plan_deadline)


def _contents_only(resolved, motion: library.TaskMotion, planner: RecipePlanner) -> library.TaskMotion | None:
    """The task's motion as for food tracked as contents only, when its motion takes a food body on a blade (a
    flip or serving the blade cannot slide in under in this kitchen); None otherwise."""
    if not any(p.food_event is not None and p.food_event.action == "load" for p in motion.primitives):
        return None
    return library.task_motion(resolved, _FrameQuery(planner.reference))


def _plan_task(planner: RecipePlanner, motion: library.TaskMotion, codes: dict, report) -> None:
    """Plan one task's primitives; a PlanningError becomes _TaskFailed (the caller decides).  Every move of the
    task ends by ``options.task_budget_s`` after it starts."""
    context = f"step {motion.step} task {motion.task + 1} ({motion.operation})"
    budget = planner.options.task_budget_s
    planner.task_deadline = None if budget is None else budget_clock() + budget
    try:
        _plan_primitives(planner, motion, codes, report, context)
    finally:
        planner.task_deadline = None


def _plan_primitives(planner: RecipePlanner, motion: library.TaskMotion, codes: dict, report, context: str) -> None:
    held: str | None = None
    for k, primitive in enumerate(motion.primitives):
        started = time.perf_counter()
        try:
            if primitive.name == "grab":
                held = primitive.grasp_object
                planner.grasp(held, planner.q)
                planner._event(motion.step, motion.task, motion.operation, primitive, codes.get(held, held))
            elif primitive.name == "release":
                planner.release(held, planner.q)
                planner._event(motion.step, motion.task, motion.operation, primitive, codes.get(held, held))
                held = None
            elif primitive.food_event is not None:
                planner.food_event(primitive)
            elif primitive.key_poses:
                planner.motion(motion.step, motion.task, motion.operation, primitive,
                               codes.get(primitive.held) if primitive.held else None, context,
                               then=motion.primitives[k + 1] if k + 1 < len(motion.primitives) else None)
            else:
                planner._event(motion.step, motion.task, motion.operation, primitive, None)
        except PlanningError as error:
            raise _TaskFailed(error) from None
        planner.primitive_times.append((primitive.name, time.perf_counter() - started))
        report(f"{context}: {primitive.name}")
