"""Golden cases for recipe analysis: one small recipe and its expected tasks per file.

Each ``tests/data/golden/<case>.yaml`` holds ``rule`` (the spec rule or paper failure cause it
checks), ``recipe`` (recipe data, spec/recipe-format.md) and ``expect`` (steps in the gold format
of spec/motion-codes.md section 5).  The analysis of ``recipe`` must match ``expect`` step by step.
"""

from __future__ import annotations

import re
import sys
import unicodedata
from collections import Counter
from pathlib import Path

import pytest
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kitchen_planner.evaluation.gold import (  # noqa: E402
    GoldCode,
    GoldStep,
    explain_step_mismatch,
    format_code,
    parse_gold,
    step_matches,
)
from kitchen_planner.types import Code, Exclusion, StepAnalysis  # noqa: E402

GOLDEN_DIRECTORY = Path(__file__).resolve().parent / "data" / "golden"
CASE_PATHS = sorted(GOLDEN_DIRECTORY.glob("*.yaml"))
MINIMUM_CASE_COUNT = 48
HARD_CASE_RULE_NUMBERS = range(1, 12)  # spec section 3a, rules 1-11
PAPER_FAILURE_CAUSES = range(1, 5)  # the paper's four causes of failure
REQUIRED_KEYS = ("rule", "recipe", "expect")

_HARD_CASE_RULE = re.compile(r"^3a\.(\d+)(?!\d)")
_EXCLUSION_RULE = re.compile(r"^2 exclusion ([a-z-]+)")
_PAPER_CAUSE_RULE = re.compile(r"^paper (\d+)\b")
_REFERENCE = re.compile(r"^@(\d+)$")


def load_case(path: Path) -> dict:
    """The parsed YAML document of one case file."""
    with path.open(encoding="utf-8") as handle:
        return yaml.safe_load(handle)


def gold_steps_of(case: dict, path: Path) -> tuple[GoldStep, ...]:
    """The case's ``expect`` list read as gold steps (raises GoldError on a malformed entry)."""
    return parse_gold({"id": path.stem, "recipe": "-", "steps": case["expect"]}, source=str(path)).steps


# --------------------------------------------------------------------------
# Step references: gold.code_matches accepts F:キャベツ (no reference) for F:@1|キャベツ, so the
# golden suite checks separately that every task carries exactly the references the gold names.


def _gold_reference(code: GoldCode) -> int | None:
    for word in code.words:
        found = _REFERENCE.match(unicodedata.normalize("NFKC", word).strip())
        if found:
            return int(found.group(1))
    return None


def _predicted_reference(code: Code) -> int | None:
    if code.ref is not None:
        return code.ref
    found = _REFERENCE.match(unicodedata.normalize("NFKC", code.word).strip())
    return int(found.group(1)) if found else None


def reference_problems(gold_step: GoldStep, step: StepAnalysis) -> list[str]:
    """Tasks (already matched by step_matches) whose step references differ from the gold's."""
    problems = []
    for index, (gold_task, task) in enumerate(zip(gold_step.tasks, step.tasks), start=1):
        wanted = Counter(r for r in map(_gold_reference, gold_task.codes) if r is not None)
        found = Counter(r for r in map(_predicted_reference, task.codes) if r is not None)
        if wanted != found:
            problems.append(f"step {gold_step.n}, task {index} {gold_task}: references "
                            f"{sorted(wanted.elements())} expected, predicted "
                            f"[{', '.join(format_code(code) for code in task.codes)}]")
    return problems


# --------------------------------------------------------------------------
# The golden comparison


def _step_text(step: StepAnalysis) -> str:
    return " / ".join(sentence.text for sentence in step.sentences)


