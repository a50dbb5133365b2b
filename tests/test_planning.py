"""Planning the pancake recipe with Drake: complete, within limits, deterministic, in several layouts.

Seeded and tolerance-based: success, limits and clearance are asserted, never joint values.
The default-layout plan is made once per session (planning_cases.planned) and shared with test_verify.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

import pytest

from kitchen_planner.errors import PlanningError, SceneError
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.objects import ObjectDatabase
from kitchen_planner.planning.planner import PlannerOptions, plan_recipe, plan_recipe_with_stats
from kitchen_planner.planning.scene import build_scene
from planning_cases import pancake_analysis, planned

pytestmark = pytest.mark.slow


def _grabs(plan):
    return [s.held_code for s in plan.segments if s.primitive == "grab"]


def _check_complete(plan, layout):
    ops = [s.operation for s in plan.segments]
    for op in ("add", "mix", "pour", "bake", "flip", "transfer"):
        assert op in ops, op
    # both ingredient bowls, then whisk, ladle, turner (twice: flip and transfer)
    assert _grabs(plan) == ["F0", "A0", "T0", "T1", "T2", "T2"]
    assert [s.primitive for s in plan.segments if s.operation == "add"].count("add") == 2
    assert sorted(s.wait_s for s in plan.segments if s.primitive == "wait") == [120.0, 180.0]
    assert [s.change for s in plan.segments if s.primitive == "change"] == ["hot_plate=medium", "hot_plate=low"]
    assert plan.skipped == ()
    assert plan.segments[0].primitive == "home" and plan.segments[-1].primitive == "home"
    scene = build_scene(layout)
    assert np.allclose(plan.segments[-1].positions[-1], scene.q_home)
    for segment in plan.segments:
        assert not segment.positions.flags.writeable
        assert np.all(segment.positions >= scene.q_lower - 1e-9) and np.all(segment.positions <= scene.q_upper + 1e-9)
        if len(segment.times) > 1:
            velocity = np.abs(np.diff(segment.positions, axis=0)) / np.diff(segment.times)[:, None]
            assert np.all(velocity <= scene.v_max * 1.02)
            assert np.max(np.abs(np.diff(segment.positions, axis=0))) <= math.radians(1.0)


def test_pancake_plans_completely_in_the_default_layout():
    from kitchen_planner.planning.verify import verify_plan

    plan, stats, layout = planned("default")
    _check_complete(plan, layout)
    # the straight joint line where it is free, a sampled path where it is not
    assert stats.path_methods.count("straight") > 0 and any(m != "straight" for m in stats.path_methods)
    verify_plan(plan, layout)


def _pose_at(track, t, last=True):
    """The food track's pose (4x4) recorded at time t: the last one (after an event) or the first (before it)."""
    (indices,) = np.nonzero(np.isclose(track.times, t))
    return track.poses[indices[-1] if last else indices[0]]


def _lower_face_z(pose, thickness=0.01):
    """Height (m) of a disc's lower face centre: its origin when its z points up, else its other face."""
    return pose[2, 3] + (thickness * pose[2, 2] if pose[2, 2] < 0.0 else 0.0)


