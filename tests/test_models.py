"""The SDFormat models: they load, carry the named frames, and the robot matches spec/robot.md."""

from __future__ import annotations

import importlib.util
import pathlib
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest


from pydrake.multibody.parsing import LoadModelDirectivesFromString, ProcessModelDirectives  # noqa: E402
from pydrake.planning import RobotDiagramBuilder  # noqa: E402

from kitchen_planner.planning.layout import models_dir, package_xml_path  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[1]

EXPECTED_FRAMES = [
    ("vp6242", {"flange"}),
    ("gripper", {"tcp"}),
    ("table", {"centre"}),
    ("hot_plate", {"centre", "rim", "knob"}),
    ("frying_pan", {"grasp", "centre", "rim", "spout", "handle"}),
    ("pot", {"grasp", "centre", "rim", "spout", "handle"}),
    ("mixing_bowl", {"grasp", "centre", "rim", "spout"}),
    ("small_bowl", {"grasp", "centre", "rim", "spout"}),
    ("prep_cup", {"grasp", "centre", "rim", "spout"}),
    ("ingredient_tray", {"centre", "slot_1", "slot_2", "slot_3"}),
    ("plate", {"grasp", "centre", "rim"}),
    ("whisk", {"grasp", "handle", "tip"}),
    ("ladle", {"grasp", "handle", "tip"}),
    ("turner", {"grasp", "handle", "tip"}),
    ("pot_lid", {"grasp", "handle", "rim"}),
    ("pan_lid", {"grasp", "handle", "rim"}),
    ("hot_plate_lid", {"grasp", "handle", "rim"}),
    ("bag_stand", {"grasp", "centre", "rim", "spout"}),
    ("pancake", {"centre", "rim", "edge"}),
    ("heatproof_dish", {"grasp", "centre", "rim", "spout", "handle"}),
    ("mug", {"grasp", "centre", "rim", "spout", "handle"}),
    ("ramekin", {"grasp", "centre", "rim", "spout", "handle"}),
    ("colander", {"grasp", "centre", "rim", "spout"}),
    ("baking_tray", {"grasp", "centre", "rim", "handle"}),
    ("microwave", {"centre", "load_grasp", "opening", "rim"}),
    ("oven", {"centre", "load_grasp", "opening", "rim"}),
]
#: Containers held by a side handle (the robot loads them into an appliance): their grasp approaches from the side
#: and above (tests/test_appliances.py checks it), not straight down.
SIDE_GRASPED = ("heatproof_dish", "mug", "ramekin", "baking_tray")

# spec/robot.md: joint origin (m), axis, lower, upper (rad)
PUBLISHED_JOINTS = {
    "joint1": ((0, 0, 0.155), (0, 0, 1), -2.7925, 2.7925),
    "joint2": ((0, 0, 0.125), (0, -1, 0), -2.0944, 2.0944),
    "joint3": ((0, 0, 0.210), (0, -1, 0), -2.7925, 2.7925),
    "joint4": ((-0.075, 0, 0), (0, 0, 1), -2.7925, 2.7925),
    "joint5": ((0, 0, 0.210), (0, -1, 0), -2.0944, 2.0944),
    "joint6": ((0, 0, 0.070), (0, 0, 1), -6.283185, 6.283185),
}

ROBOT_DIRECTIVES = """
directives:
- add_model: {name: vp6242, file: package://kitchen_planner/vp6242.sdf}
- add_weld: {parent: world, child: vp6242::base_link}
- add_model: {name: gripper, file: package://kitchen_planner/gripper.sdf}
- add_weld: {parent: vp6242::link6, child: gripper::body}
- add_model: {name: table, file: package://kitchen_planner/table.sdf}
- add_weld: {parent: world, child: table::body}
"""


