"""Food as a body: the batter poured on the hot plate becomes a pancake disc the turner goes under and turns over."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw

from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.food import (FoodTracker, landing_pose, lower_face_centre, onto_blade, rest_pose,
                                           turned_angle_rad)
from kitchen_planner.planning.motion_library import food_model_for
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.objects import ObjectDatabase, resolve_recipe
from kitchen_planner.planning.scene import FoodBody, build_scene
from planning_cases import pancake_analysis

PANCAKE_URL = "package://kitchen_planner/pancake.sdf"
THICKNESS = 0.01


def test_a_batter_poured_on_a_flat_cooking_surface_becomes_a_pancake():
    batter = ("ホットケーキミックス", "卵", "牛乳")
    assert food_model_for("pour", "hot_plate", batter) == "pancake"
    assert food_model_for("pour", "frying_pan", ("小麦粉", "水")) == "pancake"
    assert food_model_for("pour", "frying_pan", ("生地",)) == "pancake"
    assert food_model_for("add", "hot_plate", batter) is None  # adding is not spreading a batter
    assert food_model_for("pour", "mixing_bowl", batter) is None  # in a bowl it stays contents
    assert food_model_for("pour", None, batter) is None


def test_a_poured_food_that_is_no_batter_stays_contents():
    """A sauce (しょうゆ, 酒, 砂糖) or beaten egg poured into a frying pan is no disc a turner goes under."""
    assert food_model_for("pour", "frying_pan", ("しょうゆ", "酒", "砂糖", "片栗粉")) is None  # a starch thickens
    assert food_model_for("pour", "frying_pan", ("しょうゆ", "酒", "砂糖")) is None
    assert food_model_for("pour", "frying_pan", ("卵",)) is None


def test_a_disc_lies_level_facing_away_from_the_robot_and_turned_over_points_down():
    X_WS = RigidTransform([0.30, 0.10, 0.035])
    up = rest_pose(X_WS)
    assert up.rotation().matrix()[2, 2] == pytest.approx(1.0)
    x = up.rotation().matrix()[:, 0]
    assert math.atan2(x[1], x[0]) == pytest.approx(math.atan2(0.10, 0.30))  # its edge frame on the robot's side
    down = rest_pose(X_WS, upside_down=True, thickness_m=THICKNESS)
    assert down.rotation().matrix()[2, 2] == pytest.approx(-1.0)
    # either way its lower face lies on the surface
    assert lower_face_centre(up, THICKNESS)[2] == pytest.approx(lower_face_centre(down, THICKNESS)[2])
    assert lower_face_centre(down, THICKNESS)[2] == pytest.approx(0.035, abs=0.0015)


@pytest.mark.parametrize("turned_deg, lands_over", [(110.0, True), (170.0, True), (60.0, False)])
def test_a_disc_let_go_lands_on_its_lower_face(turned_deg, lands_over):
    X_WS = RigidTransform([0.30, 0.0, 0.035])
    start = rest_pose(X_WS)
    carried = RigidTransform(RollPitchYaw(math.radians(turned_deg), 0.0, 0.0), [0.31, 0.0, 0.20])
    landed = landing_pose(carried, X_WS, THICKNESS)
    assert math.degrees(turned_angle_rad(start, landed)) == pytest.approx(180.0 if lands_over else 0.0, abs=1e-6)
    assert lower_face_centre(landed, THICKNESS) == pytest.approx([0.30, 0.0, 0.036], abs=1e-6)


def test_a_blade_slid_under_a_disc_carries_it_on_its_top_face():
    start = rest_pose(RigidTransform([0.30, 0.0, 0.035]))
    tip = RigidTransform(RollPitchYaw(0.0, math.radians(4.0), 0.0), [0.30, 0.0, 0.043])
    on_blade = onto_blade(start, THICKNESS, tip, 0.002)
    low = lower_face_centre(on_blade, THICKNESS)
    z_blade = tip.rotation().matrix()[:, 2]
    assert float((low - tip.translation()) @ z_blade) == pytest.approx(0.002)  # on the blade's top face
    assert on_blade.rotation().matrix()[:, 2] == pytest.approx(z_blade)  # lying in the blade's plane
    assert low[:2] == pytest.approx([0.30, 0.0], abs=1e-3)  # where it lay


def test_the_tracker_records_appear_load_and_land():
    tracker = FoodTracker()
    X_WS = RigidTransform([0.30, 0.0, 0.035])
    tracker.appear("pancake_2_1", "pancake", "hot_plate", X_WS, 10.0, thickness_m=THICKNESS)
    assert tracker.on("hot_plate") == "pancake_2_1" and tracker.on("plate") is None
    X_WH = RigidTransform([0.2, 0.0, 0.05])
    tracker.load("pancake_2_1", "turner", X_WH, tracker.pose("pancake_2_1"), 12.0)
    assert tracker.on("hot_plate") is None and tracker.carried_by("turner") == ("pancake_2_1",)
    (body,) = tracker.scene_bodies("turner")
    assert body.carried_by == "turner"
    assert tracker.scene_bodies(None) == ()  # the other scenes do not hold it
    turned = RigidTransform(RollPitchYaw(math.radians(120.0), 0.0, 0.0), [0.2, 0.0, 0.15])
    tracker.land("pancake_2_1", "hot_plate", X_WS, turned, 14.0)
    (track,) = tracker.tracks()
    assert [s for _, s in track.surfaces] == ["hot_plate", "", "hot_plate"]
    assert track.poses[-1][2, 2] == pytest.approx(-1.0)
    assert np.all(np.diff(track.times) >= 0.0)


class _Frames(library.FrameQuery):
    """Frames as the default models have them, with a pancake body on the hot plate once it is poured."""

    def __init__(self, food_on_hot_plate: bool):
        self.food = food_on_hot_plate

    def has_frame(self, obj, frame):
        return frame != "tip" or obj in ("whisk", "ladle", "turner")

    def horizontal_distance(self, obj, a, b):
        return 0.085 if obj == "mixing_bowl" else None

    def model_name(self, obj):
        return obj  # the default layout names objects after their models

    def food_on(self, surface):
        return "pancake_2_1" if self.food and surface == "hot_plate" else None


def _tasks(food_on_hot_plate: bool):
    database = ObjectDatabase.from_layout(load_layout(), pancake_analysis())
    resolved, _ = resolve_recipe(database, pancake_analysis())
    tasks, _ = library.recipe_motions(resolved, _Frames(food_on_hot_plate))
    return {t.operation: t for t in tasks}


def _events(task):
    return [(p.food_event.action, p.food_event.food, p.food_event.surface) for p in task.primitives
            if p.food_event is not None]


def test_the_pour_onto_the_hot_plate_makes_a_pancake_body():
    pour = _tasks(False)["pour"]
    assert _events(pour) == [("appear", "pancake_2_1", "hot_plate")]
    assert pour.primitives[-1].food_event.model == "pancake"
    assert _events(_tasks(False)["add"]) == []  # the mixing bowl's contents stay contents


def test_the_flip_slides_under_the_body_carries_it_through_the_turn_and_lets_it_land():
    flip = _tasks(True)["flip"]
    names = [p.food_event.action if p.name == "food" else p.name for p in flip.primitives]
    load, land = names.index("load"), names.index("land")
    assert load < land
    slide = flip.primitives[load - 1]
    assert slide.name == "flip" and slide.under_food == "pancake_2_1" and slide.held == "turner"
    # from the disc's edge to under its centre, the blade's mid-plane TURNER_SLIDE_M above the surface
    assert [(k.reference, k.frame) for k in slide.key_poses] == [("pancake_2_1", "edge"), ("pancake_2_1", "centre")]
    blade_bottom = library.TURNER_SLIDE_M - library.TURNER_BLADE_THICKNESS_M / 2
    for key in slide.key_poses:
        assert key.offset_m[2] == library.TURNER_SLIDE_M and key.orientation == "flat"
        # asked for: its underside 10 mm above the surface, its edge (0.04 m from its centre) tilted down still clear
        leading_edge = blade_bottom - 0.04 * math.sin(key.angle_rad)
        assert 0.0025 <= leading_edge and blade_bottom <= 0.010
    turn = [k for p in flip.primitives[load:land] for k in p.key_poses if k.orientation == "flipped"]
    assert len(turn) == 1 and turn[0].angle_rad < math.radians(90.0)  # the blade turns past vertical
    assert all(p.under_food is None for p in flip.primitives[load:])


def test_the_turner_transfer_carries_the_same_body_to_the_plate():
    transfer = _tasks(True)["transfer"]
    assert _events(transfer) == [("load", "pancake_2_1", None), ("land", "pancake_2_1", "plate")]


def test_without_a_body_the_flip_turns_the_blade_over_the_contents():
    flip = _tasks(False)["flip"]
    assert _events(flip) == [] and all(p.under_food is None for p in flip.primitives)
    assert any(k.orientation == "flipped" for p in flip.primitives for k in p.key_poses)


def test_the_scene_holds_a_resting_body_and_one_carried_on_the_held_tool():
    layout = load_layout()
    X_WS = build_scene(layout).frame_pose("hot_plate", "centre")
    resting = FoodBody("pancake_a", PANCAKE_URL, X_WF=rest_pose(X_WS))
    scene = build_scene(layout, foods=(resting,))
    assert scene.frame_pose("pancake_a", "centre").translation()[2] == pytest.approx(X_WS.translation()[2] + 0.001)
    assert scene.carried_foods == ()
    X_TO = RigidTransform(RollPitchYaw(math.pi, 0.0, 0.0), [0.0, 0.0, -0.022]).inverse()
    carried = FoodBody("pancake_b", PANCAKE_URL, carried_by="turner", X_HF=RigidTransform([0.07, 0.0, 0.008]))
    held = build_scene(layout, held=("turner", X_TO), foods=(resting, carried))
    assert held.carried_foods == ("pancake_b",)
    instances = {held.plant.GetModelInstanceName(i) for i in held.robot_instances}
    assert {"turner", "pancake_b"} <= instances and "pancake_a" not in instances
    assert held.frame_pose("pancake_b", "centre", held.q_home).translation() == pytest.approx(
        (held.frame_pose("turner", "body", held.q_home) @ RigidTransform([0.07, 0.0, 0.008])).translation())
    turner_body = held.plant.GetBodyByName("body", held.plant.GetModelInstanceByName("turner"))
    food_a = held.plant.GetBodyByName("body", held.plant.GetModelInstanceByName("pancake_a"))
    held.filter_food_contact("pancake_a", True)
    assert held.checker.IsCollisionFilteredBetween(turner_body, food_a)
    held.filter_food_contact("pancake_a", False)
    assert not held.checker.IsCollisionFilteredBetween(turner_body, food_a)


def test_the_recording_draws_the_disc_hidden_until_poured_then_where_it_was_planned(tmp_path):
    from pydrake.geometry import Meshcat

    from kitchen_planner.planning import viewer
    from kitchen_planner.types import FoodTrack, Plan, PlanSegment

    layout = load_layout()
    scene = build_scene(layout)
    X_WS = scene.frame_pose("hot_plate", "centre")
    lying = rest_pose(X_WS)
    over = rest_pose(X_WS, upside_down=True, thickness_m=THICKNESS)
    poses = np.array([lying.GetAsMatrix4(), lying.GetAsMatrix4(), over.GetAsMatrix4()])
    food = FoodTrack("pancake_2_1", PANCAKE_URL, np.array([2.0, 3.0, 4.0]), poses,
                     ((2.0, "hot_plate"), (3.0, ""), (4.0, "hot_plate")))
    q = scene.q_home
    segment = PlanSegment(step=1, task=0, operation="flip", primitive="move", times=np.linspace(0.0, 5.0, 6),
                          positions=np.array([q] * 6))
    plan = Plan(recipe="test", layout=layout.path, joint_names=scene.joint_names, segments=(segment,), foods=(food,))
    animator = viewer._Animator(layout, Meshcat(port=0), 10.0, None, (), foods=plan.foods)
    timeline = viewer._timeline(plan)
    intervals = animator.prepare(timeline)
    body = animator.bodies["pancake_2_1"]

    def pose_at(t):
        animator.set_frame(t, timeline.q(t), intervals)
        return body.EvalPoseInWorld(animator.plant_context)

    assert pose_at(1.0).translation()[2] == pytest.approx(viewer.FOOD_HIDDEN_Z)  # not poured yet: in the table
    assert pose_at(2.5).translation() == pytest.approx(lying.translation())
    assert pose_at(5.0).rotation().matrix()[2, 2] == pytest.approx(-1.0)  # turned over
    animator.publish()
    assert animator.meshcat.HasPath(f"/drake/{viewer.MESHCAT_PREFIX}/pancake_2_1")  # drawn
    path = tmp_path / "plan.html"
    viewer.record_html(layout, plan, path)
    assert path.stat().st_size > 100_000


def test_a_flip_with_no_food_on_the_surface_is_refused_and_makes_no_body():
    from planning_cases import analysis

    recipe = analysis("empty plate", ["ホットケーキミックス"], [
        [["heat", "E:ホットプレート", "C:heated"]], [["flip", "T:フライ返し"]]])
    database = ObjectDatabase.from_layout(load_layout(), recipe)
    resolved, _ = resolve_recipe(database, recipe)
    flip = resolved[-1]
    assert flip.operation == "flip" and not flip.executable and "no food" in flip.reason
    tasks, skipped = library.recipe_motions(resolved, _Frames(False))
    assert [s.operation for s in skipped] == ["flip"]
    assert all(p.food_event is None for t in tasks for p in t.primitives)


def test_a_carried_body_keeps_the_held_objects_bounds_and_a_resting_one_the_margin():
    from kitchen_planner.planning.clearance import DEFAULT_CLEARANCE, PLANNER_MARGIN_M, pair_bounds

    layout = load_layout()
    X_WS = build_scene(layout).frame_pose("hot_plate", "centre")
    resting = FoodBody("pancake_a", PANCAKE_URL, X_WF=rest_pose(X_WS))
    carried = FoodBody("pancake_b", PANCAKE_URL, carried_by="turner", X_HF=RigidTransform([0.07, 0.0, 0.008]))
    X_TO = RigidTransform(RollPitchYaw(math.pi, 0.0, 0.0), [0.0, 0.0, -0.022]).inverse()
    scene = build_scene(layout, held=("turner", X_TO), foods=(resting, carried))
    plant = scene.plant

    def index(name):
        return int(plant.GetBodyByName("body", plant.GetModelInstanceByName(name)).index())

    moving = pair_bounds(scene, "move", clearance=DEFAULT_CLEARANCE)
    flipping = pair_bounds(scene, "flip", clearance=DEFAULT_CLEARANCE)
    assert moving[index("pancake_b"), index("hot_plate")] == pytest.approx(PLANNER_MARGIN_M)
    # while flipping, the carried disc near the hot plate is the turner's task contact (bound 0 plus the allowance)
    assert flipping[index("pancake_b"), index("hot_plate")] == pytest.approx(DEFAULT_CLEARANCE.allowance_m)
    assert moving[index("pancake_b"), index("turner")] == 0.0  # it lies on the blade
    assert flipping[index("turner"), index("pancake_a")] == pytest.approx(PLANNER_MARGIN_M)  # resting: the margin


def test_where_the_blade_cannot_slide_under_the_body_the_task_has_the_contents_motion():
    from kitchen_planner.planning.planner import PlannerOptions, RecipePlanner, _contents_only

    layout = load_layout()
    database = ObjectDatabase.from_layout(layout, pancake_analysis())
    resolved, _ = resolve_recipe(database, pancake_analysis())
    by_operation = {r.operation: r for r in resolved}
    planner = RecipePlanner(layout, PlannerOptions(validate=False))
    flip = by_operation["flip"]
    fallback = _contents_only(flip, library.task_motion(flip, _Frames(True)), planner)
    assert fallback is not None and _events(fallback) == []
    assert any(k.orientation == "flipped" for p in fallback.primitives for k in p.key_poses)
    pour = by_operation["pour"]  # a motion that takes no body on a blade has none
    assert _contents_only(pour, library.task_motion(pour, _Frames(False)), planner) is None
