"""vocab/planning/models.tsv rows of session 12: a mould (型) is realised by the side-handled heatproof dish, a wok
(中華鍋) by the frying pan, a deep-frying pot (天ぷら鍋) by the pot; a task naming them is planned on those models (it
was refused: no model)."""

from __future__ import annotations

import pytest

from planning_cases import analysis, composed_kitchen_resolution


def _resolved(recipe):
    kitchen, resolved, snapshots = composed_kitchen_resolution(recipe)
    return snapshots[0], resolved


def test_batter_poured_into_the_mould_goes_into_the_heatproof_dish():
    """生地を型に流し入れる."""
    recipe = analysis("r", ["卵", "砂糖"], [[["add", "F:卵", "A:砂糖", "U:ボウル"], ["mix"]],
                                          [["pour", "F:@1", "U:型"]]])
    database, resolved = _resolved(recipe)
    pour = resolved[-1]
    assert pour.executable, pour.reason
    assert database.model_of(pour.target) == "heatproof_dish" and pour.sources == ("mixing_bowl",)


@pytest.mark.parametrize("code, model", [("E:中華鍋", "frying_pan"), ("E:天ぷら鍋", "pot")])
def test_a_wok_and_a_frying_pot_are_realised_by_the_pan_and_the_pot(code, model):
    recipe = analysis("r", ["油"], [[["add", "A:油", code], ["heat", "C:medium"]]])
    database, resolved = _resolved(recipe)
    add, heat = resolved
    assert add.executable and heat.executable, (add.reason, heat.reason)
    assert database.model_of(add.target) == model and heat.heater is not None