def test_the_flip_turns_the_pancake_body_over_and_the_turner_serves_it():
    """The batter poured on the hot plate is a pancake body; the turner's blade goes in under it (a few mm above the
    surface), carries it through the blade's turn and lets it land turned over by 180 deg; the turner then serves the
    same body onto the plate."""
    plan, _, layout = planned("default")
    (pancake,) = plan.foods
    assert [s for _, s in pancake.surfaces] == ["hot_plate", "", "hot_plate", "", "plate"]
    (t_poured, _), (t_loaded, _), (t_turned, _), (t_served, _), (t_landed, _) = pancake.surfaces
    scene = build_scene(layout)
    surface = scene.frame_pose("hot_plate", "centre").translation()
    pour_end = max(s.times[-1] for s in plan.segments if s.operation == "pour")
    flip_start = min(s.times[0] for s in plan.segments if s.operation == "flip")
    assert pour_end <= t_poured <= flip_start  # there after the pour, before the flip
    lying = _pose_at(pancake, t_poured)
    assert lying[2, 2] == pytest.approx(1.0) and lying[:2, 3] == pytest.approx(surface[:2], abs=1e-6)
    assert _lower_face_z(lying) == pytest.approx(surface[2], abs=0.002)
    # the blade went in between the disc and the surface: the disc rides on it where it lay, its lower face (on the
    # blade's top face) at least the blade's 4 mm and at most 20 mm above the surface (the motion library asks for
    # the blade's centre 12 mm above it; IK's tolerance lets it rise to 15 mm, the disc tilted with the blade)
    on_blade = _pose_at(pancake, t_loaded)
    assert 0.004 <= _lower_face_z(on_blade) - surface[2] <= 0.020
    assert on_blade[:2, 3] == pytest.approx(lying[:2, 3], abs=0.003)
    # carried through the turn: the blade turned it past vertical before letting go
    released = _pose_at(pancake, t_turned, last=False)
    blade_turn = math.degrees(math.acos(np.clip(on_blade[:3, 2] @ released[:3, 2], -1.0, 1.0)))
    assert blade_turn >= 105.0
    assert released[2, 3] > surface[2] + 0.1
    # landed turned over where it lay: its z axis points down, its other face on the surface
    turned = _pose_at(pancake, t_turned)
    assert math.degrees(math.acos(np.clip(lying[:3, 2] @ turned[:3, 2], -1.0, 1.0))) == pytest.approx(180.0, abs=3.0)
    assert turned[2, 2] < math.cos(math.radians(177.0))
    assert _lower_face_z(turned) == pytest.approx(surface[2], abs=0.002)
    assert turned[:2, 3] == pytest.approx(lying[:2, 3], abs=0.001)
    # served: the same body on the plate, still turned over
    plate = scene.frame_pose("plate", "centre").translation()
    served = _pose_at(pancake, t_landed)
    assert t_served < t_landed and served[2, 2] < -0.99
    assert served[:2, 3] == pytest.approx(plate[:2], abs=1e-6)
    assert _lower_face_z(served) == pytest.approx(plate[2], abs=0.002)


def test_plan_keeps_clearance():
    """Every empty-handed sample clears 0.5 mm over all pairs (the robot's own bodies keep 1 mm, the kitchen
    10 mm outside task contacts, which the verifier checks with its own model)."""
    plan, _, layout = planned("default")
    scene = build_scene(layout)
    checked = 0
    for segment in plan.segments:
        if segment.held_code is None:
            for q in segment.positions[::5]:
                assert scene.min_distance(q) >= 0.0005
                checked += 1
    assert checked > 100


@pytest.mark.parametrize("layout_name", ["compact", "mirrored"])
def test_pancake_plans_in_other_layouts(layout_name):
    from kitchen_planner.planning.verify import verify_plan

    plan, _, layout = planned(layout_name)
    _check_complete(plan, layout)
    verify_plan(plan, layout)


def _short_case():
    """One bowl poured into the mixing bowl: its first transit needs a sampled path (the straight line collides)."""
    from planning_cases import analysis

    return analysis("r", ["水"], [[["add", "A:水", "U:ボウル"]]])


def test_same_inputs_give_identical_plans(tmp_path):
    """Planned twice in one process, the same input gives the same arrays (every budget is a count, not a time)."""
    from kitchen_planner.export import job_joint_path, parse_job_file, plan_joint_path, write_job_file

    layout = load_layout()
    plan, stats = plan_recipe_with_stats(_short_case(), layout, PlannerOptions(seed=0))
    again = plan_recipe(_short_case(), layout, PlannerOptions(seed=0))
    assert any(m.startswith("rrt") for m in stats.path_methods)  # the sampled path is part of what is compared
    assert len(again.segments) == len(plan.segments)
    for a, b in zip(plan.segments, again.segments):
        assert (a.primitive, a.step, a.held_code, a.gripper, a.change, a.wait_s) == \
            (b.primitive, b.step, b.held_code, b.gripper, b.change, b.wait_s)
        assert np.array_equal(a.times, b.times) and np.array_equal(a.positions, b.positions)
    first, second = write_job_file(plan, tmp_path / "a.job"), write_job_file(again, tmp_path / "b.job")
    assert first.read_bytes() == second.read_bytes()
    # the job file of a planned trajectory parses back to the checked joint path (0.001 deg rounding)
    commanded = job_joint_path(parse_job_file(first), joint_names=plan.joint_names)
    expected = plan_joint_path(plan)
    assert commanded.shape == expected.shape
    assert np.max(np.abs(np.degrees(commanded - expected))) <= 0.0006


