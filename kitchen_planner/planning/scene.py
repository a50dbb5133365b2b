"""The Drake scene of a kitchen layout: plant, scene graph, collision checker, named frames.

:func:`build_scene` turns a :class:`~kitchen_planner.planning.layout.Layout` into a
:class:`KitchenScene`: model directives generated from the layout's values (so that moved
objects and random layouts need no file), loaded through the ``kitchen_planner`` package map
into a ``RobotDiagramBuilder``.  Every object is welded to the world, except a held object,
which is welded to the gripper's ``tcp`` frame and joins the robot's bodies in the
``SceneGraphCollisionChecker``.  The plant's only degrees of freedom are the arm's six joints.
Food bodies (:class:`FoodBody`: a pancake poured on the hot plate) rest welded to the world, or ride welded to
the held object's body (a disc on the turner's blade), then one of the robot's bodies too.

:func:`validate_layout` refuses a layout before any planning when objects overlap, the robot
collides at home, or an object's grasp or working position is out of reach (SceneError, E51x):

    E510 objects overlap                E511 an object is out of reach
    E512 the robot collides at home     E513 unknown object or frame / bad held object
    E514 an object's grasp always collides (no room for the gripper), or a pose where the gripper holds an
         object (a container in front of an appliance's opening) always collides
"""

from __future__ import annotations

import contextlib
import logging
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from pydrake.common import Parallelism
from pydrake.common.schema import Transform
from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.multibody.parsing import (AddModel, AddWeld, ModelDirective, ModelDirectives,
                                       ProcessModelDirectives)
from pydrake.planning import RobotDiagramBuilder, SceneGraphCollisionChecker
from pydrake.solvers import Solve

from kitchen_planner.errors import PlanningError, SceneError
from kitchen_planner.planning.layout import (GRIPPER_NAME, PACKAGE_PREFIX, ROBOT_NAME, ROOT_LINK, Layout,
                                             PlacedObject, model_file, package_xml_path)

JOINT_NAMES = ("joint1", "joint2", "joint3", "joint4", "joint5", "joint6")

# Home: upper arm vertical, forearm forward and level, tool pointing straight down; the TCP is
# 0.21 m in front of the base axis and 0.395 m above the table.
Q_HOME = np.array([0.0, 0.0, -math.pi / 2, 0.0, -math.pi / 2, 0.0])
Q_HOME.setflags(write=False)

# Published geometry (spec/robot.md): shoulder (J2 axis) height and the largest J2-to-J5 distance.
SHOULDER_HEIGHT = 0.280  # m
MAX_SHOULDER_TO_WRIST = 0.433  # m
FLANGE_TO_WRIST = 0.070  # m, J5 centre to flange along link6 z
TCP_OFFSET = 0.100  # m, flange to tcp along link6 z (gripper.sdf)

#: Joint offsets (rad) at which a clearance query is asked again when FCL's narrow phase fails at a configuration
#: (GJK/EPA on a nearly touching capsule pair), and a bound (m per rad of any joint) on how far a point of the arm,
#: the gripper or a held object moves per radian (the arm reaches about 0.8 m, a held pan's handle 0.4 m more).
CLEARANCE_NUDGES_RAD = tuple(scale * np.array(signs, float) for scale in (1e-9, 1e-7, 1e-5)
                             for signs in ((1, -1, 1, -1, 1, -1), (-1, 1, -1, 1, -1, 1)))
NUDGE_LEVER_M = 2.0

# How far above a container's / heater's centre frame the TCP must be able to point down for
# the working-position reach test (m) and how far it may tilt from vertical (rad).
WORKING_HEIGHT = 0.15
WORKING_TILT = math.radians(30)

DEFAULT_EDGE_STEP = math.radians(1.0)  # rad: the checker's edge step (1 degree, the bound)
OVERLAP_TOLERANCE = 0.001  # m: penetration below this between two objects is contact, not overlap


@contextlib.contextmanager
def quiet_drake():
    """Keep Drake's INFO log lines (context allocation, Meshcat's URL) out of library output."""
    logger = logging.getLogger("drake")
    level = logger.level
    logger.setLevel(max(level, logging.WARNING))
    try:
        yield
    finally:
        logger.setLevel(level)


def _transform_schema(x: float, y: float, z: float, yaw: float) -> Transform:
    return Transform(RigidTransform(RollPitchYaw(0.0, 0.0, yaw), [x, y, z]))


def _root_link(placed: PlacedObject) -> str:
    return f"{placed.name}::{ROOT_LINK.get(placed.model_name, 'body')}"