def _robot_plant():
    builder = RobotDiagramBuilder(time_step=0.0)
    builder.parser().package_map().AddPackageXml(str(package_xml_path()))
    ProcessModelDirectives(LoadModelDirectivesFromString(ROBOT_DIRECTIVES), builder.plant(), builder.parser())
    builder.plant().Finalize()
    diagram = builder.Build()
    plant = diagram.plant()
    context = plant.GetMyMutableContextFromRoot(diagram.CreateDefaultContext())
    return diagram, plant, context


def _origin(plant, context, frame_name):
    return plant.GetFrameByName(frame_name).CalcPoseInWorld(context).translation()


def test_package_xml_names_the_package():
    root = ET.parse(package_xml_path()).getroot()
    assert root.findtext("name") == "kitchen_planner"


@pytest.mark.parametrize("model_name, frames", EXPECTED_FRAMES, ids=[m for m, _ in EXPECTED_FRAMES])
def test_model_loads_with_named_frames_and_geometry(model_name, frames):
    builder = RobotDiagramBuilder(time_step=0.0)
    builder.parser().package_map().AddPackageXml(str(package_xml_path()))
    (instance,) = builder.parser().AddModels(url=f"package://kitchen_planner/{model_name}.sdf")
    plant, scene_graph = builder.plant(), builder.scene_graph()
    for frame in frames:
        assert plant.HasFrameNamed(frame, instance), f"{model_name} lacks frame {frame}"
    inspector = scene_graph.model_inspector()
    from pydrake.geometry import Role
    bodies = [plant.get_body(i) for i in plant.GetBodyIndices(instance)]
    shapes = {Role.kProximity: [], Role.kIllustration: []}
    for body in bodies:
        frame_id = plant.GetBodyFrameIdOrThrow(body.index())
        for role in shapes:
            for geometry_id in inspector.GetGeometries(frame_id, role):
                shapes[role].append(inspector.GetShape(geometry_id).__class__.__name__)
    assert shapes[Role.kProximity], f"{model_name} has no collision geometry"
    assert shapes[Role.kIllustration], f"{model_name} has no visual geometry"
    # Collision shapes are smooth/convex primitives that signed distance handles for every pair.
    assert set(shapes[Role.kProximity]) <= {"Box", "Sphere", "Capsule"}, shapes[Role.kProximity]


def test_grasp_frames_point_down_and_containers_open_upwards():
    builder = RobotDiagramBuilder(time_step=0.0)
    builder.parser().package_map().AddPackageXml(str(package_xml_path()))
    plant = builder.plant()
    instances = {m: builder.parser().AddModels(url=f"package://kitchen_planner/{m}.sdf")[0]
                 for m, frames in EXPECTED_FRAMES if "grasp" in frames and m not in SIDE_GRASPED}
    for model_name, instance in instances.items():
        grasp = plant.GetFrameByName("grasp", instance).GetFixedPoseInBodyFrame()
        approach = grasp.rotation().matrix()[:, 2]
        np.testing.assert_allclose(approach, [0, 0, -1], atol=1e-9, err_msg=model_name)
        assert grasp.translation()[2] > 0.01, f"{model_name}: grasp too close to the table"
        if plant.HasFrameNamed("rim", instance) and plant.HasFrameNamed("centre", instance):  # a container
            rim = plant.GetFrameByName("rim", instance).GetFixedPoseInBodyFrame().translation()
            centre = plant.GetFrameByName("centre", instance).GetFixedPoseInBodyFrame().translation()
            assert rim[2] > centre[2], model_name


CONTAINERS_WITH_FLOORS = ("small_bowl", "prep_cup", "mixing_bowl", "frying_pan", "pot", "plate", "heatproof_dish", "mug",
                          "ramekin", "colander", "baking_tray")


