"""Dense collision checks that measure some configurations and prove the others by a swept bound.

A dense path (configurations a fraction of a degree apart) is mostly far from everything, and a collision check
costs the same far away as close by.  :class:`SweptChecker` answers "is every configuration of this path free for
this collision checker" with the checker's own test, exactly: a configuration is either *measured* (every pair's
signed distance in the checker's scene, the checker's padding and filters: a pair within its padding is a
collision, as ``CheckConfigCollisionFree`` decides) or *proven* from a measured one, when no body can have moved
far enough to close any pair's slack:

- each moving body's move from the measured configuration is bounded by the farthest travel of the points that
  carry its shapes (box corners, capsule and cylinder ends, sphere centres) plus ``2 sin(theta / 2)`` times the
  radius round those points (``theta`` the body's rotation), from forward kinematics of both configurations
  (:class:`ChainKinematics`, the plant's own joint frames);
- every pair of a moving and a static body keeps ``distance - padding`` above the moving body's bound plus
  :data:`DISTANCE_TOLERANCE_M`; a pair of the robot's own bodies keeps it above one body's bound computed in the
  other's frame (their relative move); a pair not measured (farther than the largest padding plus
  :data:`MEASURED_SLACK_M`) counts with that slack.

So the answer is the one checking every configuration gives (tested); only the work differs.  Scenes whose
moving bodies have shapes without a bound here (meshes), added checker shapes, or joints other than revolute and
weld use the plain checks.  Lengths m, angles rad.
"""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np
from pydrake.common import Parallelism
from pydrake.geometry import Box, Capsule, Cylinder, Ellipsoid, GeometrySet, Role, Sphere
from pydrake.multibody.tree import BodyIndex, JointIndex

#: Pairs closer than the largest padding plus this are measured (m): the slack of every pair not measured.
MEASURED_SLACK_M = 0.02
#: What a proof keeps beyond the bodies' moves (m): the signed distances' own numerical error, twice, with room.
DISTANCE_TOLERANCE_M = 1e-4
#: Configurations checked in the first pass (every this many, and the last): a path that collides is usually
#: refused there, after a sixteenth of the work.
FIRST_PASS_STRIDE = 16
#: Forward kinematics must reproduce the plant's body poses to this (m, and rad-sized rotation entries).
KINEMATICS_TOLERANCE = 1e-9


class Unsupported(Exception):
    """The scene has something the swept bound does not cover: use the plain checks."""


def _shape_points(shape) -> tuple[np.ndarray, float]:
    """Points (K x 3, in the shape's frame) and a radius round them that together contain the shape."""
    if isinstance(shape, Box):
        half = np.array([shape.width(), shape.depth(), shape.height()]) / 2.0
        corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
        return corners * half, 0.0
    if isinstance(shape, (Capsule, Cylinder)):
        half = shape.length() / 2.0
        return np.array([[0.0, 0.0, -half], [0.0, 0.0, half]]), shape.radius()
    if isinstance(shape, Sphere):
        return np.zeros((1, 3)), shape.radius()
    if isinstance(shape, Ellipsoid):
        return np.zeros((1, 3)), max(shape.a(), shape.b(), shape.c())
    raise Unsupported(f"no swept bound for a moving {type(shape).__name__}")


