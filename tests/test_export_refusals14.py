"""An exporter's refusal (the job file's or PacScript's check of what it writes) names the primitive it refuses and,
like the verifier's, skips only that task: the rest of the plan is planned again (planner.plan_verified); and
benchmarks/bench_coverage.py plans recipes in a process pool with the figures of one process."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from planning_cases import pancake_analysis, planned, replay_cached_plan

ROOT = Path(__file__).resolve().parents[1]


def test_the_job_file_and_pacscript_checks_name_the_primitive_they_refuse(tmp_path, kitchen):
    """A move sweeping through the hot plate: the sparse selection's refusal carries that move's segment index
    (before, it carried none, so the refusal could only end the whole plan)."""
    from kitchen_planner.errors import ExportError
    from kitchen_planner.export import write_job_file, write_pacscript
    from kitchen_planner.verification.path import refused_segment
    from test_verify import HIGH_LEFT, LOW_LEFT, LOW_RIGHT, plan_through

    _, verifier, _ = kitchen
    plan = plan_through(("move", HIGH_LEFT), ("move", LOW_LEFT), ("move", LOW_RIGHT))
    sweeping = len(plan.segments) - 1  # LOW_LEFT -> LOW_RIGHT crosses the hot plate
    for writer in (write_job_file, write_pacscript):
        with pytest.raises(ExportError) as refusal:
            writer(plan, tmp_path / "out.txt", verify=verifier)
        assert refusal.value.code == "E731"
        assert refused_segment(refusal.value) == sweeping


def test_a_controller_limit_names_the_primitive_past_it():
    """E713 (a joint past the controller's own limits, from the joint map) names the first segment that leaves
    them: J1's upper limit set just below the plan's largest joint1 angle."""
    from kitchen_planner.errors import ExportError
    from kitchen_planner.export import JointMap
    from kitchen_planner.export.plan_path import _check_limits
    from kitchen_planner.verification.path import refused_segment
    from test_verify import HIGH_LEFT, HIGH_RIGHT, plan_through

    plan = plan_through(("move", HIGH_RIGHT), ("move", HIGH_LEFT), ("move", HIGH_RIGHT))
    peaks = [float(np.max(np.degrees(np.asarray(s.positions)[:, 0]))) for s in plan.segments]
    upper = max(peaks) - 0.5
    refused = next(k for k, peak in enumerate(peaks) if peak > upper)
    assert refused > 0, peaks
    axes = {f"J{k}": {"joint": f"joint{k}", "sign": 1, "offset_deg": 0.0} for k in range(1, 7)}
    axes["J1"].update(lower_deg=-170.0, upper_deg=upper)
    with pytest.raises(ExportError) as refusal:
        _check_limits(plan, JointMap.from_dict({"controller": "test", "axes": axes}, source="test"))
    assert refusal.value.code == "E713" and refused_segment(refusal.value) == refused


def _job_file_refusing_once(refuse_step: int, refuse_task: int, calls: list):
    """An export check that refuses, the first time, task (step, task)'s first primitive with E731 (as the job
    file's check of its written points would), then accepts."""
    from kitchen_planner.errors import ExportError
    from kitchen_planner.verification.path import note_segment

    def check(plan) -> None:
        calls.append(plan)
        if len(calls) == 1:
            index = next(i for i, s in enumerate(plan.segments) if (s.step, s.task) == (refuse_step, refuse_task))
            raise note_segment(ExportError(f"step {refuse_step}, primitive {plan.segments[index].primitive}: link6 "
                                           "is 9.9 mm from the pot as written (test refusal)", code="E731"), index)

    return check


@pytest.mark.slow
def test_a_task_the_job_files_check_refuses_is_skipped_and_the_rest_planned_again():
    """PLANNING (Drake, the pancake's last tasks planned again, about 30 s): the task the export check refuses is
    skipped with the exporter's coded reason, the rest planned (the verifier and the check accept the result);
    before, the refusal ended the plan."""
    from kitchen_planner.planning.planner import PlannerOptions, plan_verified

    reference, reference_stats, layout = planned("default")
    robot_tasks = [(s.step, s.task) for s in reference_stats.statuses if s.status == "planned"]
    refused = robot_tasks[-2]
    calls: list = []
    plan, stats, report = plan_verified(pancake_analysis(), layout, PlannerOptions(seed=0, skip_unplannable=True),
                                        exports=(("job file", _job_file_refusing_once(*refused, calls)),))
    assert len(calls) == 2 and report.checked_configurations > 0
    status = {(s.step, s.task): s for s in stats.statuses}
    assert status[refused].status == "skipped"
    assert status[refused].reason.startswith("refused by the job file's check: [E731]")
    assert all(status[key].status == "planned" for key in robot_tasks if key != refused)
    assert not any((s.step, s.task) == refused for s in plan.segments)
    assert calls[1] is plan  # the plan returned is the one the check accepted


def test_without_skip_unplannable_an_export_refusal_stops_the_plan(monkeypatch):
    """--strict: the export check's refusal is raised as it is."""
    from kitchen_planner.errors import ExportError
    from kitchen_planner.planning import planner as planner_module

    reference, stats, layout = planned("default")
    refused = next((s.step, s.task) for s in stats.statuses if s.status == "planned")
    replay_cached_plan(monkeypatch, reference, stats, verify=lambda plan, layout, **kwargs: "report")
    with pytest.raises(ExportError, match=r"\[E731\]"):
        planner_module.plan_verified(pancake_analysis(), layout, planner_module.PlannerOptions(skip_unplannable=False),
                                     exports=(("job file", _job_file_refusing_once(*refused, [])),))


@pytest.mark.slow
def test_bench_coverage_plans_in_a_pool_with_the_figures_of_one_process(tmp_path):
    """PLANNING (two one-step recipes, twice each, about a minute): ``--jobs 2`` gives each recipe the statuses and
    verdict ``--jobs 1`` gives, in the order of the recipes."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import bench_coverage

    boil = tmp_path / "boil.txt"
    boil.write_text("お湯\n\n[材料]\n水 200ml\n\n[作り方]\n① 鍋に水を入れて中火にかける。\n", encoding="utf-8")
    whisk = tmp_path / "whisk.txt"
    whisk.write_text("卵液\n\n[材料]\n卵 1個\n牛乳 50ml\n\n[作り方]\n① ボウルに卵と牛乳を入れ、泡立て器で混ぜる。\n",
                     encoding="utf-8")
    one = [(path, statuses, verdict) for path, statuses, verdict, _ in bench_coverage.planned_in_order([boil, whisk], 1)]
    two = [(path, statuses, verdict) for path, statuses, verdict, _ in bench_coverage.planned_in_order([boil, whisk], 1,
                                                                                                       jobs=2)]
    assert [path for path, _, _ in two] == [boil, whisk]
    assert one == two
    assert all(verdict == "verified" and any(s.status == "planned" for s in statuses) for _, statuses, verdict in one)
