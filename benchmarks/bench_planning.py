"""Benchmark of the planning stage; prints figures (nothing is asserted).

    PYTHONPATH=. python3 benchmarks/bench_planning.py [--layouts N] [--jobs J] [--seed S]

1. planning time per primitive and for the whole pancake recipe in the default layout;
2. success rate over N random valid layouts (layout.random_layout(seed), default 100);
3. on the same scenes and collision checkers, for every free transit the KTO planner solved in (1):
   OMPL RRT-Connect after simplification, retimed with the same Toppra limits (edge by edge, the
   polyline being the path), its planning time and path duration as ratios against the KTO planner's.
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
    from planning_cases import pancake_analysis  # the hand-made pancake analysis (gold tasks)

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


def _polyline_toppra(scene, waypoints, options):
    import numpy as np
    from pydrake.trajectories import PiecewisePolynomial

    from kitchen_planner.planning.trajectory import retime_toppra

    duration = 0.0
    for a, b in zip(waypoints[:-1], waypoints[1:]):
        if np.max(np.abs(b - a)) < 1e-9:
            continue
        edge = PiecewisePolynomial.FirstOrderHold([0.0, 1.0], np.column_stack([a, b]))
        times, _ = retime_toppra(scene, edge, options)
        duration += float(times[-1])
    return duration


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--layouts", type=int, default=100, help="random layouts for the success rate")
    parser.add_argument("--first-layout", type=int, default=0, help="seed of the first random layout")
    parser.add_argument("--skip-pancake", action="store_true", help="only the random layouts")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes for the random layouts")
    parser.add_argument("--seed", type=int, default=0, help="planner seed")
    args = parser.parse_args()
    logging.getLogger("drake").setLevel(logging.WARNING)

    from kitchen_planner.planning.layout import load_layout
    from kitchen_planner.planning.planner import PlannerOptions, RecipePlanner, plan_recipe_with_stats
    from kitchen_planner.planning.trajectory import TrajectoryOptions, rrt_connect_path

    layout = load_layout()
    options = PlannerOptions(seed=args.seed)
    if args.skip_pancake:
        _random_layouts(args)
        return
    plan, stats = plan_recipe_with_stats(_pancake(), layout, options)
    print(f"pancake, default layout: {stats.wall_time_s:.2f} s to plan {len(plan.segments)} primitives "
          f"(trajectory {plan.segments[-1].times[-1]:.1f} s including waits)")
    by_primitive: dict[str, list[float]] = {}
    for name, seconds in stats.primitive_times_s:
        by_primitive.setdefault(name, []).append(seconds)
    print(f"{'primitive':<10} {'count':>5} {'median s':>9} {'max s':>7} {'total s':>8}")
    for name, values in sorted(by_primitive.items(), key=lambda item: -sum(item[1])):
        print(f"{name:<10} {len(values):>5} {statistics.median(values):>9.3f} {max(values):>7.3f} {sum(values):>8.2f}")
    methods = {m: stats.path_methods.count(m) for m in sorted(set(stats.path_methods))}
    print("joint paths by method:", ", ".join(f"{m} {n}" for m, n in methods.items()))

    # 3. RRT-Connect on the same transits, scenes and checkers
    planner = RecipePlanner(layout, options)
    trajectory_options = TrajectoryOptions()
    rows = []
    for k, transit in enumerate(stats.transits):
        scene = planner.scene_for(transit.held)
        started = time.perf_counter()
        try:
            waypoints = rrt_connect_path(scene.collision_checker(), transit.q0, transit.q1, scene.q_lower,
                                         scene.q_upper, seed=k + 1, time_limit_s=5.0)
        except Exception as error:  # noqa: BLE001 - reported, the benchmark goes on
            print(f"  transit {k}: RRT-Connect failed: {error}")
            continue
        rrt_time = time.perf_counter() - started
        rrt_duration = _polyline_toppra(scene, waypoints, trajectory_options)
        rows.append((transit.planning_time_s, transit.duration_s, rrt_time, rrt_duration))
    if rows:
        kto_time = statistics.median(r[0] for r in rows)
        kto_duration = statistics.median(r[1] for r in rows)
        rrt_time = statistics.median(r[2] for r in rows)
        rrt_duration = statistics.median(r[3] for r in rows)
        print(f"free transits: {len(rows)} (of {len(stats.transits)})")
        print(f"  KTO + Toppra:         median {kto_time * 1000:7.1f} ms to plan, path duration {kto_duration:5.2f} s")
        print(f"  RRT-Connect + Toppra: median {rrt_time * 1000:7.1f} ms to plan, path duration {rrt_duration:5.2f} s")
        ratios_time = [r[2] / r[0] for r in rows]
        ratios_duration = [r[3] / r[1] for r in rows]
        print(f"  ratio RRT/KTO: planning time median {statistics.median(ratios_time):.2f}, "
              f"path duration median {statistics.median(ratios_duration):.2f} "
              f"(totals {sum(r[2] for r in rows) / sum(r[0] for r in rows):.2f} and "
              f"{sum(r[3] for r in rows) / sum(r[1] for r in rows):.2f})")

    _random_layouts(args)


def _random_layouts(args) -> None:
    """2. success over random layouts."""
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


if __name__ == "__main__":
    main()
