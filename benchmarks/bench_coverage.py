"""How much of real recipes the robot can do: every task's status in the kitchen composed for its recipe.

    cd /work/main && python3 benchmarks/bench_coverage.py [PATH ...] [--plan N [--jobs J]] [--show-tasks] [--kitchen-seed 0]

PATH: recipe files or directories (default: the development corpora, ../shared/recipes, tests/data/devset,
tests/data/webstyle/dev, tests/data/webstyle/frozen, tests/data/webstyle3/dev, tests/data/webstyle4/dev,
tests/data/webstyle5/dev, and examples/pancake.txt; missing ones are left out).  Each recipe is analysed,
its kitchen composed (``kitchen.compose_kitchen`` with ``--kitchen-seed``; placement only, without the IK and collision check,
which does not change a task's status), and its procedure built: every task is planned (executable),
prerequisite (done by a person before cooking) or skipped with a reason.

Printed: one line per recipe (executable / non-prerequisite tasks), the executable share of all
non-prerequisite tasks, and the skip reasons as templates (objects, foods and numbers replaced by
placeholders) with counts, most frequent first.

``--plan N`` also motion-plans and verifies the first N recipes in their composed kitchens (checked by IK and
collision; slow: one to three minutes each): a task counts as planned and verified when the planner planned it, the
independent verifier accepted the whole plan and the job file's check accepted what it writes.  Their
planned+verified share is printed beside the procedure-level share of the same recipes.  ``--jobs J`` plans them in
a pool of J processes, one recipe a process; the lines are printed in the same order and with the same figures as
with one job (every planning budget is CPU time of the planning thread, ``ik.budget_clock``, so a process sharing
the machine plans the same).
"""

from __future__ import annotations

import argparse
import logging
import re
import sys
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

DEFAULT_PATHS = ("../shared/recipes", "tests/data/devset", "tests/data/webstyle/dev", "tests/data/webstyle/frozen",
                 "tests/data/webstyle3/dev", "tests/data/webstyle4/dev", "tests/data/webstyle5/dev",
                 "examples/pancake.txt")
RECIPE_SUFFIXES = (".txt", ".json", ".html", ".htm")


def recipe_files(paths) -> list[Path]:
    """Recipe files under ``paths`` (directories: their recipe files, sorted; missing paths left out)."""
    files: list[Path] = []
    for raw in paths:
        path = Path(raw) if Path(raw).is_absolute() else ROOT / raw
        if path.is_dir():
            files.extend(sorted(p for p in path.iterdir() if p.suffix in RECIPE_SUFFIXES and p.is_file()
                                and p.name.upper() != "SOURCES.MD"))
        elif path.is_file():
            files.append(path)
    return files


def _corpus_of(path: Path) -> str:
    """The corpus a recipe file belongs to: its directory relative to the repository (or the shared recipes)."""
    try:
        return str(path.parent.relative_to(ROOT))
    except ValueError:
        return str(path.parent)


def reason_template(reason: str, names) -> str:
    """A skip reason with its objects, foods and numbers replaced by placeholders (so reasons group)."""
    text = reason
    for name in sorted(names, key=len, reverse=True):
        if name:
            text = text.replace(name, "<x>")
    text = re.sub(r"\([^()]*\)", "", text)
    text = re.sub(r"\d+(\.\d+)?", "N", text)
    text = re.sub(r"@N", "<x>", text)
    text = re.sub(r"(<x>[,、 ]*)+", "<x> ", text)
    return re.sub(r"\s+", " ", text).strip()


def procedure_statuses(path: Path, seed: int = 0):
    """(analysis, kitchen, statuses) of one recipe in its composed kitchen of ``seed`` (placement only)."""
    from kitchen_planner.analysis.pipeline import analyze_file
    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.objects import ObjectDatabase
    from kitchen_planner.planning.procedure import build_procedure

    analysis = analyze_file(path)
    kitchen = compose_kitchen(analysis, seed=seed, validate=False)
    procedure = build_procedure(analysis, ObjectDatabase.from_layout(kitchen.layout, analysis))
    return analysis, kitchen, procedure.statuses


