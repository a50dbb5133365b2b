"""Analysis throughput on a generated corpus: recipes per second, cost over bare fugashi, memory.

    cd /work/main && PYTHONPATH=. python3 benchmarks/bench_analysis.py [--recipes 10000] [--jobs 0]

Generates ``--recipes`` recipe data files (seeded; words drawn from the vocabulary and
step templates in the style of web recipes) into a temporary folder, then prints:

- analysis wall time and throughput (recipes/s) with ``--jobs`` workers (0: all cores),
  streamed through :func:`kitchen_planner.analysis.batch.iter_analyses`;
- the total analysis time (sum of each recipe's own wall time, s) over the time bare
  fugashi takes to tokenise the same step text in one process (the ratio is per core);
- peak resident memory of this process and of the largest worker (MiB), and this
  process's memory at 10 % and 100 % of the stream (flat when results are not kept).

``--evaluate`` also writes gold files from the templates' expected tasks and times
``evaluate`` (analysis, scoring and diagnosis) over the same corpus.
"""

from __future__ import annotations

import argparse
import random
import resource
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kitchen_planner.analysis.batch import iter_analyses, resolve_jobs, worker_vocabulary  # noqa: E402
from kitchen_planner.analysis.textnorm import fold_width, split_sentences  # noqa: E402
from kitchen_planner.types import CodeType  # noqa: E402

FALLBACK_FOODS = ("玉ねぎ", "人参", "じゃがいも", "キャベツ", "豚肉", "鶏もも肉", "卵", "豆腐", "ブロッコリー", "しめじ")
#: Step templates and the tasks spec/motion-codes.md gives for them (for the synthetic gold of --evaluate).
STEP_TEMPLATES = (
    ("{F1}は一口大に切る。", [["cut", "F:{F1}"]]),
    ("{F1}と{F2}を{U}に入れ、{T}でよく混ぜる。",
     [["add", "F:{F1}", "F:{F2}", "U:{U}"], ["mix", "T:{T}", "S:よく"]]),
    ("{E}に{A1}をひき、{F1}を中火で炒める。", [["add", "E:{E}", "A:{A1}"], ["stir_fry", "F:{F1}", "C:medium"]]),
    ("{F2}を加えてさっと炒める。", [["add", "F:{F2}"], ["stir_fry", "S:さっと"]]),
    ("{E}に水を入れて沸騰させ、{F1}を3分茹でる。",
     [["add", "E:{E}", "A:水"], ["boil"], ["parboil", "F:{F1}", "S:3分"]]),
    ("{F1}の色が変わったら{F2}を加えて弱火で5分煮る。", [["add", "F:{F2}"], ["simmer", "C:low", "S:5分"]]),
    ("ひっくり返し、蓋をして2分焼く。", [["flip"], ["cover"], ["bake", "S:2分"]]),
    ("{U}に盛り付ける。", [["transfer", "U:{U}"]]),
    ("今回は冷凍のものを使いました。", "comment"),
    ("{F1}に{A1}をふり、10分ほど置く。", [["sprinkle", "F:{F1}", "A:{A1}"], ["rest", "S:10分"]]),
)


def _words(vocabulary, code_type: CodeType, fallback: tuple[str, ...] = ()) -> list[str]:
    words = [entry.word for entry in vocabulary.entries(code_type)]
    return words or list(fallback)


def generate_corpus(directory: Path, count: int, seed: int = 7, *, gold: bool = False) -> list[Path]:
    """Write ``count`` recipe data files (and, with ``gold``, ``gold/<stem>.yaml``); returns the recipe paths."""
    import yaml

    vocabulary = worker_vocabulary()
    rng = random.Random(seed)
    foods = _words(vocabulary, CodeType.F, FALLBACK_FOODS)
    seasonings = [word for word in _words(vocabulary, CodeType.A, ("塩", "醤油", "砂糖")) if word != "水"]
    large = _words(vocabulary, CodeType.E, ("フライパン", "鍋"))
    small = _words(vocabulary, CodeType.U, ("ボウル", "皿"))
    tools = _words(vocabulary, CodeType.T, ("菜箸",))
    if gold:
        (directory / "gold").mkdir(exist_ok=True)
    paths = []
    for number in range(count):
        chosen_foods = rng.sample(foods, 2)
        chosen_seasonings = rng.sample(seasonings, 2)
        fill = {"F1": chosen_foods[0], "F2": chosen_foods[1], "A1": chosen_seasonings[0],
                "A2": chosen_seasonings[1], "E": rng.choice(large), "U": rng.choice(small), "T": rng.choice(tools)}
        templates = [rng.choice(STEP_TEMPLATES) for _ in range(rng.randint(3, 7))]
        steps = [text.format(**fill) for text, _ in templates]
        text = (f"{chosen_foods[0]}の簡単炒め {number}\n今日のおかずにどうぞ。\n\n[ingredients]\n"
                f"{chosen_foods[0]} 1個\n{chosen_foods[1]} 100g\n{chosen_seasonings[0]} 大さじ1\n"
                f"{chosen_seasonings[1]} 少々\n\n[steps]\n"
                + "".join(f"{index}. {step}\n" for index, step in enumerate(steps, start=1)))
        path = directory / f"recipe-{number:05d}.txt"
        path.write_text(text, encoding="utf-8")
        paths.append(path)
        if gold:
            gold_steps = []
            for index, (_, expected) in enumerate(templates, start=1):
                if isinstance(expected, str):
                    gold_steps.append({"n": index, "excluded": expected})
                else:
                    gold_steps.append({"n": index, "tasks": [[part.format(**fill) for part in task]
                                                            for task in expected]})
            document = {"id": path.stem, "recipe": path.name, "steps": gold_steps}
            (directory / "gold" / f"{path.stem}.yaml").write_text(
                yaml.safe_dump(document, allow_unicode=True, sort_keys=False), encoding="utf-8")
    return paths


