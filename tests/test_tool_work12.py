"""Knead (練る, こねる) and crush (つぶす) done with a held tool in a container (planning/tool_work.py,
vocab/planning/tool_work.tsv): resolved and checked as mixing tasks, their key poses the mixing circle's turned
longer, or pressed at points of it; planned and verified in the composed kitchen."""

from __future__ import annotations

import dataclasses
import math

import pytest

from kitchen_planner.errors import VocabularyError
from kitchen_planner.planning import motion_library as library
from kitchen_planner.planning.objects import (MIXING_OPERATIONS, OPERATIONS_WITHOUT_MOTION, TOOL_WORK_OPERATIONS,
                                             _read_planning_table, is_prerequisite)
from kitchen_planner.planning.tool_work import tool_work
from planning_cases import analysis, composed_kitchen_resolution, planned_and_verified


def _kneaded(*codes):
    """ボウルにひき肉と塩を入れ、(codes)こねる."""
    return analysis("r", ["ひき肉", "塩"], [[["add", "F:ひき肉", "A:塩", "U:ボウル"], ["knead", *codes]]])


def test_every_tool_work_operation_has_a_row_and_a_motion_and_none_is_without_motion():
    for op in TOOL_WORK_OPERATIONS:
        assert tool_work(op) is not None and op in MIXING_OPERATIONS and op not in OPERATIONS_WITHOUT_MOTION
        assert op in library.library_operations()
    assert tool_work("cut") is None and "cut" in OPERATIONS_WITHOUT_MOTION


def test_a_row_with_an_unknown_work_or_count_is_refused_naming_its_line(tmp_path):
    table = tmp_path / "tool_work.tsv"
    columns = ("operation", "work", "count", "example", "source")
    table.write_text("\t".join(columns) + "\nknead\tstirs\t3\tこねる\twritten for this test\n", encoding="utf-8")
    with pytest.raises(VocabularyError) as error:
        _read_planning_table(str(table), columns)
    assert error.value.code == "E225" and "tool_work.tsv:2" in str(error.value)
    table.write_text("\t".join(columns) + "\ncut\tpresses\t0\t切る\twritten for this test\n", encoding="utf-8")
    with pytest.raises(VocabularyError):
        _read_planning_table(str(table), columns)


def test_kneading_minced_meat_put_in_the_bowl_is_the_robots_with_the_turner():
    kitchen, resolved, snapshots = composed_kitchen_resolution(_kneaded("S:よく"))
    knead = resolved[-1]
    assert knead.executable, knead.reason
    assert knead.target == "mixing_bowl" and knead.tool == "turner"  # default_tools.tsv: no piece added for it
    assert set(snapshots[-1].object("mixing_bowl").contents) == {"ひき肉", "塩"}
    assert "turner" in {o.name for o in kitchen.layout.objects}


def test_kneading_turns_the_mixing_circle_the_rows_count_of_times():
    class Frames(library.FrameQuery):
        def has_frame(self, obj, frame):
            return True

        def horizontal_distance(self, obj, a, b):
            return None

        def vertical_distance(self, obj, a, b):
            return None

        def model_name(self, obj):
            return None

    _, resolved, _ = composed_kitchen_resolution(_kneaded())
    knead = resolved[-1]
    circle = next(p for p in library.task_motion(knead, Frames()).primitives if p.name == "mix")
    turns = tool_work("knead").count
    assert len([k for k in circle.key_poses if k.label.startswith("mix mixing_bowl turn")]) == \
        turns * (library.MIX_CIRCLE_POINTS + 1)
    strong = dataclasses.replace(knead, modifiers=("よく",))
    circle = next(p for p in library.task_motion(strong, Frames()).primitives if p.name == "mix")
    assert {k.label.split(" point")[0] for k in circle.key_poses if k.label.startswith("mix ")} == \
        {f"mix mixing_bowl turn {n}" for n in range(1, turns + 2)}