def plan_statuses(path: Path, seed: int):
    """Statuses after motion planning, verification and the job file's check of what it writes (as ``plan`` does)
    in the composed kitchen (checked by IK and collision), and the verdict: ``"verified"`` or the coded error that
    stopped planning or verification (a task the verifier or the job file's check refuses is skipped with the
    refusal and the rest planned again: planner.plan_verified)."""
    from kitchen_planner.analysis.pipeline import analyze_file
    from kitchen_planner.errors import KitchenPlannerError
    from kitchen_planner.export import job_file_text
    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.planner import PlannerOptions, plan_verified

    analysis = analyze_file(path)
    try:
        layout = compose_kitchen(analysis, seed=seed).layout
        _, stats, _ = plan_verified(analysis, layout, PlannerOptions(skip_unplannable=True),
                                    exports=(("job file", job_file_text),))
    except KitchenPlannerError as error:
        return (), str(error)[:200]
    return stats.statuses, "verified"


def _timed_plan(job: tuple[Path, int]):
    """(statuses, verdict, wall s) of :func:`plan_statuses` for ``job`` = (recipe, seed); runs in a pool worker."""
    logging.getLogger("drake").setLevel(logging.WARNING)
    started = time.perf_counter()
    statuses, verdict = plan_statuses(*job)
    return statuses, verdict, time.perf_counter() - started


def planned_in_order(paths, seed: int, jobs: int = 1):
    """(path, statuses, verdict, wall s) of each recipe in ``paths`` planned in the kitchen of ``seed``, in the order
    of ``paths``, as each becomes known: in this process (``jobs`` 1) or a pool of ``jobs`` processes, one recipe a
    process (a fresh process each, so no recipe inherits another's state)."""
    work = [(path, seed) for path in paths]
    if jobs <= 1:
        for job in work:
            yield (job[0], *_timed_plan(job))
        return
    with ProcessPoolExecutor(max_workers=jobs, max_tasks_per_child=1) as pool:
        for job, result in zip(work, pool.map(_timed_plan, work)):
            yield (job[0], *result)


