"""Plan a whole recipe: analysis + layout -> :class:`kitchen_planner.types.Plan`.

Pipeline: validate the layout (SceneError before any planning), fill in the
object database and resolve every task (kitchen_planner.planning.objects), turn tasks
into primitives (motion_library), then for each motion primitive solve IK for
its key poses (ik) and join them: short ``fine`` steps as straight joint
motions with a trapezoidal time-optimal profile, free transits by
KinematicTrajectoryOptimization with collision constraints and Toppra
retiming (trajectory).  A held object is welded to the gripper in its own
scene (scene.build_scene(held=...)), so it is part of every collision check.

Deterministic: every random choice comes from one generator seeded with
``PlannerOptions.seed``; the same analysis, layout and options give
identical arrays.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.inverse_kinematics import AngleBetweenVectorsConstraint

from kitchen_planner.errors import PlanningError
from kitchen_planner.planning.objects import ObjectDatabase, resolve_recipe
from kitchen_planner.types import Plan, PlanSegment, RecipeAnalysis
from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.ik import AngleConstraint, IkOptions, IkTarget, solve_ik
from kitchen_planner.planning.layout import Layout
from kitchen_planner.planning.scene import KitchenScene, build_scene, validate_layout
from kitchen_planner.planning.trajectory import (TrajectoryOptions, densify, first_collision, optimise_path, retime_toppra,
                         straight_segment)

#: Time the gripper takes to open or close (s).
GRIP_TIME_S = 0.5
#: Objects are set down this far above where they stood, so that IK tolerance never presses them into
#: their support (m).
PLACE_CLEARANCE_M = 0.003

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


@dataclass(frozen=True, eq=False)
class Transit:
    """One free transit planned by trajectory optimisation (for benchmarks): held object, ends (rad),
    planning wall time including retiming (s), retimed duration (s), method."""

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
    def __init__(self, scene: KitchenScene):
        self.scene = scene

    def has_frame(self, obj: str, frame: str) -> bool:
        instance = self.scene.plant.GetModelInstanceByName(obj)
        return self.scene.plant.HasFrameNamed(frame, instance)

    def horizontal_distance(self, obj: str, frame_a: str, frame_b: str) -> float | None:
        if not (self.has_frame(obj, frame_a) and self.has_frame(obj, frame_b)):
            return None
        a = self.scene.frame_pose(obj, frame_a).translation()
        b = self.scene.frame_pose(obj, frame_b).translation()
        return float(np.hypot(*(b - a)[:2]))


class RecipePlanner:
    """Plans primitives one after another, keeping the current configuration and time."""

    def __init__(self, layout: Layout, options: PlannerOptions):
        self.layout = layout
        self.options = options
        self.rng = np.random.default_rng(options.seed)
        self.base = build_scene(layout, collision_padding=options.collision_padding_m)
        self.frames = _FrameQuery(self.base)
        self._held_scenes: dict[str, KitchenScene] = {}
        self._placements: dict[str, _Placement] = {}
        self.q = np.asarray(self.base.q_home, float).copy()
        self.t = 0.0
        self.segments: list[PlanSegment] = []
        self.primitive_times: list[tuple[str, float]] = []  # (primitive name, planning wall time s)
        self.grasp_configurations: dict[str, np.ndarray] = {}  # object -> q at its last grasp
        self.methods: list[str] = []  # how each joint path was found: straight, kto, kto-perturbed, kto-rrt
        self.transits: list[Transit] = []

    # ------------------------------------------------------------ scenes and frames

    def placement(self, name: str) -> _Placement:
        if name not in self._placements:
            plant = self.base.plant
            instance = plant.GetModelInstanceByName(name)
            X_WG = self.base.frame_pose(name, "grasp")
            body = plant.GetBodyByName("body", instance)
            X_WO = body.EvalPoseInWorld(self.base.plant_context())
            X_TO = X_WG.inverse() @ X_WO
            frames = {}
            for frame_name in ("grasp", "rim", "spout", "centre", "handle", "tip", "body"):
                if plant.HasFrameNamed(frame_name, instance):
                    frames[frame_name] = X_WG.inverse() @ self.base.frame_pose(name, frame_name)
            role = self.layout.object(name).role
            self._placements[name] = _Placement(X_TO, X_TO.rotation().matrix(), frames, role)
        return self._placements[name]

    def scene_for(self, held: str | None) -> KitchenScene:
        if held is None:
            return self.base
        if held not in self._held_scenes:
            self._held_scenes[held] = build_scene(self.layout, held=(held, self.placement(held).X_TO),
                                                  collision_padding=self.options.collision_padding_m)
        return self._held_scenes[held]

    # ------------------------------------------------------------ key poses

    def ik_target(self, key: library.KeyPose, held: str | None, q_previous: np.ndarray) -> IkTarget:
        X_WF = self.base.frame_pose(key.reference, key.frame)
        p_WQ = X_WF.translation() + np.asarray(key.offset_m) - key.approach_m * X_WF.rotation().matrix()[:, 2]
        if key.frame == "grasp" and key.approach_m == 0.0 and key.orientation == "frame":
            p_WQ = p_WQ + np.array([0.0, 0.0, PLACE_CLEARANCE_M])
        label = key.label
        if key.moving == "tcp":
            p_TQ = np.zeros(3)
        else:
            if held is None:
                raise PlanningError(f"{label}: key pose moves frame {key.moving!r} of a held object, but nothing "
                                    "is held", code="E605")
            frames = self.placement(held).frames_T
            if key.moving not in frames:
                raise PlanningError(f"{label}: {held} has no frame {key.moving!r}", code="E605")
            p_TQ = frames[key.moving].translation()
        R_WT = None
        angles: list[AngleConstraint] = []
        up = np.array([0.0, 0.0, 1.0])
        placement = self.placement(held) if held else None
        if key.orientation == "frame":
            R_WT = X_WF.rotation()
        elif key.orientation == "keep":
            R_WT = self.base.tcp_pose(q_previous).rotation()
        elif key.orientation in ("upright", "tilt"):
            z_T = placement.R_TO[:, 2]
            if key.orientation == "upright":
                angles.append(AngleConstraint(up, z_T, 0.0, self.options.upright_limit_rad,
                                              f"{held} upright within {math.degrees(self.options.upright_limit_rad):.0f} deg"))
            else:
                tol = library.POUR_TILT_TOLERANCE_RAD
                angles.append(AngleConstraint(up, z_T, key.angle_rad - tol, key.angle_rad + tol,
                                              f"{held} tilted {math.degrees(key.angle_rad):.0f} deg"))
                spout = placement.frames_T.get("spout")
                centre = placement.frames_T.get("rim") or placement.frames_T.get("centre")
                if spout is not None and centre is not None:
                    d_T = spout.translation() - centre.translation()
                    d_T = d_T - z_T * float(d_T @ z_T)
                    if np.linalg.norm(d_T) > 1e-6:
                        off = abs(math.pi / 2 - key.angle_rad)
                        angles.append(AngleConstraint(-up, d_T, max(0.0, off - tol), off + tol,
                                                      f"{held} spout lowest"))
        elif key.orientation == "tip_down":
            tip = placement.frames_T["tip"].translation()
            axis_T = tip / np.linalg.norm(tip)
            angles.append(AngleConstraint(-up, axis_T, 0.0, key.angle_rad,
                                          f"{held} tip down within {math.degrees(key.angle_rad):.0f} deg"))
        elif key.orientation in ("flat", "flipped", "tool_tilt"):
            tip_z_T = placement.frames_T["tip"].rotation().matrix()[:, 2]
            if key.orientation == "flat":
                angles.append(AngleConstraint(up, tip_z_T, 0.0, key.angle_rad, f"{held} blade/cup level"))
            elif key.orientation == "flipped":
                angles.append(AngleConstraint(-up, tip_z_T, 0.0, key.angle_rad, f"{held} turned over"))
            else:
                tol = math.radians(10.0)
                angles.append(AngleConstraint(up, tip_z_T, key.angle_rad - tol, key.angle_rad + tol,
                                              f"{held} tilted {math.degrees(key.angle_rad):.0f} deg"))
        tolerance = key.position_tolerance_m
        if key.frame == "grasp" and key.approach_m == 0.0:
            tolerance = min(tolerance, 0.001)
        return IkTarget(label, p_WQ, p_TQ, tolerance, R_WT, 0.03, tuple(angles))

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

    def _path(self, scene, q0, q1, fine: bool, held: str | None, upright_limit: float | None, label: str):
        """(times from 0, positions) from q0 to q1; ``upright_limit`` (rad) keeps ``held`` upright."""
        options = self.options.trajectory
        if fine:
            times, positions = straight_segment(q0, q1, scene.v_max, scene.a_max, options)
            ok = first_collision(scene.collision_checker(), positions) is None
            if ok and upright_limit is not None and held is not None:
                ok = self.tilt_along(held, densify(positions, math.radians(1.0))) <= upright_limit
            if ok:
                self.methods.append("straight")
                return times, positions
        started = time.perf_counter()
        extra = check = None
        if upright_limit is not None and held is not None:
            extra = self.upright_path_constraints(scene, held, upright_limit)
            check = lambda positions: self.tilt_along(held, positions) <= upright_limit + 1e-3  # noqa: E731
        result = optimise_path(scene, q0, q1, self.rng, options, checker=scene.collision_checker(), label=label,
                               extra_path_constraint=extra, extra_check=check)
        self.methods.append(result.method)
        if result.waypoints is not None:
            return _join_straight(result.waypoints, scene, options)
        times, positions = retime_toppra(scene, result.path, options, label=label)
        if first_collision(scene.collision_checker(), positions) is not None:  # the samples that are exported
            raise PlanningError(f"{label}: the retimed path's samples collide", code="E602")
        self.transits.append(Transit(held, np.array(q0), np.array(q1), time.perf_counter() - started,
                                     float(times[-1]), result.method))
        return times, positions

    def motion(self, step, task, operation, primitive: library.Primitive, held_code, context: str):
        scene = self.scene_for(primitive.held)
        times_all: list[np.ndarray] = []
        positions_all: list[np.ndarray] = []
        t_local = 0.0
        q = self.q
        for key in primitive.key_poses:
            where = f"{context}, primitive {primitive.name}, key pose '{key.label}'"
            target = self.ik_target(key, primitive.held, q)
            hints = tuple(self.grasp_configurations[n] for n in (key.reference, primitive.held)
                          if n in self.grasp_configurations)
            q_next = solve_ik(scene, target, q, self.rng, self.options.ik, context=where, hints=hints,
                              prefer_hints=primitive.held is not None and key.reference == primitive.held)
            upright_limit = None
            if primitive.keep_upright and primitive.held is not None:
                upright_limit = min(primitive.upright_limit_rad, self.options.upright_limit_rad) \
                    if self.placement(primitive.held).role != "tool" else primitive.upright_limit_rad
            try:
                times, positions = self._path(scene, q, q_next, key.fine, primitive.held, upright_limit, where)
            except PlanningError as error:
                raise PlanningError(error.message if error.message.startswith(context) else f"{where}: {error.message}",
                                    code=error.code) from None
            if positions_all:
                times, positions = times[1:], positions[1:]
            times_all.append(times + t_local)
            positions_all.append(positions)
            if len(times):
                t_local = float(times_all[-1][-1])
            q = q_next
        if not positions_all:
            return
        times = np.concatenate(times_all)
        positions = np.concatenate(positions_all)
        if len(times) == 0:
            return
        segment = PlanSegment(step=step, task=task, operation=operation, primitive=primitive.name,
                              times=_readonly(times + self.t), positions=_readonly(positions), held_code=held_code)
        self.segments.append(segment)
        self.t += float(times[-1])
        self.q = positions[-1].copy()

    def home(self, step: int, task: int, label: str):
        q_home = np.asarray(self.base.q_home, float)
        if np.max(np.abs(self.q - q_home)) < 1e-9:
            return
        times, positions = self._path(self.base, self.q, q_home, False, None, None, label)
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
    """How planning went: wall time per primitive (name, s), how each joint path was found, total (s)."""

    primitive_times_s: tuple[tuple[str, float], ...]
    path_methods: tuple[str, ...]
    wall_time_s: float
    transits: tuple[Transit, ...] = ()


def plan_recipe(analysis: RecipeAnalysis, layout: Layout, options: PlannerOptions = PlannerOptions(),
                progress: Progress | None = None) -> Plan:
    """Plan every executable task of ``analysis`` in ``layout``.

    Not executable tasks (motion ``none``, cookware the layout lacks) are in
    ``Plan.skipped``; a primitive that cannot be planned raises PlanningError
    naming the step, the task, the primitive and the violated constraints.
    ``progress(done, total, label)`` is called after each primitive.
    """
    return plan_recipe_with_stats(analysis, layout, options, progress)[0]


def plan_recipe_with_stats(analysis: RecipeAnalysis, layout: Layout, options: PlannerOptions = PlannerOptions(),
                           progress: Progress | None = None) -> tuple[Plan, PlanningStats]:
    """:func:`plan_recipe` plus timings (for benchmarks)."""
    started_all = time.perf_counter()
    database, resolved = prepare(analysis, layout, validate=options.validate)
    planner = RecipePlanner(layout, options)
    motions, skipped = library.recipe_motions(resolved, planner.frames)
    total = sum(len(m.primitives) for m in motions) + 2
    done = 0

    def report(label: str) -> None:
        nonlocal done
        done += 1
        if progress:
            progress(done, total, label)

    planner._event(0, 0, "home", library.Primitive("home"), None)
    report("home")
    codes = {obj.name: obj.code for obj in database.objects}
    held: str | None = None
    for motion in motions:
        for primitive in motion.primitives:
            context = f"step {motion.step} task {motion.task + 1} ({motion.operation})"
            started = time.perf_counter()
            if primitive.name == "grab":
                held = primitive.grasp_object
                planner.grasp_configurations[held] = planner.q.copy()
                planner._event(motion.step, motion.task, motion.operation, primitive, codes.get(held, held))
            elif primitive.name == "release":
                planner._event(motion.step, motion.task, motion.operation, primitive, codes.get(held, held))
                held = None
            elif primitive.key_poses:
                planner.motion(motion.step, motion.task, motion.operation, primitive,
                               codes.get(primitive.held) if primitive.held else None, context)
            else:
                planner._event(motion.step, motion.task, motion.operation, primitive, None)
            planner.primitive_times.append((primitive.name, time.perf_counter() - started))
            report(f"{context}: {primitive.name}")
    started = time.perf_counter()
    planner.home(0, 0, "return home")
    planner.primitive_times.append(("home", time.perf_counter() - started))
    report("home")
    plan = Plan(recipe=analysis.recipe.name, layout=layout.path, joint_names=tuple(planner.base.joint_names),
                segments=tuple(planner.segments), skipped=skipped)
    stats = PlanningStats(tuple(planner.primitive_times), tuple(planner.methods), time.perf_counter() - started_all,
                          tuple(planner.transits))
    return plan, stats