@pytest.mark.parametrize("case_path", CASE_PATHS, ids=[path.stem for path in CASE_PATHS])
def test_golden_case(case_path: Path) -> None:
    from kitchen_planner.analysis.pipeline import analyze_text  # imported here: the file checks below run without it

    case = load_case(case_path)
    gold_steps = gold_steps_of(case, case_path)
    analysis = analyze_text(case["recipe"], source=case_path.name)
    predicted = {step.n: step for step in analysis.steps}

    failed = False
    report = [f"{case_path.name} ({case['rule']}): gold vs predicted, '!' marks a difference"]
    for gold_step in gold_steps:
        step = predicted.get(gold_step.n)
        if step is None:
            failed = True
            report.append(f"step {gold_step.n}: expected, but the analysis has steps {sorted(predicted)}")
            continue
        matches = step_matches(gold_step, step)
        references = reference_problems(gold_step, step) if matches else []
        failed = failed or not matches or bool(references)
        report.append(f"-- {_step_text(step)}")
        report.append(explain_step_mismatch(gold_step, step))
        report.extend(f"  ! {problem}" for problem in references)
    for n in sorted(set(predicted) - {gold_step.n for gold_step in gold_steps}):
        failed = True
        report.append(f"step {n}: in the analysis but not in expect: {_step_text(predicted[n])}")
    if failed:
        pytest.fail("\n".join(report), pytrace=False)


# --------------------------------------------------------------------------
# The case files themselves


@pytest.mark.parametrize("case_path", CASE_PATHS, ids=[path.stem for path in CASE_PATHS])
def test_case_file_is_complete(case_path: Path) -> None:
    case = load_case(case_path)
    assert isinstance(case, dict), f"{case_path.name}: a case file is one YAML mapping"
    missing = [key for key in REQUIRED_KEYS if key not in case]
    assert not missing, f"{case_path.name}: missing {', '.join(missing)}"
    assert isinstance(case["rule"], str) and case["rule"].strip(), f"{case_path.name}: empty rule"
    assert isinstance(case["recipe"], str) and re.search(r"^\s*[\[［](steps|作り方)[\]］]", case["recipe"], re.M), \
        f"{case_path.name}: recipe is not recipe data with a [steps] section"
    assert isinstance(case["expect"], list) and case["expect"], f"{case_path.name}: expect must list the steps"
    gold_steps = gold_steps_of(case, case_path)
    assert all(step.tasks or step.excluded for step in gold_steps), \
        f"{case_path.name}: every expected step has tasks or an exclusion"


def test_suite_has_enough_cases() -> None:
    assert len(CASE_PATHS) >= MINIMUM_CASE_COUNT, \
        f"{len(CASE_PATHS)} golden cases in {GOLDEN_DIRECTORY}, at least {MINIMUM_CASE_COUNT} wanted"


def test_rules_cover_the_spec_and_the_paper() -> None:
    cases = {path.stem: load_case(path) for path in CASE_PATHS}
    rules = {case["rule"].strip() for case in cases.values()}
    hard_case_rules = {int(m.group(1)) for m in map(_HARD_CASE_RULE.match, rules) if m}
    tagged_exclusions = {m.group(1) for m in map(_EXCLUSION_RULE.match, rules) if m}
    paper_causes = {int(m.group(1)) for m in map(_PAPER_CAUSE_RULE.match, rules) if m}
    used_exclusions = set()
    for path in CASE_PATHS:
        for step in gold_steps_of(cases[path.stem], path):
            used_exclusions.update([step.excluded] if step.excluded else [])
            used_exclusions.update(step.dropped)
    reasons = {reason.value for reason in Exclusion}

    assert len(rules) >= len(HARD_CASE_RULE_NUMBERS) + len(reasons) + len(PAPER_FAILURE_CAUSES)
    assert set(HARD_CASE_RULE_NUMBERS) <= hard_case_rules, \
        f"section 3a rules without a case: {sorted(set(HARD_CASE_RULE_NUMBERS) - hard_case_rules)}"
    assert reasons <= tagged_exclusions, f"exclusion reasons without a case: {sorted(reasons - tagged_exclusions)}"
    assert reasons <= used_exclusions, f"exclusion reasons no case expects: {sorted(reasons - used_exclusions)}"
    assert set(PAPER_FAILURE_CAUSES) <= paper_causes, \
        f"paper failure causes without a case: {sorted(set(PAPER_FAILURE_CAUSES) - paper_causes)}"