def count(statuses) -> tuple[int, int]:
    """(executable, non-prerequisite) tasks."""
    from kitchen_planner.planning.procedure import PLANNED, PREREQUISITE

    robot = [s for s in statuses if s.status != PREREQUISITE]
    return sum(1 for s in robot if s.status == PLANNED), len(robot)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("paths", nargs="*", default=list(DEFAULT_PATHS))
    parser.add_argument("--plan", type=int, default=0, metavar="N", help="also plan and verify the first N recipes")
    parser.add_argument("--jobs", type=int, default=1, metavar="J",
                        help="plan --plan's recipes in J processes, one recipe a process (same results as 1)")
    parser.add_argument("--kitchen-seed", type=int, default=0)
    parser.add_argument("--show-tasks", action="store_true", help="print every skipped task with its reason")
    parser.add_argument("--top", type=int, default=25, help="skip reasons shown")
    args = parser.parse_args(argv)
    logging.getLogger("drake").setLevel(logging.WARNING)
    from kitchen_planner.errors import KitchenPlannerError
    from kitchen_planner.planning.objects import DURING_COOKING
    from kitchen_planner.planning.procedure import SKIPPED

    files = recipe_files(args.paths)
    if not files:
        print("no recipes found", file=sys.stderr)
        return 1
    reasons: Counter = Counter()
    by_operation: Counter = Counter()
    examples: dict[str, str] = {}
    executable = robot = prerequisites = 0
    per_recipe: dict[Path, tuple[int, int]] = {}
    per_corpus: dict[str, list[int]] = {}  # corpus -> [executable, non-prerequisite, a person's tasks during cooking]
    during_cooking = 0
    started = time.perf_counter()
    for path in files:
        label = f"{path.parent.name}/{path.name}"
        try:
            analysis, kitchen, statuses = procedure_statuses(path, args.kitchen_seed)
        except KitchenPlannerError as error:
            print(f"{label:44s} ERROR {str(error)[:120]}")
            reasons[f"(recipe) {error.code}"] += 1
            continue
        done, total = count(statuses)
        per_recipe[path] = (done, total)
        executable += done
        robot += total
        prerequisites += sum(1 for s in statuses if s.status == "prerequisite")
        corpus = per_corpus.setdefault(_corpus_of(path), [0, 0, 0])
        corpus[0] += done
        corpus[1] += total
        persons = sum(1 for s in statuses if s.status == SKIPPED and s.reason.endswith(DURING_COOKING))
        corpus[2] += persons
        during_cooking += persons
        names = {o.name for o in kitchen.layout.objects} | {o.vocab_word or "" for o in kitchen.layout.objects}
        names |= {i.name for i in analysis.recipe.ingredients}
        names |= {code.word for _, task in analysis.tasks for code in task.codes}
        share = f"{100.0 * done / total:5.1f} %" if total else "   - "
        left_out = f"; left out: {', '.join(name for name, _ in kitchen.left_out)}" if kitchen.left_out else ""
        print(f"{label:44s} {done:3d}/{total:3d} {share}  ({len(kitchen.ingredient_groups)} containers, "
              f"{len(kitchen.pieces)} pieces{left_out})", flush=True)
        for status in statuses:
            if status.status != SKIPPED:
                continue
            template = f"{status.operation}: {reason_template(status.reason, names)}"
            reasons[template] += 1
            by_operation[status.operation] += 1
            examples.setdefault(template, f"{label} step {status.step}: {status.reason}")
            if args.show_tasks:
                print(f"    skip step {status.step} {status.operation}: {status.reason}")
    elapsed = time.perf_counter() - started
    print()
    print(f"recipes: {len(per_recipe)} of {len(files)}; tasks: {executable + (robot - executable) + prerequisites} "
          f"({prerequisites} prerequisite)")
    if robot:
        print(f"executable share of non-prerequisite tasks (procedure level): {executable}/{robot} = "
              f"{100.0 * executable / robot:.1f} %   ({elapsed:.0f} s)")
        print(f"  leaving out the {during_cooking} tasks without a motion that a person must do during cooking: "
              f"{executable}/{robot - during_cooking} = {100.0 * executable / max(robot - during_cooking, 1):.1f} %")
        for name, (done, total, persons) in per_corpus.items():
            if total:
                print(f"  {name:40s} {done:4d}/{total:4d} = {100.0 * done / total:5.1f} %   "
                      f"(without a person's tasks during cooking: {100.0 * done / max(total - persons, 1):5.1f} %)")
    print()
    print("skipped, by operation: " + ", ".join(f"{op} {n}" for op, n in by_operation.most_common()))
    print(f"skip reasons (top {args.top}):")
    for template, n in reasons.most_common(args.top):
        print(f"  {n:4d}  {template}")
        if template in examples:
            print(f"        e.g. {examples[template][:150]}")
    if args.plan:
        print()
        planned_total = robot_total = procedure_done = 0
        for path, statuses, verdict, seconds in planned_in_order(list(per_recipe)[:args.plan], args.kitchen_seed,
                                                                 args.jobs):
            label = f"{path.parent.name}/{path.name}"
            done, total = count(statuses) if statuses else (0, per_recipe[path][1])
            planned_total += done
            robot_total += per_recipe[path][1]
            procedure_done += per_recipe[path][0]
            print(f"planned+verified {label:44s} {done:3d}/{per_recipe[path][1]:3d}  {verdict[:90]}  "
                  f"({seconds:.0f} s)", flush=True)
            for status in statuses:
                if status.status == SKIPPED:
                    print(f"    skip step {status.step} {status.operation}: {status.reason[:160]}", flush=True)
        if robot_total:
            print(f"planned and verified share ({min(args.plan, len(per_recipe))} recipes): {planned_total}/{robot_total} "
                  f"= {100.0 * planned_total / robot_total:.1f} % (procedure level on the same recipes: "
                  f"{100.0 * procedure_done / robot_total:.1f} %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
