"""Planning the pancake recipe with Drake: complete, within limits, deterministic, in several layouts.

Seeded and tolerance-based: success, limits and clearance are asserted, never joint values.
The default-layout plan is made once per session (planning_cases.planned) and shared with test_verify.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

import pytest

from kitchen_planner.errors import PlanningError, SceneError
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.planner import PlannerOptions, plan_recipe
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
    plan, stats, layout = planned("default")
    _check_complete(plan, layout)
    assert stats.path_methods.count("straight") > 0 and any(m.startswith("kto") for m in stats.path_methods)


def test_plan_keeps_clearance():
    """The planner keeps a 1 mm margin (verification allows 0): every empty-handed sample clears 0.5 mm."""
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


def test_same_inputs_give_identical_plans(tmp_path):
    from kitchen_planner.export import job_joint_path, parse_job_file, plan_joint_path, write_job_file

    plan, _, layout = planned("default")
    again = plan_recipe(pancake_analysis(), layout, PlannerOptions(seed=0))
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


def test_plan_command_plans_the_bundled_recipe_from_its_real_analysis(tmp_path):
    """End to end, nothing stubbed: recipe file -> analysis -> procedure -> Drake plan -> verification -> files."""
    from click.testing import CliRunner

    from kitchen_planner.export import parse_job_file
    from kitchen_planner.cli.planning import plan_command

    job, data = tmp_path / "job.txt", tmp_path / "plan.json"
    result = CliRunner().invoke(plan_command, [str(_recipe_file(tmp_path)), "-o", str(job), "--json", str(data)])
    assert result.exit_code == 0, result.output
    assert "verified" in result.output
    commands = parse_job_file(job).commands
    assert commands[0].kind == "home"
    assert sum(1 for c in commands if c.kind == "grip") >= 10  # bowls, whisk, ladle, turner: each grabbed and released
    assert {c.kind for c in commands} >= {"home", "move", "grip", "wait", "change"}
    assert data.exists()


def test_plan_command_refuses_a_broken_plan_and_writes_nothing(tmp_path, monkeypatch):
    import dataclasses

    from click.testing import CliRunner

    import kitchen_planner.planning.planner as planner_module
    from kitchen_planner.cli.planning import plan_command

    plan, _, layout = planned("default")
    index = next(i for i, s in enumerate(plan.segments) if s.primitive == "move" and len(s.times) > 10)
    positions = np.array(plan.segments[index].positions)
    positions[len(positions) // 2, 0] = build_scene(layout).q_upper[0] + 0.1
    segments = list(plan.segments)
    segments[index] = dataclasses.replace(segments[index], positions=positions)
    broken = dataclasses.replace(plan, segments=tuple(segments))
    monkeypatch.setattr(planner_module, "plan_recipe", lambda *args, **kwargs: broken)
    job = tmp_path / "job.txt"
    result = CliRunner().invoke(plan_command, [str(_recipe_file(tmp_path)), "-o", str(job)])
    assert result.exit_code == 1
    assert "[E701]" in result.output and "Traceback" not in result.output
    assert not job.exists()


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
    plan = plan_recipe(recipe, layout, PlannerOptions(seed=3))
    assert [(s.step, s.operation) for s in plan.skipped] == [(1, "cut"), (3, "bake")]
    assert "オーブン" in plan.skipped[1].reason
    assert [s.held_code for s in plan.segments if s.primitive == "grab"] == ["A0"]
    assert any(s.primitive == "add" for s in plan.segments)
    verify_plan(plan, layout)
