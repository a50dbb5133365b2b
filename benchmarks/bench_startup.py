"""Start-up time of `kitchen-planner analyze` on one recipe against a bare fugashi process, side by side.

    python3 benchmarks/bench_startup.py [--runs 5] [--limit 3] [--stages] [RECIPE]

Runs, alternately, ``python -c "import fugashi; fugashi.Tagger()"`` and ``kitchen-planner analyze RECIPE``
(the console entry of pyproject.toml's ``[project.scripts]`` called as its installed script calls it, with
the same interpreter), after one warm-up run of each that also
fills the bytecode cache and the vocabulary's caches (each in a scratch directory of its own: the user's
cache directory is shared with other checkouts, whose runs may prune its files mid-benchmark); prints the
median wall time of each and their ratio, and exits 1
when the ratio is above ``--limit`` (issue 9: at most 3).  ``--stages`` then prints where one run's CPU time
goes (imports by module group, the vocabulary load, the first analysis), each the least over ``--runs`` fresh
interpreters: for the owners of the modules, not part of the verdict.
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[1]
BARE_FUGASHI = [sys.executable, "-c", "import fugashi; fugashi.Tagger()"]


def console_entry() -> tuple[str, str]:
    """(module, function) of the ``kitchen-planner`` script in pyproject.toml (what pip's script imports)."""
    text = (REPOSITORY / "pyproject.toml").read_text(encoding="utf-8")
    found = re.search(r'^kitchen-planner\s*=\s*"([\w.]+):(\w+)"', text, re.MULTILINE)
    if found is None:
        raise SystemExit("pyproject.toml names no kitchen-planner script")
    return found.group(1), found.group(2)


def wall_time(command: list[str], environment: dict[str, str]) -> float:
    """Seconds of wall time for one run of ``command`` (its output discarded; a failure stops the benchmark)."""
    start = time.perf_counter()
    completed = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=REPOSITORY,
                               env=environment, check=False)
    elapsed = time.perf_counter() - start
    if completed.returncode != 0:
        raise SystemExit(f"{' '.join(command)} failed: {completed.stderr.decode(errors='replace').strip()}")
    return elapsed


#: One `analyze` run cut into stages, timed in CPU inside a fresh interpreter (what `main` does, in order).
STAGE_PROBE = r"""
import sys, time
marks, names = [time.process_time()], []
def mark(name):
    marks.append(time.process_time()); names.append(name)
import gc; gc.disable()  # as the console entry runs
import kitchen_planner.console; mark("import kitchen_planner.console (errors, json)")
import kitchen_planner.types; mark("import types (its dataclasses, with dataclasses, enum, typing)")
import kitchen_planner.analysis.vocabulary; mark("import vocabulary, morphology, textnorm, paths")
import kitchen_planner.analysis.reader; mark("import reader")
import kitchen_planner.analysis.inference, kitchen_planner.analysis.phrases, kitchen_planner.analysis.measures
mark("import inference, phrases, measures")
import kitchen_planner.analysis.extraction; mark("import extraction")
import kitchen_planner.analysis.sequencing; mark("import sequencing")
import kitchen_planner.analysis.pipeline, kitchen_planner.analysis.batch, kitchen_planner.analysis.document
import kitchen_planner.files
mark("import pipeline, batch, document, files")
import fugashi; mark("import fugashi (the reference pays it too)")
from kitchen_planner.analysis.morphology import tokenize
tokenize("塩"); mark("fugashi.Tagger() (the reference pays it too)")
from kitchen_planner.analysis.batch import worker_vocabulary
worker_vocabulary(); mark("vocabulary: digest stamp, compiled index from the cache")
from kitchen_planner.analysis.reader import read_recipe
recipe = read_recipe(sys.argv[1]); mark("read the recipe")
from kitchen_planner.analysis.pipeline import analyze_recipe
analysis = analyze_recipe(recipe); mark("first analysis (phrase tables, rules compiled on first use)")
from kitchen_planner.analysis.document import motion_code_tree
motion_code_tree(analysis); mark("output")
print(";".join(f"{name}={marks[i + 1] - marks[i]}" for i, name in enumerate(names)))
"""


def stage_times(recipe: str, runs: int, environment: dict[str, str]) -> dict[str, float]:
    """CPU seconds of each stage of STAGE_PROBE: the least over ``runs`` fresh interpreters."""
    least: dict[str, float] = {}
    for _ in range(max(1, runs)):
        completed = subprocess.run([sys.executable, "-c", STAGE_PROBE, recipe], capture_output=True, text=True,
                                   cwd=REPOSITORY, env=environment, check=False)
        if completed.returncode != 0:
            raise SystemExit(f"the stage probe failed: {completed.stderr.strip()}")
        for part in completed.stdout.strip().splitlines()[-1].split(";"):
            name, seconds = part.rsplit("=", 1)
            least[name] = min(least.get(name, float("inf")), float(seconds))
    return least


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("recipe", nargs="?", default=str(REPOSITORY / "examples" / "pancake.txt"))
    parser.add_argument("--runs", type=int, default=5, help="timed runs of each command")
    parser.add_argument("--limit", type=float, default=3.0, help="the largest acceptable ratio")
    parser.add_argument("--stages", action="store_true", help="also print where one run's CPU time goes")
    arguments = parser.parse_args(argv)
    module, function = console_entry()
    analyze = [sys.executable, "-c", f"import sys; from {module} import {function}; sys.exit({function}())",
               "analyze", arguments.recipe]
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as bytecode, tempfile.TemporaryDirectory() as caches:
        # As an installed package runs: compiled bytecode is kept (here in a scratch directory, so that a
        # PYTHONDONTWRITEBYTECODE in the caller's environment does not make every run recompile every module).
        environment = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        environment["PYTHONPYCACHEPREFIX"] = bytecode
        environment["KITCHEN_PLANNER_CACHE"] = caches
        wall_time(BARE_FUGASHI, environment)
        wall_time(analyze, environment)  # compiles the bytecode, and the vocabulary index if its cache is cold
        bare, ours = [], []
        for _ in range(max(1, arguments.runs)):
            bare.append(wall_time(BARE_FUGASHI, environment))
            ours.append(wall_time(analyze, environment))
        stages = stage_times(arguments.recipe, arguments.runs, environment) if arguments.stages else {}
    if stages:
        print("CPU of one run by stage (least of each over the runs; imports include their module-level set-up):")
        for name, seconds in stages.items():
            print(f"  {name:<62} {seconds * 1000:6.1f} ms")
        print(f"  {'sum (the interpreter start-up comes on top)':<62} {sum(stages.values()) * 1000:6.1f} ms")
    bare_median, ours_median = statistics.median(bare), statistics.median(ours)
    ratio = ours_median / bare_median
    print(f"bare fugashi.Tagger()      {bare_median * 1000:8.1f} ms (median of {len(bare)})")
    print(f"kitchen-planner analyze    {ours_median * 1000:8.1f} ms (median of {len(ours)}, {Path(arguments.recipe).name})")
    print(f"ratio                      {ratio:8.2f} (limit {arguments.limit:g}; runs {min(o / b for o, b in zip(ours, bare)):.2f}"
          f" to {max(o / b for o, b in zip(ours, bare)):.2f} against the bare run before each)")
    print(f"machine load (1 min)       {load_before:8.2f} before, {os.getloadavg()[0]:.2f} after, on {os.cpu_count()} cores")
    return 0 if ratio <= arguments.limit else 1


if __name__ == "__main__":
    sys.exit(main())