def _rss_mib() -> float:
    with open("/proc/self/statm") as stream:
        pages = int(stream.read().split()[1])
    return pages * resource.getpagesize() / 2**20


def _step_text(path: Path) -> list[str]:
    text = path.read_text(encoding="utf-8")
    body = text.split("[steps]", 1)[1]
    lines = [line.split(". ", 1)[1] for line in body.splitlines() if ". " in line]
    return [sentence for line in lines for sentence, _ in split_sentences(fold_width(line))]


def bare_tokenisation_s(paths: list[Path]) -> float:
    """Time for fugashi alone to tokenise every sentence of the steps, one process, s."""
    import fugashi

    tagger = fugashi.Tagger()
    sentences = [sentence for path in paths for sentence in _step_text(path)]
    started = time.perf_counter()
    for sentence in sentences:
        for node in tagger(sentence):
            node.feature.lemma  # read a field, as analysis does
    return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--recipes", type=int, default=10_000)
    parser.add_argument("--jobs", type=int, default=0, help="worker processes (0: all cores)")
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--evaluate", action="store_true",
                        help="also write synthetic gold from the templates and time `evaluate` on the corpus")
    arguments = parser.parse_args()
    if arguments.evaluate:
        evaluate_benchmark(arguments)
        return

    with tempfile.TemporaryDirectory(prefix="kp-bench-") as folder:
        started = time.perf_counter()
        paths = generate_corpus(Path(folder), arguments.recipes, arguments.seed)
        print(f"generated {len(paths)} recipes in {time.perf_counter() - started:.1f} s")

        jobs = resolve_jobs(arguments.jobs, len(paths))
        analysed = failed = 0
        total_analysis_s = 0.0
        tasks = 0
        rss_at_tenth = None
        started = time.perf_counter()
        for result in iter_analyses(paths, jobs=jobs):
            if result.ok:
                analysed += 1
                total_analysis_s += result.analysis.elapsed_s
                tasks += len(result.analysis.tasks)
            else:
                failed += 1
            if rss_at_tenth is None and analysed + failed >= len(paths) // 10:
                rss_at_tenth = _rss_mib()
        wall_s = time.perf_counter() - started
        rss_at_end = _rss_mib()

        tokenise_s = bare_tokenisation_s(paths)
        self_peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        child_peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024

    print(f"analysed {analysed} recipes ({failed} failed, {tasks} tasks) with {jobs} worker(s) "
          f"in {wall_s:.1f} s: {analysed / wall_s:.0f} recipes/s")
    print(f"total analysis time {total_analysis_s:.1f} s (sum over recipes); bare fugashi tokenisation "
          f"{tokenise_s:.2f} s; ratio {total_analysis_s / tokenise_s:.1f}x")
    print(f"peak memory: this process {self_peak:.0f} MiB, largest worker {child_peak:.0f} MiB; "
          f"this process at 10 % {rss_at_tenth or 0:.0f} MiB, at 100 % {rss_at_end:.0f} MiB")


def evaluate_benchmark(arguments) -> None:
    """Score the generated corpus against its template gold, streaming; prints throughput, memory, measures."""
    from kitchen_planner.evaluation.scoring import find_gold_pairs, iter_recipe_scores, summarise

    with tempfile.TemporaryDirectory(prefix="kp-bench-") as folder:
        started = time.perf_counter()
        generate_corpus(Path(folder), arguments.recipes, arguments.seed, gold=True)
        pairs, _ = find_gold_pairs(folder, Path(folder) / "gold")
        print(f"generated {len(pairs)} recipes with template gold in {time.perf_counter() - started:.1f} s")
        jobs = resolve_jobs(arguments.jobs, len(pairs))
        rss_at_tenth = None
        seen = 0

        def watched(scores):
            nonlocal rss_at_tenth, seen
            for score in scores:
                seen += 1
                if rss_at_tenth is None and seen >= len(pairs) // 10:
                    rss_at_tenth = _rss_mib()
                yield score

        started = time.perf_counter()
        evaluation = summarise(watched(iter_recipe_scores(pairs, jobs=jobs)), all_steps=False)
        wall_s = time.perf_counter() - started
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    child_peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    print(f"evaluated {seen} recipes with {jobs} worker(s) in {wall_s:.1f} s: {seen / wall_s:.0f} recipes/s")
    print(f"peak memory: this process {peak:.0f} MiB, largest worker {child_peak:.0f} MiB; "
          f"this process at 10 % {rss_at_tenth or 0:.0f} MiB, at 100 % {_rss_mib():.0f} MiB")
    print("synthetic corpus (template gold, not a benchmark of accuracy on real recipes):")
    for measure in ("recipe exact match (%)", "task precision", "task recall", "task F1"):
        print(f"  {measure}: {evaluation.measure(measure):.4g}")
    causes = evaluation.causes.set_index("cause")["task_problems"]
    print("  task problems by cause: " + ", ".join(f"{cause} {count}" for cause, count in causes.items() if count))


if __name__ == "__main__":
    main()
