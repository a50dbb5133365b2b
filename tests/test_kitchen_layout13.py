"""Generated layouts (``--kitchen-seed``) of crowded kitchens: what the table has no room for is said, naming it and
the steps skipped for it, never dropped silently; a table that holds nothing names the piece that found no place
(session 13, issue 10)."""

from __future__ import annotations

import re

import pytest

from kitchen_planner.errors import SceneError
from kitchen_planner.planning import kitchen as kitchen_module
from kitchen_planner.planning.kitchen import VIRTUAL_PIECES, compose_kitchen
from kitchen_planner.planning.objects import ObjectDatabase
from kitchen_planner.planning.procedure import build_procedure
from planning_cases import analysis

def test_a_table_that_cannot_hold_the_kitchen_refuses_naming_the_piece_that_found_no_place():
    """Every virtual piece and twelve ingredient bowls: no greedy placement fits them, and E515 names the piece
    that most often found no place, not only that nothing fitted."""
    recipe = analysis("everything", ["材料"], [[["add", "F:材料", "E:鍋"]]])
    groups = tuple((f"材料{k}",) for k in range(12))
    with pytest.raises(SceneError) as caught:
        kitchen_module._placed_kitchen(recipe, VIRTUAL_PIECES, groups, 0, validate=False, tries=6)
    assert caught.value.code == "E515"
    named = caught.value.message.split("; ")[-1]
    assert "found no place" in named
    assert named.split(" ")[0] in {p.name for p in VIRTUAL_PIECES} | {f"ingredient_{k}" for k in range(1, 13)}


def test_pieces_left_out_are_said_with_the_steps_skipped_for_them():
    """A kitchen too crowded for every piece (test_kitchen's thirteen pieces and ten ingredients) states each piece
    it leaves out, and the steps that lose their task for it are exactly steps the procedure skips."""
    from test_kitchen import crowded_thirteen_pieces_recipe

    recipe = crowded_thirteen_pieces_recipe()
    kitchen = compose_kitchen(recipe, validate=False)
    assert kitchen.left_out, "this kitchen now fits whole: the test needs a more crowded one"
    lines = kitchen.left_out_lines()
    for name, why in kitchen.left_out:
        assert any(name in line and why in line for line in lines)
    statuses = build_procedure(recipe, ObjectDatabase.from_layout(kitchen.layout, recipe)).statuses
    skipped = {(s.step, s.operation) for s in statuses if s.status == "skipped"}
    assert set(kitchen.lost_tasks) <= skipped
    costs = sum(int(n) for _, why in kitchen.left_out for n in re.findall(r"the (\d+) tasks? needing it", why))
    assert len(kitchen.lost_tasks) <= costs
    if kitchen.lost_tasks:
        assert any(f"step {step} ({operation})" in lines[-1] for step, operation in kitchen.lost_tasks)


def test_a_kitchen_with_room_for_everything_says_nothing_left_out():
    recipe = analysis("r", ["玉ねぎ", "油"], [[["add", "A:油", "E:フライパン"], ["heat"]],
                                             [["stir_fry", "F:玉ねぎ"]], [["transfer", "U:皿"]]])
    kitchen = compose_kitchen(recipe, validate=False)
    assert kitchen.left_out == () and kitchen.lost_tasks == () and kitchen.left_out_lines() == ()