def _directives(layout: Layout, held: tuple[str, RigidTransform] | None, free_objects: bool = False
                ) -> ModelDirectives:
    """Model directives for a layout; ``free_objects`` gives objects floating joints instead of welds."""
    directives = []
    held_name = held[0] if held else None
    for placed in layout.objects:
        if placed.role == "robot":
            directives += [ModelDirective(add_model=AddModel(name=placed.name, file=placed.model_url)),
                           ModelDirective(add_weld=AddWeld(parent="world", child=_root_link(placed))),
                           ModelDirective(add_model=AddModel(name=GRIPPER_NAME, file=layout.gripper_model_url)),
                           ModelDirective(add_weld=AddWeld(parent=f"{placed.name}::link6",
                                                           child=f"{GRIPPER_NAME}::body"))]
            continue
        if free_objects and placed.role != "table":
            directives.append(ModelDirective(add_model=AddModel(
                name=placed.name, file=placed.model_url,
                default_free_body_pose={ROOT_LINK.get(placed.model_name, "body"): _transform_schema(*placed.pose)})))
            continue
        directives.append(ModelDirective(add_model=AddModel(name=placed.name, file=placed.model_url)))
        if placed.name == held_name:
            X_TcpObject = held[1]
            directives.append(ModelDirective(add_weld=AddWeld(
                parent=f"{GRIPPER_NAME}::tcp", child=_root_link(placed), X_PC=Transform(X_TcpObject))))
        else:
            directives.append(ModelDirective(add_weld=AddWeld(
                parent="world", child=_root_link(placed), X_PC=_transform_schema(*placed.pose))))
    return ModelDirectives(directives=directives)


@dataclass(frozen=True, eq=False)
class FoodBody:
    """A food body in a scene: model instance ``name``, its ``model_url``, and where it is: resting at ``X_WF``
    (its model frame in the world), or carried on the held object ``carried_by`` at ``X_HF`` (its model frame in
    that object's body frame)."""

    name: str
    model_url: str
    X_WF: RigidTransform | None = None
    carried_by: str | None = None
    X_HF: RigidTransform | None = None


def _add_foods(plant, parser, foods, free_objects: bool, visuals: bool = True) -> None:
    """Each food body from its model text: welded where it rests (a free body with ``free_objects``), or to the
    body of the held object carrying it (``visuals`` as in :func:`make_builder`)."""
    for food in foods:
        text = _model_text(food.model_url, visuals)
        if text is None:
            raise SceneError(f"food model {food.model_url!r} cannot be read", code="E505")
        instance = _add_model(parser, text, food.name)
        root = plant.GetFrameByName("body", instance)
        if food.carried_by is not None:
            carrier = plant.GetFrameByName("body", plant.GetModelInstanceByName(food.carried_by))
            plant.WeldFrames(carrier, root, food.X_HF)
        elif free_objects:
            plant.SetDefaultFloatingBaseBodyPose(root.body(), food.X_WF)
        else:
            plant.WeldFrames(plant.world_frame(), root, food.X_WF)


