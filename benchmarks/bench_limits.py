"""Time and peak memory of ``kitchen-planner analyze`` up to the largest recipe the reader accepts.

The reader's limits (kitchen_planner.analysis.reader: MAX_STEPS steps of MAX_STEP_CHARS characters,
MAX_INGREDIENTS ingredient lines of MAX_INGREDIENT_CHARS) bound the work; this script builds recipes of
1/8, 1/4, 1/2 and all of that size from the development set's own sentences and ingredients (each
ingredient line padded with a note to the longest accepted), runs the CLI on each in a fresh process (with
``--output-dir``, the costlier mode), and prints wall time, peak resident memory and characters per second.
Time should grow linearly (the last column near 1.0) and the largest run stay under 1 GB.

    python3 benchmarks/bench_limits.py            # four sizes
    python3 benchmarks/bench_limits.py --sizes 1  # only the largest accepted input
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from kitchen_planner.analysis.reader import (MAX_INGREDIENT_CHARS, MAX_INGREDIENTS,  # noqa: E402
                                             MAX_RECIPE_BYTES, MAX_STEP_CHARS, MAX_STEPS, parse_recipe_text)

DEVSET = ROOT / "tests" / "data" / "devset"


def _material() -> tuple[list[str], list[str]]:
    """The development set's step sentences and ingredient lines."""
    sentences: list[str] = []
    ingredients: list[str] = []
    for path in sorted(DEVSET.glob("*.txt")):
        recipe = parse_recipe_text(path.read_text(encoding="utf-8"), str(path))
        sentences += [s for step in recipe.steps for s in re.split(r"(?<=。)", step.text.replace("\n", "")) if s]
        ingredients += [line.strip() for line in path.read_text(encoding="utf-8").split("[作り方]")[0]
                        .split("[材料]")[-1].splitlines() if line.strip() and not line.strip().startswith("【")]
    return sentences, ingredients


def build_recipe(fraction: float, sentences: list[str], ingredients: list[str]) -> str:
    """A recipe of ``fraction`` of the largest accepted size: steps filled to MAX_STEP_CHARS."""
    step_count = max(1, round(MAX_STEPS * fraction))
    lines = ["上限の試験", "", "[材料]"]
    for index in range(max(1, round(MAX_INGREDIENTS * fraction))):
        name, _, quantity = ingredients[index % len(ingredients)].rpartition(" ")
        note = ("下ごしらえして食べやすく切ったもの、" * 10)[:MAX_INGREDIENT_CHARS - len(name) - len(quantity) - 3]
        lines.append(f"{name}（{note}） {quantity}")
    lines += ["", "[作り方]"]
    position = 0
    for number in range(1, step_count + 1):
        text = ""
        while True:
            sentence = sentences[position % len(sentences)]
            if len(text) + len(sentence) > MAX_STEP_CHARS:
                break
            text += sentence
            position += 1
        lines.append(f"{number}. {text}")
    return "\n".join(lines) + "\n"


def run_once(recipe: Path, out_dir: Path) -> tuple[float, float, int]:
    """Wall seconds, peak resident MB and exit code of one analyze run in a fresh process."""
    command = [sys.executable, "-c", "from kitchen_planner.cli import main; main()", "analyze",
               "--output-dir", str(out_dir), str(recipe)]
    start = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(process.pid, 0)
    elapsed = time.perf_counter() - start
    process.returncode = os.waitstatus_to_exitcode(status)
    if process.returncode != 0:
        print(process.stderr.read().decode("utf-8", "replace"), file=sys.stderr)
    process.stderr.close()
    return elapsed, usage.ru_maxrss / 1024, process.returncode


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=float, nargs="+", default=[0.125, 0.25, 0.5, 1.0],
                        help="fractions of the largest accepted input")
    arguments = parser.parse_args()
    sentences, ingredients = _material()
    work = Path(tempfile.mkdtemp(prefix="bench_limits."))
    try:
        baseline_rate = None
        print(f"limits: {MAX_STEPS} steps x {MAX_STEP_CHARS} characters, {MAX_INGREDIENTS} ingredients x "
              f"{MAX_INGREDIENT_CHARS} characters, {MAX_RECIPE_BYTES // (1024 * 1024)} MiB")
        print(f"{'size':>6} {'bytes':>10} {'steps':>6} {'characters':>11} {'seconds':>8} {'peak MB':>8} "
              f"{'chars/s':>9} {'time/linear':>11}")
        for fraction in arguments.sizes:
            text = build_recipe(fraction, sentences, ingredients)
            recipe = work / f"limit-{fraction:g}.txt"
            recipe.write_text(text, encoding="utf-8")
            parsed = parse_recipe_text(text, str(recipe))
            characters = sum(len(step.text) for step in parsed.steps)
            seconds, peak_mb, code = run_once(recipe, work / "out")
            rate = characters / seconds
            baseline_rate = baseline_rate or rate
            print(f"{fraction:>6g} {len(text.encode()):>10,} {len(parsed.steps):>6} {characters:>11,} "
                  f"{seconds:>8.2f} {peak_mb:>8.0f} {rate:>9,.0f} {baseline_rate / rate:>11.2f}"
                  + ("" if code == 0 else f"  exit {code}"))
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
