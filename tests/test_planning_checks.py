"""The planner's dense path checks: what the cheaper forms (vectorised densify, two-pass batched collision check,
the padded check standing for a clearance bound at or below 0) decide is what the direct forms decide."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kitchen_planner.planning.clearance import apply_pair_bounds
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.planner import PlannerOptions, RecipePlanner
from kitchen_planner.planning.trajectory import (clearance_bound, clearance_influence_m, collision_free, densify,
                                                 first_collision, straight_segment)


def _loop_densify(positions, step):
    rows = [positions[0]]
    for a, b in zip(positions[:-1], positions[1:]):
        steps = max(1, int(math.ceil(np.max(np.abs(b - a)) / step)))
        rows.extend(a + (b - a) * (k / steps) for k in range(1, steps + 1))
    return np.array(rows)


def test_densify_keeps_every_row_and_steps_no_farther_than_asked():
    rng = np.random.default_rng(3)
    for n in (1, 2, 3, 40):
        positions = np.cumsum(rng.normal(0.0, 0.03, (n, 6)), axis=0)
        if n > 2:
            positions[2] = positions[1]  # a repeated row stays one row per segment
        dense = densify(positions, 0.01)
        assert np.array_equal(dense, _loop_densify(positions, 0.01))
        assert np.array_equal(dense[0], positions[0]) and np.array_equal(dense[-1], positions[-1])
        if n > 1:
            assert np.max(np.abs(np.diff(dense, axis=0))) <= 0.01 + 1e-12
            for row in positions:  # every given configuration is one of the checked ones
                assert np.min(np.max(np.abs(dense - row), axis=1)) == 0.0


@pytest.fixture(scope="module")
def planner():
    return RecipePlanner(load_layout(), PlannerOptions(seed=0, validate=False))


def _random_segments(scene, count, seed):
    rng = np.random.default_rng(seed)
    found = []
    while len(found) < count:
        q0 = rng.uniform(scene.q_lower, scene.q_upper)
        if scene.is_collision_free(q0):
            q1 = np.clip(q0 + rng.uniform(-0.6, 0.6, 6), scene.q_lower, scene.q_upper)
            found.append((q0, q1))
    return found


def test_the_sparse_to_dense_passes_check_every_configuration_once():
    """collision_free's plain passes (every 16th, every 4th of the rest, the others) partition the densified path."""
    class Recording:
        def __init__(self):
            self.rows = []

        def CheckConfigsCollisionFree(self, configs, parallelize=None):
            self.rows.extend(np.asarray(q) for q in configs)
            return [True] * len(configs)

    rng = np.random.default_rng(5)
    for n_dense in (1, 2, 5, 16, 17, 64, 203):
        positions = np.array([np.zeros(6), np.full(6, 0.0099 * (n_dense - 1))]) if n_dense > 1 else np.zeros((1, 6))
        positions[:, 0] += rng.normal()
        checker = Recording()
        assert collision_free(checker, positions, 0.01, swept=False)
        dense = densify(positions, 0.01)
        assert len(checker.rows) == len(dense)
        assert sorted(map(tuple, checker.rows)) == sorted(map(tuple, dense))


def test_two_pass_collision_check_decides_as_the_single_batch(planner):
    scene = planner.base
    apply_pair_bounds(scene, "move", planner.options.trajectory.clearance)
    checker = scene.collision_checker()
    verdicts = []
    for q0, q1 in _random_segments(scene, 20, 1):
        positions = np.array([q0, 0.5 * (q0 + q1), q1])
        two_pass = collision_free(checker, positions, math.radians(0.25))
        verdicts.append(two_pass)
        assert two_pass == (first_collision(checker, positions, math.radians(0.25)) is None)
    assert any(verdicts) and not all(verdicts)  # both outcomes were compared


