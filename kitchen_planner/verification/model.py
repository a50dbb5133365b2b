"""The verifier's own collision model of a kitchen: a Drake plant it builds itself from the layout.

Independent of the planner's scene builder (:mod:`kitchen_planner.planning.scene`): the arm and the gripper are
welded as the layout says, the table is welded, and every other object is a *free body* whose pose the verifier
sets itself at every check: where the layout puts it, where the plan set it down after a release, or carried at
the pose the gripper had when it closed on it.  The gripper is the layout's gripper with its fingers on prismatic
joints (``<stem>_fingers.sdf`` beside the layout's ``<stem>.sdf``; the planner keeps the fixed open fingers): the
verifier sets the opening from the grip commands it checks (:meth:`KitchenModel.set_opening`).  Distances are exact signed distances between the models'
collision shapes (SceneGraph); the verifier's padding is its clearance margin (settings), not the planner's.

A free body carries its object's shapes only while the object moves with the hand (held, or carried on the held
object: ``moving`` of :meth:`KitchenModel.set_state`).  While it rests, its shapes are anchored copies on the world
frame at the world poses its free body would give them (the body's pose as the plant evaluates it times each
shape's, so the same numbers to the bit), and the free body's own shapes are out of the queries: SceneGraph
neither moves anchored shapes nor pairs them with each other, so the resting kitchen costs a query nothing
beyond its pairs with what moves (about a quarter less per query for the pancake's kitchen).

Lengths m, angles rad.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import NamedTuple

import numpy as np
from pydrake.geometry import (Box, Capsule, CollisionFilterDeclaration, Cylinder, Ellipsoid, GeometryInstance, GeometrySet,
                             ProximityProperties, Role, Sphere)
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
from pydrake.multibody.tree import BodyIndex
from pydrake.systems.framework import DiagramBuilder

from kitchen_planner.errors import ExportError
from kitchen_planner.planning.layout import Layout, model_file, package_xml_path

ARM_JOINTS = ("joint1", "joint2", "joint3", "joint4", "joint5", "joint6")
#: The articulated gripper's finger joints; each position is the distance (m) from the tcp's x-z plane to that
#: finger's inner face, so the opening is their sum (models/sdf/gripper_fingers.sdf).
FINGER_JOINTS = ("finger_left_joint", "finger_right_joint")
FINGER_MODEL_SUFFIX = "_fingers"
FIXED_ROLES = ("robot", "table")
#: The role of a food body (a pancake poured on the hot plate, Plan.foods): a free body like the layout's objects.
FOOD_ROLE = "food"
#: Where a food body waits before it appears (m): far below the kitchen, farther than any measured distance.
FOOD_PARKING_Z_M = -50.0
#: Robot body pairs this close in the chain are never checked against each other (their shapes overlap by design).
SELF_PAIR_CHAIN_GAP = 3


class Contact(NamedTuple):
    """One measured pair: the moving body (arm link, gripper or held object), the other body, distance (m).  A named
    tuple (immutable, like the stages' frozen dataclasses): a walk makes several for every query, and a named tuple
    is made in a fifth of the time."""

    moving: str
    other: str
    distance_m: float
    moving_is_held: bool
    other_is_robot: bool
    other_object: str | None  # the object's name when the other body is an object


def finger_model_url(gripper_url: str) -> str:
    """The articulated variant of a gripper model: ``.../gripper.sdf`` -> ``.../gripper_fingers.sdf``."""
    stem = gripper_url.removesuffix(".sdf")
    return f"{stem}{FINGER_MODEL_SUFFIX}.sdf"


#: SDF texts of model files read so far, without their visual elements (path -> text, None: let Drake read the
#: file itself).
_MODEL_TEXTS: dict[str, str | None] = {}
#: An SDF ``<visual>`` element (empty, or up to its end tag: visual elements do not nest).
_VISUAL = re.compile(r"<visual\b[^>]*?(?:/>|>.*?</visual>)", re.S)


def _add_model_file(parser, path) -> list:
    """The model instances of the SDF file ``path``, parsed from its text (read once per process) without its
    ``<visual>`` elements: Drake parses a model given as text in a few ms and the same file given by name in about
    80 ms, the verifier's model holds a dozen, and it measures collision shapes only (SceneGraph registers every
    shape it is given).  A file with references to other files (``<include>``, ``<uri>``), or one Drake refuses as
    text, is parsed by name (the error then names the file)."""
    key = str(path)
    if key not in _MODEL_TEXTS:
        try:
            text = Path(key).read_text(encoding="utf-8")
        except (OSError, ValueError):
            text = None
        if text is not None and ("<include" in text or "uri>" in text or not key.endswith(".sdf")):
            text = None
        _MODEL_TEXTS[key] = None if text is None else _VISUAL.sub("", text)
    text = _MODEL_TEXTS[key]
    if text is not None:
        try:
            return parser.AddModels(file_contents=text, file_type="sdf")
        except RuntimeError:
            pass
    return parser.AddModels(key)


def _bounding_radius(shape) -> float:
    if isinstance(shape, Box):
        return 0.5 * math.sqrt(shape.width() ** 2 + shape.depth() ** 2 + shape.height() ** 2)
    if isinstance(shape, Capsule):
        return shape.radius() + 0.5 * shape.length()
    if isinstance(shape, Sphere):
        return shape.radius()
    if isinstance(shape, Cylinder):
        return math.hypot(shape.radius(), 0.5 * shape.length())
    if isinstance(shape, Ellipsoid):
        return max(shape.a(), shape.b(), shape.c())
    raise ExportError(f"the verifier's model has no bound for shape {type(shape).__name__}", code="E738")


class KitchenModel:
    """The layout as the verifier sees it; the robot's joint positions are model radians (``ARM_JOINTS``).

    ``foods``: (name, model_url) of the plan's food bodies (Plan.foods), each a free body of role
    :data:`FOOD_ROLE` from its own model file, parked far below the kitchen until the verifier places it."""

    def __init__(self, layout: Layout, foods: tuple[tuple[str, str], ...] = ()):
        self.layout = layout
        builder = DiagramBuilder()
        plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
        parser = Parser(plant)
        parser.package_map().AddPackageXml(str(package_xml_path()))
        robot = layout.robot
        (self.robot,) = _add_model_file(parser, model_file(robot.model_url))
        plant.RenameModelInstance(self.robot, "arm")
        plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", self.robot), _pose(robot.pose))
        fingered = model_file(finger_model_url(layout.gripper_model_url))
        if not fingered.is_file():
            raise ExportError(f"the verifier needs the gripper's articulated model {fingered.name} beside "
                              f"{layout.gripper_model_url}", code="E738")
        (self.gripper,) = _add_model_file(parser, fingered)
        plant.RenameModelInstance(self.gripper, "hand")
        plant.WeldFrames(plant.GetFrameByName("link6", self.robot), plant.GetFrameByName("body", self.gripper))
        self.objects: dict[str, object] = {}
        self.roles: dict[str, str] = {}
        self.model_names: dict[str, str] = {}
        for placed in layout.objects:
            if placed.role == "robot":
                continue
            (instance,) = _add_model_file(parser, model_file(placed.model_url))
            plant.RenameModelInstance(instance, placed.name)
            body_name = "body" if plant.HasBodyNamed("body", instance) else plant.get_body(
                plant.GetBodyIndices(instance)[0]).name()
            if placed.role in FIXED_ROLES:
                plant.WeldFrames(plant.world_frame(), plant.GetFrameByName(body_name, instance), _pose(placed.pose))
            else:
                self.objects[placed.name] = plant.GetBodyByName(body_name, instance)
            self.roles[placed.name] = placed.role
            self.model_names[placed.name] = placed.model_name
        self.food_names: tuple[str, ...] = tuple(name for name, _ in foods)
        self.food_urls = dict(foods)
        for name, url in foods:
            if name in self.roles:
                raise ExportError(f"food body {name!r} has the name of a layout object", code="E730")
            path = model_file(url)
            if not path.is_file():
                raise ExportError(f"food body {name!r}: its model {url} is not in the package", code="E730")
            (instance,) = _add_model_file(parser, path)
            plant.RenameModelInstance(instance, name)
            if not plant.HasBodyNamed("body", instance):
                raise ExportError(f"food body {name!r}: its model {url} has no link 'body'", code="E730")
            self.objects[name] = plant.GetBodyByName("body", instance)
            self.roles[name] = FOOD_ROLE
            self.model_names[name] = url.rsplit("/", 1)[-1].removesuffix(".sdf")
        plant.Finalize()
        self.plant, self.scene_graph = plant, scene_graph
        self.diagram = builder.Build()
        self.context = self.diagram.CreateDefaultContext()
        self.plant_context = plant.GetMyMutableContextFromRoot(self.context)
        self._arm_set: bytes | None = None  # the arm's joints last set (bytes of the float array)
        self._fingers_set: tuple[float, float] | None = None  # the finger positions last set (m)
        self.sg_context = scene_graph.GetMyContextFromRoot(self.context)
        self._query_port = scene_graph.get_query_output_port()
        self.joints = [plant.GetJointByName(n, self.robot) for n in ARM_JOINTS]
        self.q_lower = np.array([j.position_lower_limits()[0] for j in self.joints])
        self.q_upper = np.array([j.position_upper_limits()[0] for j in self.joints])
        self.v_max = np.array([j.velocity_upper_limits()[0] for j in self.joints])
        self.a_max = np.array([j.acceleration_upper_limits()[0] for j in self.joints])
        self.finger_joints = [plant.GetJointByName(n, self.gripper) for n in FINGER_JOINTS]
        self.finger_bodies = [j.child_body() for j in self.finger_joints]
        #: the opening (m) between the fingers' inner faces when fully open
        self.finger_opening_m = float(sum(j.position_upper_limits()[0] for j in self.finger_joints))
        self.tcp = plant.GetFrameByName("tcp", self.gripper)
        self.flange = plant.GetFrameByName("link6", self.robot)
        self.rest_poses = {name: _pose(layout.object(name).pose) for name in self.objects if name not in self.food_urls}
        for k, name in enumerate(self.food_names):
            self.rest_poses[name] = RigidTransform([float(k), 0.0, FOOD_PARKING_Z_M])
        self._body_owner = {}
        for index in range(plant.num_bodies()):
            body = plant.get_body(BodyIndex(index))
            self._body_owner[body.index()] = plant.GetModelInstanceName(body.model_instance())
        self._chain_index = {}
        for k, name in enumerate(("base_link", "link1", "link2", "link3", "link4", "link5", "link6")):
            self._chain_index[plant.GetBodyByName(name, self.robot).index()] = k
        self._chain_index[plant.GetBodyByName("body", self.gripper).index()] = 7
        for finger in self.finger_bodies:
            self._chain_index[finger.index()] = 7
        self._radii_arm = self._arm_lever_radii()
        self._info: dict = {}
        self._placed: dict[str, RigidTransform] = {}  # the pose object each free body was last set to
        self._frames: dict[tuple[str, str], RigidTransform | None] = {}  # (object, frame) -> pose in its body
        # Objects never move against each other while checked: only pairs with a moving side are measured.
        manager = scene_graph.collision_filter_manager(scene_graph.GetMyMutableContextFromRoot(self.context))
        self._filters = manager
        self._geometry = {name: GeometrySet(plant.GetCollisionGeometriesForBody(body))
                          for name, body in self.objects.items()}
        environment = [g for name in self.roles for g in plant.GetCollisionGeometriesForBody(
            plant.GetBodyByName("body", plant.GetModelInstanceByName(name)))]
        self._environment_ids = environment
        manager.Apply(CollisionFilterDeclaration().ExcludeWithin(GeometrySet(environment)))
        # robot bodies close in the chain overlap by design: never measured against each other (the hand's body and
        # its two fingers share one chain index, so the fingers are not measured against each other either: every
        # query paid for that pair and dropped it)
        chain_bodies = {index: plant.get_body(index) for index in self._chain_index}
        for ia, ba in chain_bodies.items():
            for ib, bb in chain_bodies.items():
                if ia < ib and abs(self._chain_index[ia] - self._chain_index[ib]) < SELF_PAIR_CHAIN_GAP:
                    manager.Apply(CollisionFilterDeclaration().ExcludeBetween(
                        GeometrySet(plant.GetCollisionGeometriesForBody(ba)),
                        GeometrySet(plant.GetCollisionGeometriesForBody(bb))))
        self._holding_hand = GeometrySet(
            [g for body in (plant.GetBodyByName("body", self.gripper), *self.finger_bodies)
             for g in plant.GetCollisionGeometriesForBody(body)]
            + list(plant.GetCollisionGeometriesForBody(plant.GetBodyByName("link6", self.robot))))
        self._held_filter = None
        self._held_name = None  # (held, carried food bodies) the transient filter is set for
        self._pair_roles: dict[tuple, dict] = {}  # (held, carried) -> {(id_A, id_B): what the pair is}
        # A resting object's shapes are anchored copies on the world frame where it rests: SceneGraph never pairs
        # anchored shapes with each other nor moves them, so the resting kitchen costs nothing between queries.  Its
        # free body's shapes are out of the queries meanwhile; they stand for it while it moves with the hand.
        self._sg_context = scene_graph.GetMyMutableContextFromRoot(self.context)
        self._source = plant.get_source_id()
        self._world_frame = scene_graph.model_inspector().world_frame_id()
        self._copies_made = 0  # anchored copies registered so far (each one's name is unique)
        self._anchored: dict[str, tuple[RigidTransform, list]] = {}  # name -> (the pose it rests at, its shapes)
        self._roleless: set[str] = set()  # objects whose free body's shapes are out of the queries (resting)
        fixed = [g for name, role in self.roles.items() if role in FIXED_ROLES
                 for g in plant.GetCollisionGeometriesForBody(plant.GetBodyByName("body",
                                                                                  plant.GetModelInstanceByName(name)))]
        self._fixed_environment = GeometrySet(fixed)
        self.set_state(np.zeros(6), dict(self.rest_poses))

    # ------------------------------------------------------------------ state

    def set_opening(self, width_m: float) -> None:
        """Set the fingers to ``width_m`` (m) between their inner faces, symmetric about the tcp (the opening a
        grip command gives), within the joints' range."""
        half = min(max(0.5 * float(width_m), 0.0), 0.5 * self.finger_opening_m)
        self._set_fingers(half, half)

    def set_finger_positions(self, left_m: float, right_m: float) -> None:
        """Each finger's inner face at this distance (m) from the tcp's x-z plane."""
        self._set_fingers(float(left_m), float(right_m))

    def _set_fingers(self, left_m: float, right_m: float) -> None:
        # the plant's context is changed (and its kinematics invalidated) only when the fingers move
        if self._fingers_set != (left_m, right_m):
            self.plant.SetPositions(self.plant_context, self.gripper, np.array([left_m, right_m]))
            self._fingers_set = (left_m, right_m)

    @property
    def opening_m(self) -> float:
        """The fingers' current opening (m) between their inner faces."""
        return float(np.sum(self.plant.GetPositions(self.plant_context, self.gripper)))

    def set_state(self, q: np.ndarray, object_poses: dict[str, RigidTransform], moving: tuple[str, ...] = ()) -> None:
        """Arm joints (rad) and every free object's pose in the world; ``moving``: the objects that move with the
        hand (held, and carried on the held one), whose free bodies carry their shapes; every other object rests,
        its shapes anchored where it lies (a pose object set last time is not set again: the context holds it)."""
        self.set_arm(q)
        placed = self._placed
        for name, body in self.objects.items():
            pose = object_poses[name]
            if name in moving:
                if name in self._anchored:
                    self._unanchor(name)
                if placed.get(name) is not pose:
                    self.plant.SetFreeBodyPose(self.plant_context, body, pose)
                    placed[name] = pose
            else:
                anchored = self._anchored.get(name)
                if anchored is None or anchored[0] is not pose:
                    self._anchor(name, pose)

    def _anchor(self, name: str, pose: RigidTransform) -> None:
        """Object ``name`` rests at ``pose``: its shapes as anchored copies where its free body at that pose puts
        them (the same world poses, to the bit: the body's pose as the plant evaluates it, times each shape's)."""
        self._unanchor(name)
        self._drop_held_filter()
        body = self.objects[name]
        self.plant.SetFreeBodyPose(self.plant_context, body, pose)
        self._placed[name] = pose
        X_WB = body.EvalPoseInWorld(self.plant_context)
        inspector = self.scene_graph.model_inspector()
        copies = []
        for g in self.plant.GetCollisionGeometriesForBody(body):
            self._copies_made += 1
            instance = GeometryInstance(X_WB @ inspector.GetPoseInFrame(g), inspector.GetShape(g).Clone(),
                                        f"{name}::{inspector.GetName(g)}@rest{self._copies_made}")
            instance.set_proximity_properties(ProximityProperties(inspector.GetProximityProperties(g)))
            copy = self.scene_graph.RegisterGeometry(self._sg_context, self._source, self._world_frame, instance)
            self._info[copy] = self._geometry_info(g)
            copies.append(copy)
        # the kitchen's welded bodies (the table) are not measured against resting objects either (as before)
        self._filters.Apply(CollisionFilterDeclaration().ExcludeBetween(GeometrySet(copies), self._fixed_environment))
        self._anchored[name] = (pose, copies)
        if name not in self._roleless:  # the free body's own shapes leave the queries while the copies stand in
            for g in self.plant.GetCollisionGeometriesForBody(body):
                self.scene_graph.RemoveRole(self._sg_context, self._source, g, Role.kProximity)
            self._roleless.add(name)

    def _drop_held_filter(self) -> None:
        """Remove the transient filter of what is held (SceneGraph changes its geometry only without one); the next
        :meth:`contacts` declares it again."""
        if self._held_filter is not None:
            self._filters.RemoveDeclaration(self._held_filter)
            self._held_filter = None
        self._held_name = None

    def _unanchor(self, name: str) -> None:
        anchored = self._anchored.pop(name, None)
        if anchored is not None:
            self._drop_held_filter()
            for g in anchored[1]:
                self.scene_graph.RemoveGeometry(self._sg_context, self._source, g)
                self._info.pop(g, None)
        if name in self._roleless:  # the free body carries the object's shapes again
            self._drop_held_filter()
            inspector = self.scene_graph.model_inspector()
            own = self.plant.GetCollisionGeometriesForBody(self.objects[name])
            for g in own:
                self.scene_graph.AssignRole(self._sg_context, self._source, g,
                                            ProximityProperties(inspector.GetProximityProperties(g)))
            self._roleless.discard(name)
            # as before it rested: not measured against the other objects' free bodies, nor the welded kitchen
            # unless held (the held filter allows that)
            others = [g for other in self.objects if other != name and other not in self._roleless
                      for g in self.plant.GetCollisionGeometriesForBody(self.objects[other])]
            declaration = CollisionFilterDeclaration().ExcludeBetween(GeometrySet(own), self._fixed_environment)
            if others:
                declaration.ExcludeBetween(GeometrySet(own), GeometrySet(others))
            self._filters.Apply(declaration)

    def shape_ids(self, name: str) -> list:
        """The collision shapes that stand for object ``name`` now: anchored copies while it rests, its free body's
        while it moves; a fixed object's own."""
        anchored = self._anchored.get(name)
        if anchored is not None:
            return list(anchored[1])
        return self._geometry_ids(name)

    def set_arm(self, q: np.ndarray) -> None:
        """The arm's joints (rad); the plant's context is changed (and its kinematics invalidated) only when they
        change."""
        q = np.asarray(q, float)
        key = q.tobytes()
        if key != self._arm_set:
            self.plant.SetPositions(self.plant_context, self.robot, q)
            self._arm_set = key

    def tcp_pose(self, q: np.ndarray | None = None) -> RigidTransform:
        if q is not None:
            self.set_arm(q)
        return self.tcp.CalcPoseInWorld(self.plant_context)

    def flange_pose(self, q: np.ndarray | None = None) -> RigidTransform:
        if q is not None:
            self.set_arm(q)
        return self.flange.CalcPoseInWorld(self.plant_context)

    def object_frame_in_body(self, name: str, frame: str) -> RigidTransform | None:
        key = (name, frame)
        if key not in self._frames:
            instance = self.objects[name].model_instance()
            self._frames[key] = (self.plant.GetFrameByName(frame, instance).GetFixedPoseInBodyFrame()
                                 if self.plant.HasFrameNamed(frame, instance) else None)
        return self._frames[key]

    # ------------------------------------------------------------------ distances

    def _hold(self, held: str | None, carried: tuple[str, ...] = ()) -> None:
        """Measure ``held`` and the food bodies ``carried`` on it against the other objects (a transient filter
        change), nothing else when None; ``held`` is not measured against the hand holding it, nor a carried body
        against ``held``."""
        key = (held, tuple(carried))
        if key == self._held_name:
            return
        if self._held_filter is not None:
            self._filters.RemoveDeclaration(self._held_filter)
            self._held_filter = None
        if held is not None:
            moving = (held, *carried)
            own = {g for name in moving for g in self.plant.GetCollisionGeometriesForBody(self.objects[name])}
            resting = {g for name in self._roleless for g in self.plant.GetCollisionGeometriesForBody(self.objects[name])}
            others = GeometrySet([g for g in self._environment_ids if g not in own and g not in resting])
            declaration = CollisionFilterDeclaration()
            for name in moving:
                declaration.AllowBetween(self._geometry[name], others)
            declaration.ExcludeBetween(self._geometry[held], self._holding_hand)
            self._held_filter = self._filters.ApplyTransient(declaration)
        self._held_name = key

    def _geometry_info(self, gid):
        """(owner, body label, chain index or None) of a collision geometry, cached."""
        info = self._info.get(gid)
        if info is None:
            inspector = self.scene_graph.model_inspector()
            body = self.plant.GetBodyFromFrameId(inspector.GetFrameId(gid))
            owner = self._body_owner[body.index()]
            chain = self._chain_index.get(body.index())
            info = (owner, f"{owner}::{body.name()}", chain, owner in ("arm", "hand"),
                    owner == "hand" or (owner == "arm" and body.name() == "link6"))
            self._info[gid] = info
        return info

    def contacts(self, held: str | None, within_m: float, carried: tuple[str, ...] = ()) -> list[Contact]:
        """Every body pair closer than ``within_m`` with a moving side (arm, gripper, held object and the food
        bodies ``carried`` on it), at the set state, with the smallest distance between their shapes."""
        self._hold(held, carried)
        query = self._query_port.Eval(self.sg_context)
        roles = self._pair_roles.get(self._held_name)
        if roles is None:
            if len(self._pair_roles) >= 64:
                self._pair_roles.clear()
            roles = self._pair_roles[self._held_name] = {}
        elif len(roles) >= 16384:  # resting objects' copies get new ids each time they are set down
            roles.clear()
        best: dict[tuple[str, str], tuple] = {}
        for pair in self._pairs_within(query, within_m):
            ids = (pair.id_A, pair.id_B)
            role = roles.get(ids)
            if role is None:
                role = roles[ids] = self._pair_role(pair.id_A, pair.id_B, held, carried)
            if role is False:
                continue
            distance = pair.distance
            known = best.get(role[0])
            if known is None or distance < known[1]:
                best[role[0]] = (role, distance)
        return [Contact(role[0][0], role[0][1], distance, role[1], role[2], role[3]) for role, distance in best.values()]

    def _pairs_within(self, query, within_m: float):
        """Every unfiltered geometry pair closer than ``within_m`` with its signed distance.  Where FCL's narrow phase
        fails on one pair (GJK/EPA on nearly touching shapes: 'Error with configuration'), every candidate pair is
        measured on its own, and the pair that fails is refused (:meth:`_pair_closest`): a configuration the
        verifier cannot measure is not accepted."""
        try:
            return query.ComputeSignedDistancePairwiseClosestPoints(within_m)
        except RuntimeError as error:
            from kitchen_planner.planning.ik import geometry_query_failed

            if not geometry_query_failed(error):
                raise
        pairs = []
        for id_A, id_B in query.inspector().GetCollisionCandidates():
            pair = self._pair_closest(query, id_A, id_B)
            if pair.distance <= within_m:
                pairs.append(pair)
        return pairs

    def _pair_closest(self, query, id_A, id_B):
        """The signed distance pair of two geometries at the set state; ExportError E731 naming both bodies when
        FCL's narrow phase cannot measure them (they nearly touch: the verifier does not know by how much)."""
        try:
            return query.ComputeSignedDistancePairClosestPoints(id_A, id_B)
        except RuntimeError as error:
            from kitchen_planner.planning.ik import geometry_query_failed

            if not geometry_query_failed(error):
                raise
            raise ExportError(f"the distance between {self._geometry_info(id_A)[1]} and {self._geometry_info(id_B)[1]} "
                              "cannot be measured at this configuration (FCL's narrow phase fails on the nearly "
                              f"touching pair: {str(error).splitlines()[0][:100]}): not accepted", code="E731") from None

    def _pair_role(self, id_A, id_B, held: str | None, carried: tuple[str, ...]):
        """What a measured geometry pair is, given what is held: False when it is not reported, else ((moving body
        label, other body label), moving_is_held, other_is_robot, other_object)."""
        moving = {held, *carried} if held is not None else set()
        a = self._geometry_info(id_A)
        b = self._geometry_info(id_B)
        held_a = a[0] in moving
        held_b = b[0] in moving
        if not (a[3] or b[3] or held_a or held_b):
            return False
        if held_a and held_b:
            return False  # the held object and the food it carries
        if a[3] and b[3] and abs(a[2] - b[2]) < SELF_PAIR_CHAIN_GAP:
            return False
        if (a[0] == held and b[4]) or (b[0] == held and a[4]):
            return False  # the held object against the hand that holds it
        if held_b or (b[3] and not a[3] and not held_a):
            a, b, held_a, held_b = b, a, held_b, held_a
        return (a[1], b[1]), held_a, b[3] or held_b, b[0] if b[0] in self.roles else None

    # ------------------------------------------------------------------ fingers

    def _finger_geometries(self) -> list[list]:
        """Each finger's collision geometries (left, right)."""
        return [list(self.plant.GetCollisionGeometriesForBody(b)) for b in self.finger_bodies]

    def finger_distances(self, name: str) -> tuple[float, float]:
        """Signed distance (m) from each finger (left, right) to object ``name`` at the set state."""
        query = self._query_port.Eval(self.sg_context)
        own = self.shape_ids(name)
        return tuple(min(self._pair_closest(query, f, g).distance for f in fingers for g in own)
                     for fingers in self._finger_geometries())

    def finger_contact(self, name: str, *, tolerance_m: float = 1e-5) -> tuple[float, float] | None:
        """Where each finger, closing from its present position, first touches object ``name`` (its joint
        position, m: the inner face's distance from the tcp's x-z plane, negative past it), at the set arm and
        object state; None when a finger meets nothing before the other finger's open position.  Each finger
        closes on its own (a signed-distance advance: a finger moving by d along its axis comes at most d closer),
        the other left where it is; past the tcp plane, where the real finger cannot go, it measures how far the
        other finger must push an object lying on one side."""
        start = self.plant.GetPositions(self.plant_context, self.gripper).copy()
        found = []
        for k in range(2):
            position = float(start[k])
            floor = -float(start[1 - k])
            contact = None
            for _ in range(200):
                positions = start.copy()
                positions[k] = position
                self._set_fingers(float(positions[0]), float(positions[1]))
                gap = self.finger_distances(name)[k]
                if gap <= tolerance_m:
                    contact = position
                    break
                if position <= floor:
                    break
                position = max(floor, position - gap)
            found.append(contact)
        self._set_fingers(float(start[0]), float(start[1]))
        if found[0] is None or found[1] is None:
            return None
        return found[0], found[1]

    def grasp_width_m(self, name: str) -> float | None:
        """Object ``name``'s width across its grasp (m), from its model alone: the extent of its collision shapes
        along the ``grasp`` frame's y axis (the fingers' closing direction) through the frame's origin -- the
        stretch of that line inside the shapes which holds the origin, or the one nearest it.  None without a
        grasp frame or with no shape on that line."""
        X_BG = self.object_frame_in_body(name, "grasp")
        if X_BG is None:
            return None
        inspector = self.scene_graph.model_inspector()
        origin, axis = X_BG.translation(), X_BG.rotation().matrix()[:, 1]
        spans = []
        for gid in self.plant.GetCollisionGeometriesForBody(self.objects[name]):
            X_GB = inspector.GetPoseInFrame(gid).inverse()
            span = _line_span(inspector.GetShape(gid), X_GB @ origin, X_GB.rotation().matrix() @ axis)
            if span is not None:
                spans.append(span)
        if not spans:
            return None
        spans.sort()
        merged = [list(spans[0])]
        for lo, hi in spans[1:]:
            if lo <= merged[-1][1]:
                merged[-1][1] = max(merged[-1][1], hi)
            else:
                merged.append([lo, hi])
        lo, hi = min(merged, key=lambda span: 0.0 if span[0] <= 0.0 <= span[1] else min(abs(span[0]), abs(span[1])))
        return float(hi - lo)

    # ------------------------------------------------------------------ swept-motion bound

    def _arm_lever_radii(self) -> np.ndarray:
        """For joint k, a bound (m) on the distance from its axis to any point of the arm and hand beyond it,
        over every configuration: the chain of joint-origin distances plus each body's geometry radius."""
        plant = self.plant
        self.set_arm(np.zeros(6))
        origins = [j.frame_on_child().CalcPoseInWorld(self.plant_context).translation() for j in self.joints]
        bodies = [plant.GetBodyByName(f"link{k}", self.robot) for k in range(1, 7)]
        hand_bodies = [plant.GetBodyByName("body", self.gripper), *self.finger_bodies]
        link_reach = []
        for k, body in enumerate(bodies):
            offset = np.linalg.norm(body.EvalPoseInWorld(self.plant_context).translation() - origins[k])
            link_reach.append(offset + self._geometry_radius(body))
        self.set_opening(self.finger_opening_m)  # open: the fingers' farthest from the wrist
        hand_reach = max(self._geometry_radius(b) + float(np.linalg.norm(
            b.EvalPoseInWorld(self.plant_context).translation() - origins[5])) for b in hand_bodies)
        self._hand_reach = hand_reach
        self._origins = origins
        radii = np.zeros(6)
        for k in range(6):
            chain = 0.0
            best = 0.0
            for m in range(k, 6):
                best = max(best, chain + link_reach[m])
                if m < 5:
                    chain += float(np.linalg.norm(origins[m + 1] - origins[m]))
            radii[k] = max(best, chain + hand_reach)
        self._chain_to_flange = [float(sum(np.linalg.norm(origins[m + 1] - origins[m]) for m in range(k, 5)))
                                 for k in range(6)]
        return radii

    def _geometry_radius(self, body, X_BO: RigidTransform | None = None) -> float:
        """Largest distance (m) from the body's origin to any point of its collision shapes (shapes of an object
        carried at X_BO in this body's frame when given)."""
        inspector = self.scene_graph.model_inspector()
        radius = 0.0
        for gid in self.plant.GetCollisionGeometriesForBody(body):
            X_FG = inspector.GetPoseInFrame(gid)
            if X_BO is not None:
                X_FG = X_BO @ X_FG
            radius = max(radius, float(np.linalg.norm(X_FG.translation())) + _bounding_radius(inspector.GetShape(gid)))
        return radius

    def lever_radii(self, held: str | None, X_6O: RigidTransform | None,
                    carried: tuple[tuple[str, RigidTransform], ...] = ()) -> np.ndarray:
        """Per joint (m): a bound on how far any moving point travels per radian of that joint (arm, hand, held,
        and the food bodies ``carried`` on it: (name, its pose in the flange frame))."""
        if held is None:
            return self._radii_arm
        held_reach = self._geometry_radius(self.objects[held], X_6O)
        for name, X_6F in carried:
            held_reach = max(held_reach, self._geometry_radius(self.objects[name], X_6F))
        return np.maximum(self._radii_arm, np.array(self._chain_to_flange) + held_reach)

    def body_radius(self, name: str) -> float:
        """Largest distance (m) from object ``name``'s frame to any point of its collision shapes."""
        return self._geometry_radius(self.objects[name])

    def distance_between(self, a: str, b: str) -> float:
        """Signed distance (m) between objects ``a`` and ``b`` at the set state (a query of those shapes alone:
        objects are otherwise never measured against each other); negative: they intersect by that depth."""
        ids_a, ids_b = self.shape_ids(a), self.shape_ids(b)
        query = self._query_port.Eval(self.sg_context)
        return float(min(self._pair_closest(query, ga, gb).distance for ga in ids_a for gb in ids_b))

    def _geometry_ids(self, name: str) -> list:
        body = self.objects.get(name) or self.plant.GetBodyByName("body", self.plant.GetModelInstanceByName(name))
        return list(self.plant.GetCollisionGeometriesForBody(body))