@dataclass(eq=False)
class KitchenScene:
    """One built scene (a layout, object poses and what the gripper holds).

    Joint quantities are in model joint order ``joint_names``: ``q_home``, ``q_lower``,
    ``q_upper`` (rad), ``v_max`` (rad/s), ``a_max`` (rad/s^2).  ``diagram`` is the
    collision checker's RobotDiagram (plant + scene graph); make contexts with
    ``diagram.CreateDefaultContext()`` (IK and trajectory optimisation need the plant context
    taken from a diagram context).  ``tcp`` is the gripper's tool-centre-point frame.
    """

    layout: Layout
    held: tuple[str, RigidTransform] | None
    checker: SceneGraphCollisionChecker
    joint_names: tuple[str, ...]
    q_home: np.ndarray
    q_lower: np.ndarray
    q_upper: np.ndarray
    v_max: np.ndarray
    a_max: np.ndarray
    robot_instances: tuple = ()
    _context: object = field(default=None, repr=False)
    #: What the checker's padding holds now (clearance.apply_pair_bounds), and the standalone context of its
    #: minimum-distance constraints (clearance.distance_constraint).
    pair_bounds_key: object = field(default=None, repr=False)
    clearance_context: object = field(default=None, repr=False)
    #: The food bodies in the scene (resting, or carried on the held object).
    foods: tuple = ()
    #: A diagram context kept for the scene's solves (:meth:`solve_context`).
    _solve_context: object = field(default=None, repr=False)

    def solve_context(self):
        """A context of :attr:`diagram` kept for this scene's IK solves, one after another: a solve sets the arm's
        positions in it wherever it evaluates a constraint (as each solve in a fresh context), and making a context
        costs about 3 ms, a plan has some 130 solves."""
        if self._solve_context is None:
            self._solve_context = self.diagram.CreateDefaultContext()
        return self._solve_context

    @property
    def carried_foods(self) -> tuple[str, ...]:
        """Food bodies riding on the held object: they move with it and are checked as part of it."""
        return tuple(f.name for f in self.foods if f.carried_by is not None)

    def filter_food_contact(self, food_name: str, filtered: bool) -> None:
        """Leave the pair held object - resting food ``food_name`` out of every check (``filtered``), or back in:
        a turner's blade sliding in between a pancake and the surface it lies on (clearance.py's task contact)."""
        if self.held is None:
            return
        plant = self.plant
        food = plant.GetBodyByName("body", self.object_instance(food_name))
        for index in plant.GetBodyIndices(plant.GetModelInstanceByName(self.held[0])):
            self.checker.SetCollisionFilteredBetween(plant.get_body(index), food, filtered)

    @property
    def diagram(self):
        return self.checker.model()

    @property
    def plant(self):
        return self.checker.plant()

    @property
    def scene_graph(self):
        return self.checker.model().scene_graph()

    @property
    def robot(self):
        """The arm's model instance."""
        return self.plant.GetModelInstanceByName(ROBOT_NAME)

    @property
    def gripper(self):
        return self.plant.GetModelInstanceByName(GRIPPER_NAME)

    @property
    def tcp(self):
        """The gripper's ``tcp`` frame."""
        return self.plant.GetFrameByName("tcp", self.gripper)

    @property
    def held_name(self) -> str | None:
        return self.held[0] if self.held else None

    def plant_context(self, q=None):
        """This scene's own plant context (from its diagram context), at q (default: home)."""
        plant = self.plant
        context = plant.GetMyMutableContextFromRoot(self._context)
        plant.SetPositions(context, self.q_home if q is None else np.asarray(q, dtype=float))
        return context

    def object_instance(self, object_name: str):
        if not self.plant.HasModelInstanceNamed(object_name):
            names = ", ".join(o.name for o in self.layout.objects)
            raise SceneError(f"no object named {object_name!r} in the scene (it has: {names})",
                             path=self.layout.path, code="E513")
        return self.plant.GetModelInstanceByName(object_name)

    def frame(self, object_name: str, frame_name: str):
        instance = self.object_instance(object_name)
        if not self.plant.HasFrameNamed(frame_name, instance):
            frames = sorted(self.plant.get_frame(i).name() for i in self.plant.GetFrameIndices(instance)
                            if not self.plant.get_frame(i).name().startswith("__")
                            and "_welds_to_" not in self.plant.get_frame(i).name())
            raise SceneError(f"object {object_name!r} has no frame {frame_name!r} (it has: {', '.join(frames)})",
                             path=self.layout.path, code="E513")
        return self.plant.GetFrameByName(frame_name, instance)

    def frame_pose(self, object_name: str, frame_name: str, q=None) -> RigidTransform:
        """X_WF: the pose in the world of frame ``frame_name`` of an object (at q for a held one)."""
        frame = self.frame(object_name, frame_name)
        return frame.CalcPoseInWorld(self.plant_context(q))

    def tcp_pose(self, q) -> RigidTransform:
        """X_WT: the gripper's TCP in the world at joint positions q (rad)."""
        return self.tcp.CalcPoseInWorld(self.plant_context(q))

    def inverse_kinematics(self, X_WT: RigidTransform, exact_orientation: bool = True) -> np.ndarray | None:
        """Joint positions (rad) putting the TCP at X_WT, ignoring collisions; None when unreachable.

        With ``exact_orientation=False`` only the TCP's z axis is held within 30 deg of straight
        down (a working pose above a container).  A few seeds are tried; cheap (a few ms).
        """
        return _solve_reach(self, X_WT, exact_orientation)[0]

    def collision_checker(self) -> SceneGraphCollisionChecker:
        """The checker: robot, gripper (and the held object) against the environment and themselves."""
        return self.checker

    def is_collision_free(self, q) -> bool:
        return bool(self.checker.CheckConfigCollisionFree(np.asarray(q, dtype=float)))

    def min_distance(self, q, influence_distance: float = 1.0) -> float:
        """Smallest signed distance (m) between robot bodies and anything else (or themselves).

        Pairs farther apart than ``influence_distance`` are not measured; when none is closer
        the result is ``influence_distance``.  Negative means penetration.
        """
        _, _, distances = self._clearance(q, influence_distance)
        return float(np.min(distances)) if len(distances) else float(influence_distance)

    def _clearance(self, q, influence_distance: float):
        """(robot body indices, other body indices, distances m) of the checker's robot clearance at q.  Where FCL's
        narrow phase fails on a nearly touching pair ('Error with configuration', :func:`ik.geometry_query_failed`)
        the query is asked again at q nudged by :data:`CLEARANCE_NUDGES_RAD`, its distances lowered by what the
        nudge can move any point (:data:`NUDGE_LEVER_M` per rad); PlanningError E602 naming q when every nudge
        fails too (the configuration is not known to be clear: the move it belongs to fails, not the plan)."""
        q = np.asarray(q, dtype=float)
        try:
            clearance = self.checker.CalcRobotClearance(q, influence_distance)
            return clearance.robot_indices(), clearance.other_indices(), clearance.distances()
        except RuntimeError as error:
            from kitchen_planner.planning.ik import geometry_query_failed

            if not geometry_query_failed(error):
                raise
            failure = error
        for nudge in CLEARANCE_NUDGES_RAD:
            try:
                clearance = self.checker.CalcRobotClearance(q + nudge, influence_distance)
            except RuntimeError as error:
                if not geometry_query_failed(error):
                    raise
                continue
            bound = NUDGE_LEVER_M * float(np.sum(np.abs(nudge)))
            return clearance.robot_indices(), clearance.other_indices(), np.asarray(clearance.distances()) - bound
        raise PlanningError(f"the distance query fails at q = {np.round(np.degrees(q), 3).tolist()} deg and at every "
                            f"nudge of it (FCL's narrow phase: {str(failure).splitlines()[0][:120]})", code="E602")

    def collisions(self, q, padding: float = 0.0) -> list[tuple[str, str, float]]:
        """Body pairs closer than ``padding`` (m) at q: (robot body, other body, distance m), closest first."""
        robot_indices, other_indices, distances = self._clearance(q, max(padding, 0.0) + 0.05)
        plant = self.plant
        pairs = []
        for robot_index, other_index, distance in zip(robot_indices, other_indices, distances):
            if distance < padding:
                pairs.append((_body_label(plant, robot_index), _body_label(plant, other_index), float(distance)))
        return sorted(pairs, key=lambda pair: pair[2])