def test_straight_move_check_keeps_the_clearance_bound_it_no_longer_measures(planner):
    """With the default bound (every pair at its own padded bound) the planner's acceptance test of a straight move
    measures no distances; every configuration 1 deg apart it accepts still clears the bound when measured."""
    scene = planner.base
    options = planner.options.trajectory
    apply_pair_bounds(scene, "move", options.clearance)
    influence = clearance_influence_m(options.clearance)
    accepted = refused = 0
    for q0, q1 in _random_segments(scene, 15, 2):
        _, positions = straight_segment(q0, q1, scene.v_max, scene.a_max, options)
        ok = planner._passes_path_checks(scene, positions, None, None, [positions[0], positions[-1]])
        dense = densify(positions, math.radians(1.0))
        bound = clearance_bound(options, min(scene.min_distance(q, influence) for q in (positions[0], positions[-1])))
        measured = all(scene.min_distance(q, influence) >= bound for q in dense)
        if ok:
            accepted += 1
            assert measured
        else:
            refused += 1
            assert not collision_free(scene.collision_checker(), positions, options.check_step_rad)
    assert accepted and refused


def test_rrt_connect_that_cannot_succeed_stops_at_its_deadline_with_a_coded_failure(planner):
    """An impossible search (a wall of invalid states between the ends) ends at the move's deadline, E607, however
    many iterations its count budget would still allow."""
    from kitchen_planner.errors import PlanningError
    from kitchen_planner.planning.ik import budget_clock
    from kitchen_planner.planning.trajectory import rrt_connect_path

    scene = planner.base
    q0 = np.asarray(scene.q_home, float)
    q1 = q0.copy()
    q1[0] += 0.6
    wall = q0[0] + 0.3
    started = budget_clock()  # the planning thread's CPU time: what the deadline counts, under any load
    with pytest.raises(PlanningError) as failure:
        rrt_connect_path(scene.collision_checker(), q0, q1, scene.q_lower, scene.q_upper, seed=3,
                         max_iterations=10**9, extra_valid=lambda q: abs(q[0] - wall) > 0.05,
                         deadline=started + 1.0)
    assert failure.value.code == "E607" and "time budget" in failure.value.message
    assert budget_clock() - started < 30.0


def test_a_move_out_of_its_time_budget_fails_with_its_reason_and_its_task_is_skipped_when_allowed():
    import dataclasses

    from kitchen_planner.errors import PlanningError
    from kitchen_planner.planning.planner import plan_recipe_with_stats
    from planning_cases import analysis

    recipe = analysis("r", ["水"], [[["add", "A:水", "U:ボウル"]]])
    options = PlannerOptions(seed=0, move_budget_s=0.0)
    with pytest.raises(PlanningError) as failure:
        plan_recipe_with_stats(recipe, load_layout(), options)
    assert failure.value.code == "E607" and "step 1 task 1 (add)" in failure.value.message
    plan, stats = plan_recipe_with_stats(recipe, load_layout(), dataclasses.replace(options, skip_unplannable=True))
    assert [s.status for s in stats.statuses] == ["skipped"]
    assert "E607" in plan.skipped[0].reason and "time budget" in plan.skipped[0].reason
    task_only = PlannerOptions(seed=0, move_budget_s=None, task_budget_s=0.0)  # the task's budget bounds its moves
    with pytest.raises(PlanningError) as failure:
        plan_recipe_with_stats(recipe, load_layout(), task_only)
    assert failure.value.code == "E607"


def test_a_solve_stops_at_the_moves_deadline():
    """stop_at ends a long SNOPT solve (a 200-variable Rosenbrock chain, about 10 s here) at its deadline."""
    from pydrake.solvers import MathematicalProgram, Solve

    from kitchen_planner.planning.ik import budget_clock, past, stop_at

    prog = MathematicalProgram()
    x = prog.NewContinuousVariables(200)
    prog.AddCost(sum(100.0 * (x[i + 1] - x[i] ** 2) ** 2 + (1.0 - x[i]) ** 2 for i in range(199)))
    prog.SetInitialGuess(x, np.full(200, -1.2))
    started = budget_clock()  # the planning thread's CPU time: what the deadline counts, under any load
    deadline = started + 0.3
    stop_at(prog, deadline)
    with pytest.raises(RuntimeError):
        Solve(prog)
    assert past(deadline) and budget_clock() - started < 5.0


