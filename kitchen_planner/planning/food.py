"""Food as bodies where a motion acts on it: a batter poured on a flat cooking surface becomes a disc.

``vocab/planning/food_bodies.tsv`` says which operation onto which surface model makes which food model (a pour
onto the hot plate or into a frying pan: ``pancake``; motion_library.food_model_for).  :class:`FoodTracker` is the planner's record of every
food body: where it rests (welded to the world in the collision scenes), when a held turner's blade has gone under
it and carries it (welded to the turner's body, checked as part of it), and where it lands when let go (turned
over when the blade turned it past vertical).  Its :meth:`FoodTracker.tracks` are the bodies' poses over the plan
(``Plan.foods``), which the viewer draws.

Poses are model frames in the world (m); a food model's frame is the centre of its underside, z out of the face
that lay on the surface (``models/sdf/pancake.sdf``).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from pydrake.math import RigidTransform, RotationMatrix

from kitchen_planner.planning.layout import PACKAGE_PREFIX
from kitchen_planner.planning.scene import FoodBody
from kitchen_planner.types import FoodTrack

#: A landed food body rests this far above the surface (m), so that its collision shapes clear it.
REST_CLEARANCE_M = 0.001


def rest_pose(X_WS: RigidTransform, upside_down: bool = False, thickness_m: float = 0.0,
              yaw_rad: float | None = None) -> RigidTransform:
    """A food body lying on a surface frame ``X_WS`` (its centre): level, its x axis pointing away from the robot's
    base (or at ``yaw_rad``); ``upside_down`` turns it over about that axis (its frame's z points down and its
    origin, the old underside, lies ``thickness_m`` above the surface)."""
    p = X_WS.translation()
    yaw = math.atan2(p[1], p[0]) if yaw_rad is None else yaw_rad
    R = RotationMatrix.MakeZRotation(yaw) @ RotationMatrix.MakeXRotation(math.pi if upside_down else 0.0)
    height = REST_CLEARANCE_M + (thickness_m if upside_down else 0.0)
    return RigidTransform(R, p + np.array([0.0, 0.0, height]))


def landing_pose(X_WF: RigidTransform, X_WS: RigidTransform, thickness_m: float) -> RigidTransform:
    """Where a food body carried at ``X_WF`` settles when let go over a surface at ``X_WS``: on the face that is
    lower (its z axis below horizontal: turned over), level, keeping its heading, at the surface frame's centre."""
    R = X_WF.rotation().matrix()
    upside_down = R[2, 2] < 0.0
    x = R[:, 0] - R[2, 0] * np.array([0.0, 0.0, 1.0])
    if np.linalg.norm(x) < 1e-6:
        x = R[:, 1] - R[2, 1] * np.array([0.0, 0.0, 1.0])
    yaw = math.atan2(x[1], x[0])
    return rest_pose(X_WS, upside_down, thickness_m, yaw_rad=yaw)


def lower_face_centre(X_WF: RigidTransform, thickness_m: float) -> np.ndarray:
    """The centre of a food body's lower face (m): its origin when its z points up, else the top it turned down."""
    z = X_WF.rotation().matrix()[:, 2]
    return X_WF.translation() + (thickness_m * z if z[2] < 0.0 else 0.0)


def onto_blade(X_WF: RigidTransform, thickness_m: float, X_Wtip: RigidTransform, half_blade_m: float) -> RigidTransform:
    """A resting food body taken on by a blade slid in under it (the blade's mid-plane at X_Wtip, z its normal):
    tilted into the blade's plane about its lower face's centre and lifted onto the blade's top face."""
    z_blade = X_Wtip.rotation().matrix()[:, 2]
    if z_blade[2] < 0.0:
        z_blade = -z_blade
    # the smallest rotation taking world z onto the blade's normal
    axis = np.cross([0.0, 0.0, 1.0], z_blade)
    angle = math.asin(min(1.0, float(np.linalg.norm(axis))))
    if angle > 1e-9:
        from pydrake.common.eigen_geometry import AngleAxis

        R_align = RotationMatrix(AngleAxis(angle, axis / np.linalg.norm(axis)))
    else:
        R_align = RotationMatrix()
    p_low = lower_face_centre(X_WF, thickness_m)
    p_top = X_Wtip.translation() + half_blade_m * z_blade
    lift = float((p_top - p_low) @ z_blade) * z_blade
    R = R_align @ X_WF.rotation()
    p_origin = p_low + R_align.matrix() @ (X_WF.translation() - p_low) + lift
    return RigidTransform(R, p_origin)


def turned_angle_rad(X_start: RigidTransform, X_end: RigidTransform) -> float:
    """The angle (rad) between a body's z axis at two poses: 180 deg for a pancake turned over."""
    z0, z1 = X_start.rotation().matrix()[:, 2], X_end.rotation().matrix()[:, 2]
    return math.acos(max(-1.0, min(1.0, float(z0 @ z1))))


@dataclasses.dataclass
class _Food:
    name: str
    model_url: str
    thickness_m: float
    X_WF: RigidTransform | None  # resting
    surface: str | None  # what it rests on
    X_HF: RigidTransform | None = None  # carried: in the held object's body frame
    carried_by: str | None = None
    times: list = dataclasses.field(default_factory=list)
    poses: list = dataclasses.field(default_factory=list)
    surfaces: list = dataclasses.field(default_factory=list)