def _rotations(axis: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """Rotation matrices (N x 3 x 3) about the unit ``axis`` by ``angles`` (N,) (Rodrigues)."""
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    s, c = np.sin(angles)[:, None, None], np.cos(angles)[:, None, None]
    return np.eye(3) + s * k + (1.0 - c) * (k @ k)


class ChainKinematics:
    """World poses of a plant's bodies for many configurations at once, from its joints' fixed frames.

    Every joint must be revolute or a weld (the arm's six joints and the welded objects); a body is placed by
    ``X_WP X_PF R(axis, q) X_CM^-1`` along its joints from the world.  Checked against the plant at build time."""

    def __init__(self, plant, context, bodies):
        self._steps: dict[int, tuple] = {}  # body index -> (parent index or None, X_PF (R, p), joint data)
        inboard = {}
        for index in range(plant.num_joints()):
            joint = plant.get_joint(JointIndex(index))
            inboard[int(joint.child_body().index())] = joint
        self._order: list[int] = []
        for body in bodies:
            self._add(plant, context, inboard, int(body))
        self._check(plant, context, bodies)

    def _add(self, plant, context, inboard, body: int) -> None:
        if body in self._steps:
            return
        joint = inboard.get(body)
        if joint is None:  # the world body
            if body != int(plant.world_body().index()):
                raise Unsupported(f"body {body} has no inboard joint")
            self._steps[body] = (None, None, None)
            self._order.append(body)
            return
        parent = int(joint.parent_body().index())
        self._add(plant, context, inboard, parent)
        if joint.num_positions() == 0:  # a weld: the child's pose in the parent's, the same at every q
            X = plant.CalcRelativeTransform(context, joint.parent_body().body_frame(), joint.child_body().body_frame())
            self._steps[body] = (parent, (X.rotation().matrix(), X.translation()), None)
        elif joint.type_name() == "revolute" and joint.num_positions() == 1:
            X_PF = joint.frame_on_parent().GetFixedPoseInBodyFrame()
            X_MC = joint.frame_on_child().GetFixedPoseInBodyFrame().inverse()
            axis = np.asarray(joint.revolute_axis(), float)
            self._steps[body] = (parent, (X_PF.rotation().matrix(), X_PF.translation()),
                                 (joint.position_start(), axis / np.linalg.norm(axis),
                                  X_MC.rotation().matrix(), X_MC.translation()))
        else:
            raise Unsupported(f"joint {joint.name()!r} is a {joint.type_name()} joint")
        self._order.append(body)

    def poses(self, q: np.ndarray, bodies) -> dict[int, tuple[np.ndarray, np.ndarray]]:
        """Body index -> (R_WB (N x 3 x 3), p_WB (N x 3)) at configurations ``q`` (N x nq)."""
        q = np.atleast_2d(np.asarray(q, float))
        n = len(q)
        done: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        for body in self._order:
            parent, fixed, revolute = self._steps[body]
            if parent is None:
                done[body] = (np.broadcast_to(np.eye(3), (n, 3, 3)), np.zeros((n, 3)))
                continue
            R, p = done[parent]
            R_F, p_F = fixed
            R, p = R @ R_F, p + R @ p_F
            if revolute is not None:
                start, axis, R_MC, p_MC = revolute
                R = R @ _rotations(axis, q[:, start])
                R, p = R @ R_MC, p + R @ p_MC
            done[body] = (R, p)
        return {int(b): done[int(b)] for b in bodies}

    def _check(self, plant, context, bodies) -> None:
        rng = np.random.default_rng(7)
        lower, upper = plant.GetPositionLowerLimits(), plant.GetPositionUpperLimits()
        q = rng.uniform(np.maximum(lower, -math.pi), np.minimum(upper, math.pi), (2, plant.num_positions()))
        poses = self.poses(q, bodies)
        for k in range(len(q)):
            plant.SetPositions(context, q[k])
            for body in bodies:
                X = plant.get_body(BodyIndex(int(body))).EvalPoseInWorld(context)
                R, p = poses[int(body)]
                if np.max(np.abs(R[k] - X.rotation().matrix())) > KINEMATICS_TOLERANCE or \
                        np.max(np.abs(p[k] - X.translation())) > KINEMATICS_TOLERANCE:
                    raise Unsupported(f"forward kinematics disagree with the plant at body {body}")


class SweptChecker:
    """Whether every configuration of a dense path is free for ``checker``: measured or proven (module docstring)."""

    def __init__(self, checker):
        if any(checker.GetAllAddedCollisionShapes().values()):
            raise Unsupported("the checker has added collision shapes")
        self.checker = checker
        diagram = checker.model()
        plant = diagram.plant()
        scene_graph = diagram.scene_graph()
        self._plant = plant
        self._context = diagram.CreateDefaultContext()
        self._plant_context = plant.GetMyMutableContextFromRoot(self._context)
        self._scene_graph_context = scene_graph.GetMyContextFromRoot(self._context)
        self._query_port = scene_graph.get_query_output_port()
        inspector = scene_graph.model_inspector()
        proximity = inspector.GetGeometryIds(GeometrySet(inspector.GetAllGeometryIds()), Role.kProximity)
        self._body_of: dict = {}  # geometry id -> body index
        shapes: dict[int, list] = {}
        for geometry in proximity:
            index = int(plant.GetBodyFromFrameId(inspector.GetFrameId(geometry)).index())
            self._body_of[geometry] = index
            shapes.setdefault(index, []).append(geometry)
        bodies = sorted(shapes)
        self._kinematics = ChainKinematics(plant, plant.CreateDefaultContext(), bodies)
        probe = np.zeros((2, plant.num_positions()))
        probe[1] = 1.0
        poses = self._kinematics.poses(probe, bodies)
        #: bodies whose pose depends on q, and for each the points (body frame) and radii that contain its shapes
        self._moving = [b for b in bodies
                        if not (np.array_equal(*poses[b][0]) and np.array_equal(*poses[b][1]))]
        if not self._moving:
            raise Unsupported("nothing in the scene moves")
        self._column = {body: k for k, body in enumerate(self._moving)}
        points, radii = [], []
        for body in self._moving:
            body_points, body_radii = [], []
            for geometry in shapes[body]:
                shape_points, radius = _shape_points(inspector.GetShape(geometry))  # Unsupported: plain checks
                X_BG = inspector.GetPoseInFrame(geometry)
                body_points.append((X_BG.rotation().matrix() @ shape_points.T).T + X_BG.translation())
                body_radii += [radius] * len(shape_points)
            points.append(np.vstack(body_points))
            radii.append(np.array(body_radii))
        width = max((len(r) for r in radii), default=1)
        # padded to one width by repeating a body's first point (a bound is a maximum over points)
        self._points = np.array([np.vstack([p, np.repeat(p[:1], width - len(p), axis=0)]) for p in points])
        self._radii = np.array([np.concatenate([r, np.repeat(r[:1], width - len(r))]) for r in radii])
        self._own_pairs = [(a, b) for k, a in enumerate(self._moving) for b in self._moving[k + 1:]]

    # ------------------------------------------------------------------ the two kinds of evidence

    def _measure(self, q: np.ndarray, padding: np.ndarray, filtered: np.ndarray):
        """None when q collides as the checker decides (an unfiltered pair at or within its padding), else the
        pairs closer than the largest padding plus MEASURED_SLACK_M: (body a, body b, distance - padding m)."""
        self._plant.SetPositions(self._plant_context, q)
        query = self._query_port.Eval(self._scene_graph_context)
        pairs = query.ComputeSignedDistancePairwiseClosestPoints(float(np.max(padding)) + MEASURED_SLACK_M)
        measured = []
        body_of = self._body_of
        for pair in pairs:
            body_a, body_b = body_of[pair.id_A], body_of[pair.id_B]
            if filtered[body_a, body_b]:
                continue
            margin = pair.distance - padding[body_a, body_b]
            if margin <= 0.0:
                return None
            measured.append((body_a, body_b, margin))
        return measured

    def _record(self, measured, own: dict, env_slack: np.ndarray, own_slack: np.ndarray) -> None:
        """Into ``env_slack`` (per moving body) and ``own_slack`` (per unfiltered pair of the robot's own bodies),
        both starting at MEASURED_SLACK_M (every pair not measured keeps more), the smallest measured
        ``distance - padding`` of each: pairs of a moving and a static body by the moving one."""
        column = self._column
        for body_a, body_b, margin in measured:
            if body_a in column and body_b in column:
                k = own[(min(body_a, body_b), max(body_a, body_b))]
                own_slack[k] = min(own_slack[k], margin)
            elif body_a in column or body_b in column:
                k = column[body_a] if body_a in column else column[body_b]
                env_slack[k] = min(env_slack[k], margin)
            # two static bodies: their distance cannot change

    @staticmethod
    def _point_moves(points, rotations, radii, sources: np.ndarray, js: np.ndarray) -> np.ndarray:
        """Bound (len(js) x bodies, m) on how far any point of each body's shapes is at configuration js[k] from
        where it was at sources[k]: the farthest of its points' travel plus ``2 sin(theta / 2)`` times that
        point's radius (theta: the body's rotation).  ``points``: N x bodies x 3 x K, ``rotations``:
        N x bodies x 3 x 3, ``radii``: bodies x K."""
        travel = np.sqrt(np.sum(np.square(points[js] - points[sources]), axis=2))  # J x bodies x K
        trace = np.sum(rotations[js] * rotations[sources], axis=(2, 3))  # tr(R_j R_i^T)
        chord = np.sqrt(np.clip(3.0 - trace, 0.0, None))  # 2 sin(theta / 2)
        return np.max(travel + chord[:, :, None] * radii, axis=2)

    def _proven(self, frames, env_slack, own_slack, sources: np.ndarray, js: np.ndarray) -> np.ndarray:
        """Which configurations ``js`` the measurements at ``sources`` (one each) prove free."""
        world, rotations, relative, relative_rotations, own_radii = frames
        moves = self._point_moves(world, rotations, self._radii, sources, js)
        ok = np.all(moves + DISTANCE_TOLERANCE_M < env_slack[sources], axis=1)
        if own_slack.shape[1]:  # the robot's own pairs: one body's move in the other's frame
            own_moves = self._point_moves(relative, relative_rotations, own_radii, sources, js)
            ok &= np.all(own_moves + DISTANCE_TOLERANCE_M < own_slack[sources], axis=1)
        return ok

    # ------------------------------------------------------------------ the check

    def _frames(self, dense: np.ndarray, own: dict):
        """Each moving body's shape points and rotation in the world at every configuration, and for each of the
        robot's own pairs (a, b) in ``own`` (pair -> index), a's points and rotation in b's frame."""
        poses = self._kinematics.poses(dense, self._moving)
        rotations = np.stack([poses[b][0] for b in self._moving], axis=1)  # N x bodies x 3 x 3
        origins = np.stack([poses[b][1] for b in self._moving], axis=1)  # N x bodies x 3
        world = rotations @ self._points.transpose(0, 2, 1) + origins[..., None]  # N x bodies x 3 x K
        pairs = sorted(own, key=own.get)
        if pairs:
            ia = np.array([self._column[a] for a, _ in pairs])
            ib = np.array([self._column[b] for _, b in pairs])
            R_bT = rotations[:, ib].transpose(0, 1, 3, 2)  # N x P x 3 x 3
            relative = R_bT @ (world[:, ia] - origins[:, ib, :, None])  # a's points in b's frame
            relative_rotations = R_bT @ rotations[:, ia]
            own_radii = self._radii[ia]
        else:
            relative = np.zeros((len(dense), 0, 3, 1))
            relative_rotations = np.zeros((len(dense), 0, 3, 3))
            own_radii = np.zeros((0, 1))
        return world, rotations, relative, relative_rotations, own_radii

    def all_free(self, dense: np.ndarray) -> bool:
        """Whether every configuration of ``dense`` (N x nq) is free, as checking each with the checker says.

        Every FIRST_PASS_STRIDE-th configuration (and the last) is measured first; each one between two of them
        proven by either is settled; then, in rounds, the first unsettled configuration between each two is
        measured and proves what it can of the rest there, until every configuration is settled (or one collides).
        """
        dense = np.asarray(dense, float)
        n = len(dense)
        if n == 0:
            return True
        padding = np.asarray(self.checker.GetPaddingMatrix())
        filtered = np.asarray(self.checker.GetFilteredCollisionMatrix()) != 0
        own = {pair: k for k, pair in enumerate((a, b) for a, b in self._own_pairs if not filtered[a, b])}
        env_slack = np.full((n, len(self._moving)), MEASURED_SLACK_M)
        own_slack = np.full((n, len(own)), MEASURED_SLACK_M)
        settled = np.zeros(n, bool)

        def measure(indices) -> bool:
            for i in indices:
                measured = self._measure(dense[i], padding, filtered)
                if measured is None:
                    return False
                self._record(measured, own, env_slack[i], own_slack[i])
                settled[i] = True
            return True

        anchors = np.array(sorted(set(range(0, n, FIRST_PASS_STRIDE)) | {n - 1}))
        if not measure(anchors):  # the sparse pass first: a colliding path is usually refused here
            return False
        frames = self._frames(dense, own)  # (after the sparse pass: not for a path it refuses)
        window = np.searchsorted(anchors, np.arange(n), side="right") - 1  # the anchor at or before each
        for side in (0, 1):
            open_ = np.flatnonzero(~settled)
            if len(open_):
                sources = anchors[np.minimum(window[open_] + side, len(anchors) - 1)]
                settled[open_[self._proven(frames, env_slack, own_slack, sources, open_)]] = True
        while True:
            open_ = np.flatnonzero(~settled)
            if len(open_) == 0:
                return True
            first = open_[np.unique(window[open_], return_index=True)[1]]  # the first open one of each window
            if not measure(first):
                return False
            rest = np.flatnonzero(~settled)
            if len(rest):
                picked = np.full(len(anchors), -1)
                picked[window[first]] = first
                sources = picked[window[rest]]
                settled[rest[self._proven(frames, env_slack, own_slack, sources, rest)]] = True


_CACHE: OrderedDict[int, tuple[object, SweptChecker | None]] = OrderedDict()
#: Checkers whose swept checkers are kept (a plan builds a scene per held object and after each set-down).
CACHE_SIZE = 8


def swept_checker(checker) -> SweptChecker | None:
    """The :class:`SweptChecker` of ``checker`` (kept for the last CACHE_SIZE checkers), None when unsupported."""
    key = id(checker)
    entry = _CACHE.get(key)
    if entry is None or entry[0] is not checker:
        try:
            swept = SweptChecker(checker)
        except Unsupported:
            swept = None
        entry = (checker, swept)
        _CACHE[key] = entry
        while len(_CACHE) > CACHE_SIZE:
            _CACHE.popitem(last=False)
    _CACHE.move_to_end(key)
    return entry[1]


def plain_all_free(checker, dense: np.ndarray) -> bool:
    """Every configuration checked by the checker itself (the reference the swept check equals)."""
    return bool(all(checker.CheckConfigsCollisionFree(list(np.asarray(dense, float)), parallelize=Parallelism(1))))
