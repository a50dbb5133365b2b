"""Animate a plan in Meshcat: a self-contained HTML recording, or a live view in the browser.

The viewing plant is the layout's scene with every object except the table on a floating joint,
so that objects can move.  Each frame sets the arm's joint positions and the objects' poses in
the plant context and force-publishes the MeshcatVisualizer into a recording
(``StartRecording(set_transforms_while_recording=False)``, then ``PublishRecording``).

Held objects: ``object_tracks`` (name -> [(time s, 4x4 pose in the world)], interpolated
linearly in position and by slerp in orientation) moves objects explicitly.  Objects without a
track follow the gripper automatically: at each ``grip close`` event of the plan the object
whose ``grasp`` frame is nearest the TCP (within ``ATTACH_DISTANCE``) is attached with its
current offset, and it stays where it is released at the next ``grip open``.

Food bodies (``Plan.foods``: a pancake poured on the hot plate, turned over, served) follow their planned poses;
before a body appears it is drawn inside the table top (:data:`FOOD_HIDDEN_Z`), out of sight.

Keyframes: Meshcat's player interpolates every body's pose between recorded frames (three.js keyframe
tracks: position linearly, orientation by quaternion slerp), so the recording keeps only the frames that
hold the played picture within :data:`TOLERANCE_M` of the plan (:func:`_keyframe_ticks`) and those on
both sides of every grip event and every start or stop of motion.  ``fps`` is the recording's clock:
keyframes fall on its ticks, so 1/fps is the finest spacing of keyframes (at most fps frames a second).
"""

from __future__ import annotations

import contextlib
import math
import os
import pathlib
import tempfile
import webbrowser
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from pydrake.geometry import Meshcat, MeshcatParams, MeshcatVisualizer, MeshcatVisualizerParams, Role
from pydrake.math import RigidTransform
from pydrake.trajectories import PiecewisePose

from kitchen_planner.errors import ExportError, SceneError
from kitchen_planner.planning.layout import GRIPPER_NAME, ROBOT_NAME, Layout
from kitchen_planner.planning.scene import JOINT_NAMES, Q_HOME, FoodBody, make_builder, quiet_drake
from kitchen_planner.planning.sweep import ChainKinematics
from kitchen_planner.types import Plan

ATTACH_DISTANCE = 0.03  # m: a grip-close attaches the object whose grasp frame is this close to the TCP
DEFAULT_FPS = 30.0  # 1/s: the recording's clock; keyframes fall on its ticks (an upper bound of the frame rate)
TOLERANCE_M = 0.003  # m: how far the player's interpolated picture may stray from the plan (at the clock's ticks)
PROBE_M = 0.15  # m: the arm's links are checked at their origin and this far from it along each axis
HELD_REACH_M = 0.22  # m: the gripper is checked at its TCP and this far beyond it (a held utensil's far end)
OBJECT_EXTENT_M = 0.25  # m: bound on the distance of a tracked object's points from its body frame
FOOD_HIDDEN_Z = -0.025  # m: a food body not there yet is drawn at this height, inside the 0.04 m table top
MESHCAT_PREFIX = "kitchen"  # meshcat path of the scene: /drake/kitchen/<model instance>/...

# Camera: front-right, above the table, looking at the workspace (m).
CAMERA_POSITION = (0.80, -0.70, 0.70)
CAMERA_TARGET = (0.05, 0.0, 0.08)


@dataclass
class _Timeline:
    times: np.ndarray  # (N,) s, non-decreasing
    positions: np.ndarray  # (N, 6) rad
    events: list  # (time s, "open" / "close")

    @property
    def duration(self) -> float:
        return float(self.times[-1]) if len(self.times) else 0.0

    def q(self, t: float) -> np.ndarray:
        if len(self.times) == 0:
            return Q_HOME.copy()
        return np.array([np.interp(t, self.times, self.positions[:, j]) for j in range(self.positions.shape[1])])