def test_a_held_object_keeps_only_a_small_allowance_from_what_it_is_lifted_off(planner):
    """During a lift (a straight move up off the support) the planner adds LIFT_ALLOWANCE_M to the contact bound,
    elsewhere the full allowance; outside task contacts the margin."""
    from kitchen_planner.planning.clearance import (DEFAULT_CLEARANCE, LIFT_ALLOWANCE_M, PLANNER_ALLOWANCE_M,
                                                    PLANNER_MARGIN_M, pair_bounds)

    scene = planner.scene_for("ingredient_bowl_1")
    plant = scene.plant
    bowl = plant.GetBodyByName("body", plant.GetModelInstanceByName("ingredient_bowl_1")).index()
    table = plant.GetBodyByName("body", plant.GetModelInstanceByName("table")).index() \
        if plant.HasBodyNamed("body", plant.GetModelInstanceByName("table")) else None
    assert table is not None
    assert pair_bounds(scene, "lift", clearance=DEFAULT_CLEARANCE)[bowl, table] == pytest.approx(LIFT_ALLOWANCE_M)
    assert pair_bounds(scene, "place", clearance=DEFAULT_CLEARANCE)[bowl, table] == pytest.approx(LIFT_ALLOWANCE_M)
    assert pair_bounds(scene, "move", clearance=DEFAULT_CLEARANCE)[bowl, table] == pytest.approx(PLANNER_MARGIN_M)
    assert LIFT_ALLOWANCE_M < PLANNER_ALLOWANCE_M


def test_a_food_body_rides_in_a_container_lifted_with_it_and_rests_in_it_where_it_is_set_down():
    from pydrake.math import RigidTransform, RotationMatrix

    from kitchen_planner.planning.food import FoodTracker

    food = FoodTracker()
    X_WS = RigidTransform([0.3, 0.1, 0.05])  # the pan's centre frame
    X_WF = food.appear("pancake_1_1", "pancake", "frying_pan", X_WS, t=1.0)
    assert food.resting_on("frying_pan") == ("pancake_1_1",) and food.resting_on("plate") == ()
    X_WH = RigidTransform([0.3, 0.1, 0.045])  # the pan's body as it rests, grasped
    food.load("pancake_1_1", "frying_pan", X_WH, X_WF, t=2.0)
    assert food.carried_by("frying_pan") == ("pancake_1_1",) and food.resting_on("frying_pan") == ()
    moved = RigidTransform(RotationMatrix.MakeZRotation(0.5), [0.1, -0.2, 0.045])  # set down elsewhere, turned
    X_rest = food.put_down("pancake_1_1", moved, t=3.0)
    assert food.resting_on("frying_pan") == ("pancake_1_1",) and food.carried_by("frying_pan") == ()
    expected = moved @ X_WH.inverse() @ X_WF  # where it rode in the pan
    assert np.allclose(X_rest.GetAsMatrix4(), expected.GetAsMatrix4())
    assert np.allclose(food.pose("pancake_1_1").GetAsMatrix4(), expected.GetAsMatrix4())


def test_a_sampled_transit_is_the_rrt_polyline_checked_densely_and_joined_by_straight_moves(planner):
    """Where the straight joint line collides, the path is RRT-Connect's simplified polyline from q0 to q1, free at
    the dense check step, and the planner times it as straight moves at rest at each vertex within the limits."""
    from kitchen_planner.planning.planner import _join_straight
    from kitchen_planner.planning.trajectory import TrajectoryOptions, optimise_path
    from kitchen_planner.verification.timing import check_timed_samples

    scene = planner.base
    options = TrajectoryOptions()
    apply_pair_bounds(scene, "move", options.clearance)
    checker = scene.collision_checker()
    rng = np.random.default_rng(11)
    while True:
        q0, q1 = (np.clip(scene.q_home + rng.uniform(-1.2, 1.2, 6), scene.q_lower, scene.q_upper) for _ in range(2))
        if scene.is_collision_free(q0) and scene.is_collision_free(q1) and \
                not collision_free(checker, np.array([q0, q1]), options.check_step_rad):
            break
    result = optimise_path(scene, q0, q1, np.random.default_rng(0), options)
    assert result.method == "rrt-path" and result.path is None
    assert np.array_equal(result.waypoints[0], q0) and np.array_equal(result.waypoints[-1], q1)
    assert collision_free(checker, result.waypoints, options.check_step_rad)
    times, positions = _join_straight(result.waypoints, scene, options)
    check_timed_samples(times, positions, scene.v_max, scene.a_max)
    assert collision_free(checker, positions, options.check_step_rad)
    for vertex in result.waypoints:  # it passes through every vertex
        assert np.min(np.max(np.abs(positions - vertex), axis=1)) < 1e-12


