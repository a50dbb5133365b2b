"""Success rate of the whole pancake plan over random valid layouts (planned and verified); prints figures.

    cd /work/main && python3 benchmarks/bench_layouts.py [--layouts 100] [--first-layout 0] [--jobs 2] [--seed 0]

Each layout is ``layout.random_layout(seed)``; the recipe is the hand-made pancake analysis of
tests/planning_cases.py (gold tasks, so analysis does not decide the figure).  A layout counts as planned
when ``plan_recipe_with_stats`` and ``verify_plan`` both succeed; each failure's coded message is printed.
(Moved unchanged from the former bench_planning.py, which now compares the planner with OMPL.)

``--compose`` instead measures composing kitchens (``kitchen.compose_kitchen``, with its reach and collision check):
CPU seconds for tests/data/fixtures/twenty_ingredients.txt and for test_kitchen's two-burner twenty-ingredient
recipe, and which pieces each left out.

``--budget-rates [RECIPE]`` measures what a unit of the planner's work budget (``ik.WorkBudget``) costs: CPU
milliseconds of one distance query with its gradient and of one RRT-Connect iteration of a search that cannot
succeed (their ratio is ``ik.RRT_ITERATION_UNITS``), then plans RECIPE (default examples/pancake.txt) in its
composed kitchen and prints each move's units against its CPU seconds, and the units a CPU second over the moves
that searched (what ``PlannerOptions.move_budget_units`` is set from: about 90 CPU seconds of it).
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


def _unit_costs() -> float:
    """CPU ms of a distance query and of an RRT-Connect iteration in the default layout; returns their ratio."""
    import numpy as np
    from pydrake.autodiffutils import InitializeAutoDiff

    from kitchen_planner.errors import PlanningError
    from kitchen_planner.planning.clearance import apply_pair_bounds, distance_constraint
    from kitchen_planner.planning.ik import RRT_ITERATION_UNITS, WorkBudget
    from kitchen_planner.planning.layout import load_layout
    from kitchen_planner.planning.scene import build_scene
    from kitchen_planner.planning.trajectory import rrt_connect_path

    scene = build_scene(load_layout())
    apply_pair_bounds(scene, "move")
    constraint = distance_constraint(scene)
    rng = np.random.default_rng(0)
    configurations = [np.asarray(scene.q_home, float) + rng.uniform(-0.3, 0.3, 6) for _ in range(300)]
    started = time.process_time()
    for q in configurations:
        constraint.Eval(InitializeAutoDiff(q))
    query_ms = 1e3 * (time.process_time() - started) / len(configurations)
    q0 = np.asarray(scene.q_home, float)
    q1 = q0.copy()
    q1[0] += 0.6
    wall = q0[0] + 0.3  # a wall of invalid states between the ends: the search cannot succeed
    budget = WorkBudget()
    started = time.process_time()
    try:
        rrt_connect_path(scene.collision_checker(), q0, q1, scene.q_lower, scene.q_upper, seed=3, max_iterations=3000,
                         extra_valid=lambda q: abs(q[0] - wall) > 0.05, deadline=budget)
    except PlanningError:
        pass
    iterations = budget.used / RRT_ITERATION_UNITS
    iteration_ms = 1e3 * (time.process_time() - started) / iterations
    print(f"distance query {query_ms:.2f} ms CPU, RRT-Connect iteration {iteration_ms:.2f} ms CPU: "
          f"ratio {iteration_ms / query_ms:.1f} (RRT_ITERATION_UNITS = {RRT_ITERATION_UNITS})")
    return iteration_ms / query_ms


def _budget_rates(recipe: str) -> None:
    """Units against CPU seconds, move by move, planning ``recipe`` in its composed kitchen without count limits."""
    from kitchen_planner.analysis.pipeline import analyze_file
    from kitchen_planner.planning import planner as planner_module
    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.planner import PlannerOptions, plan_recipe_with_stats

    _unit_costs()
    moves: list[list] = []  # [budget, CPU s at its start, CPU s spent]
    original = planner_module.RecipePlanner._deadline

    def recorded(self):
        now = time.process_time()
        if moves:
            moves[-1][2] = now - moves[-1][1]
        budget = original(self)
        moves.append([budget, now, 0.0])
        return budget

    planner_module.RecipePlanner._deadline = recorded
    analysis = analyze_file(Path(recipe))
    layout = compose_kitchen(analysis).layout
    options = PlannerOptions(skip_unplannable=True, move_budget_units=None, task_budget_units=None,
                             plan_budget_units=None)
    plan_recipe_with_stats(analysis, layout, options)
    if moves:
        moves[-1][2] = time.process_time() - moves[-1][1]
    searched = [(b.used, cpu) for b, _, cpu in moves if b.used >= 1000]
    units, cpu = sum(u for u, _ in searched), sum(c for _, c in searched)
    print(f"{recipe}: {len(moves)} moves, {len(searched)} searched (at least 1000 units): {units} units in "
          f"{cpu:.1f} s CPU = {units / max(cpu, 1e-9):.0f} units a CPU second")
    if searched:
        rates = sorted(u / max(c, 1e-9) for u, c in searched)
        print(f"  per move: min {rates[0]:.0f}, median {statistics.median(rates):.0f}, max {rates[-1]:.0f} units/s; "
              f"largest move {max(u for u, _ in searched)} units")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layouts", type=int, default=100, help="random layouts")
    parser.add_argument("--first-layout", type=int, default=0, help="seed of the first random layout")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes")
    parser.add_argument("--seed", type=int, default=0, help="planner seed")
    parser.add_argument("--compose", action="store_true", help="time composing the twenty-ingredient kitchens")
    parser.add_argument("--budget-rates", nargs="?", const="examples/pancake.txt", metavar="RECIPE",
                        help="what a unit of the planner's work budget costs, move by move on RECIPE")
    arguments = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)
    if arguments.budget_rates:
        _budget_rates(arguments.budget_rates)
    elif arguments.compose:
        _compose()
    else:
        _random_layouts(arguments)


if __name__ == "__main__":
    main()