def _inside_measure(shape, p: np.ndarray) -> float:
    """A convex function of the point p (shape frame, m) that is at most 1 exactly inside ``shape``."""
    if isinstance(shape, Box):
        return float(np.max(np.abs(p) / (0.5 * np.array([shape.width(), shape.depth(), shape.height()]))))
    if isinstance(shape, Sphere):
        return float(np.linalg.norm(p)) / shape.radius()
    if isinstance(shape, Capsule):
        z = min(max(float(p[2]), -0.5 * shape.length()), 0.5 * shape.length())
        return float(np.linalg.norm(p - np.array([0.0, 0.0, z]))) / shape.radius()
    if isinstance(shape, Cylinder):
        return max(math.hypot(p[0], p[1]) / shape.radius(), abs(float(p[2])) / (0.5 * shape.length()))
    if isinstance(shape, Ellipsoid):
        return float(np.linalg.norm(p / np.array([shape.a(), shape.b(), shape.c()])))
    raise ExportError(f"the verifier's model has no line test for shape {type(shape).__name__}", code="E738")


def _line_span(shape, origin: np.ndarray, axis: np.ndarray, reach_m: float = 0.2,
               tolerance_m: float = 1e-7) -> tuple[float, float] | None:
    """The parameters (m) where the line origin + s axis (shape frame, |axis| = 1, |s| <= reach_m) enters and
    leaves the convex ``shape``, None when it misses: the convex measure's minimum along the line (golden
    section), then bisection to its level 1 on either side."""
    def f(s: float) -> float:
        return _inside_measure(shape, origin + s * axis)

    lo, hi = -reach_m, reach_m
    ratio = (math.sqrt(5.0) - 1.0) / 2.0
    while hi - lo > tolerance_m:
        a, b = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
        if f(a) <= f(b):
            hi = b
        else:
            lo = a
    centre = 0.5 * (lo + hi)
    if f(centre) > 1.0:
        return None

    def boundary(inside: float, outside: float) -> float:
        if f(outside) <= 1.0:
            return outside
        while abs(outside - inside) > tolerance_m:
            mid = 0.5 * (inside + outside)
            inside, outside = (mid, outside) if f(mid) <= 1.0 else (inside, mid)
        return 0.5 * (inside + outside)

    return boundary(centre, -reach_m), boundary(centre, reach_m)


def _pose(pose: tuple[float, float, float, float]) -> RigidTransform:
    x, y, z, yaw = pose
    return RigidTransform(RollPitchYaw(0.0, 0.0, yaw), [x, y, z])