def test_crushing_presses_the_tip_down_at_points_of_the_mixing_circle_and_raises_it_between():
    recipe = analysis("r", ["じゃがいも"], [[["add", "F:じゃがいも", "U:ボウル"], ["crush", "T:スプーン"]]])
    _, resolved, _ = composed_kitchen_resolution(recipe)
    crush = resolved[-1]
    assert crush.executable and crush.tool == "spoon" and crush.target == "mixing_bowl", crush.reason
    primitives = library.task_motion(crush, None).primitives
    assert [p.grasp_object for p in primitives if p.name == "grab"] == ["spoon"]
    work = next(p for p in primitives if p.name == "mix")
    presses = [k for k in work.key_poses if k.label.startswith("press ")]
    assert len(presses) == tool_work("crush").count
    radius = library.MIX_RADIUS_FRACTION * library.DEFAULT_RIM_RADIUS_M
    assert presses[0].offset_m[:2] == (0.0, 0.0)
    for key in presses[1:]:
        assert math.hypot(*key.offset_m[:2]) == pytest.approx(radius)
    for key in presses:  # pressed at the mixing height, raised PRESS_RISE_M before and after
        assert key.offset_m[2] == pytest.approx(library.MIX_HEIGHT_M) and key.moving == "tip"
        k = work.key_poses.index(key)
        for side in (work.key_poses[k - 1], work.key_poses[k + 1]):
            assert side.offset_m[:2] == key.offset_m[:2]
            assert side.offset_m[2] == pytest.approx(library.MIX_HEIGHT_M + library.PRESS_RISE_M)


def test_a_tool_not_made_for_crushing_is_refused_by_the_preconditions():
    """菜箸でつぶす: the chopsticks (the tongs model) have two thin tips, no flat back to press with."""
    recipe = analysis("r", ["じゃがいも"], [[["add", "F:じゃがいも", "U:ボウル"], ["crush", "T:菜箸"]]])
    kitchen, resolved, _ = composed_kitchen_resolution(recipe)
    crush = resolved[-1]
    assert "tongs" in {o.name for o in kitchen.layout.objects}
    assert not crush.executable and "cannot crush" in crush.reason


def test_crushing_on_the_flat_plate_is_refused_with_the_reason():
    recipe = analysis("r", ["じゃがいも"], [[["add", "F:じゃがいも", "U:皿"], ["crush", "F:じゃがいも", "U:皿"]]])
    _, resolved, _ = composed_kitchen_resolution(recipe)
    crush = resolved[-1]
    assert not crush.executable and not is_prerequisite(crush)
    assert "is not a container food can be mixed in" in crush.reason


def test_knead_plans_and_verifies_in_the_composed_kitchen():
    """ボウルにひき肉と塩を入れてこねる: planned with Drake in the composed kitchen (the turner upright, circling in the
    bowl) and accepted by the independent verifier."""
    recipe = analysis("r", ["ひき肉", "塩"], [[["add", "F:ひき肉", "A:塩", "U:ボウル"], ["knead", "S:よく"]]])
    plan = planned_and_verified(recipe)
    knead = [s.primitive for s in plan.segments if s.operation == "knead"]
    assert "mix" in knead and "grab" in knead


def test_crush_in_the_pot_on_the_burner_plans_and_verifies():
    recipe = analysis("r", ["じゃがいも", "水"], [[["add", "F:じゃがいも", "A:水", "E:鍋"], ["boil"], ["heat_off"]],
                                               [["crush", "F:じゃがいも"]]])
    _, resolved, _ = composed_kitchen_resolution(recipe)
    crush = resolved[-1]
    assert crush.executable and crush.target == "pot" and crush.tool == "turner", crush.reason
    plan = planned_and_verified(recipe)
    assert "mix" in [s.primitive for s in plan.segments if s.operation == "crush"]


def test_a_crush_the_robot_cannot_place_on_raw_food_is_a_persons_task_before_starting():
    """「梅干しから種を外して細かく潰す」: the crush names no food and no container; the plum, trimmed by a person, is
    still raw in its ingredient container, so a person crushes it before starting too (mise-en-place, as before
    tool_work), not the robot in that small container nor skipped."""
    recipe = analysis("r", ["梅干し", "鶏肉"], [[["trim", "F:梅干し"], ["crush", "S:細かく"]],
                                              [["add", "F:鶏肉", "E:フライパン"]]])
    _, resolved, _ = composed_kitchen_resolution(recipe)
    trim, crush = resolved[:2]
    assert is_prerequisite(trim)
    assert not crush.executable and is_prerequisite(crush) and "梅干し" in crush.reason, crush.reason


def test_crush_with_the_spoon_in_the_bowl_plans_and_verifies():
    """じゃがいもをボウルに入れ、スプーンでつぶす: the spoon's back pressed at five points of the bowl."""
    recipe = analysis("r", ["じゃがいも"], [[["add", "F:じゃがいも", "U:ボウル"], ["crush", "T:スプーン"]]])
    plan = planned_and_verified(recipe)
    assert "mix" in [s.primitive for s in plan.segments if s.operation == "crush"]
