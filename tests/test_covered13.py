"""A pour into a covered pan on a switched-on heater puts the lid back on after it, unless a 蓋をする covers it later:
in its step, or first thing in the next step with only heater changes and waits between (objects._covered_later)."""

from __future__ import annotations

from kitchen_planner.planning.objects import lid_moves
from planning_cases import analysis, composed_kitchen_resolution
from test_resolver11 import with_verb


def _simmered_covered(next_step):
    """フライパンで玉ねぎを煮て蓋をする。溶き卵を回し入れ、火を止める。(次の手順)"""
    recipe = analysis("r", ["玉ねぎ", "卵", "だし汁"], [
        [["add", "F:玉ねぎ", "A:だし汁", "E:フライパン", "C:medium"], ["cover"], ["simmer"]],
        [["pour", "F:卵"], ["heat_off"]],
        next_step,
    ])
    return with_verb(recipe, 1, 1, "蓋をする")


def test_the_next_steps_cover_puts_the_lid_on_not_the_pour_before_it():
    recipe = with_verb(_simmered_covered([["cover"], ["rest", "S:1分"]]), 3, 0, "蓋をする")
    _, resolved, _ = composed_kitchen_resolution(recipe)
    pour, cover = resolved[3], resolved[5]
    lid_off, lid_on = lid_moves(pour)
    assert lid_off and not lid_on, pour  # taken off to pour, not put back
    assert cover.executable and lid_moves(cover)[1], cover.reason  # the next step's 蓋をする puts it on


def test_without_a_cover_after_it_the_lid_goes_back_on_after_the_pour():
    _, resolved, _ = composed_kitchen_resolution(_simmered_covered([["rest", "S:1分"]]))
    lid_off, lid_on = lid_moves(resolved[3])
    assert lid_off and lid_on