def _timeline(plan: Plan) -> _Timeline:
    times, positions, events = [], [], []
    for segment in plan.segments:
        segment_times = np.asarray(segment.times, dtype=float).reshape(-1)
        segment_positions = np.asarray(segment.positions, dtype=float).reshape(len(segment_times), -1)
        if segment_positions.shape[1] != len(JOINT_NAMES):
            raise ExportError(f"step {segment.step} {segment.primitive}: positions have "
                              f"{segment_positions.shape[1]} columns, expected {len(JOINT_NAMES)}",
                              code="E701")
        times.append(segment_times)
        positions.append(segment_positions)
        if segment.gripper in ("open", "close") and len(segment_times):
            events.append((float(segment_times[0]), segment.gripper))
    if not times:
        return _Timeline(np.zeros(0), np.zeros((0, len(JOINT_NAMES))), [])
    all_times = np.concatenate(times)
    all_positions = np.concatenate(positions)
    order = np.argsort(all_times, kind="stable")
    return _Timeline(all_times[order], all_positions[order], sorted(events, key=lambda e: e[0]))


class _Animator:
    """The viewing diagram and the poses of every object over time."""

    def __init__(self, layout: Layout, meshcat: Meshcat, fps: float, object_tracks, hidden: Iterable[str],
                 foods=()):
        food_bodies = [FoodBody(f.name, f.model_url, X_WF=_hidden_pose(f)) for f in foods]
        builder = make_builder(layout, None, free_objects=True, foods=food_bodies)
        plant = builder.plant()
        params = MeshcatVisualizerParams(role=Role.kIllustration, prefix=MESHCAT_PREFIX,
                                         publish_period=1.0 / fps, delete_on_initialization_event=False)
        self.visualizer = MeshcatVisualizer.AddToBuilder(builder.builder(), builder.scene_graph(), meshcat, params)
        self.diagram = builder.Build()
        self.plant = plant
        self.meshcat = meshcat
        self.context = self.diagram.CreateDefaultContext()
        self.plant_context = plant.GetMyMutableContextFromRoot(self.context)
        self.robot = plant.GetModelInstanceByName(ROBOT_NAME)
        self.tcp = plant.GetFrameByName("tcp", plant.GetModelInstanceByName(GRIPPER_NAME))
        self.bodies = {}
        self.grasps = {}
        for placed in layout.objects:
            if placed.role in ("robot", "table"):
                continue
            instance = plant.GetModelInstanceByName(placed.name)
            self.bodies[placed.name] = plant.GetBodyByName("body", instance)
            if plant.HasFrameNamed("grasp", instance):
                self.grasps[placed.name] = plant.GetFrameByName("grasp", instance).GetFixedPoseInBodyFrame()
        for food in foods:
            self.bodies[food.name] = plant.GetBodyByName("body", plant.GetModelInstanceByName(food.name))
        self.rest = {name: body.EvalPoseInWorld(self.plant_context) for name, body in self.bodies.items()}
        self.tracks = {food.name: _track(food.name, _food_samples(food)) for food in foods}
        for name, samples in (object_tracks or {}).items():
            if name not in self.bodies:
                raise SceneError(f"object_tracks names {name!r}, which the layout does not have",
                                 path=layout.path, code="E513")
            self.tracks[name] = _track(name, samples)
        self.hidden = []
        for name in hidden:
            if name not in self.bodies and name not in (ROBOT_NAME, GRIPPER_NAME, "table"):
                raise SceneError(f"cannot hide {name!r}: the layout has no such object", path=layout.path,
                                 code="E513")
            self.hidden.append(name)

    def tcp_pose(self, q) -> RigidTransform:
        self.plant.SetPositions(self.plant_context, self.robot, q)
        return self.tcp.CalcPoseInWorld(self.plant_context)

    def attachments(self, timeline: _Timeline) -> list:
        """[(start s, end s, name, X_TcpObject)] from the plan's grip events."""
        intervals, current, poses = [], None, dict(self.rest)
        for time, action in timeline.events:
            X_WT = self.tcp_pose(timeline.q(time))
            if action == "close" and current is None:
                best, best_distance = None, ATTACH_DISTANCE
                for name, X_OG in self.grasps.items():
                    if name in self.tracks:
                        continue
                    distance = np.linalg.norm((poses[name] @ X_OG).translation() - X_WT.translation())
                    if distance <= best_distance:
                        best, best_distance = name, distance
                if best is not None:
                    current = (time, best, X_WT.inverse() @ poses[best])
            elif action == "open" and current is not None:
                start, name, X_TO = current
                intervals.append((start, time, name, X_TO))
                poses[name] = X_WT @ X_TO
                current = None
        if current is not None:
            start, name, X_TO = current
            intervals.append((start, math.inf, name, X_TO))
        return intervals

    def set_frame(self, t: float, q, intervals, clock_s: float | None = None) -> None:
        """Pose everything as the plan has it at ``t`` s; the recording files it at ``clock_s`` (default ``t``)."""
        self.context.SetTime(t if clock_s is None else clock_s)
        X_WT = self.tcp_pose(q)
        poses = dict(self.rest)
        for start, end, name, X_TO in intervals:  # in time order: later releases override
            if t >= end:
                poses[name] = self._released_pose(end, name, X_TO)
            elif t >= start:
                poses[name] = X_WT @ X_TO
        for name, trajectory in self.tracks.items():
            poses[name] = trajectory(t)
        for name, X_WO in poses.items():
            self.plant.SetFreeBodyPose(self.plant_context, self.bodies[name], X_WO)
        # tcp_pose() above set the arm; SetFreeBodyPose leaves it as it is.

    def _released_pose(self, end, name, X_TO) -> RigidTransform:
        return self._release_cache[(end, name)]

    def prepare(self, timeline: _Timeline):
        intervals = self.attachments(timeline)
        self._release_cache = {}
        for start, end, name, X_TO in intervals:
            if math.isfinite(end):
                self._release_cache[(end, name)] = self.tcp_pose(timeline.q(end)) @ X_TO
        return intervals

    def publish(self) -> None:
        self.visualizer.ForcedPublish(self.visualizer.GetMyContextFromRoot(self.context))

    def apply_view_settings(self) -> None:
        self.meshcat.SetCameraPose(np.array(CAMERA_POSITION), np.array(CAMERA_TARGET))
        for name in self.hidden:
            self.meshcat.SetProperty(f"/drake/{MESHCAT_PREFIX}/{name}", "visible", False)