def test_a_polyline_that_fails_the_dense_check_is_explored_again_at_the_check_step(monkeypatch):
    """RRT-Connect explores at ``rrt_step_rad``; when its polyline fails the dense check at ``check_step_rad``, it
    explores again with its edges checked at that step, and that polyline is the path."""
    from types import SimpleNamespace

    from kitchen_planner.planning import trajectory
    from kitchen_planner.planning.trajectory import TrajectoryOptions, optimise_path

    steps, checks = [], []
    q0, q1 = np.zeros(6), np.full(6, 0.5)

    def fake_rrt(checker, a, b, lower, upper, *, max_step_rad, **_):
        steps.append(max_step_rad)
        return np.array([a, (a + b) / 2 + 0.1 * len(steps), b])

    def fake_free(checker, positions, max_step_rad=math.radians(1.0)):
        checks.append(max_step_rad)
        return len(checks) > 1  # the first polyline collides at the dense step

    monkeypatch.setattr(trajectory, "rrt_connect_path", fake_rrt)
    monkeypatch.setattr(trajectory, "collision_free", fake_free)
    options = TrajectoryOptions()
    scene = SimpleNamespace(q_lower=np.full(6, -3.0), q_upper=np.full(6, 3.0))
    result = optimise_path(scene, q0, q1, np.random.default_rng(0), options, checker=object())
    assert steps == [options.rrt_step_rad, options.check_step_rad]
    assert checks == [options.check_step_rad, options.check_step_rad]
    assert result.method == "rrt-path" and result.waypoints[1][0] == pytest.approx(0.25 + 0.2)


def test_a_layout_that_passed_validation_is_not_checked_again_and_a_refused_one_is(monkeypatch):
    """validate_layout remembers the layouts it passed (the composer's and the planner's checks of one kitchen):
    an equal layout is passed without its checks; a layout that fails is refused every time."""
    from kitchen_planner.errors import SceneError
    from kitchen_planner.planning import scene as scene_module

    checked = []
    monkeypatch.setattr(scene_module, "_VALID_LAYOUTS", set())
    monkeypatch.setattr(scene_module, "_check_layout", lambda layout: checked.append(layout))
    layout = load_layout()
    scene_module.validate_layout(layout)
    scene_module.validate_layout(load_layout())  # equal, not the same object
    assert checked == [layout]
    moved = layout.with_poses({"mixing_bowl": (*layout.object("mixing_bowl").pose[:2], 0.3, 0.0)})
    scene_module.validate_layout(moved)  # another kitchen: checked
    assert checked == [layout, moved]

    def refuse(layout):
        checked.append(layout)
        raise SceneError("refused", code="E510")

    monkeypatch.setattr(scene_module, "_check_layout", refuse)
    other = layout.with_poses({"mixing_bowl": (*layout.object("mixing_bowl").pose[:2], 0.4, 0.0)})
    for _ in range(2):
        with pytest.raises(SceneError):
            scene_module.validate_layout(other)
    assert checked[-2:] == [other, other]


def test_the_scene_with_nothing_held_is_taken_again_for_a_kitchen_state_met_before():
    """RecipePlanner._rebuild_scenes: the same objects and food bodies where they were take the scene built for them;
    an object set down elsewhere gets a scene of its own, with the object where it now is."""
    planner = RecipePlanner(load_layout(), PlannerOptions())
    planner._rebuild_scenes()
    first = planner.base
    planner._rebuild_scenes()
    assert planner.base is first
    layout = planner.current_layout
    x, y, z, yaw = layout.object("mixing_bowl").pose
    planner._use_layout(layout.with_poses({"mixing_bowl": (x + 0.01, y, z, yaw)}))
    moved = planner.base
    assert moved is not first
    assert moved.frame_pose("mixing_bowl", "body").translation()[0] == pytest.approx(
        first.frame_pose("mixing_bowl", "body").translation()[0] + 0.01)
    planner._use_layout(layout)
    assert planner.base is first