def test_rrt_connect_gives_the_same_path_on_a_slow_machine():
    """RRT-Connect's budget is iterations: a checker ten times slower (a loaded machine) finds the same path."""
    import time

    from kitchen_planner.planning.trajectory import rrt_connect_path

    scene = build_scene(load_layout())
    checker = scene.collision_checker()
    rng = np.random.default_rng(7)
    pairs = ((rng.uniform(scene.q_lower, scene.q_upper), rng.uniform(scene.q_lower, scene.q_upper)) for _ in range(3000))
    q0, q1 = next((a, b) for a, b in pairs if scene.is_collision_free(a) and scene.is_collision_free(b)
                  and not checker.CheckEdgeCollisionFree(a, b))  # two free configurations the straight line cannot join

    class SlowChecker:
        def CheckConfigCollisionFree(self, q):
            started = time.perf_counter()
            while time.perf_counter() - started < 1e-4:
                pass
            return checker.CheckConfigCollisionFree(q)

    fast = rrt_connect_path(checker, q0, q1, scene.q_lower, scene.q_upper, seed=5, max_iterations=5000)
    slow = rrt_connect_path(SlowChecker(), q0, q1, scene.q_lower, scene.q_upper, seed=5, max_iterations=5000)
    assert np.array_equal(fast, slow)
    assert np.allclose(fast[0], q0) and np.allclose(fast[-1], q1)


def test_unreachable_object_fails_before_planning():
    layout = load_layout().with_poses({"mixing_bowl": (0.62, 0.0, 0.0, 0.0)})
    calls = []
    with pytest.raises(SceneError) as error:
        plan_recipe(pancake_analysis(), layout, progress=lambda *args: calls.append(args))
    assert error.value.code in ("E510", "E511") and "mixing_bowl" in str(error.value)
    assert calls == []


def test_overlapping_layout_fails_before_planning():
    default = load_layout()
    x, y, z, yaw = default.object("mixing_bowl").pose
    layout = default.with_poses({"plate": (x, y, z, yaw)})
    with pytest.raises(SceneError) as error:
        plan_recipe(pancake_analysis(), layout, progress=lambda *args: pytest.fail("planning started"))
    assert error.value.code == "E510"


def test_planning_error_names_task_primitive_and_constraint():
    # skip the layout check so that planning itself meets the unreachable bowl
    layout = load_layout().with_poses({"mixing_bowl": (0.62, 0.0, 0.0, 0.0)})
    with pytest.raises(PlanningError) as error:
        plan_recipe(pancake_analysis(), layout, PlannerOptions(validate=False))
    message = str(error.value)
    assert message.startswith("[E60") and "step 1 task 1 (add)" in message and "primitive" in message
    assert "violated:" in message and "mixing_bowl" in message


PANCAKE_TEXT = (Path(__file__).resolve().parent.parent / "examples" / "pancake.txt").read_text(encoding="utf-8")


def _recipe_file(tmp_path):
    path = tmp_path / "pancake.txt"
    path.write_text(PANCAKE_TEXT, encoding="utf-8")
    return path


SHORT_RECIPE_TEXT = """玉ねぎ炒め

[材料]
玉ねぎ 1個
サラダ油 大さじ1

[作り方]
1. フライパンにサラダ油を入れ、中火で熱する。
2. 玉ねぎを入れて炒める。
"""


def test_plan_command_plans_a_recipe_from_its_real_analysis(tmp_path):
    """End to end, nothing stubbed: recipe file -> analysis -> composed kitchen -> Drake plan -> verification ->
    files.  (A short recipe: the full pancake in its composed kitchen is the README's main command.)"""
    from click.testing import CliRunner

    from kitchen_planner.export import parse_job_file
    from kitchen_planner.cli.planning import plan_command

    recipe = tmp_path / "tamanegi.txt"
    recipe.write_text(SHORT_RECIPE_TEXT, encoding="utf-8")
    job, data = tmp_path / "job.txt", tmp_path / "plan.json"
    result = CliRunner().invoke(plan_command, [str(recipe), "-o", str(job), "--json", str(data)])
    assert result.exit_code == 0, result.output
    assert "verified" in result.output
    commands = parse_job_file(job).commands
    assert commands[0].kind == "home"
    assert sum(1 for c in commands if c.kind == "grip") >= 4  # the oil's and the onion's containers at least
    assert {c.kind for c in commands} >= {"home", "move", "grip", "change"}
    assert data.exists()


