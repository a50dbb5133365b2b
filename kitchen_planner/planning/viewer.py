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
from kitchen_planner.types import Plan

ATTACH_DISTANCE = 0.03  # m: a grip-close attaches the object whose grasp frame is this close to the TCP
DEFAULT_FPS = 20.0  # frames per second of recordings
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

    def set_frame(self, t: float, q, intervals) -> None:
        self.context.SetTime(t)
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


def _track(name: str, samples: Sequence) -> "callable":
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
    if len(times) == 1:
        return lambda t: poses[0]
    trajectory = PiecewisePose.MakeLinear(times, poses)

    def pose_at(t: float) -> RigidTransform:
        return trajectory.GetPose(min(max(t, times[0]), times[-1]))

    return pose_at


def _frame_times(timeline: _Timeline, fps: float, tracks) -> list[float]:
    """Frame times (s) on a 1/fps grid, leaving out the inside of still stretches (waits, grips).

    Meshcat interpolates between recorded frames, so a pause needs only its first and last frame;
    this keeps recordings of plans with long waits small.
    """
    count = max(1, int(math.ceil(timeline.duration * fps)) + 1)
    times = [min(k / fps, timeline.duration) for k in range(count)]
    if tracks or count <= 2:
        return times
    states = np.array([timeline.q(t) for t in times])
    still = np.all(np.abs(np.diff(states, axis=0)) < 1e-9, axis=1)  # frame k -> k+1 shows no motion
    keep = [0]
    for k in range(1, count - 1):
        if not (still[k - 1] and still[k]):
            keep.append(k)
    keep.append(count - 1)
    return [times[k] for k in keep]


def _animate(layout: Layout, plan: Plan, meshcat: Meshcat, fps: float, object_tracks, hidden,
             set_transforms: bool) -> _Animator:
    if fps <= 0:
        raise ValueError("fps must be positive")
    timeline = _timeline(plan)
    animator = _Animator(layout, meshcat, fps, object_tracks, hidden, foods=getattr(plan, "foods", ()))
    intervals = animator.prepare(timeline)
    animator.visualizer.StartRecording(set_transforms_while_recording=set_transforms)
    for t in _frame_times(timeline, fps, animator.tracks):
        animator.set_frame(t, timeline.q(t), intervals)
        animator.publish()
    animator.visualizer.StopRecording()
    animator.visualizer.PublishRecording()
    animator.apply_view_settings()
    return animator


def record_html(layout: Layout, plan: Plan, path, *, object_tracks: Mapping | None = None,
                fps: float = DEFAULT_FPS, hidden: Iterable[str] = ()) -> None:
    """Write the animated plan as a self-contained Meshcat HTML file (opens offline), atomically.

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