@pytest.mark.parametrize("model_name", CONTAINERS_WITH_FLOORS)
def test_a_containers_centre_frame_lies_on_its_inner_floor(model_name):
    """Food set on a container's centre frame rests on its floor (neither sunk into the bottom plate nor floating):
    the frame is at the top of the collision shapes under it, and no shape rises through it there."""
    from pydrake.geometry import Box, Role

    builder = RobotDiagramBuilder(time_step=0.0)
    builder.parser().package_map().AddPackageXml(str(package_xml_path()))
    (instance,) = builder.parser().AddModels(url=f"package://kitchen_planner/{model_name}.sdf")
    plant, inspector = builder.plant(), builder.scene_graph().model_inspector()
    centre = plant.GetFrameByName("centre", instance).GetFixedPoseInBodyFrame().translation()
    body = plant.GetBodyByName("body", instance)
    tops = []
    for geometry_id in inspector.GetGeometries(plant.GetBodyFrameIdOrThrow(body.index()), Role.kProximity):
        shape, X_BG = inspector.GetShape(geometry_id), inspector.GetPoseInFrame(geometry_id)
        if not isinstance(shape, Box):
            continue
        p_GC = X_BG.inverse() @ centre  # the centre frame's origin in the box's frame
        half = np.array([shape.width(), shape.depth(), shape.height()]) / 2
        if abs(p_GC[0]) <= half[0] and abs(p_GC[1]) <= half[1]:  # the box lies under (or round) the centre
            tops.append(float(X_BG.translation()[2] + half[2]))
    assert tops, f"{model_name}: no floor under its centre frame"
    assert max(tops) == pytest.approx(centre[2], abs=1e-9), (model_name, tops, centre)