def test_plan_command_refuses_a_broken_plan_and_writes_nothing(tmp_path, monkeypatch):
    import dataclasses

    from click.testing import CliRunner

    import kitchen_planner.planning.planner as planner_module
    from kitchen_planner.cli.planning import plan_command

    plan, stats, layout = planned("default")
    index = next(i for i, s in enumerate(plan.segments) if s.primitive == "move" and len(s.times) > 10)
    positions = np.array(plan.segments[index].positions)
    positions[len(positions) // 2, 0] = build_scene(layout).q_upper[0] + 0.1
    segments = list(plan.segments)
    segments[index] = dataclasses.replace(segments[index], positions=positions)
    broken = dataclasses.replace(plan, segments=tuple(segments))
    monkeypatch.setattr(planner_module._RecipeRun, "plan_from", lambda self, position: None)
    monkeypatch.setattr(planner_module._RecipeRun, "finish", lambda self: (broken, stats))
    job = tmp_path / "job.txt"
    result = CliRunner().invoke(plan_command, [str(_recipe_file(tmp_path)), "-o", str(job), "--strict",
                                               "--layout", str(Path(layout.path))])
    assert result.exit_code == 1
    # the independent verifier's codes (E73x: here the jump's velocity or the joint limit), not the old E701
    assert "[E73" in result.output and "Traceback" not in result.output
    assert not job.exists()


def test_plan_command_checks_every_output_before_planning_and_keeps_the_old_files(tmp_path, monkeypatch):
    """An output in a missing directory is E714 before any analysis or planning; an existing job file stays."""
    from click.testing import CliRunner

    import kitchen_planner.planning.planner as planner_module
    from kitchen_planner.cli.planning import plan_command

    def must_not_plan(*args, **kwargs):
        raise AssertionError("planning started although an output path is bad")

    monkeypatch.setattr(planner_module, "plan_verified", must_not_plan)
    recipe = tmp_path / "small.txt"
    recipe.write_text("材料\n水 100ml\n作り方\n1. ボウルに水を入れる。\n", encoding="utf-8")
    old_job = tmp_path / "old.job"
    old_job.write_bytes(b"previous job file\n")
    result = CliRunner().invoke(plan_command, [str(recipe), "-o", str(old_job),
                                               "--json", str(tmp_path / "nodir" / "x.json")])
    assert result.exit_code == 1, result.output
    assert "[E714]" in result.output and "nodir" in result.output and "Traceback" not in result.output
    assert old_job.read_bytes() == b"previous job file\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["old.job", "small.txt"]  # no temporary left


def test_plan_command_bad_layout(tmp_path):
    from click.testing import CliRunner

    from kitchen_planner.cli.planning import plan_command

    layout = tmp_path / "bad.dmd.yaml"
    layout.write_text("directives:\n- add_model: {name: x, file: nowhere.sdf}\n", encoding="utf-8")
    result = CliRunner().invoke(plan_command, [str(_recipe_file(tmp_path)), "-o", str(tmp_path / "j.txt"),
                                               "--layout", str(layout)])
    assert result.exit_code == 1 and "[E50" in result.output and "Traceback" not in result.output


def test_not_executable_tasks_are_skipped_and_the_rest_plans():
    from kitchen_planner.planning.verify import verify_plan
    from planning_cases import analysis

    recipe = analysis("r", ["玉ねぎ", "水"], [[["cut", "F:玉ねぎ"]], [["add", "A:水", "U:ボウル"]],
                                            [["bake", "E:オーブン", "S:20分"]]])
    layout = load_layout()
    plan, stats = plan_recipe_with_stats(recipe, layout, PlannerOptions(seed=3))
    assert [(s.step, s.operation) for s in plan.skipped] == [(3, "bake")]  # cut: a prerequisite
    assert "オーブン" in plan.skipped[0].reason
    assert [(s.operation, s.status) for s in stats.statuses] == [("cut", "prerequisite"), ("add", "planned"),
                                                                 ("bake", "skipped")]
    assert [s.held_code for s in plan.segments if s.primitive == "grab"] == ["A0"]
    assert any(s.primitive == "add" for s in plan.segments)
    verify_plan(plan, layout)


def test_a_short_recipe_plans_and_verifies_in_its_composed_kitchen():
    """The kitchen composed for the recipe (a pan on a burner, the oil and onion in their containers)."""
    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.verify import verify_plan
    from planning_cases import analysis

    recipe = analysis("r", ["玉ねぎ", "油"], [[["add", "A:油", "E:フライパン"], ["heat", "C:medium"]],
                                             [["stir_fry", "F:玉ねぎ"]]])
    kitchen = compose_kitchen(recipe)
    plan, stats = plan_recipe_with_stats(recipe, kitchen.layout, PlannerOptions(seed=0))
    assert [s.status for s in stats.statuses] == ["planned"] * 3 and plan.skipped == ()
    assert [s.change for s in plan.segments if s.primitive == "change"] == ["burner_1=medium"]
    grabbed = [s.held_code for s in plan.segments if s.primitive == "grab"]
    codes = {o.name: o.code for o in ObjectDatabase.from_layout(kitchen.layout, recipe).objects}
    assert grabbed == [codes["ingredient_2"], codes["ingredient_1"], codes["turner"]]  # oil, onion, turner
    verify_plan(plan, kitchen.layout)


def test_a_task_that_cannot_be_planned_is_skipped_with_its_reason_when_allowed(monkeypatch):
    from kitchen_planner.planning import planner as planner_module
    from planning_cases import analysis

    recipe = analysis("r", ["水", "塩"], [[["add", "A:水", "U:ボウル"]], [["add", "A:塩", "U:ボウル"]]])
    real_motion = planner_module.RecipePlanner.motion

    def failing_motion(self, step, task, operation, primitive, held_code, context, *rest, **keywords):
        if step == 1 and primitive.held is not None:
            raise PlanningError(f"{context}: no joint configuration (test)", code="E601")
        return real_motion(self, step, task, operation, primitive, held_code, context, *rest, **keywords)

    monkeypatch.setattr(planner_module.RecipePlanner, "motion", failing_motion)
    with pytest.raises(PlanningError, match="E601"):
        plan_recipe(recipe, load_layout(), PlannerOptions(seed=0))
    plan, stats = plan_recipe_with_stats(recipe, load_layout(), PlannerOptions(seed=0, skip_unplannable=True))
    assert [(s.step, s.status) for s in stats.statuses] == [(1, "skipped"), (2, "planned")]
    assert "could not be planned" in plan.skipped[0].reason and "E601" in plan.skipped[0].reason
    assert {s.step for s in plan.segments if s.operation == "add"} == {2}  # nothing of step 1 is left


def test_a_plan_past_its_whole_budget_ends_with_a_coded_error_naming_the_primitive():
    """The whole plan's budget (PlannerOptions.plan_budget_s) ends it with E607 at the move that runs out, naming
    step, task and primitive; with skip_unplannable that task and every later one are skipped with that reason and
    the plan so far is kept (here: nothing but home)."""
    from planning_cases import analysis

    recipe = analysis("r", ["水", "塩"], [[["add", "A:水", "U:ボウル"]], [["add", "A:塩", "U:ボウル"]]])
    with pytest.raises(PlanningError) as error:
        plan_recipe(recipe, load_layout(), PlannerOptions(seed=0, validate=False, plan_budget_s=0.0))
    message = str(error.value)
    assert message.startswith("[E607]") and "step 1 task 1 (add)" in message and "primitive" in message
    plan, stats = plan_recipe_with_stats(recipe, load_layout(), PlannerOptions(seed=0, validate=False,
                                                                               skip_unplannable=True, plan_budget_s=0.0))
    assert [(s.step, s.status) for s in stats.statuses] == [(1, "skipped"), (2, "skipped")]
    first, second = plan.skipped
    assert first.reason.startswith("could not be planned: [E607]") and "step 1 task 1 (add)" in first.reason
    assert second.reason.startswith("not planned: the plan's time budget was spent ([E607]")
    assert {s.operation for s in plan.segments} == {"home"}