def _body_label(plant, body_index) -> str:
    body = plant.get_body(body_index)
    return f"{plant.GetModelInstanceName(body.model_instance())}::{body.name()}"


def make_builder(layout: Layout, held=None, free_objects: bool = False, foods=(), *,
                 visuals: bool = True) -> RobotDiagramBuilder:
    """A finalized RobotDiagramBuilder holding the layout (objects welded, or floating when
    ``free_objects``; ``held`` as in build_scene) and the food bodies ``foods``, not yet built.

    Each model is parsed from its file's text, read once per process (:func:`_model_text`): Drake parses an SDF
    text in a few ms, the same file by name in about 50 ms, and a plan builds a scene for every object it holds
    and every object it sets down.  A model whose file cannot be read that way goes through model directives.
    ``visuals``: False leaves the models' ``<visual>`` elements out (a scene only for collision and kinematics:
    SceneGraph registers every shape it is given, and the visual ones were half of a scene build's time; bodies,
    frames, joints and collision shapes are the same)."""
    builder = RobotDiagramBuilder(time_step=0.0)
    parser = builder.parser()
    parser.package_map().AddPackageXml(str(package_xml_path()))
    plant = builder.plant()
    try:
        texts = {url: _model_text(url, visuals)
                 for url in {o.model_url for o in layout.objects} | {layout.gripper_model_url}}
        if any(text is None for text in texts.values()):
            ProcessModelDirectives(_directives(layout, held, free_objects), plant, parser)
        else:
            _add_models(layout, held, free_objects, plant, parser, texts)
        _add_foods(plant, parser, foods, free_objects, visuals)
    except RuntimeError as exc:  # Drake's parser: a broken model file, a bad frame name
        raise SceneError(f"Drake could not load the layout: {exc}", path=layout.path, code="E505") from None
    plant.Finalize()
    return builder


_MODEL_NAME = re.compile(r'(<model\s+name\s*=\s*)(["\'])[^"\']*\2')
#: An SDF ``<visual>`` element (empty, or up to its end tag: visual elements do not nest).
_VISUAL = re.compile(r"<visual\b[^>]*?(?:/>|>.*?</visual>)", re.S)
_MODEL_TEXTS: dict[str, str | None] = {}
_COLLISION_TEXTS: dict[str, str | None] = {}


def _model_text(model_url: str, visuals: bool = True) -> str | None:
    """The SDF text of a ``package://kitchen_planner/`` model with one top-level model (None otherwise); without
    its ``<visual>`` elements unless ``visuals``."""
    if not visuals:
        if model_url not in _COLLISION_TEXTS:
            text = _model_text(model_url)
            _COLLISION_TEXTS[model_url] = None if text is None else _VISUAL.sub("", text)
        return _COLLISION_TEXTS[model_url]
    if model_url not in _MODEL_TEXTS:
        text = None
        if model_url.startswith(PACKAGE_PREFIX) and model_url.endswith(".sdf"):
            try:
                text = model_file(model_url).read_text(encoding="utf-8")
            except (OSError, ValueError):
                text = None
            if text is not None and (len(_MODEL_NAME.findall(text)) != 1 or "<include" in text
                                     or "uri>" in text):
                text = None  # nested models or relative references: let Drake read the file itself
        _MODEL_TEXTS[model_url] = text
    return _MODEL_TEXTS[model_url]


def _add_model(parser, text: str, name: str):
    (instance,) = parser.AddModelsFromString(_MODEL_NAME.sub(lambda m: f'{m.group(1)}"{name}"', text, count=1), "sdf")
    return instance


