"""The swept dense check (planning/sweep.py): it decides what checking every configuration decides, its kinematics
are the plant's, its bounds contain every shape's move, and away from obstacles it measures few configurations."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydrake.geometry import HalfSpace
from pydrake.math import RigidTransform
from pydrake.multibody.tree import BodyIndex

from kitchen_planner.planning import sweep
from kitchen_planner.planning.clearance import apply_pair_bounds
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.scene import build_scene
from kitchen_planner.planning.trajectory import collision_free, densify


@pytest.fixture(scope="module")
def scenes():
    layout = load_layout()
    held = next(o.name for o in layout.objects if o.role == "tool")
    return (build_scene(layout, collision_padding=0.001),
            build_scene(layout, held=(held, RigidTransform([0.0, 0.0, 0.04])), collision_padding=0.001))


def _paths(scene, count, seed, spread=0.8):
    """Short random polylines from collision-free starts: some free, some colliding."""
    rng = np.random.default_rng(seed)
    paths = []
    while len(paths) < count:
        q0 = rng.uniform(scene.q_lower, scene.q_upper)
        if scene.is_collision_free(q0):
            q1 = np.clip(q0 + rng.uniform(-spread, spread, 6), scene.q_lower, scene.q_upper)
            q2 = np.clip(q1 + rng.uniform(-spread, spread, 6), scene.q_lower, scene.q_upper)
            paths.append(np.array([q0, q1, q2]))
    return paths


def test_kinematics_reproduce_the_plants_body_poses(scenes):
    rng = np.random.default_rng(11)
    for scene in scenes:
        plant = scene.plant
        bodies = list(range(plant.num_bodies()))
        kinematics = sweep.ChainKinematics(plant, plant.CreateDefaultContext(), bodies)
        q = rng.uniform(scene.q_lower, scene.q_upper, (5, 6))
        poses = kinematics.poses(q, bodies)
        context = plant.CreateDefaultContext()
        for k in range(len(q)):
            plant.SetPositions(context, q[k])
            for body in bodies:
                X = plant.get_body(BodyIndex(body)).EvalPoseInWorld(context)
                assert np.allclose(poses[body][0][k], X.rotation().matrix(), atol=1e-12)
                assert np.allclose(poses[body][1][k], X.translation(), atol=1e-12)


@pytest.mark.parametrize("primitive", ["move", "scoop"])
def test_the_swept_check_decides_as_checking_every_configuration(scenes, primitive):
    """Free and colliding paths, the arm alone and holding a tool, the margin and a task contact's bounds, and a
    pair filtered by the checker: the same verdict as the checker on every densified configuration."""
    verdicts = []
    for index, scene in enumerate(scenes):
        apply_pair_bounds(scene, primitive)
        checker = scene.collision_checker()
        swept = sweep.swept_checker(checker)
        assert swept is not None
        for filtered in (False, True):
            if filtered:  # the checker's own filters count, as filter_food_contact sets them
                plant = scene.plant
                hand = plant.GetBodyByName("body", scene.gripper)
                table = plant.GetBodyByName("body", plant.GetModelInstanceByName("table")) \
                    if plant.HasBodyNamed("body", plant.GetModelInstanceByName("table")) else None
                if table is None:
                    continue
                checker.SetCollisionFilteredBetween(hand, table, True)
            for positions in _paths(scene, 12, 3 + index):
                dense = densify(positions, math.radians(0.25))
                expected = sweep.plain_all_free(checker, dense)
                assert swept.all_free(dense) == expected
                assert collision_free(checker, positions, math.radians(0.25)) == expected
                verdicts.append(expected)
            if filtered:
                checker.SetCollisionFilteredBetween(hand, table, False)
    assert any(verdicts) and not all(verdicts)  # both outcomes were compared


def test_each_bound_contains_every_shape_point_move(scenes):
    """A body's bound from configuration i to j is at least how far each of its shapes' corners, ends and
    centres moved, plus the radius those points carry times the rotation's chord."""
    rng = np.random.default_rng(4)
    for scene in scenes:
        swept = sweep.swept_checker(scene.collision_checker())
        dense = densify(np.array([rng.uniform(scene.q_lower, scene.q_upper) for _ in range(3)]), math.radians(2.0))
        own = {}
        world, rotations, *_ = swept._frames(dense, own)
        sources = rng.integers(0, len(dense), 40)
        js = rng.integers(0, len(dense), 40)
        bounds = swept._point_moves(world, rotations, swept._radii, sources, js)
        plant = scene.plant
        context = plant.CreateDefaultContext()
        for k, (i, j) in enumerate(zip(sources, js)):
            for column, body in enumerate(swept._moving):
                X = []
                for q in (dense[i], dense[j]):
                    plant.SetPositions(context, q)
                    X.append(plant.get_body(BodyIndex(body)).EvalPoseInWorld(context))
                for point in swept._points[column]:
                    moved = np.linalg.norm(X[1] @ point - X[0] @ point)
                    assert moved <= bounds[k, column] + 1e-12


def test_far_from_obstacles_most_configurations_are_proven_not_measured(scenes, monkeypatch):
    scene = scenes[0]
    apply_pair_bounds(scene, "move")
    swept = sweep.swept_checker(scene.collision_checker())
    measured = []
    original = sweep.SweptChecker._measure
    monkeypatch.setattr(sweep.SweptChecker, "_measure",
                        lambda self, q, *rest: measured.append(q) or original(self, q, *rest))
    q0 = np.array(scene.q_home)
    q1 = q0 + np.array([0.6, 0.0, 0.0, 0.0, 0.0, 0.0])  # the arm at home turning about its base
    dense = densify(np.array([q0, q1]), math.radians(0.25))
    assert sweep.plain_all_free(scene.collision_checker(), dense)
    assert swept.all_free(dense)
    assert len(measured) < len(dense) / 4


def test_a_moving_shape_without_a_bound_leaves_the_plain_checks():
    with pytest.raises(sweep.Unsupported):
        sweep._shape_points(HalfSpace())
