"""The pseudo-execution code (SET / EXECUTE) and the `procedure` command."""

from __future__ import annotations

import json
import pathlib

import pytest
from click.testing import CliRunner

from kitchen_planner.planning.objects import ObjectDatabase
from kitchen_planner.planning.layout import load_layout
from kitchen_planner.planning.procedure import ProcedureLine, build_procedure, executability_report
from planning_cases import analysis, pancake_analysis

SHARED = pathlib.Path(__file__).resolve().parents[1].parent / "shared"


def procedure_for(recipe):
    return build_procedure(recipe, ObjectDatabase.from_layout(load_layout(), recipe))


def test_line_formatting():
    assert str(ProcedureLine(1, 0, "SET", "ボウル", "mixing_bowl")) == "SET ボウル (mixing_bowl)"
    assert str(ProcedureLine(1, 0, "EXECUTE", "add", "水 -> ボウル")) == "EXECUTE add 水 -> ボウル"


def test_pancake_procedure():
    procedure = procedure_for(pancake_analysis())
    lines = [str(line) for line in procedure.lines]
    executes = [line for line in lines if line.startswith("EXECUTE")]
    assert [e.split()[1] for e in executes] == ["add", "mix", "pour", "bake", "flip", "bake", "transfer"]
    assert "EXECUTE add ホットケーキミックス, 水 -> ボウル" in lines
    assert "SET 泡立て器 (whisk)" in lines and "SET お玉 (ladle)" in lines and "SET フライ返し (turner)" in lines
    assert lines.index("SET ボウル (mixing_bowl)") < lines.index("EXECUTE add ホットケーキミックス, 水 -> ボウル")
    assert procedure.skipped == ()
    assert "# step 4" in procedure.text()


def test_prerequisites_form_the_checklist_and_skipped_tasks_carry_step_and_reason():
    recipe = analysis("r", ["玉ねぎ", "水"], [[["cut", "F:玉ねぎ"]], [["add", "A:水", "U:ボウル"]],
                                            [["flip", "T:フライ返し"]]])
    procedure = procedure_for(recipe)
    assert procedure.checklist == ("before starting: cut 玉ねぎ (in ingredient_bowl_1)",)
    assert [(s.step, s.operation) for s in procedure.skipped] == [(3, "flip")]
    assert "not on a heater" in procedure.skipped[0].reason
    assert any(str(line) == "EXECUTE add 水 -> ボウル" for line in procedure.lines)
    text = procedure.text()
    assert text.startswith("# before starting: cut 玉ねぎ") and "SKIP flip" in text


def test_executability_report_counts_every_task():
    recipe = analysis("r", ["玉ねぎ", "水"], [[["cut", "F:玉ねぎ"]], [["add", "A:水", "U:ボウル"], ["cover"]]])
    report = executability_report(procedure_for(recipe).statuses, recipe="r")
    assert [(t["step"], t["operation"], t["status"]) for t in report["tasks"]] == [
        (1, "cut", "prerequisite"), (2, "add", "planned"), (2, "cover", "skipped")]
    assert all(t["reason"] for t in report["tasks"] if t["status"] != "planned")
    assert report["summary"] == {"planned": 1, "prerequisite": 1, "skipped": 1, "planned_share": 0.5}
    json.dumps(report)  # plain JSON values only


def test_procedure_command_reports_bad_layout(tmp_path):
    from kitchen_planner.cli.planning import procedure_command

    recipe = tmp_path / "r.txt"
    recipe.write_text("x", encoding="utf-8")
    bad = tmp_path / "bad.dmd.yaml"
    bad.write_text("directives: [", encoding="utf-8")
    result = CliRunner().invoke(procedure_command, [str(recipe), "--layout", str(bad)])
    assert result.exit_code == 1, result.output
    assert "[E502]" in result.output and "Traceback" not in result.output


@pytest.mark.skipif(not (SHARED / "recipes" / "pancake.txt").exists(), reason="needs ../shared/recipes")
def test_procedure_command_on_the_pancake_recipe():
    from kitchen_planner.cli.planning import procedure_command

    result = CliRunner().invoke(procedure_command, [str(SHARED / "recipes" / "pancake.txt")])
    assert result.exit_code == 0, result.output
    assert "EXECUTE add" in result.output and "EXECUTE flip" in result.output


def test_a_lid_put_back_after_a_task_is_printed_after_it():
    """「蓋をして煮込む。時々混ぜる」: lid off, mix, lid back on, in that order."""
    import dataclasses

    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.types import Code, CodeType
    from planning_cases import analysis

    recipe = analysis("r", ["水", "人参"], [[["add", "A:水", "F:人参", "E:鍋"], ["cover"], ["simmer", "C:low", "S:20分"],
                                          ["mix"]]])
    step = recipe.steps[0]
    sentence = step.sentences[0]
    tasks = list(sentence.tasks)
    tasks[1] = dataclasses.replace(tasks[1], verb=Code(CodeType.V, 0, "蓋をする", "蓋をする"))
    step = dataclasses.replace(step, sentences=(dataclasses.replace(sentence, tasks=tuple(tasks)),))
    recipe = dataclasses.replace(recipe, steps=(step,))
    kitchen = compose_kitchen(recipe, validate=False)
    text = build_procedure(recipe, ObjectDatabase.from_layout(kitchen.layout, recipe)).text().splitlines()
    executes = [line for line in text if line.startswith("EXECUTE")]
    mix = next(k for k, line in enumerate(executes) if line.startswith("EXECUTE mix"))
    assert executes[mix - 1] == "EXECUTE cover lid off 鍋" and executes[mix + 1] == "EXECUTE cover lid on 鍋"