def _add_models(layout: Layout, held, free_objects: bool, plant, parser, texts: dict[str, str]) -> None:
    """What :func:`_directives` describes, added from the model texts: the same names, welds and free bodies."""
    world = plant.world_frame()
    held_name = held[0] if held else None
    for placed in layout.objects:
        instance = _add_model(parser, texts[placed.model_url], placed.name)
        root = plant.GetFrameByName(ROOT_LINK.get(placed.model_name, "body"), instance)
        if placed.role == "robot":
            plant.WeldFrames(world, root)
            gripper = _add_model(parser, texts[layout.gripper_model_url], GRIPPER_NAME)
            plant.WeldFrames(plant.GetFrameByName("link6", instance), plant.GetFrameByName("body", gripper))
            continue
        x, y, z, yaw = placed.pose
        X_WO = RigidTransform(RollPitchYaw(0.0, 0.0, yaw), [x, y, z])
        if free_objects and placed.role != "table":
            plant.SetDefaultFloatingBaseBodyPose(root.body(), X_WO)
        elif placed.name == held_name:
            plant.WeldFrames(plant.GetFrameByName("tcp", plant.GetModelInstanceByName(GRIPPER_NAME)), root, held[1])
        else:
            plant.WeldFrames(world, root, X_WO)


def build_scene(layout: Layout, object_poses: Mapping[str, tuple] | None = None,
                held: tuple[str, RigidTransform] | None = None, *,
                collision_padding: float = 0.0, edge_step_size: float = DEFAULT_EDGE_STEP,
                parallelism: int = 1, foods: tuple[FoodBody, ...] = ()) -> KitchenScene:
    """Build the scene of ``layout`` with some objects moved and one possibly held.

    ``object_poses`` maps object name -> (x, y, z m, yaw rad) overriding the layout's poses.
    ``held = (object name, X_TcpObject)`` welds that object to the gripper's TCP instead.
    ``collision_padding`` (m) pads robot-environment checks; ``edge_step_size`` (rad) is the
    checker's step when checking an edge between two configurations; ``parallelism`` is the
    number of threads the checker may use for edge and batch queries.  ``foods`` are the food bodies
    (:class:`FoodBody`); one carried on the held object joins the robot's bodies.
    """
    if object_poses:
        layout = layout.with_poses(object_poses)
    if held is not None:
        held_name, X_TcpObject = held
        placed = layout.object(held_name)
        if placed.role in ("robot", "table", "heater"):
            raise SceneError(f"the gripper cannot hold {held_name!r} (a {placed.role})",
                             path=layout.path, code="E513")
        if not isinstance(X_TcpObject, RigidTransform):
            X_TcpObject = RigidTransform(np.asarray(X_TcpObject, dtype=float))
        held = (held_name, X_TcpObject)
    foods = tuple(foods)
    for food in foods:
        if food.carried_by is not None and food.carried_by != (held[0] if held else None):
            raise SceneError(f"food {food.name!r} rides on {food.carried_by!r}, which the gripper does not hold",
                             path=layout.path, code="E513")
    builder = make_builder(layout, held, foods=foods, visuals=False)
    plant = builder.plant()
    robot_instances = [plant.GetModelInstanceByName(ROBOT_NAME), plant.GetModelInstanceByName(GRIPPER_NAME)]
    if held is not None:
        robot_instances.append(plant.GetModelInstanceByName(held[0]))
    robot_instances += [plant.GetModelInstanceByName(f.name) for f in foods if f.carried_by is not None]
    robot = robot_instances[0]
    joints = [plant.GetJointByName(name, robot) for name in JOINT_NAMES]
    if plant.num_positions() != len(JOINT_NAMES):
        raise SceneError(f"the scene has {plant.num_positions()} degrees of freedom, expected the arm's 6",
                         path=layout.path, code="E513")
    q_lower = np.array([j.position_lower_limits()[0] for j in joints])
    q_upper = np.array([j.position_upper_limits()[0] for j in joints])
    q_lower, q_upper = _within_controller_limits(q_lower, q_upper)
    v_max = np.array([j.velocity_upper_limits()[0] for j in joints])
    a_max = np.array([j.acceleration_upper_limits()[0] for j in joints])
    diagram = builder.Build()
    with quiet_drake():
        checker = SceneGraphCollisionChecker(model=diagram, robot_model_instances=robot_instances,
                                             edge_step_size=edge_step_size,
                                             env_collision_padding=collision_padding,
                                             self_collision_padding=0.0,
                                             implicit_context_parallelism=Parallelism(parallelism))
    context = checker.model().CreateDefaultContext()
    return KitchenScene(layout=layout, held=held, checker=checker, joint_names=JOINT_NAMES,
                        q_home=_readonly(Q_HOME), q_lower=_readonly(q_lower), q_upper=_readonly(q_upper),
                        v_max=_readonly(v_max), a_max=_readonly(a_max),
                        robot_instances=tuple(robot_instances), _context=context, foods=foods)


_CONTROLLER_LIMITS: list = []


