"""Independent verification of a finished plan, before anything is exported.

:func:`verify_plan` reads only the :class:`~kitchen_planner.types.Plan` and the
layout, never the optimiser's state: it rebuilds the scenes, works out which
object is held from the grip events and the geometry (the object whose grasp
frame is at the TCP when the gripper closes), and checks

- the plan's shape: (N, 6) positions, increasing times, continuity between segments (E705);
- joint position limits (E701) and joint velocity limits (E702) on the stored samples;
- collisions with the SceneGraphCollisionChecker, the held object welded to the
  gripper, at configurations no more than 1 degree apart in any joint (E703);
- held containers (ingredient bowls, cookware) upright within the limit from
  their grasp until their pour/add primitive (E704).

The first violation raises ExportError naming step, primitive and time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform

from kitchen_planner.errors import ExportError
from kitchen_planner.types import Plan, PlanSegment
from kitchen_planner.planning.layout import Layout
from kitchen_planner.planning.motion_library import UPRIGHT_LIMIT_RAD
from kitchen_planner.planning.scene import build_scene

#: Largest joint motion between two checked configurations (rad).
MAX_CHECK_STEP_RAD = math.radians(1.0)
#: Tolerances of the checks: joint positions (rad), velocities (fraction of the limit), tilt (rad).
POSITION_TOLERANCE_RAD = 1e-6
VELOCITY_TOLERANCE = 0.02
TILT_TOLERANCE_RAD = math.radians(1.0)
#: The TCP must be this close to an object's grasp frame for a closing gripper to take it (m).
GRASP_CAPTURE_M = 0.02
CONTAINER_ROLES = ("ingredient_bowl", "cookware")
POURING_PRIMITIVES = ("pour", "add")


@dataclass(frozen=True)
class VerificationReport:
    """What was checked: configurations (after densifying), the smallest clearance over every one of them (m)."""

    checked_configurations: int
    min_clearance_m: float
    segments: int


def _where(segment: PlanSegment, t: float) -> str:
    return f"step {segment.step}, {segment.operation}, primitive {segment.primitive}, t={t:.2f} s"


class _Scenes:
    def __init__(self, layout: Layout):
        self.layout = layout
        self.base = build_scene(layout)
        self._held = {}
        self._X_TO = {}
        self._up_T = {}

    def graspable(self) -> list[str]:
        names = []
        plant = self.base.plant
        for obj in self.layout.objects:
            if obj.role in ("robot", "table", "heater"):
                continue
            if plant.HasFrameNamed("grasp", plant.GetModelInstanceByName(obj.name)):
                names.append(obj.name)
        return names

    def X_TO(self, name: str) -> RigidTransform:
        if name not in self._X_TO:
            plant = self.base.plant
            X_WG = self.base.frame_pose(name, "grasp")
            body = plant.GetBodyByName("body", plant.GetModelInstanceByName(name))
            self._X_TO[name] = X_WG.inverse() @ body.EvalPoseInWorld(self.base.plant_context())
        return self._X_TO[name]

    def scene(self, held: str | None):
        if held is None:
            return self.base
        if held not in self._held:
            self._held[held] = build_scene(self.layout, held=(held, self.X_TO(held)))
        return self._held[held]

    def held_at(self, q) -> str | None:
        p_WT = self.base.tcp_pose(q).translation()
        best, best_distance = None, GRASP_CAPTURE_M
        for name in self.graspable():
            distance = float(np.linalg.norm(self.base.frame_pose(name, "grasp").translation() - p_WT))
            if distance < best_distance:
                best, best_distance = name, distance
        return best

    def tilt(self, held: str, q) -> float:
        z_T = self.X_TO(held).rotation().matrix()[:, 2]
        z_W = self.base.tcp_pose(q).rotation().matrix() @ z_T
        return math.acos(max(-1.0, min(1.0, float(z_W[2]))))


def _dense(times: np.ndarray, positions: np.ndarray, max_step: float):
    """(times, positions) linearly interpolated so no two rows differ by more than ``max_step`` in any joint."""
    out_t = [times[0]]
    out_q = [positions[0]]
    for k in range(1, len(times)):
        a, b = positions[k - 1], positions[k]
        steps = max(1, int(math.ceil(float(np.max(np.abs(b - a))) / max_step)))
        for j in range(1, steps + 1):
            r = j / steps
            out_t.append(times[k - 1] + r * (times[k] - times[k - 1]))
            out_q.append(a + r * (b - a))
    return np.array(out_t), np.array(out_q)


def verify_plan(plan: Plan, layout: Layout, *, upright_limit_rad: float = UPRIGHT_LIMIT_RAD,
                max_step_rad: float = MAX_CHECK_STEP_RAD) -> VerificationReport:
    """Check ``plan`` in ``layout`` independently of the optimiser; ExportError (E70x) at the first violation."""
    scenes = _Scenes(layout)
    base = scenes.base
    if tuple(plan.joint_names) != tuple(base.joint_names):
        raise ExportError(f"plan joints {plan.joint_names} do not match the robot's {base.joint_names}", code="E705")
    q_lower, q_upper, v_max = base.q_lower, base.q_upper, base.v_max
    held: str | None = None
    must_stay_upright = False
    previous_end = None
    previous_time = -math.inf
    checked = 0
    min_clearance = math.inf
    for segment in plan.segments:
        times = np.asarray(segment.times, float)
        positions = np.asarray(segment.positions, float)
        if positions.ndim != 2 or positions.shape[1] != len(base.joint_names) or len(times) != len(positions) \
                or len(times) == 0:
            raise ExportError(f"{_where(segment, float(times[0]) if len(times) else 0.0)}: positions must be N x 6 "
                              f"with one time each (got {positions.shape}, {len(times)} times)", code="E705")
        if not (np.all(np.isfinite(times)) and np.all(np.isfinite(positions))):
            raise ExportError(f"{_where(segment, float(times[0]))}: non-finite time or joint value", code="E705")
        if np.any(np.diff(times) <= 0.0) or times[0] < previous_time - 1e-9:
            bad = int(np.argmax(np.diff(times) <= 0.0)) if np.any(np.diff(times) <= 0.0) else 0
            raise ExportError(f"{_where(segment, float(times[bad]))}: times must increase", code="E705")
        if previous_end is not None:
            jump = float(np.max(np.abs(positions[0] - previous_end)))
            if jump > 1e-6:
                raise ExportError(f"{_where(segment, float(times[0]))}: the path jumps {math.degrees(jump):.2f} deg "
                                  "from the end of the previous primitive", code="E705")
        # joint position limits
        below = positions < q_lower[None, :] - POSITION_TOLERANCE_RAD
        above = positions > q_upper[None, :] + POSITION_TOLERANCE_RAD
        if np.any(below | above):
            k, j = map(int, np.argwhere(below | above)[0])
            raise ExportError(f"{_where(segment, float(times[k]))}: {base.joint_names[j]} at "
                              f"{math.degrees(positions[k, j]):.2f} deg is outside its limits "
                              f"[{math.degrees(q_lower[j]):.1f}, {math.degrees(q_upper[j]):.1f}] deg", code="E701")
        # joint velocity limits (finite differences of the stored samples)
        if len(times) > 1:
            velocity = np.abs(np.diff(positions, axis=0)) / np.diff(times)[:, None]
            over = velocity > v_max[None, :] * (1.0 + VELOCITY_TOLERANCE)
            if np.any(over):
                k, j = map(int, np.argwhere(over)[0])
                raise ExportError(f"{_where(segment, float(times[k]))}: {base.joint_names[j]} moves at "
                                  f"{velocity[k, j]:.3f} rad/s, over its limit {v_max[j]:.3f} rad/s", code="E702")
        # grip events change what is held
        if segment.primitive == "grab" or segment.gripper == "close":
            held = scenes.held_at(positions[0])
            if held is None:
                raise ExportError(f"{_where(segment, float(times[0]))}: the gripper closes where no object's grasp "
                                  "frame is", code="E706")
            must_stay_upright = layout.object(held).role in CONTAINER_ROLES
        elif segment.primitive == "release" or segment.gripper == "open":
            held = None
            must_stay_upright = False
        if segment.primitive in POURING_PRIMITIVES:
            must_stay_upright = False
        scene = scenes.scene(held)
        checker = scene.collision_checker()
        dense_t, dense_q = _dense(times, positions, max_step_rad)
        for t, q in zip(dense_t, dense_q):
            min_clearance = min(min_clearance, scene.min_distance(q, influence_distance=0.1))
            if not checker.CheckConfigCollisionFree(q):
                pairs = scene.collisions(q)
                what = ", ".join(f"{a} with {b} ({d * 1000:.1f} mm)" for a, b, d in pairs[:2]) or "unknown bodies"
                raise ExportError(f"{_where(segment, float(t))}: collision: {what}", code="E703")
            if must_stay_upright and held is not None:
                tilt = scenes.tilt(held, q)
                if tilt > upright_limit_rad + TILT_TOLERANCE_RAD:
                    raise ExportError(f"{_where(segment, float(t))}: held {held} is tilted {math.degrees(tilt):.1f} deg "
                                      f"before its pour (limit {math.degrees(upright_limit_rad):.0f} deg)", code="E704")
        checked += len(dense_q)
        previous_end = positions[-1]
        previous_time = float(times[-1])
    return VerificationReport(checked_configurations=checked,
                              min_clearance_m=float(min_clearance if math.isfinite(min_clearance) else 0.1),
                              segments=len(plan.segments))


def held_object_tracks(plan: Plan, layout: Layout, *, period_s: float = 0.1) -> dict[str, list]:
    """Poses of every object the plan picks up, for the viewer: name -> [(time s, 4x4 X_WO)].

    Held objects follow the TCP (found from the grip events as in :func:`verify_plan`), sampled
    about every ``period_s``; before their first grasp and after each release they stay put.
    """
    scenes = _Scenes(layout)
    plant = scenes.base.plant
    tracks: dict[str, list] = {}
    held: str | None = None
    last_t = -math.inf

    def rest_pose(name: str) -> np.ndarray:
        body = plant.GetBodyByName("body", plant.GetModelInstanceByName(name))
        return body.EvalPoseInWorld(scenes.base.plant_context()).GetAsMatrix4()

    for segment in plan.segments:
        times = np.asarray(segment.times, float)
        positions = np.asarray(segment.positions, float)
        if segment.primitive == "grab" or segment.gripper == "close":
            held = scenes.held_at(positions[0])
            if held is not None and held not in tracks:
                tracks[held] = [(0.0, rest_pose(held))] if times[0] > 0.0 else []
        elif segment.primitive == "release" or segment.gripper == "open":
            held = None
            continue
        if held is None:
            continue
        for k, (t, q) in enumerate(zip(times, positions)):
            if k not in (0, len(times) - 1) and t - last_t < period_s:
                continue
            if tracks[held] and t <= tracks[held][-1][0]:
                continue
            X_WO = scenes.base.tcp_pose(q) @ scenes.X_TO(held)
            tracks[held].append((float(t), X_WO.GetAsMatrix4()))
            last_t = t
    return tracks