def _collision_points(model_name):
    """Corners and end points of a model's collision shapes in its body frame (box corners, capsule and sphere
    extents along x and y), and the plant and instance."""
    from pydrake.geometry import Box, Capsule, Role, Sphere

    builder = RobotDiagramBuilder(time_step=0.0)
    builder.parser().package_map().AddPackageXml(str(package_xml_path()))
    (instance,) = builder.parser().AddModels(url=f"package://kitchen_planner/{model_name}.sdf")
    plant, inspector = builder.plant(), builder.scene_graph().model_inspector()
    points = []
    body = plant.GetBodyByName("body", instance)
    for geometry_id in inspector.GetGeometries(plant.GetBodyFrameIdOrThrow(body.index()), Role.kProximity):
        shape, X_BG = inspector.GetShape(geometry_id), inspector.GetPoseInFrame(geometry_id)
        if isinstance(shape, Box):
            half = np.array([shape.width(), shape.depth(), shape.height()]) / 2
            local = [half * np.array([sx, sy, sz]) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
        elif isinstance(shape, Capsule):
            r, h = shape.radius(), shape.length() / 2
            local = [np.array([dx, dy, dz]) for dz in (-h, h) for dx, dy in ((r, 0), (-r, 0), (0, r), (0, -r))]
        else:
            assert isinstance(shape, Sphere)
            r = shape.radius()
            local = [np.array([dx, dy, 0.0]) for dx, dy in ((r, 0), (-r, 0), (0, r), (0, -r))]
        points += [X_BG.multiply(p) for p in local]
    return points, plant, instance


@pytest.mark.parametrize("model_name", ["prep_cup", "ingredient_tray", "small_bowl", "heatproof_dish", "mug", "ramekin",
                                        "colander", "baking_tray", "microwave", "oven", "hot_plate_lid", "bag_stand"])
def test_layout_footprints_enclose_the_collision_geometry(model_name):
    """layout.FOOTPRINTS (the composed kitchen's table areas) hold every collision shape seen from above."""
    from kitchen_planner.planning.layout import FOOTPRINTS

    points, _, _ = _collision_points(model_name)
    for p in points:
        assert any(np.hypot(p[0] - cx, p[1] - cy) <= r + 1e-6 for cx, cy, r in FOOTPRINTS[model_name]), \
            f"{model_name}: collision point {p[:2]} outside its footprint"


def test_tray_slots_in_the_layout_module_are_the_models_slot_frames():
    """A cup welded at layout.slot_pose stands on the tray's top, in its slot frame, above the board (not in it)."""
    from kitchen_planner.planning.layout import TRAY_SLOTS, TRAY_TOP_M, slot_pose

    points, plant, instance = _collision_points("ingredient_tray")
    top = max(p[2] for p in points)
    assert TRAY_TOP_M == pytest.approx(top, abs=1e-9)
    for k, (x, y) in enumerate(TRAY_SLOTS, start=1):
        slot = plant.GetFrameByName(f"slot_{k}", instance).GetFixedPoseInBodyFrame().translation()
        np.testing.assert_allclose(slot, [x, y, TRAY_TOP_M], atol=1e-9)
        wx, wy, wz, _ = slot_pose((0.3, 0.1, 0.0, 0.0), k - 1)
        assert (wx, wy, wz) == pytest.approx((0.3 + x, 0.1 + y, TRAY_TOP_M))
    cup_points, _, _ = _collision_points("prep_cup")
    assert min(p[2] for p in cup_points) > 0.0  # a cup in a slot keeps its clearance above the board
    half_pitch = min(abs(a[1] - b[1]) for a, b in zip(TRAY_SLOTS, TRAY_SLOTS[1:])) / 2
    assert max(np.hypot(p[0], p[1]) for p in cup_points) < half_pitch  # neighbouring cups do not touch


def test_robot_joints_match_the_published_kinematics():
    diagram, plant, context = _robot_plant()
    assert plant.num_positions() == 6
    for name, (xyz, axis, lower, upper) in PUBLISHED_JOINTS.items():
        joint = plant.GetJointByName(name)
        np.testing.assert_allclose(joint.frame_on_parent().GetFixedPoseInBodyFrame().translation(), xyz,
                                   atol=1e-9, err_msg=name)
        np.testing.assert_allclose(joint.revolute_axis(), axis, atol=1e-9, err_msg=name)
        assert joint.position_lower_limits()[0] == pytest.approx(lower)
        assert joint.position_upper_limits()[0] == pytest.approx(upper)
        assert joint.velocity_upper_limits()[0] == pytest.approx(1.0)
        assert joint.acceleration_upper_limits()[0] == pytest.approx(2.0)


def test_forward_kinematics_cross_checks_robot_md():
    diagram, plant, context = _robot_plant()
    rng = np.random.default_rng(7)
    lower, upper = plant.GetPositionLowerLimits(), plant.GetPositionUpperLimits()
    for q in [np.zeros(6), *rng.uniform(lower, upper, size=(20, 6))]:
        plant.SetPositions(context, q)
        p_J2 = _origin(plant, context, "link2")
        p_J3 = _origin(plant, context, "link3")
        p_J4 = _origin(plant, context, "link4")
        p_J5 = _origin(plant, context, "link5")
        p_flange = _origin(plant, context, "link6")
        p_tcp = _origin(plant, context, "tcp")
        assert p_J2[2] == pytest.approx(0.280)  # shoulder height 155 + 125 mm, whatever q
        assert np.linalg.norm(p_J3 - p_J2) == pytest.approx(0.210)  # upper arm
        assert np.linalg.norm(p_J4 - p_J3) == pytest.approx(0.075)  # elbow offset
        assert np.linalg.norm(p_J5 - p_J4) == pytest.approx(0.210)  # forearm
        assert np.linalg.norm(p_flange - p_J5) == pytest.approx(0.070)  # wrist to flange
        assert np.linalg.norm(p_tcp - p_flange) == pytest.approx(0.100)  # gripper TCP offset
        assert np.linalg.norm(p_J5 - p_J2) <= 0.433 + 1e-6
    # The J5 centre reaches 0.433 m from J2 with the forearm in line with the upper arm.
    reaches = []
    for q3 in np.linspace(-1.0, 1.0, 2001):
        plant.SetPositions(context, [0, 0, q3, 0, 0, 0])
        reaches.append(np.linalg.norm(_origin(plant, context, "link5") - _origin(plant, context, "link2")))
    assert max(reaches) == pytest.approx(0.433, abs=0.0005)
    plant.SetPositions(context, np.zeros(6))
    np.testing.assert_allclose(_origin(plant, context, "link6"), [-0.075, 0, 0.770], atol=1e-9)


def test_home_pose_is_free_of_self_collision():
    from pydrake.planning import SceneGraphCollisionChecker
    from kitchen_planner.planning.scene import Q_HOME

    diagram, plant, _ = _robot_plant()
    instances = [plant.GetModelInstanceByName("vp6242"), plant.GetModelInstanceByName("gripper")]
    checker = SceneGraphCollisionChecker(model=diagram, robot_model_instances=instances, edge_step_size=0.05)
    assert checker.CheckConfigCollisionFree(Q_HOME)
    # ... and a folded pose that drives the gripper into the base is caught.
    assert not checker.CheckConfigCollisionFree(np.array([0, 2.0, 2.7, 0, 0, 0]))


def test_generated_models_are_up_to_date(tmp_path):
    spec = importlib.util.spec_from_file_location("generate_models", REPO / "tools" / "generate_models.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["generate_models"] = module  # dataclasses look their module up while building
    try:
        spec.loader.exec_module(module)
    finally:
        sys.modules.pop("generate_models", None)
    for written in module.write_models(tmp_path):
        committed = models_dir() / written.name
        assert committed.read_text(encoding="utf-8") == written.read_text(encoding="utf-8"), (
            f"{committed} differs from tools/generate_models.py's output: run it")


def test_the_layouts_grasp_room_follows_the_gripper_and_each_grasp_frame():
    """layout.py keeps neighbours clear of the open fingers from its own numbers: they match gripper.sdf's finger
    capsules (33 mm from the tcp along y, 8 mm radius) and each model's grasp frame (the axis the fingers close
    along, in the object's frame)."""
    from pydrake.geometry import Capsule, Role

    from kitchen_planner.planning.layout import (GRASP_CLOSING_AXIS, GRASP_ZONES, GRIPPER_FINGER_OFFSET_M,
                                                 GRIPPER_FINGER_RADIUS_M)

    builder = RobotDiagramBuilder(time_step=0.0)
    builder.parser().package_map().AddPackageXml(str(package_xml_path()))
    (gripper,) = builder.parser().AddModels(url="package://kitchen_planner/gripper.sdf")
    instances = {m: builder.parser().AddModels(url=f"package://kitchen_planner/{m}.sdf")[0] for m in GRASP_ZONES}
    plant, inspector = builder.plant(), builder.scene_graph().model_inspector()
    tcp = plant.GetFrameByName("tcp", gripper).GetFixedPoseInBodyFrame()
    body = plant.GetBodyByName("body", gripper)
    fingers = []
    for geometry_id in inspector.GetGeometries(plant.GetBodyFrameIdOrThrow(body.index()), Role.kProximity):
        shape, X_BG = inspector.GetShape(geometry_id), inspector.GetPoseInFrame(geometry_id)
        axis = X_BG.rotation().matrix()[:, 2]
        if isinstance(shape, Capsule) and abs(axis[2]) > 0.99:  # along the tcp's z: a finger
            fingers.append(((tcp.inverse() @ X_BG).translation(), shape.radius()))
    assert len(fingers) == 2
    for p_TF, radius in fingers:
        assert abs(p_TF[1]) == pytest.approx(GRIPPER_FINGER_OFFSET_M, abs=1e-9) and abs(p_TF[0]) < 1e-9
        assert radius == pytest.approx(GRIPPER_FINGER_RADIUS_M)
    for model, instance in instances.items():
        closing = plant.GetFrameByName("grasp", instance).GetFixedPoseInBodyFrame().rotation().matrix()[:, 1]
        expected = np.array([1.0, 0.0, 0.0]) if GRASP_CLOSING_AXIS.get(model, "y") == "x" else np.array([0, 1.0, 0])
        assert abs(float(closing @ expected)) == pytest.approx(1.0, abs=1e-9), model