def _hidden_pose(food) -> RigidTransform:
    """Where a food body is drawn before it appears: at its first pose, sunk into the table top."""
    matrix = np.array(food.poses[0], float)
    matrix[2, 3] = FOOD_HIDDEN_Z
    return RigidTransform(matrix)


def _food_samples(food) -> list:
    """A food body's track: hidden until it appears, then its planned poses."""
    samples = []
    if len(food.times) and food.times[0] > 0.0:
        samples += [(0.0, _hidden_pose(food).GetAsMatrix4()),
                    (max(0.0, float(food.times[0]) - 1e-3), _hidden_pose(food).GetAsMatrix4())]
    samples += [(float(t), pose) for t, pose in zip(food.times, food.poses)]
    return samples


class _Track:
    """An object's poses over time: linear in position and slerp in orientation between knots, held at the ends.

    Called with a time (s) it returns the pose (RigidTransform); ``times`` (s), ``positions`` (m) and
    ``quaternions`` (w, x, y, z; each on the near side of the one before) are its knots, for choosing keyframes.
    """

    def __init__(self, times: list, poses: list):
        self.times = np.asarray(times, float)
        self.positions = np.array([pose.translation() for pose in poses])
        quaternions = []
        for pose in poses:
            q = pose.rotation().ToQuaternion()
            w = np.array([q.w(), q.x(), q.y(), q.z()])
            if quaternions and np.dot(w, quaternions[-1]) < 0.0:
                w = -w
            quaternions.append(w)
        self.quaternions = np.array(quaternions)
        self._poses = poses
        self._trajectory = PiecewisePose.MakeLinear(list(times), poses) if len(times) > 1 else None

    def __call__(self, t: float) -> RigidTransform:
        if self._trajectory is None:
            return self._poses[0]
        return self._trajectory.GetPose(min(max(t, self.times[0]), self.times[-1]))

    def sample(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions (len(times), 3) m and quaternions (len(times), 4) at ``times`` s, as the track interpolates."""
        times = np.clip(np.asarray(times, float), self.times[0], self.times[-1])
        k = np.clip(np.searchsorted(self.times, times, side="right") - 1, 0, max(0, len(self.times) - 2))
        if len(self.times) == 1:
            return np.repeat(self.positions, len(times), axis=0), np.repeat(self.quaternions, len(times), axis=0)
        span = self.times[k + 1] - self.times[k]
        s = np.where(span > 0, (times - self.times[k]) / np.where(span > 0, span, 1.0), 1.0)
        positions = self.positions[k] + s[:, None] * (self.positions[k + 1] - self.positions[k])
        return positions, _slerp_pairs(self.quaternions[k], self.quaternions[k + 1], s)

    def change_times(self) -> list[float]:
        """Knot times where the object starts or stops moving (a jump, as a food body's appearance, is both)."""
        if len(self.times) < 2:
            return []
        moving = ((np.abs(np.diff(self.positions, axis=0)).max(axis=1) > 1e-9)
                  | (np.abs(np.diff(self.quaternions, axis=0)).max(axis=1) > 1e-9))
        changes = np.flatnonzero(np.diff(moving.astype(int))) + 1  # knot k: interval k-1 and interval k differ
        times = [float(self.times[k]) for k in changes]
        if moving[0]:
            times.append(float(self.times[0]))
        if moving[-1]:
            times.append(float(self.times[-1]))
        return times

    def deviation(self, ta: float, tb: float, ends=None, inside: slice | None = None) -> float:
        """Largest distance (m) of the track's knots inside (ta, tb) from the player's interpolation between ta
        and tb: position error plus the orientation error (rad) times :data:`OBJECT_EXTENT_M`.

        ``ends`` ((position, quaternion) at ta and at tb) and ``inside`` (the knots strictly inside), if the
        caller has them."""
        if inside is None:
            inside = slice(int(np.searchsorted(self.times, ta, side="right")),
                           int(np.searchsorted(self.times, tb, side="left")))
        times = self.times[inside]
        if not len(times):
            return 0.0
        if ends is None:
            positions, quaternions = self.sample(np.array([ta, tb]))
            ends = ((positions[0], quaternions[0]), (positions[1], quaternions[1]))
        (pa, qa), (pb, qb) = ends
        s = (times - ta) / (tb - ta)
        position_error = np.linalg.norm(self.positions[inside] - (pa + s[:, None] * (pb - pa)), axis=1)
        dots = np.abs(np.sum(self.quaternions[inside] * _slerp(qa, qb, s), axis=1))
        angle_error = 2.0 * np.arccos(np.clip(dots, 0.0, 1.0))
        return float(np.max(position_error + OBJECT_EXTENT_M * angle_error))


def _slerp_pairs(q0: np.ndarray, q1: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Row-wise slerp from q0[i] (s = 0) to q1[i] (s = 1), unit quaternions (n, 4)."""
    dots = np.sum(q0 * q1, axis=1)
    q1 = np.where(dots[:, None] < 0.0, -q1, q1)
    dots = np.abs(dots)
    theta = np.arccos(np.clip(dots, -1.0, 1.0))
    near = dots > 1.0 - 1e-12
    sin_theta = np.where(near, 1.0, np.sin(theta))
    w0 = np.where(near, 1.0 - s, np.sin((1.0 - s) * theta) / sin_theta)
    w1 = np.where(near, s, np.sin(s * theta) / sin_theta)
    out = w0[:, None] * q0 + w1[:, None] * q1
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def _slerp(q0: np.ndarray, q1: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Unit quaternions (len(s), 4) along the shorter arc from q0 (s = 0) to q1 (s = 1)."""
    shape = (len(s), 4)
    return _slerp_pairs(np.broadcast_to(q0, shape), np.broadcast_to(q1, shape), s)


def _track(name: str, samples: Sequence) -> _Track:
    times, poses = [], []
    for time, pose in samples:
        matrix = np.asarray(pose.GetAsMatrix4() if isinstance(pose, RigidTransform) else pose, dtype=float)
        if matrix.shape != (4, 4):
            raise SceneError(f"object_tracks[{name!r}]: each pose must be a 4x4 matrix", code="E513")
        if times and time <= times[-1]:
            if time < times[-1]:
                raise SceneError(f"object_tracks[{name!r}]: times must increase", code="E513")
            poses[-1] = RigidTransform(matrix)
            continue
        times.append(float(time))
        poses.append(RigidTransform(matrix))
    if not times:
        raise SceneError(f"object_tracks[{name!r}] is empty", code="E513")
    return _Track(times, poses)


class _ArmModel:
    """The arm's moving bodies (links, gripper) as the recording draws them, with forward kinematics for many
    configurations at once (:class:`kitchen_planner.planning.sweep.ChainKinematics`), and the probe points
    (body frame, m) where the played picture is checked."""

    def __init__(self, animator: "_Animator"):
        plant = animator.plant
        self.joints = [plant.GetJointByName(name, animator.robot) for name in JOINT_NAMES]
        self._bodies = [int(joint.child_body().index()) for joint in self.joints] + [int(animator.tcp.body().index())]
        self._kinematics = ChainKinematics(plant, plant.CreateDefaultContext(), self._bodies)
        self._positions = plant.num_positions()
        self._starts = [joint.position_start() for joint in self.joints]
        axes = [sign * PROBE_M * axis for axis in np.eye(3) for sign in (1.0, -1.0)]
        link_probes = np.array([np.zeros(3)] + axes)
        tcp = animator.tcp.GetFixedPoseInBodyFrame().translation()
        gripper_probes = np.array([np.zeros(3), tcp] + [tcp + HELD_REACH_M / PROBE_M * a for a in axes])
        width = max(len(link_probes), len(gripper_probes))
        pad = lambda points: np.vstack([points, np.repeat(points[:1], width - len(points), axis=0)])  # noqa: E731
        self.probes = np.array([pad(link_probes)] * len(self.joints) + [pad(gripper_probes)])  # (B, P, 3)
        self._probes_t = np.swapaxes(self.probes, 1, 2)  # (B, 3, P)

    def poses(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World rotations (N, B, 3, 3) and origins (N, B, 3) of link1..link6 and the gripper for q (N, 6)."""
        full = np.zeros((len(q), self._positions))
        full[:, self._starts] = q
        poses = self._kinematics.poses(full, self._bodies)
        return (np.stack([poses[b][0] for b in self._bodies], axis=1),
                np.stack([poses[b][1] for b in self._bodies], axis=1))

    def points(self, rotations: np.ndarray, origins: np.ndarray) -> np.ndarray:
        """World positions (N, B, 3, P) of the probe points (coordinates in axis 2)."""
        return rotations @ self._probes_t + origins[..., None]

    def played_error(self, a, b, s: np.ndarray, truth: np.ndarray) -> float:
        """Largest distance (m) between ``truth`` (n, B, 3, P) and the probe points as the player draws them at
        fractions ``s`` (n,) of the way from keyframe pose ``a`` to ``b`` ((rotations, origins) of one frame):
        origins linearly, rotations by slerp (the shortest rotation from a's to b's, a share s of it)."""
        (Ra, pa), (Rb, pb) = a, b
        relative = np.swapaxes(Ra, -1, -2) @ Rb  # (B, 3, 3), in a's body frame
        cos = np.clip((np.trace(relative, axis1=-2, axis2=-1) - 1.0) / 2.0, -1.0, 1.0)
        angle = np.arccos(cos)
        if float(angle.max()) > 3.0:  # near a half turn the shortest rotation is ambiguous: split the interval
            return math.inf
        vee = np.stack([relative[:, 2, 1] - relative[:, 1, 2], relative[:, 0, 2] - relative[:, 2, 0],
                        relative[:, 1, 0] - relative[:, 0, 1]], axis=-1)
        norm = np.linalg.norm(vee, axis=-1, keepdims=True)
        axis = np.where(norm > 1e-12, vee / np.where(norm > 1e-12, norm, 1.0), np.array([0.0, 0.0, 1.0]))
        # Slerp: R(s) = Ra (I + sin(s angle) K + (1 - cos(s angle)) K^2), K the axis' cross-product matrix.
        K = np.zeros(axis.shape[:-1] + (3, 3))
        K[..., 0, 1], K[..., 0, 2], K[..., 1, 2] = -axis[..., 2], axis[..., 1], -axis[..., 0]
        K = K - np.swapaxes(K, -1, -2)
        RaK = Ra @ K
        A0, A1, A2 = Ra @ self._probes_t, RaK @ self._probes_t, (RaK @ K) @ self._probes_t  # (B, 3, P)
        turn = s[:, None] * angle  # (n, B)
        shown = (A0 + np.sin(turn)[:, :, None, None] * A1 + (1.0 - np.cos(turn))[:, :, None, None] * A2
                 + (pa + s[:, None, None] * (pb - pa))[..., None])  # (n, B, 3, P)
        return float(np.sqrt(((shown - truth) ** 2).sum(axis=-2)).max())


def _frame_times(timeline: _Timeline, fps: float, tracks, arm: _ArmModel,
                 tolerance_m: float | None = None) -> list[float]:
    """Keyframe times (s): :func:`_keyframe_ticks` on the recording's clock."""
    return [min(k / fps, timeline.duration) for k in _keyframe_ticks(timeline, fps, tracks, arm, tolerance_m)]


def _keyframe_ticks(timeline: _Timeline, fps: float, tracks, arm: _ArmModel,
                    tolerance_m: float | None = None) -> list[int]:
    """Keyframes as ticks k of the recording's 1/fps clock (frame k shows the plan at min(k / fps, duration)),
    few enough, and keeping the played picture within ``tolerance_m`` (m; default :data:`TOLERANCE_M`) of the plan.

    Meshcat interpolates every body's pose between recorded frames, so a keyframe is needed only where
    that interpolation would stray from the plan by more than the tolerance: the arm's links and gripper
    (``arm``'s probe points, the gripper's reaching a held utensil's far end) are played back between two
    candidate keyframes and compared with the plan (forward kinematics) at every clock tick in between; a
    tracked object or food body at its knots (position error plus orientation error times
    :data:`OBJECT_EXTENT_M`).  Keyframes are also put on both clock ticks around every instant where
    something starts or stops moving: the arm (the ends of still stretches: waits, grips), a grip event
    (grab, release), a tracked object or food body (appearing, flipping, being picked up).  Where one
    tick is already too long for the tolerance (motion faster than fps allows), every tick is a keyframe.
    """
    tolerance_m = TOLERANCE_M if tolerance_m is None else tolerance_m
    duration = timeline.duration
    last = max(1, int(math.ceil(duration * fps - 1e-9)))
    grid = np.minimum(np.arange(last + 1) / fps, duration)
    if len(timeline.times) == 0:
        return list(range(last + 1))
    samples, positions = timeline.times, timeline.positions
    at_grid = np.column_stack([np.interp(grid, samples, positions[:, j]) for j in range(positions.shape[1])])
    track_list = [track for track in (tracks or {}).values() if isinstance(track, _Track)]

    changes = [time for time, _ in timeline.events]
    moving = np.abs(np.diff(positions, axis=0)).max(axis=1) > 1e-9
    flips = np.flatnonzero(np.diff(moving.astype(int))) + 1
    changes += [float(samples[k]) for k in flips]
    for track in track_list:
        changes += track.change_times()
    required = {0, last}
    for time in changes:
        tick = time * fps
        required.update(k for k in (int(math.floor(tick + 1e-9)), int(math.ceil(tick - 1e-9))) if 0 <= k <= last)
    required = sorted(required)

    tick_rotations, tick_origins = arm.poses(at_grid)
    tick_points = arm.points(tick_rotations, tick_origins)
    tick_moves = np.concatenate([[0], np.cumsum(np.abs(np.diff(at_grid, axis=0)).max(axis=1) > 1e-12)]).tolist()
    after = np.searchsorted(samples, grid, side="right").tolist()  # first sample after tick k
    before = np.searchsorted(samples, grid, side="left").tolist()  # first sample at or after tick k
    track_knots = [(track, *track.sample(grid), np.searchsorted(track.times, grid, side="right").tolist(),
                    np.searchsorted(track.times, grid, side="left").tolist()) for track in track_list]

    def fits(a: int, b: int) -> bool:
        ta, tb = grid[a], grid[b]
        ends = (tick_rotations[a], tick_origins[a]), (tick_rotations[b], tick_origins[b])
        if tick_moves[b] > tick_moves[a] and b > a + 1:  # the arm moves: play it back at the ticks in between
            s = (grid[a + 1:b] - ta) / (tb - ta)
            if arm.played_error(*ends, s, tick_points[a + 1:b]) > tolerance_m:
                return False
        for track, track_positions, track_quaternions, knots_after, knots_before in track_knots:
            if knots_before[b] > knots_after[a] and track.deviation(
                    ta, tb, ((track_positions[a], track_quaternions[a]), (track_positions[b], track_quaternions[b])),
                    slice(knots_after[a], knots_before[b])) > tolerance_m:
                return False
        return True

    keep, length = [0], 1
    for stop in required[1:]:
        a = keep[-1]
        while a < stop:
            # A long interval from a that fits (one tick always: the clock allows no finer), searched from the
            # last interval's length in steps of 2 and one of 1.5 (within 2/3 of the longest, few trials).
            trial = min(a + length, stop)
            if fits(a, trial):
                good = trial
                while good < stop and fits(a, min(a + 2 * (good - a), stop)):
                    good = min(a + 2 * (good - a), stop)
                middle = min(a + (3 * (good - a)) // 2, stop)
                if good < middle < min(a + 2 * (good - a), stop) and fits(a, middle):
                    good = middle
            else:
                good = a + max(1, (trial - a) // 2)
                while good > a + 1 and not fits(a, good):
                    good = a + max(1, (good - a) // 2)
                middle = a + (3 * (good - a)) // 2
                if good < middle < trial and fits(a, middle):
                    good = middle
            keep.append(good)
            length, a = good - a, good
    return keep


def _animate(layout: Layout, plan: Plan, meshcat: Meshcat, fps: float, object_tracks, hidden,
             set_transforms: bool) -> _Animator:
    if fps <= 0:
        raise ValueError("fps must be positive")
    timeline = _timeline(plan)
    animator = _Animator(layout, meshcat, fps, object_tracks, hidden, foods=getattr(plan, "foods", ()))
    intervals = animator.prepare(timeline)
    animator.visualizer.StartRecording(set_transforms_while_recording=set_transforms)
    for k in _keyframe_ticks(timeline, fps, animator.tracks, _ArmModel(animator)):
        t = min(k / fps, timeline.duration)
        animator.set_frame(t, timeline.q(t), intervals, clock_s=(k + 0.5) / fps)  # Meshcat files it at floor(fps t)
        animator.publish()
    animator.visualizer.StopRecording()
    animator.visualizer.PublishRecording()
    animator.apply_view_settings()
    return animator


def record_html(layout: Layout, plan: Plan, path, *, object_tracks: Mapping | None = None,
                fps: float = DEFAULT_FPS, hidden: Iterable[str] = ()) -> None:
    """Write the animated plan as a self-contained Meshcat HTML file (opens offline), atomically.

    ``fps`` (1/s): the recording's clock; keyframes are chosen among its ticks (at most ``fps`` a second).
    ``hidden`` names model instances (objects, ``vp6242``, ``gripper``, ``table``) drawn invisible.
    """
    path = pathlib.Path(path)
    with quiet_drake():
        meshcat = Meshcat(MeshcatParams(port=0, host="localhost"))
        _animate(layout, plan, meshcat, fps, object_tracks, tuple(hidden), set_transforms=False)
        html = meshcat.StaticHtml()
    directory = path.parent if str(path.parent) else pathlib.Path(".")
    try:
        with tempfile.NamedTemporaryFile("w", encoding="utf-8", dir=directory, prefix=f".{path.name}.",
                                         suffix=".tmp", delete=False) as handle:
            temporary = handle.name
            handle.write(html)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)  # an ordinary file's mode, not the temporary file's 0600
        os.replace(temporary, path)
    except OSError as exc:
        with contextlib.suppress(NameError, OSError):
            os.unlink(temporary)
        raise ExportError(f"cannot write the HTML recording: {exc}", path=str(path), code="E702") from None


_LIVE_VIEWERS: list = []  # keep live Meshcat servers (and their diagrams) alive after view() returns


def view(layout: Layout, plan: Plan, *, open_browser: bool = True, object_tracks: Mapping | None = None,
         fps: float = DEFAULT_FPS, port: int | None = None) -> str:
    """Serve the animated plan in a live Meshcat and return its URL (the browser opens it if asked).

    The server lives as long as this Python process; the recording plays from Meshcat's
    animation controls.  Nothing is printed.
    """
    with quiet_drake():
        meshcat = Meshcat(MeshcatParams(port=port, host="localhost")) if port is not None else Meshcat()
        animator = _animate(layout, plan, meshcat, fps, object_tracks, (), set_transforms=True)
    _LIVE_VIEWERS.append((meshcat, animator))
    url = meshcat.web_url()
    if open_browser:
        webbrowser.open(url)
    return url
