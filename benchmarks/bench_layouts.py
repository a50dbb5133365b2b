"""Success rate of the whole pancake plan over random valid layouts (planned and verified); prints figures.

    cd /work/main && python3 benchmarks/bench_layouts.py [--layouts 100] [--first-layout 0] [--jobs 2] [--seed 0]

Each layout is ``layout.random_layout(seed)``; the recipe is the hand-made pancake analysis of
tests/planning_cases.py (gold tasks, so analysis does not decide the figure).  A layout counts as planned
when ``plan_recipe_with_stats`` and ``verify_plan`` both succeed; each failure's coded message is printed.
(Moved unchanged from the former bench_planning.py, which now compares the planner with OMPL.)

``--compose`` instead measures composing kitchens (``kitchen.compose_kitchen``, with its reach and collision check):
CPU seconds for tests/data/fixtures/twenty_ingredients.txt and for test_kitchen's two-burner twenty-ingredient
recipe, and which pieces each left out.
"""

from __future__ import annotations

import argparse
import logging
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))


def _pancake():
    from planning_cases import (
        pancake_analysis,  # the hand-made pancake analysis (gold tasks)
    )

    return pancake_analysis()


def _plan_random(seed_and_options):
    layout_seed, planner_seed = seed_and_options
    logging.getLogger("drake").setLevel(logging.WARNING)
    from kitchen_planner.errors import KitchenPlannerError
    from kitchen_planner.planning.layout import random_layout
    from kitchen_planner.planning.planner import PlannerOptions, plan_recipe_with_stats
    from kitchen_planner.planning.verify import verify_plan

    started = time.perf_counter()
    try:
        layout = random_layout(layout_seed)
        plan, _ = plan_recipe_with_stats(_pancake(), layout, PlannerOptions(seed=planner_seed))
        verify_plan(plan, layout)
        return layout_seed, "ok", time.perf_counter() - started
    except KitchenPlannerError as error:
        return layout_seed, str(error)[:160], time.perf_counter() - started


def _random_layouts(args) -> None:
    """Success over random layouts."""
    if args.layouts > 0:
        started = time.perf_counter()
        jobs = [(seed, args.seed) for seed in range(args.first_layout, args.first_layout + args.layouts)]
        with ProcessPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            results = list(pool.map(_plan_random, jobs))
        ok = [r for r in results if r[1] == "ok"]
        print(f"random layouts: {len(ok)}/{len(results)} planned and verified "
              f"({100.0 * len(ok) / len(results):.0f} %), median {statistics.median(r[2] for r in results):.1f} s "
              f"each, {time.perf_counter() - started:.0f} s wall with {args.jobs} workers")
        for seed, message, _ in results:
            if message != "ok":
                print(f"  seed {seed}: {message}")


def _compose() -> None:
    """CPU time of composing the two twenty-ingredient kitchens."""
    from kitchen_planner.analysis.pipeline import analyze_file
    from kitchen_planner.planning.kitchen import compose_kitchen
    from test_kitchen import TWENTY, two_burner_twenty_ingredient_recipe

    for label, recipe in (("fixtures/twenty_ingredients.txt", analyze_file(TWENTY)),
                          ("two burners, twenty ingredients", two_burner_twenty_ingredient_recipe())):
        started = time.process_time()
        kitchen = compose_kitchen(recipe)
        print(f"{label}: composed in {time.process_time() - started:.1f} s CPU, "
              f"{len(kitchen.layout.objects) - 2} pieces, {len(kitchen.ingredient_groups)} ingredient containers, "
              f"left out: {', '.join(name for name, _ in kitchen.left_out) or 'nothing'}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layouts", type=int, default=100, help="random layouts")
    parser.add_argument("--first-layout", type=int, default=0, help="seed of the first random layout")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes")
    parser.add_argument("--seed", type=int, default=0, help="planner seed")
    parser.add_argument("--compose", action="store_true", help="time composing the twenty-ingredient kitchens")
    arguments = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    if arguments.compose:
        _compose()
    else:
        _random_layouts(arguments)


if __name__ == "__main__":
    main()
