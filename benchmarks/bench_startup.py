"""Start-up time of `kitchen-planner analyze` on one recipe against a bare fugashi process, side by side.

    python3 benchmarks/bench_startup.py [--runs 5] [--limit 3] [RECIPE]

Runs, alternately, ``python -c "import fugashi; fugashi.Tagger()"`` and ``kitchen-planner analyze RECIPE``
(as ``python -m kitchen_planner.cli``, the same interpreter), after one warm-up run of each that also
fills the vocabulary's index cache and the bytecode cache (in a scratch directory); prints the median wall time of each and their ratio, and exits 1
when the ratio is above ``--limit`` (issue 9: at most 3).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[1]
BARE_FUGASHI = [sys.executable, "-c", "import fugashi; fugashi.Tagger()"]


def wall_time(command: list[str], environment: dict[str, str]) -> float:
    """Seconds of wall time for one run of ``command`` (its output discarded; a failure stops the benchmark)."""
    start = time.perf_counter()
    completed = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=REPOSITORY,
                               env=environment, check=False)
    elapsed = time.perf_counter() - start
    if completed.returncode != 0:
        raise SystemExit(f"{' '.join(command)} failed: {completed.stderr.decode(errors='replace').strip()}")
    return elapsed


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("recipe", nargs="?", default=str(REPOSITORY / "examples" / "pancake.txt"))
    parser.add_argument("--runs", type=int, default=5, help="timed runs of each command")
    parser.add_argument("--limit", type=float, default=3.0, help="the largest acceptable ratio")
    arguments = parser.parse_args(argv)
    analyze = [sys.executable, "-c", "import sys; from kitchen_planner.cli import main; sys.exit(main())",
               "analyze", arguments.recipe]
    with tempfile.TemporaryDirectory() as bytecode:
        # As an installed package runs: compiled bytecode is kept (here in a scratch directory, so that a
        # PYTHONDONTWRITEBYTECODE in the caller's environment does not make every run recompile every module).
        environment = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        environment["PYTHONPYCACHEPREFIX"] = bytecode
        wall_time(BARE_FUGASHI, environment)
        wall_time(analyze, environment)  # compiles the bytecode, and the vocabulary index if its cache is cold
        bare, ours = [], []
        for _ in range(max(1, arguments.runs)):
            bare.append(wall_time(BARE_FUGASHI, environment))
            ours.append(wall_time(analyze, environment))
    bare_median, ours_median = statistics.median(bare), statistics.median(ours)
    ratio = ours_median / bare_median
    print(f"bare fugashi.Tagger()      {bare_median * 1000:8.1f} ms (median of {len(bare)})")
    print(f"kitchen-planner analyze    {ours_median * 1000:8.1f} ms (median of {len(ours)}, {Path(arguments.recipe).name})")
    print(f"ratio                      {ratio:8.2f} (limit {arguments.limit:g})")
    return 0 if ratio <= arguments.limit else 1


if __name__ == "__main__":
    sys.exit(main())