def _within_controller_limits(q_lower: np.ndarray, q_upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The model's joint ranges (rad) narrowed to the controller's (the default joint map, read once): a plan the
    controller cannot run is no plan (the VP-6242's J3 runs 19..160 deg, less than the model's joint3)."""
    if not _CONTROLLER_LIMITS:
        from kitchen_planner.errors import ExportError
        from kitchen_planner.export.joint_map import load_joint_map

        try:
            axes = load_joint_map().axes
        except ExportError:
            axes = ()
        limits = {}
        for axis in axes:
            if axis.lower_deg is not None and axis.upper_deg is not None:
                ends = sorted(math.radians((d - axis.offset_deg) / axis.sign) for d in (axis.lower_deg, axis.upper_deg))
                limits[axis.joint] = ends
        _CONTROLLER_LIMITS.append(limits)
    limits = _CONTROLLER_LIMITS[0]
    lower, upper = np.array(q_lower, float), np.array(q_upper, float)
    for k, name in enumerate(JOINT_NAMES):
        if name in limits:
            lower[k], upper[k] = max(lower[k], limits[name][0]), min(upper[k], limits[name][1])
    return lower, upper


def _readonly(values) -> np.ndarray:
    array = np.array(values, dtype=float)
    array.setflags(write=False)
    return array


# --------------------------------------------------------------------------
# Validation


def _line_of(layout: Layout, name: str) -> int | None:
    for placed in layout.objects:
        if placed.name == name:
            return placed.line or None
    return None


def _check_overlaps(layout: Layout) -> None:
    """Objects (free bodies here, so that no weld filters their collisions) must not overlap."""
    builder = make_builder(layout, None, free_objects=True, visuals=False)
    plant, scene_graph = builder.plant(), builder.scene_graph()
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant.SetPositions(plant.GetMyMutableContextFromRoot(context), plant.GetModelInstanceByName(ROBOT_NAME),
                       Q_HOME)
    query = scene_graph.get_query_output_port().Eval(scene_graph.GetMyContextFromRoot(context))
    inspector = query.inspector()
    worst: dict[tuple[str, str], float] = {}
    for pair in query.ComputePointPairPenetration():
        names = []
        for geometry_id in (pair.id_A, pair.id_B):
            body = plant.GetBodyFromFrameId(inspector.GetFrameId(geometry_id))
            names.append(plant.GetModelInstanceName(body.model_instance()))
        a, b = names
        if a == b or pair.depth <= OVERLAP_TOLERANCE:
            continue
        key = tuple(sorted((a, b)))
        worst[key] = max(worst.get(key, 0.0), pair.depth)
    robot_parts = {ROBOT_NAME, GRIPPER_NAME}
    for (a, b), depth in sorted(worst.items(), key=lambda item: -item[1]):
        if "table" in (a, b) and not ({a, b} & robot_parts):
            other = b if a == "table" else a
            raise SceneError(f"object {other!r} sinks {depth * 1000:.0f} mm into the table: raise it (z >= 0)",
                             path=layout.path, line=_line_of(layout, other), code="E510")
        if {a, b} & robot_parts:
            other = b if a in robot_parts else a
            if other == "table":
                continue  # the robot's base stands on the table
            raise SceneError(f"object {other!r} overlaps the robot at its home pose by {depth * 1000:.0f} mm: "
                             "move it away from the robot", path=layout.path, line=_line_of(layout, other),
                             code="E512")
        first, second = sorted((a, b), key=lambda name: _line_of(layout, name) or 0)
        raise SceneError(f"objects {first!r} and {second!r} overlap by {depth * 1000:.0f} mm: move one of them",
                         path=layout.path, line=_line_of(layout, second), code="E510")


def _wrist_distance(X_WT: RigidTransform) -> float:
    """Distance (m) from the J2 axis centre to the wrist centre (J5) needed for a TCP pose."""
    p_wrist = X_WT.translation() - X_WT.rotation().matrix()[:, 2] * (FLANGE_TO_WRIST + TCP_OFFSET)
    return float(np.linalg.norm(p_wrist - np.array([0.0, 0.0, SHOULDER_HEIGHT])))


def _reach_seeds(scene: KitchenScene, target) -> list[np.ndarray]:
    """Structured IK seeds: home, then reaching forward, leaning back and forearm-down postures
    towards the target, each with the last joint at 0 and +-pi (the wrist's two branches)."""
    yaw = math.atan2(target[1], target[0])
    postures = [(-0.3, -1.2, 0.0, -1.2), (-0.3, -0.6, 0.0, -1.2),  # reaching forward
                (0.3, 1.2, 0.0, 1.2), (0.3, 0.6, 0.0, 1.2),  # leaning over backwards
                (-0.8, -2.4, 0.0, 0.1)]  # forearm pointing down, close in
    seeds = [np.array(scene.q_home)]
    for wrist in (0.0, math.pi, -math.pi):
        for shoulder in (yaw, yaw - math.pi, yaw + math.pi):
            if scene.q_lower[0] <= shoulder <= scene.q_upper[0]:
                for q2, q3, q4, q5 in postures:
                    seeds.append(np.array([shoulder, q2, q3, q4, q5, wrist]))
    return seeds


def _reach_program(scene: KitchenScene, X_WT: RigidTransform, exact_orientation: bool, plant_context=None,
                   min_distance: float | None = None):
    plant = scene.plant
    world = plant.world_frame()
    target = X_WT.translation()
    ik = InverseKinematics(plant, plant_context) if plant_context is not None else InverseKinematics(plant)
    ik.AddPositionConstraint(scene.tcp, np.zeros(3), world, target - 0.002, target + 0.002)
    if exact_orientation:
        ik.AddOrientationConstraint(scene.tcp, RotationMatrix(), world, X_WT.rotation(), 0.02)
    else:
        ik.AddAngleBetweenVectorsConstraint(scene.tcp, [0, 0, 1], world, [0, 0, -1], 0.0, WORKING_TILT)
    if min_distance is not None:
        ik.AddMinimumDistanceLowerBoundConstraint(min_distance, min_distance + 0.02)
    return ik


def _solve_reach(scene: KitchenScene, X_WT: RigidTransform, exact_orientation: bool,
                 collision_free: bool = False) -> tuple[np.ndarray | None, list]:
    """IK for a TCP pose (exact orientation, or tool axis within WORKING_TILT of down).

    Returns (q or None, blocking): with ``collision_free`` the solution must also be free of
    collisions; ``blocking`` then lists the colliding pairs of the best collision-ignoring
    solution when no free one was found.
    """
    solutions = []
    for seed in _reach_seeds(scene, X_WT.translation()):
        ik = _reach_program(scene, X_WT, exact_orientation)
        prog = ik.get_mutable_prog()
        prog.SetInitialGuess(ik.q(), seed)
        result = Solve(prog)
        if not result.is_success():
            continue
        q = result.GetSolution(ik.q())
        if not collision_free or scene.is_collision_free(q):
            return q, []
        if not any(np.max(np.abs(q - other)) < 0.05 for other in solutions):
            solutions.append(q)
    if not solutions:
        return None, []
    # Every solution collides: ask IK for clearance, seeded from (a few of) them.
    context = scene.diagram.CreateDefaultContext()
    plant_context = scene.plant.GetMyMutableContextFromRoot(context)
    for seed in solutions[:4]:
        ik = _reach_program(scene, X_WT, exact_orientation, plant_context, min_distance=0.001)
        prog = ik.get_mutable_prog()
        prog.SetInitialGuess(ik.q(), seed)
        result = Solve(prog)
        if result.is_success() and scene.is_collision_free(result.GetSolution(ik.q())):
            return result.GetSolution(ik.q()), []
    return None, scene.collisions(solutions[0])


@dataclass(frozen=True, eq=False)
class ReachTarget:
    """A TCP pose a plan needs at a placed object, for :func:`validate_layout`: the object (named in the refusal),
    what the pose is (for the message), the pose ``X_WT``, whether its orientation is exact (else the tool axis within
    WORKING_TILT of down), and, for a pose where the gripper holds an object, that object and the motion_library
    primitive whose pair bounds (clearance.apply_pair_bounds: the kitchen margin, or its task contacts) the pose keeps
    there: the held object is part of the check, as it is of the planner's."""

    name: str
    what: str
    X_WT: RigidTransform
    exact: bool
    held: str | None = None
    primitive: object = None


def reach_targets(layout: Layout, scene: KitchenScene) -> list[ReachTarget]:
    """The poses the robot must reach for each object: its grasp frame, the working position above a container's or
    heater's centre, and the poses where a held container is loaded into an appliance (appliances.py)."""
    targets = []
    down = RotationMatrix.MakeXRotation(math.pi)
    for placed in layout.objects:
        if placed.role in ("robot", "table"):
            continue
        instance = scene.object_instance(placed.name)
        if scene.plant.HasFrameNamed("grasp", instance):
            targets.append(ReachTarget(placed.name, "grasp frame", scene.frame_pose(placed.name, "grasp"), True))
        if placed.role in ("heater", "cookware", "ingredient_bowl", "plate") and \
                scene.plant.HasFrameNamed("centre", instance):
            X_WC = scene.frame_pose(placed.name, "centre")
            p = X_WC.translation() + np.array([0.0, 0.0, WORKING_HEIGHT])
            targets.append(ReachTarget(placed.name, f"working position {WORKING_HEIGHT:.2f} m above its centre",
                                       RigidTransform(down, p), False))
    from kitchen_planner.planning.appliances import loading_reach_targets  # into an appliance the robot loads

    return targets + loading_reach_targets(layout, scene)


#: Position tolerance (m) of a pose checked with an object held: a loading key pose's (appliances.py).
HELD_REACH_TOLERANCE_M = 0.003


#: Layouts :func:`validate_layout` has passed in this process (the kitchen composer validates the layout it composes,
#: then the planner validates it again before planning: a second scene build and every reach solve again).
_VALID_LAYOUTS: set[Layout] = set()
#: How many passed layouts are remembered (cleared when full).
VALID_LAYOUTS_KEPT = 64


def validate_layout(layout: Layout) -> None:
    """Refuse a layout that cannot be planned in, naming the object (SceneError E510..E513).

    Checks, in order: objects overlapping each other, the table or the robot at home (E510,
    E512); the robot colliding at home (E512); every object's grasp frame, and the point
    WORKING_HEIGHT above each container's / heater's centre with the tool pointing down, reachable
    by the arm (a reach bound from spec/robot.md, then an IK solve; E511); every grasp
    reachable without collision (E514: a neighbour in the fingers' way); and every pose where the gripper holds
    an object (a container loaded into an appliance) reached with that object held, at its primitive's pair bounds
    (E514: the held container meets a neighbour).  A layout equal to one that passed
    before in this process (the same objects, models, poses and gripper: the checks depend on nothing else) is
    not checked again; a refused one is checked each time.
    """
    try:
        if layout in _VALID_LAYOUTS:
            return
    except TypeError:  # an unhashable layout (a list where a tuple belongs): checked, not remembered
        _check_layout(layout)
        return
    _check_layout(layout)
    if len(_VALID_LAYOUTS) >= VALID_LAYOUTS_KEPT:
        _VALID_LAYOUTS.clear()
    _VALID_LAYOUTS.add(layout)


def _check_layout(layout: Layout) -> None:
    """:func:`validate_layout`'s checks."""
    _check_overlaps(layout)
    scene = build_scene(layout)
    if not scene.is_collision_free(scene.q_home):
        hits = scene.collisions(scene.q_home)
        what = ", ".join(f"{a} with {b}" for a, b, _ in hits[:3]) or "unknown bodies"
        raise SceneError(f"the robot collides at its home pose ({what})", path=layout.path, code="E512")
    held_scenes: dict[str, KitchenScene] = {}
    for target in reach_targets(layout, scene):
        name, what, X_WT, exact = target.name, target.what, target.X_WT, target.exact
        p = X_WT.translation()
        where = f"({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}) m"
        needed = _wrist_distance(X_WT)
        if exact and needed > MAX_SHOULDER_TO_WRIST:
            raise SceneError(f"object {name!r} is out of reach: its {what} at {where} needs the wrist "
                             f"{needed:.3f} m from the shoulder (the VP-6242 reaches {MAX_SHOULDER_TO_WRIST} m); "
                             "move it closer to the robot", path=layout.path, line=_line_of(layout, name),
                             code="E511")
        if target.held is not None:
            if target.held not in held_scenes:
                held_scenes[target.held] = _held_at_grasp(layout, scene, target.held)
            _check_held_reach(layout, held_scenes[target.held], target, where)
            continue
        q, blocking = _solve_reach(scene, X_WT, exact, collision_free=exact)
        if q is None and not blocking:
            advice = ("move it farther from the robot's base" if math.hypot(p[0], p[1]) < 0.22
                      else "move it closer to the robot")
            raise SceneError(f"object {name!r} is out of reach: no arm configuration puts the gripper at its "
                             f"{what} {where}; {advice}", path=layout.path, line=_line_of(layout, name),
                             code="E511")
        if q is None:
            others = sorted({other.split("::")[0] for _, other, _ in blocking} - {name})
            hit = ", ".join(others) if others else ", ".join(sorted({b.split("::")[0] for b, _, _ in blocking}))
            raise SceneError(f"object {name!r} cannot be grasped: at its {what} {where} the robot always "
                             f"collides (with {hit}); give it more room", path=layout.path,
                             line=_line_of(layout, name), code="E514")


def _held_at_grasp(layout: Layout, scene: KitchenScene, held: str) -> KitchenScene:
    """The scene of ``layout`` with ``held`` in the gripper, its grasp frame at the TCP (as the planner grasps it)."""
    instance = scene.plant.GetModelInstanceByName(held)
    X_WO = scene.plant.GetBodyByName("body", instance).EvalPoseInWorld(scene.plant_context())
    return build_scene(layout, held=(held, scene.frame_pose(held, "grasp").inverse() @ X_WO))


def _check_held_reach(layout: Layout, held_scene: KitchenScene, target: ReachTarget, where: str) -> None:
    """SceneError E514 naming ``target.name`` unless the planner's own inverse kinematics (ik.solve_ik: its seeds
    and clearance constraint, at the pair bounds of ``target.primitive``) finds a pose at ``target.X_WT`` with
    ``target.held`` in the gripper; the refusal names what the held object or the arm meets there."""
    from kitchen_planner.errors import PlanningError
    from kitchen_planner.planning.clearance import apply_pair_bounds
    from kitchen_planner.planning.ik import IkTarget, solve_ik

    apply_pair_bounds(held_scene, target.primitive if target.primitive is not None else "move")
    ik_target = IkTarget(target.what, target.X_WT.translation(), np.zeros(3), HELD_REACH_TOLERANCE_M,
                         target.X_WT.rotation() if target.exact else None)
    try:
        solve_ik(held_scene, ik_target, np.asarray(held_scene.q_home, float), np.random.default_rng(0))
        return
    except PlanningError:
        pass
    q, _ = _solve_reach(held_scene, target.X_WT, target.exact)
    hits = held_scene.collisions(q) if q is not None else []  # the checker's distances less each pair's bound
    others = sorted({other.split("::")[0] for _, other, _ in hits} - {target.held})
    hit = f" (with {', '.join(others)})" if others else ""
    raise SceneError(f"object {target.name!r} cannot be reached with {target.held!r} held: at its {target.what} "
                     f"{where} the arm or {target.held!r} always collides{hit}; give it more room",
                     path=layout.path, line=_line_of(layout, target.name), code="E514")