class FoodTracker:
    """Every food body of a plan: resting, carried, landed; copied whole for the planner's checkpoints."""

    def __init__(self):
        self._foods: dict[str, _Food] = {}

    def copy(self) -> "FoodTracker":
        other = FoodTracker()
        other._foods = {name: dataclasses.replace(f, times=list(f.times), poses=list(f.poses),
                                                  surfaces=list(f.surfaces)) for name, f in self._foods.items()}
        return other

    def names(self) -> tuple[str, ...]:
        return tuple(self._foods)

    def on(self, surface: str) -> str | None:
        """The food body resting on ``surface`` (the latest), or None."""
        found = [f.name for f in self._foods.values() if f.surface == surface and f.carried_by is None]
        return found[-1] if found else None

    def carried_by(self, held: str | None) -> tuple[str, ...]:
        return tuple(f.name for f in self._foods.values() if held is not None and f.carried_by == held)

    def thickness(self, name: str) -> float:
        return self._foods[name].thickness_m

    def set_thickness(self, name: str, thickness_m: float) -> None:
        self._foods[name].thickness_m = thickness_m

    def pose(self, name: str) -> RigidTransform:
        """The resting pose of ``name`` (its model frame in the world)."""
        return self._foods[name].X_WF

    def scene_bodies(self, held: str | None) -> tuple[FoodBody, ...]:
        """The food bodies of a collision scene in which ``held`` is held (None: nothing): each resting one
        welded where it lies, one carried by ``held`` on it; one carried by another object cannot be in it."""
        bodies = []
        for f in self._foods.values():
            if f.carried_by is None:
                bodies.append(FoodBody(f.name, f.model_url, X_WF=f.X_WF))
            elif f.carried_by == held:
                bodies.append(FoodBody(f.name, f.model_url, carried_by=held, X_HF=f.X_HF))
        return tuple(bodies)

    def _record(self, food: _Food, t: float, X_WF: RigidTransform, surface: str) -> None:
        if food.times and t < food.times[-1]:
            t = food.times[-1]
        food.times.append(float(t))
        food.poses.append(X_WF.GetAsMatrix4())
        if not food.surfaces or food.surfaces[-1][1] != surface:
            food.surfaces.append((float(t), surface))

    def appear(self, name: str, model: str, surface: str, X_WS: RigidTransform, t: float,
               thickness_m: float = 0.0) -> RigidTransform:
        """A food body ``name`` of model ``model`` appears on ``surface`` (centre frame X_WS) at time ``t``."""
        X_WF = rest_pose(X_WS)
        food = _Food(name, f"{PACKAGE_PREFIX}{model}.sdf", thickness_m, X_WF, surface)
        self._foods[name] = food
        self._record(food, t, X_WF, surface)
        return X_WF

    def load(self, name: str, held: str, X_WH: RigidTransform, X_WF: RigidTransform, t: float) -> None:
        """The held object (its body at X_WH) carries ``name`` from now on, at X_WF in the world."""
        food = self._foods[name]
        self._record(food, t, food.X_WF, food.surface)
        food.X_HF = X_WH.inverse() @ X_WF
        food.carried_by, food.X_WF, food.surface = held, None, None
        self._record(food, t, X_WF, "")

    def carried_pose(self, name: str, X_WH: RigidTransform) -> RigidTransform:
        return X_WH @ self._foods[name].X_HF

    def follow(self, name: str, times, X_WHs) -> None:
        """Samples of a carried body's poses (the held object's bodies at ``X_WHs``) for its track."""
        food = self._foods[name]
        for t, X_WH in zip(times, X_WHs):
            self._record(food, t, X_WH @ food.X_HF, "")

    def land(self, name: str, surface: str, X_WS: RigidTransform, X_WH: RigidTransform, t: float) -> RigidTransform:
        """``name`` is let go over ``surface`` (centre frame X_WS) and settles there (:func:`landing_pose`)."""
        food = self._foods[name]
        X_WF_carried = X_WH @ food.X_HF
        self._record(food, t, X_WF_carried, "")
        X_WF = landing_pose(X_WF_carried, X_WS, food.thickness_m)
        food.X_WF, food.surface, food.carried_by, food.X_HF = X_WF, surface, None, None
        self._record(food, t, X_WF, surface)
        return X_WF

    def resting_on(self, surface: str) -> tuple[str, ...]:
        """Every food body resting on ``surface`` (in a pan the gripper is about to lift by its handle)."""
        return tuple(f.name for f in self._foods.values() if f.surface == surface and f.carried_by is None)

    def put_down(self, name: str, X_WH: RigidTransform, t: float) -> RigidTransform:
        """The container carrying ``name`` (its body at X_WH) is set down: the body rests in it where it rode."""
        food = self._foods[name]
        X_WF = X_WH @ food.X_HF
        surface = food.carried_by
        food.X_WF, food.surface, food.carried_by, food.X_HF = X_WF, surface, None, None
        self._record(food, t, X_WF, surface)
        return X_WF

    def tracks(self) -> tuple[FoodTrack, ...]:
        out = []
        for f in self._foods.values():
            times = np.array(f.times, float)
            poses = np.array(f.poses, float).reshape(-1, 4, 4)
            times.setflags(write=False)
            poses.setflags(write=False)
            out.append(FoodTrack(f.name, f.model_url, times, poses, tuple(f.surfaces)))
        return tuple(out)
